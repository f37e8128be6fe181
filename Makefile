# splinelab: every target creates .venv on first use and installs what it needs.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
PY     := $(BIN)/python
PIP    := $(PY) -m pip --disable-pip-version-check -q
export PATH := $(abspath $(BIN)):$(PATH)
export MPLBACKEND ?= Agg
PORT   ?= 8888
LOAD   ?= 0
# make hub: the course on a local JupyterHub (run as root; see docs/deploy.md)
HUB_ROOT     ?= /srv/splinelab-hub
HUB_VENV     ?= /opt/splinelab-hub/venv
HUB_UV_DIR   ?= $(dir $(HUB_VENV))uv
# a Python every user may run (a pyenv build under /root is not): Debian's
HUB_PYTHON   ?= /usr/bin/python3
HUB_STUDENTS ?= 3
HUB_PORT     ?= 9200
HUB_SPAWN_PORTS ?= 9210-9249
HUB_HOME_SIZE   ?= 1G
HUB_DIR      := deploy/one-machine
CHP          := $(HUB_DIR)/node_modules/.bin/configurable-http-proxy
# the hub's commands (python -m splinelab_course hub ...) from the hub's environment, on this
# checkout's course package (its lessons, exercises and etc/)
HUB_CLI      := $(HUB_VENV)/bin/python -m splinelab_course hub
COURSE ?= build/course
# the course tooling (lessons, editions, slides, grading): one command line
COURSE_CLI := $(PY) -m splinelab_course
JUPYTER_LAB := MPLBACKEND= $(abspath $(BIN))/jupyter lab --allow-root --no-browser \
	--ip=127.0.0.1 --port=$(PORT)

.PHONY: help lab lab-instructor test test-ui bench-ui slides bench bench-grading release autograde \
	feedback lint clean clean-course hub hub-env hub-down test-hub

# the first target: `make` alone lists the targets and the variables they read
help:
	@echo "splinelab: make TARGET [VARIABLE=value ...]"
	@echo ""
	@echo "  lab              the student's course in JupyterLab (build/course/; PORT=$(PORT))"
	@echo "  lab-instructor   the whole checkout with speaker notes, RISE and the formgrader"
	@echo "  test             unit, property, symbolic-vs-numeric, grading tests and every lesson"
	@echo "  test-ui          the real-browser tests (Debian chromium; SPLINELAB_UI_PORTS=LO-HI)"
	@echo "  slides           every lesson as an offline reveal.js deck in build/slides/"
	@echo "  release          the student versions of the exercises (exercises/release/)"
	@echo "  autograde        grade exercises/submitted/ in the sandbox (grades.csv)"
	@echo "  feedback         one offline feedback page per student and assignment"
	@echo "  bench            speed and accuracy against scipy, bezier, geomdl and trimesh"
	@echo "  bench-ui         repaints per second and latency of every explorer in the browser"
	@echo "                   (LOAD=N: under N busy processes it starts and stops; LOAD=$(LOAD))"
	@echo "  bench-grading    grading throughput (submissions per minute)"
	@echo "  hub / hub-down   the course on a local JupyterHub (root; HUB_STUDENTS=$(HUB_STUDENTS),"
	@echo "                   HUB_PORT=$(HUB_PORT)), and its removal"
	@echo "  test-hub         a hub's release, submit, grade and feedback round trip in chromium"
	@echo "  lint             ruff"
	@echo "  clean            generated files; keeps build/course/ (a student's edited notebooks)"
	@echo "  clean-course     also deletes build/course/, edited notebooks included"
	@echo ""
	@echo "  PYTHON=$(PYTHON) VENV=$(VENV) COURSE=$(COURSE)"

$(PY):
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --upgrade pip

$(VENV)/.stamp-%: pyproject.toml | $(PY)
	$(PIP) install -e ".[$*]"
	touch $@

# The student's course: student-edition lessons and released exercises in $(COURSE)
# (python -m splinelab_course student; a notebook the student edited is kept), served with etc/student/
# (no news pop-up; nbgrader's validate and assignment list, no instructor tools).
lab: $(VENV)/.stamp-lab
	$(COURSE_CLI) student --out $(COURSE)
	cd $(COURSE) && JUPYTER_CONFIG_PATH=$(CURDIR)/etc/student $(JUPYTER_LAB) \
		--ServerApp.root_dir=.

# The instructor's lab: the whole checkout, full lessons (speaker notes; RISE: "Render as
# slides"), nbgrader's formgrader on the course in exercises/.
lab-instructor: $(VENV)/.stamp-lab
	cd exercises && JUPYTER_CONFIG_PATH=$(CURDIR)/etc/instructor $(JUPYTER_LAB) \
		--ServerApp.root_dir=$(CURDIR)

test: $(VENV)/.stamp-test $(VENV)/.stamp-grading
	$(PY) -m mypy
	$(PY) -m pytest tests --ignore=tests/ui -q -n 2 --dist loadgroup
	$(PY) -m pytest --doctest-modules splinelab --ignore=splinelab/widgets --ignore=splinelab/plot.py -q
	$(PY) -m pytest --nbval-lax --nbval-current-env -p no:randomly -q -n 2 --dist loadfile lessons

test-ui: $(VENV)/.stamp-all
	$(PY) -m pytest tests/ui -q -p no:randomly

bench-ui: $(VENV)/.stamp-all
	$(PY) benchmarks/bench_ui.py --runs 3 --load $(LOAD)

# the single-user environment of the hub: splinelab[lab,hub,grading] (grading: what the hub's
# grade needs beyond the lab, e.g. the feedback pages' sanitiser), not editable (the same install
# as deploy/kubernetes/Dockerfile), outside the checkout so students need no access to it; the
# hub runs from it too. uv makes and fills it (from an empty cache about 11 s here against 208 s
# for pip, docs/deploy.md), with bytecode compiled, as students cannot write __pycache__ there.
# The package itself is rebuilt each time (its sources changed).
UV := $(HUB_UV_DIR)/bin/uv
$(UV):
	$(PYTHON) -m pip --disable-pip-version-check -q install --target $(HUB_UV_DIR) "uv>=0.5"

$(HUB_VENV)/.stamp: pyproject.toml $(shell find splinelab splinelab_course -name '*.py') | $(UV)
	$(UV) venv -q --allow-existing --python $(HUB_PYTHON) $(HUB_VENV)
	$(UV) pip install -q --compile-bytecode --python $(HUB_VENV)/bin/python \
		--reinstall-package splinelab ".[lab,hub,grading]"
	find $(HUB_VENV) -maxdepth 1 -name .lock -exec chmod 0644 {} +  # uv makes it 0666
	touch $@

$(CHP): $(HUB_DIR)/package.json
	cd $(HUB_DIR) && npm install --no-audit --no-fund --silent
	touch $@

hub-env: $(HUB_VENV)/.stamp $(CHP)

# the hub runs from the same environment (it has jupyterhub); .venv is not needed
hub: hub-env
	$(HUB_CLI) up --root $(HUB_ROOT) --venv $(abspath $(HUB_VENV)) \
		--students $(HUB_STUDENTS) --port $(HUB_PORT) --spawn-ports $(HUB_SPAWN_PORTS) \
		--home-size "$(HUB_HOME_SIZE)" \
		--proxy $(abspath $(CHP))
	$(HUB_CLI) serve --root $(HUB_ROOT)

hub-down:
	$(HUB_CLI) down --root $(HUB_ROOT)

test-hub: $(VENV)/.stamp-all hub-env
	SPLINELAB_TEST_HUB=1 SPLINELAB_HUB_VENV=$(abspath $(HUB_VENV)) SPLINELAB_HUB_PROXY=$(abspath $(CHP)) \
		SPLINELAB_HUB_UV=$(abspath $(UV)) \
		$(PY) -m pytest tests/hub -q -p no:randomly

slides: $(VENV)/.stamp-lab
	$(COURSE_CLI) slides

bench: $(VENV)/.stamp-all
	$(PY) benchmarks/run.py

release: $(VENV)/.stamp-grading
	$(COURSE_CLI) release

autograde: $(VENV)/.stamp-grading
	$(COURSE_CLI) autograde

feedback: $(VENV)/.stamp-grading
	$(COURSE_CLI) feedback

bench-grading: $(VENV)/.stamp-grading
	$(PY) benchmarks/bench_grading.py

lint: $(VENV)/.stamp-test
	$(BIN)/ruff check splinelab splinelab_course tests benchmarks deploy/one-machine
	$(PY) -m mypy

# build/course/ holds the notebooks a student edited in `make lab`: clean keeps it, and says so
clean:
	find build -mindepth 1 -maxdepth 1 ! -name course -exec rm -rf {} + 2>/dev/null || true
	rm -rf exercises/release exercises/autograded exercises/feedback exercises/gradebook.db \
		exercises/grades.csv
	@if [ -d $(COURSE) ]; then echo "make clean: kept $(COURSE)/ (your course and edited" \
		"notebooks); make clean-course deletes it"; fi

clean-course: clean
	rm -rf $(COURSE)
