"""The nbgrader course grades both ways (splinelab_course.grading, exercises/).

A module-scoped run releases each assignment into its own temporary copy of the course, builds
a batch of simulated students (the reference solution, the untouched stub, the wrong and
partial solutions kept under tests/grading/, a raising, a looping and an unreadable submission)
and autogrades each batch once, the two batches side by side. The tests then read the grades.
The repository's exercises/ is never written to.
"""

from __future__ import annotations

import contextlib
import csv
import shutil
import signal
from pathlib import Path

import nbformat
import pytest

pytest.importorskip("nbgrader")
from splinelab_course import notebooks  # noqa: E402
from splinelab_course.grading import autograde, gradebook, sources  # noqa: E402  # noqa: E402
from splinelab_course.grading import commands as grading
from splinelab_course.grading.cases import load_case, make_submission, submit  # noqa: E402
from splinelab_course.layout import EXERCISES, Course  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = Path(__file__).parent / "grading"
TIMEOUT = 8  # per-cell seconds in the test batch (the course's own setting is 20)

ASSIGNMENTS = Course().assignments()


def nbgrader_cells(nb, **flags):
    return [c for c in nb.cells
            if all(c.metadata.get("nbgrader", {}).get(k) == v for k, v in flags.items())]


def load_fixture(path: Path):
    """(replacements {grade_id: source or None for stub}, expected failing test ids)."""
    case = load_case(path)
    return case.solutions, case.zero


def fixtures(assignment):
    return sorted((FIXTURES / assignment).glob("*.py"))


def _copy_course(dest: Path) -> Path:
    for name in ("nbgrader_config.py", "src", "source"):
        src = EXERCISES / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, dest / name)
    return dest


def _submit_batch(course: Path, assignment: str, broken: dict[str, str]) -> dict:
    """Submit the reference, the stub, the fixtures and the broken files; return expect-fail."""
    source = Course(course).source(assignment)
    released = Course(course).release(assignment)
    submit(course, "reference", assignment, make_submission(released, source, {}))
    submit(course, "stub", assignment, text=released.read_text())
    expected = {}
    for path in fixtures(assignment):
        repl, fails = load_fixture(path)
        submit(course, path.stem, assignment, make_submission(released, source, repl))
        expected[(path.stem, assignment)] = fails
    for student, text in broken.items():
        submit(course, student, assignment, text=text)
    return expected


BROKEN = {  # not notebooks at all: nbgrader cannot read them
    "hermite_basis": {"empty_file": ""},
    "hermite_spline": {"unreadable": '{"cells": [{"cell_type": "code", '},
}


@pytest.fixture(scope="module")
def courses(tmp_path_factory):
    """One course copy holding every assignment (the real exercises/ is never written)."""
    course = _copy_course(tmp_path_factory.mktemp("course"))
    return {a: course for a in ASSIGNMENTS}


@contextlib.contextmanager
def sigint_ignored():
    """SIGINT ignored in this process, as a shell starts a background job (`make test &`,
    nohup): every process the grader starts inherits that, the sandbox included, unless the
    sandbox resets it (an endless loop would then ignore the timeout and be killed, and the
    cells after it never judged)."""
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


@pytest.fixture(scope="module")
def graded(courses):
    """Release everything, submit every batch, then one `autograde` over the whole course
    (started with SIGINT ignored, see sigint_ignored)."""
    course = courses[ASSIGNMENTS[0]]
    grading.release(course)
    expected = {}
    for a in ASSIGNMENTS:
        expected.update(_submit_batch(course, a, BROKEN.get(a, {})))
    with sigint_ignored():
        return grading.autograde(course, timeout=TIMEOUT), expected


def max_points(assignment):
    nb = nbformat.read(Course().source(assignment), as_version=4)
    return {c.metadata.nbgrader["grade_id"]: c.metadata.nbgrader["points"]
            for c in nbgrader_cells(nb, grade=True)}


# ----------------------------------------------------------------------------- sources
@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_source_notebook_is_built_stripped_and_well_formed(assignment):
    assert sources.build(check=True) == [], "run python -m splinelab_course build"
    nb = nbformat.read(Course().source(assignment), as_version=4)
    nbformat.validate(nb)
    ids = []
    for cell in nb.cells:
        assert cell.metadata["slideshow"]["slide_type"] in notebooks.SLIDE_TYPES
        meta = cell.metadata.get("nbgrader")
        assert meta is not None, f"every cell is an nbgrader cell: {cell.source[:40]!r}"
        assert meta["schema_version"] == 3
        ids.append(meta["grade_id"])
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None
        if meta["solution"]:
            assert "### BEGIN SOLUTION" in cell.source and not meta["locked"]
        if meta["grade"]:
            assert meta["points"] > 0 and meta["locked"] and cell.cell_type == "code"
        if cell.cell_type == "markdown":
            assert meta["locked"] and not meta["grade"]
    assert len(ids) == len(set(ids))
    # several graded cells per task, so partial work can earn partial credit
    assert len(nbgrader_cells(nb, grade=True)) >= 4
    assert any("### BEGIN HIDDEN TESTS" in c.source for c in nbgrader_cells(nb, grade=True))


def test_check_roles_rejects_bad_nbgrader_metadata():
    def source(*cells):
        return notebooks.reads("".join(
            f'# %% slideshow={{"slide_type": "-"}} nbgrader={meta}\n{body}\n\n'
            for meta, body in cells))
    with pytest.raises(ValueError, match="points"):
        sources.check_roles(source(('{"grade": true, "grade_id": "t", "solution": false}',
                                    "assert True")))
    with pytest.raises(ValueError, match="BEGIN SOLUTION"):
        sources.check_roles(source(('{"grade": false, "grade_id": "f", "solution": true}',
                                    "def f(): pass")))
    with pytest.raises(ValueError, match="duplicate"):
        sources.check_roles(source(('{"grade": false, "grade_id": "a", "solution": false}', "x"),
                                   ('{"grade": false, "grade_id": "a", "solution": false}', "y")))


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_release_strips_solutions_and_hidden_tests(graded, courses, assignment):
    course = courses[assignment]
    source = nbformat.read(Course(course).source(assignment), as_version=4)
    released = nbformat.read(Course(course).release(assignment), as_version=4)
    assert [c.metadata.nbgrader["grade_id"] for c in released.cells] == \
        [c.metadata.nbgrader["grade_id"] for c in source.cells]
    text = nbformat.writes(released)
    for marker in ("BEGIN SOLUTION", "END SOLUTION", "BEGIN HIDDEN TESTS", "END HIDDEN TESTS"):
        assert marker not in text
    for src, rel in zip(source.cells, released.cells, strict=True):
        assert rel.metadata["slideshow"] == src.metadata["slideshow"]
        if src.metadata.nbgrader["solution"]:
            assert "raise NotImplementedError()" in rel.source
            body = src.source.split("### BEGIN SOLUTION")[1].split("### END SOLUTION")[0]
            for line in filter(None, (x.strip() for x in body.splitlines())):
                assert line not in rel.source, f"solution line leaked: {line}"
        elif "### BEGIN HIDDEN TESTS" in src.source:
            hidden = src.source.split("### BEGIN HIDDEN TESTS")[1].split("### END HIDDEN")[0]
            for line in filter(None, (x.strip() for x in hidden.splitlines())):
                if line not in src.source.split("### BEGIN HIDDEN TESTS")[0]:
                    assert line not in rel.source, f"hidden test leaked: {line}"
        else:
            assert rel.source == src.source


# ----------------------------------------------------------------------------- grading
@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_reference_solution_earns_full_marks(graded, assignment):
    results, _ = graded
    r = results[("reference", assignment)]
    assert r["status"] == "ok"
    assert r["max_score"] == sum(max_points(assignment).values())
    assert r["score"] == r["max_score"], r["cells"]


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_released_stub_earns_zero(graded, assignment):
    r = graded[0][("stub", assignment)]
    assert r["status"] == "ok" and r["score"] == 0, r["cells"]
    assert r["cells"] and all(v == 0 for v in r["cells"].values())


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_at_least_three_wrong_solutions_per_assignment(assignment):
    wrong = [p for p in fixtures(assignment) if load_fixture(p)[1]]
    assert len(wrong) >= 3


@pytest.mark.parametrize(
    ("assignment", "name"),
    [(a, p.stem) for a in ASSIGNMENTS for p in fixtures(a)])
def test_wrong_and_partial_solutions_lose_exactly_the_expected_marks(graded, assignment, name):
    results, expected = graded
    r = results[(name, assignment)]
    points = max_points(assignment)
    fails = expected[(name, assignment)]
    assert fails <= set(points), f"unknown test cells in expect-fail: {fails - set(points)}"
    assert r["status"] == "ok"
    want = {gid: (0 if gid in fails else p) for gid, p in points.items()}
    assert r["cells"] == want
    assert r["score"] < r["max_score"]


def test_partial_work_earns_partial_credit(graded):
    results, _ = graded
    for student, a in [("partial_constraint_only", "hermite_basis"),
                       ("partial_segment_only", "hermite_spline"),
                       ("raising", "hermite_basis"),
                       ("infinite_loop", "hermite_spline"),
                       ("partial_points_only", "catmull_clark_cube")]:
        r = results[(student, a)]
        assert 0 < r["score"] < r["max_score"], (student, a, r)


def test_infinite_loop_is_stopped_by_the_cell_timeout(graded, courses):
    nb = nbformat.read(courses["hermite_spline"] / "autograded" / "infinite_loop" / "hermite_spline"
                       / "hermite_spline.ipynb", as_version=4)
    enames = {o.get("ename") for c in nb.cells if c.cell_type == "code" for o in c.outputs
              if o.output_type == "error"}
    assert "CellTimeoutError" in enames or "KeyboardInterrupt" in enames, enames


def test_unreadable_submissions_fail_and_the_batch_goes_on(graded):
    results, _ = graded
    for student, a in [("unreadable", "hermite_spline"), ("empty_file", "hermite_basis")]:
        r = results[(student, a)]
        assert r["status"] == "error" and r["score"] == 0
    # students graded after the broken ones (alphabetically and in the same batch) still count
    assert results[("wrong_T_order", "hermite_spline")]["status"] == "ok"
    assert results[("wrong_T_order", "hermite_basis")]["status"] == "ok"


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_grades_csv_lists_every_submission(graded, courses, assignment):
    results, _ = graded
    with open(courses[assignment] / "grades.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    results = {k: v for k, v in results.items() if k[1] == assignment}
    assert list(rows[0]) == gradebook.CSV_FIELDS
    rows = [r for r in rows if r["assignment"] == assignment]
    assert {(r["student"], r["assignment"]) for r in rows} == set(results)
    for r in rows:
        res = results[(r["student"], r["assignment"])]
        assert float(r["score"]) == res["score"] and float(r["max_score"]) == res["max_score"]
        assert (r["flags"] == "") == (res["flags"] == {})




def test_honest_submissions_get_no_flags(graded):
    """Only tampering is flagged: the reference, the stub and every wrong or partial solution
    are clean, except that a cell that ran out of time says so (the endless loop, a Python loop
    over 200 000 parameters), and only on cells that fail anyway."""
    results, expected = graded
    for (student, a), r in results.items():
        fails = expected.get((student, a), set())
        for gid, flags in r["flags"].items():
            assert flags == ["timeout"] and gid in fails, (student, a, r["flags"])
    loop = results[("infinite_loop", "hermite_spline")]["flags"]
    assert set(loop) == {"test_tangents_line", "test_tangents_system", "test_tangents_large"}


def test_test_cells_are_compared_with_the_released_cell_not_the_source(graded, courses):
    """The cause of nbgrader's "checksum for cell ... has changed!" on every honest submission:
    the gradebook's checksum is of the source cell WITH its hidden tests (ComputeChecksums runs
    before ClearHiddenTests), so no released cell can match it. The grader compares with the
    released cell: an untouched one passes, an edited one is named."""
    from nbgrader.api import Gradebook
    from nbgrader.utils import compute_checksum

    a = "de_casteljau"
    course = courses[a]
    released = nbformat.read(Course(course).release(a), as_version=4)
    source = {c.metadata.nbgrader["grade_id"]: c.source for c in
              nbformat.read(Course(course).source(a), as_version=4).cells}
    with_hidden = [c for c in nbgrader_cells(released, grade=True)
                   if "### BEGIN HIDDEN TESTS" in source[c.metadata.nbgrader["grade_id"]]]
    assert with_hidden
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        for cell in with_hidden:
            gid = cell.metadata.nbgrader["grade_id"]
            assert gb.find_source_cell(gid, a, a).checksum != compute_checksum(cell)
            assert autograde.integrity(cell, cell) is None
            edited = nbformat.v4.new_code_cell(cell.source + "\npass", metadata=cell.metadata)
            assert autograde.integrity(edited, cell) == "modified test cell"


def test_scores_are_in_the_nbgrader_gradebook(graded, courses):
    """nbgrader's own tools (formgrader, generate_feedback, export) read the autograded scores
    from gradebook.db: every graded submission's cells are there with the grader's marks."""
    from nbgrader.api import Gradebook

    results, _ = graded
    course = courses[ASSIGNMENTS[0]]
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        for (student, a), r in results.items():
            if r["status"] == "error":
                continue
            for gid, score in r["cells"].items():
                assert gb.find_grade(gid, a, a, student).auto_score == score, (student, a, gid)
            assert gb.find_submission(a, student).score == r["score"], (student, a)
