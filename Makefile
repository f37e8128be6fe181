# splinelab: every target creates .venv on first use and installs what it needs.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
PY     := $(BIN)/python
PIP    := $(PY) -m pip --disable-pip-version-check -q
export PATH := $(abspath $(BIN)):$(PATH)
export MPLBACKEND ?= Agg
PORT   ?= 8888
COURSE ?= build/course
JUPYTER_LAB := MPLBACKEND= $(abspath $(BIN))/jupyter lab --allow-root --no-browser \
	--ip=127.0.0.1 --port=$(PORT)

.PHONY: lab lab-instructor test test-ui slides bench release autograde lint clean

$(PY):
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --upgrade pip

$(VENV)/.stamp-%: pyproject.toml | $(PY)
	$(PIP) install -e ".[$*]"
	touch $@

# The student's course: student-edition lessons and released exercises in $(COURSE)
# (scripts/editions.py; a notebook the student edited is kept), served with etc/student/
# (no news pop-up; nbgrader's validate and assignment list, no instructor tools).
lab: $(VENV)/.stamp-lab
	$(PY) scripts/editions.py student --out $(COURSE)
	cd $(COURSE) && JUPYTER_CONFIG_PATH=$(CURDIR)/etc/student $(JUPYTER_LAB) \
		--ServerApp.root_dir=.

# The instructor's lab: the whole checkout, full lessons (speaker notes; RISE: "Render as
# slides"), nbgrader's formgrader on the course in exercises/.
lab-instructor: $(VENV)/.stamp-lab
	cd exercises && JUPYTER_CONFIG_PATH=$(CURDIR)/etc/instructor $(JUPYTER_LAB) \
		--ServerApp.root_dir=$(CURDIR)

test: $(VENV)/.stamp-test $(VENV)/.stamp-grading
	$(PY) -m pytest tests --ignore=tests/ui -q
	$(PY) -m pytest --nbval-lax --nbval-current-env -p no:randomly -q lessons

test-ui: $(VENV)/.stamp-all
	$(PY) -m pytest tests/ui -q

slides: $(VENV)/.stamp-lab
	$(PY) scripts/build_slides.py

bench: $(VENV)/.stamp-all
	$(PY) benchmarks/run.py

release: $(VENV)/.stamp-grading
	$(PY) scripts/grading.py release

autograde: $(VENV)/.stamp-grading
	$(PY) scripts/grading.py autograde

lint: $(VENV)/.stamp-test
	$(BIN)/ruff check splinelab tests benchmarks scripts

clean:
	rm -rf build exercises/release exercises/autograded exercises/feedback exercises/gradebook.db \
		exercises/grades.csv
