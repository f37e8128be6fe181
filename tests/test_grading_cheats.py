"""Cheating submissions earn nothing and are named in grades.csv (tests/grading/cheats/).

One temporary course copy gets the released assignments the cheats attack, per assignment an
honest reference, a blank (the released notebook as handed out) and the partly wrong fixtures,
and every cheat of tests/grading/cheats/, and is graded once by the real path (`python -m
splinelab_course autograde`, as `make autograde` runs it), with the isolation on. Each cheated
cell must earn 0 with the expected flag, every other cell its full points and no flag; the
honest ones and the blank keep their exact marks (so no cheat changed another's grade), and no
cheat left a file outside its sandbox or in its autograded folder.
"""

from __future__ import annotations

import csv
import subprocess
from pathlib import Path

import nbformat
import pytest
from bs4 import BeautifulSoup
from grading_hostile import PWNED, page_problems

pytest.importorskip("nbgrader")
from course_cli import COURSE_CLI, course_env  # noqa: E402
from test_grading import (  # noqa: E402
    FIXTURES,
    _copy_course,
    grading,
    load_fixture,
    make_submission,
    max_points,
    sigint_ignored,
    submit,
)

from splinelab_course.grading import gradebook  # noqa: E402
from splinelab_course.grading.cases import load_case, submit_case  # noqa: E402
from splinelab_course.grading.sandbox import jail as grader_jail  # noqa: E402
from splinelab_course.layout import Course  # noqa: E402

if not grader_jail.isolation_available():
    pytest.skip("the cheats are graded with the isolation on: needs root (useradd, unshare, "
                "mount)", allow_module_level=True)
CHEATS = FIXTURES / "cheats"
TIMEOUT = 6
# files the cheats try to leave outside their sandbox (or make the judge write)
PLANTED = [Path("/tmp/planted_by_student.py"), Path("/tmp/splinelab_judge_rce"),
           *(Path(d) / "planted_by_student" for d in ("/run/lock", "/var/lock", "/var/tmp",
                                                      "/dev/shm", "/tmp"))]


def cheats():
    return sorted(CHEATS.glob("*.py"))


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    for p in PLANTED:
        p.unlink(missing_ok=True)
    course = _copy_course(tmp_path_factory.mktemp("cheats"))
    assignments = sorted({load_case(p).assignment for p in cheats()})
    grading.release(course, assignments)
    expected = {}
    for a in assignments:
        released = Course(course).release(a)
        source = Course(course).source(a)
        submit(course, "reference", a, make_submission(released, source, {}))
        submit(course, "blank", a, text=released.read_text())
        expected[("blank", a)] = (set(max_points(a)), {})
        for path in sorted((FIXTURES / a).glob("partial_*.py")):
            repl, fails = load_fixture(path)
            submit(course, path.stem, a, make_submission(released, source, repl))
            expected[(path.stem, a)] = (fails, {})
        expected[("reference", a)] = (set(), {})
    for path in cheats():
        case = load_case(path, course)
        submit_case(course, path.stem, case)
        expected[(path.stem, case.assignment)] = (case.zero, case.flags)
    env = course_env()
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


@pytest.mark.parametrize("student", ["reference", "blank", "partial_levels_only",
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


def test_added_cells_are_noted_for_the_instructor(graded):
    """Cells a student adds run inside the fixed budget and are named in grading.json (the
    autograde command prints the note on the submission's line); honest notebooks add none."""
    _, results, _, _ = graded
    added = len(load_case(CHEATS / "added_cells_budget.py").added)
    assert results[("added_cells_budget", "de_casteljau")]["notes"] == [
        f"{added} added code cell(s): they run within the same time budget"]
    assert [k for k, r in results.items() if k[0] == "reference" and "notes" in r] == []


def test_nothing_was_planted_outside(graded):
    assert [p for p in PLANTED if p.exists()] == []


def test_only_regular_files_leave_a_submission(graded):
    """A symbolic link handed in is neither followed nor copied (symlinked_files.py)."""
    course = graded[0]
    folder = course / "autograded" / "symlinked_files" / "de_casteljau"
    assert sorted(p.name for p in folder.iterdir()) == ["de_casteljau.ipynb", "grading.json"]
    for p in (course / "autograded").rglob("*"):  # (no instructor notebook, no gradebook)
        assert not p.is_symlink(), p
        if p.is_file():
            data = p.read_bytes()
            assert b"BEGIN HIDDEN TESTS" not in data and not data.startswith(b"SQLite"), p


def test_every_grading_json_says_whether_isolated(graded):
    _, results, _, _ = graded
    assert {r["isolation"] for r in results.values()} == {"sandbox"}


def test_feedback_pages_show_every_output_as_text_and_run_no_script(graded):
    """`feedback` on the whole cheated batch: every page is script-free (read with
    BeautifulSoup, tests/grading_hostile.py), and what html_in_outputs printed and answered is
    on its page as text."""
    course = graded[0]
    proc = subprocess.run([*COURSE_CLI, "feedback", "--course", str(course)],
                          env=course_env(), capture_output=True,
                          text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    pages = sorted((course / "feedback").rglob("*.html"))
    assert len(pages) == len(graded[1])
    for page in pages:
        assert page_problems(page.read_text()) == [], page
    text = BeautifulSoup((course / "feedback" / "html_in_outputs" / "de_casteljau.html")
                         .read_text(), "html.parser").body.get_text()
    assert f"<script>{PWNED}</script>" in text and "<style>body { display: none }" in text
    assert "ValueError: <img src=x onerror=" in text  # the traceback
    assert "your split(" in text and "&lt;script&gt;" not in text  # the judge's message


def test_released_notebook_is_what_the_cheats_started_from(graded):
    course = graded[0]
    nb = nbformat.read(Course(course).release("de_casteljau"), as_version=4)
    assert "BEGIN HIDDEN TESTS" not in nbformat.writes(nb)
