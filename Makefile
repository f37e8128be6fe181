# splinelab: every target creates .venv on first use and installs what it needs.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
PY     := $(BIN)/python
PIP    := $(PY) -m pip --disable-pip-version-check -q
export PATH := $(abspath $(BIN)):$(PATH)
export MPLBACKEND ?= Agg
PORT   ?= 8888

.PHONY: lab test test-ui slides bench bench-grading release autograde feedback lint clean

$(PY):
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --upgrade pip

$(VENV)/.stamp-%: pyproject.toml | $(PY)
	$(PIP) install -e ".[$*]"
	touch $@

lab: $(VENV)/.stamp-lab
	MPLBACKEND= $(BIN)/jupyter lab --allow-root --no-browser --ip=127.0.0.1 --port=$(PORT) \
		--ServerApp.root_dir=lessons

test: $(VENV)/.stamp-test $(VENV)/.stamp-grading
	$(PY) -m pytest tests --ignore=tests/ui -q
	$(PY) -m pytest --nbval-lax --nbval-current-env -p no:randomly -q lessons

test-ui: $(VENV)/.stamp-all
	$(PY) -m pytest tests/ui -q

slides: $(VENV)/.stamp-test
	$(PY) scripts/build_slides.py

bench: $(VENV)/.stamp-all
	$(PY) benchmarks/run.py

release: $(VENV)/.stamp-grading
	$(PY) scripts/grading.py release

autograde: $(VENV)/.stamp-grading
	$(PY) scripts/grading.py autograde

feedback: $(VENV)/.stamp-grading
	$(PY) scripts/grading.py feedback

bench-grading: $(VENV)/.stamp-grading
	$(PY) benchmarks/bench_grading.py

lint: $(VENV)/.stamp-test
	$(BIN)/ruff check splinelab tests benchmarks scripts

clean:
	rm -rf build exercises/release exercises/autograded exercises/feedback exercises/gradebook.db \
		exercises/grades.csv
