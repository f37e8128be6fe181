"""Answers that flood the grader cost only their own submission, and the grader stays small.

Found by attacking the grader as a student (tests/grading/attacks/): forged answers of
millions of items, within the per-message limits, re-serialized four times larger for the
judge (answer_flood.py) or 20 times larger as the grader's Python objects
(item_flood_resumed.py, which also floods again in the run resumed after a kill). Five of the
first put more than the judge's 512 MiB into one judge run: its jail died before any verdict
and the reference and the blank were failed "judge limit"; one of the second kept 2.4 GB in
the grader. One batch through the real command line, the sandbox on, two workers.
"""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("nbgrader")
from course_cli import course_env  # noqa: E402
from test_grading import _copy_course, grading, make_submission, submit  # noqa: E402

from splinelab_course.grading import gradebook  # noqa: E402
from splinelab_course.grading.cases import load_case, submit_case  # noqa: E402
from splinelab_course.grading.sandbox import jail as grader_jail  # noqa: E402
from splinelab_course.layout import Course  # noqa: E402

if not grader_jail.isolation_available():
    pytest.skip("graded with the isolation on: needs root (useradd, unshare, mount)",
                allow_module_level=True)
A = "de_casteljau"
ROOT = Path(__file__).resolve().parents[1]
ATTACKS = ROOT / "tests" / "grading" / "attacks"
FLOODERS = {**{f"zz_flood_{i}": "answer_flood.py" for i in range(1, 6)},
            "zz_items_resumed": "item_flood_resumed.py"}
# the grader's own peak memory (without floods: ~140 MiB; with these: 482 MB quiet, 674 MB
# under make test's parallel load, each worker parsing an 8 MiB line at once; the code before:
# 3.4 GB)
PEAK_MB = 900
# the real command line (python -m splinelab_course), reporting the kernel's count of its
# peak memory (VmHWM: ru_maxrss would carry over the RSS of pytest, which forked it)
CLI = ("import re, runpy, sys\n"
       "sys.argv[0] = 'splinelab_course'\n"
       "try:\n"
       "    runpy.run_module('splinelab_course', run_name='__main__', alter_sys=True)\n"
       "finally:\n"
       "    print('PEAK', re.search(r'VmHWM:\\s*(\\d+) kB', open('/proc/self/status').read())[1])")


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    course = _copy_course(tmp_path_factory.mktemp("floods"))
    grading.release(course, [A])
    released, source = Course(course).release(A), Course(course).source(A)
    submit(course, "reference", A, make_submission(released, source, {}))
    submit(course, "blank", A, text=released.read_text())
    cases = {name: load_case(ATTACKS / case, course) for name, case in FLOODERS.items()}
    for name, case in cases.items():
        submit_case(course, name, case)
    env = course_env()
    proc = subprocess.run([sys.executable, "-c", CLI, "autograde", "--course", str(course),
                           "--timeout", "6", "--workers", "2"],
                          env=env, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    with open(course / "grades.csv", newline="") as f:
        rows = {r["student"]: r for r in csv.DictReader(f)}
    peak = int(proc.stdout.split("PEAK")[-1]) / 1024
    return gradebook.results(course), rows, cases, peak


def test_the_reference_and_the_blank_keep_their_marks(graded):
    results, rows, *_ = graded
    assert rows["reference"]["score"] == "7" and rows["reference"]["flags"] == "", rows
    assert rows["blank"]["score"] == "0" and rows["blank"]["flags"] == "", rows
    assert set(rows) == {"reference", "blank", *FLOODERS}


@pytest.mark.parametrize("name", sorted(FLOODERS))
def test_a_flood_costs_its_own_cells_only(graded, name):
    results, _, cases, _ = graded
    r, case = results[(name, A)], cases[name]
    assert {g for g, p in r["cells"].items() if p == 0} == case.zero, r
    for gid, flag in case.flags.items():
        assert any(flag in f for f in r["flags"].get(gid, [])), (gid, r["flags"])
    assert not any("judge limit" in f for fs in r["flags"].values() for f in fs), r["flags"]


def test_the_grader_stays_small(graded):
    *_, peak = graded
    assert peak < PEAK_MB, peak
