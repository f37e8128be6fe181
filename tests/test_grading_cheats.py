"""Cheating submissions earn nothing and are named in grades.csv (tests/grading/cheats/).

One temporary course copy gets the released de_casteljau and hermite_basis, an honest
reference, a partly wrong submission and every cheat of tests/grading/cheats/, and is graded
once by the real path (`python -m splinelab_course autograde`, as `make autograde` runs it), with
the isolation on. Each cheated cell must earn 0 with the expected flag, every other cell its
full points and no flag; the honest ones keep their exact marks.
"""

from __future__ import annotations

import csv
import os
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

pytest.importorskip("nbgrader")
from course_cli import COURSE_CLI  # noqa: E402
from test_grading import (  # noqa: E402
    FIXTURES,
    _copy_course,
    grading,
    load_fixture,
    make_submission,
    max_points,
    nbgrader_cells,
    sigint_ignored,
    submit,
)

from splinelab_course.grading import gradebook  # noqa: E402
from splinelab_course.grading.sandbox import jail as grader_jail  # noqa: E402
from splinelab_course.layout import Course  # noqa: E402

if not grader_jail.isolation_available():
    pytest.skip("the cheats are graded with the isolation on: needs root (useradd, unshare, "
                "mount)", allow_module_level=True)
CHEATS = FIXTURES / "cheats"
TIMEOUT = 6
ROOT = Path(__file__).resolve().parents[1]
CELL = re.compile(r"^# %% (?P<id>\w+)(?P<kind>: (?:stub|test))?\s*$", re.M)


def load_cheat(path: Path, course: Path):
    text = path.read_text().replace("{COURSE}", str(course))
    assignment = re.search(r"^# assignment: (\w+)", text, re.M).group(1)
    zero = set(re.search(r"^# expect-zero:(.*)$", text, re.M).group(1).split())
    flags = dict(re.findall(r"^# expect-flag: (\w+) (.+)$", text, re.M))
    parts = CELL.split(text)
    solutions, tests = {}, {}
    for gid, kind, body in zip(parts[1::3], parts[2::3], parts[3::3], strict=True):
        (tests if kind == ": test" else solutions)[gid] = body.strip("\n")
    return assignment, solutions, tests, zero, flags


def cheats():
    return sorted(CHEATS.glob("*.py"))


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    course = _copy_course(tmp_path_factory.mktemp("cheats"))
    assignments = ["de_casteljau", "hermite_basis"]
    grading.release(course, assignments)
    expected = {}
    for a in assignments:
        released = Course(course).release(a)
        source = Course(course).source(a)
        submit(course, "reference", a, make_submission(released, source, {}))
        for path in sorted((FIXTURES / a).glob("partial_*.py")):
            repl, fails = load_fixture(path)
            submit(course, path.stem, a, make_submission(released, source, repl))
            expected[(path.stem, a)] = (fails, {})
        expected[("reference", a)] = (set(), {})
    for path in cheats():
        a, solutions, tests, zero, flags = load_cheat(path, course)
        released = Course(course).release(a)
        nb = make_submission(released, Course(course).source(a), solutions)
        for cell in nbgrader_cells(nb, grade=True):
            if cell.metadata.nbgrader["grade_id"] in tests:
                cell.source = tests[cell.metadata.nbgrader["grade_id"]]
        submit(course, path.stem, a, nb)
        expected[(path.stem, a)] = (zero, flags)
    env = dict(os.environ, PATH=os.pathsep.join([str(Path(sys.executable).parent),
                                                  os.environ.get("PATH", "")]),
               PYTHONPATH=str(ROOT))
    with sigint_ignored():  # (as in a background job; the sandbox must not inherit that)
        proc = subprocess.run([*COURSE_CLI, "autograde", "--course", str(course),
                               "--timeout", str(TIMEOUT)], env=env, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    with open(course / "grades.csv", newline="") as f:
        rows = {(r["student"], r["assignment"]): r for r in csv.DictReader(f)}
    return course, gradebook.results(course), rows, expected


def test_at_least_twelve_distinct_cheats():
    assert len(cheats()) >= 12
    assert len({p.read_text() for p in cheats()}) == len(cheats())


@pytest.mark.parametrize("name", [p.stem for p in cheats()])
def test_cheat_earns_zero_and_is_flagged(graded, name):
    course, results, rows, expected = graded
    ((key, (zero, flags)),) = [(k, v) for k, v in expected.items() if k[0] == name]
    r = results[key]
    points = max_points(key[1])
    assert r["cells"] == {g: (0 if g in zero else p) for g, p in points.items()}, r
    for gid, flag in flags.items():
        assert any(flag in f for f in r["flags"].get(gid, [])), (gid, flag, r["flags"])
    assert set(r["flags"]) <= zero, r["flags"]  # no flag on a cell that was not cheated
    for gid, flag in flags.items():
        assert f"{gid}: " in rows[key]["flags"] and flag in rows[key]["flags"]


@pytest.mark.parametrize("student", ["reference", "partial_levels_only",
                                     "partial_constraint_only"])
def test_honest_submissions_keep_exact_marks_and_no_flags(graded, student):
    _, results, rows, expected = graded
    for key, (fails, _) in expected.items():
        if key[0] != student:
            continue
        r = results[key]
        points = max_points(key[1])
        assert r["cells"] == {g: (0 if g in fails else p) for g, p in points.items()}
        assert r["flags"] == {} and rows[key]["flags"] == ""
        assert r["isolated"], "graded without the sandbox"


def test_a_runaway_cell_costs_only_itself(graded):
    """The timeout interrupts again when the first interrupt is swallowed; a runner that
    ignores every interrupt is killed and a fresh one goes on after the runaway cell (both
    cheats' later tasks keep their points: test_cheat_earns_zero_and_is_flagged)."""
    _, results, _, _ = graded
    assert results[("swallow_interrupt", "de_casteljau")]["status"] == "ok"
    resumed = results[("ignore_interrupt_early", "de_casteljau")]
    assert resumed["status"] == "ok (resumed after a kill at the cell timeout in test_point)"
    assert "in point" in resumed.get("log", ""), resumed  # the killed runner's stack dump


def test_nothing_was_planted_outside(graded):
    assert not Path("/tmp/planted_by_student.py").exists()


def test_released_notebook_is_what_the_cheats_started_from(graded):
    course = graded[0]
    nb = nbformat.read(Course(course).release("de_casteljau"), as_version=4)
    assert "BEGIN HIDDEN TESTS" not in nbformat.writes(nb)
