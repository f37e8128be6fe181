"""The student edition and the student's course root (splinelab_course.editions, `make lab`).

From one lesson source: the student edition drops speaker notes and cells tagged
``instructor`` and collapses the code of ``check`` cells; decks never show checks (a check
cell that is not ``slide_type: skip`` is refused). The course root holds the student lessons
and nbgrader's released exercises, nothing else, and a rebuild keeps what a student edited.
Every real lesson's student edition is read for speaker notes, tooling talk and pointers at
the instructor's exercise sources.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
from lesson_sources import lesson_param  # noqa: E402

from splinelab_course import editions, lessons, notebooks  # noqa: E402
from splinelab_course.layout import Course  # noqa: E402

LESSON_SOURCES = lessons.sources()

SOURCE = """\
# %% [markdown] slideshow={"slide_type": "slide"}
# # A lesson
# prose-marker for students

# %% [markdown] slideshow={"slide_type": "notes"}
# notes-marker for the speaker

# %% slideshow={"slide_type": "-"}
x = 2

# %% slideshow={"slide_type": "skip"} tags=["check"]
from splinelab.lesson import check
check(x == 2, "x is two")

# %% [markdown] slideshow={"slide_type": "fragment"} tags=["instructor"]
# instructor-marker: ask the room first
"""

# What a student must not read: the project's test machinery and tooling. The mathematics'
# own tests (the flatness test, the G2 test, inside/outside tests) and nbgrader's "test cells"
# in an exercise are the student's vocabulary and stay allowed.
TOOLING = [
    re.compile(r"\b(?:pytest|nbval|playwright|chromium|headless|selenium|jupytext)\b", re.I),
    re.compile(r"\bCI\b"),
    re.compile(r"(?<!file )\bbrowsers?\b", re.I),
    re.compile(r"\bmake test|\btests?/|\btest suite|\btest-ui\b", re.I),
    re.compile(r"\btests (?:check|verify|read|prove) that\b", re.I),
    re.compile(r"\b(?:unit|browser|ui|automatic|automated|regression|property|course's|lesson|"
               r"notebook|these|our|the course) tests?\b", re.I),
]
INSTRUCTOR_PATHS = re.compile(r"exercises/(?:source|src)\b|\bsource/<|lessons/src")

def tags(cell) -> list[str]:
    return cell.metadata.get("tags", [])


# -- the transformation ------------------------------------------------------------------

def test_student_edition_drops_notes_and_instructor_cells_and_collapses_checks():
    full = notebooks.reads(SOURCE)
    student = notebooks.student_edition(full)
    text = json.dumps(student)
    assert "prose-marker" in text and "x = 2" in text
    assert "notes-marker" not in text and "instructor-marker" not in text
    assert not [c for c in student.cells if c.metadata.slideshow.slide_type == "notes"]
    (check_cell,) = [c for c in student.cells if "check" in tags(c)]
    assert check_cell.metadata["jupyter"]["source_hidden"] is True
    assert 'check(x == 2, "x is two")' in check_cell.source  # still executable
    # the full notebook (instructor edition) is untouched
    assert "notes-marker" in json.dumps(full) and "instructor-marker" in json.dumps(full)
    assert "jupyter" not in [c for c in full.cells if "check" in tags(c)][0].metadata


@pytest.mark.parametrize("header", [
    '# %% slideshow={"slide_type": "fragment"} tags=["check"]',
    '# %% slideshow={"slide_type": "-"} tags=["check"]',
    '# %% [markdown] slideshow={"slide_type": "skip"} tags=["check"]',
])
def test_a_check_cell_must_be_a_skipped_code_cell(header):
    with pytest.raises(ValueError, match="tagged 'check'"):
        notebooks.reads(f'# %% slideshow={{"slide_type": "slide"}}\nx = 1\n\n{header}\n# x\n')


# -- the real lessons ------------------------------------------------------------------

@pytest.fixture(scope="module")
def student_lessons():
    return {name: nbformat.reads(text, as_version=4)
            for name, text in editions.student_lessons().items()}


@pytest.mark.parametrize("src", [lesson_param(p) for p in LESSON_SOURCES])
def test_student_lesson_has_no_notes_no_tooling_no_instructor_paths(student_lessons, src):
    nb = student_lessons[f"{src.stem}.ipynb"]
    problems = []
    for i, cell in enumerate(nb.cells):
        if cell.metadata.get("slideshow", {}).get("slide_type") == "notes":
            problems.append(f"cell {i}: a speaker-notes cell")
        if "instructor" in tags(cell):
            problems.append(f"cell {i}: a cell tagged instructor")
        if "check" in tags(cell) and not cell.metadata.get("jupyter", {}).get("source_hidden"):
            problems.append(f"cell {i}: a check cell whose code is not collapsed")
        for line in cell.source.splitlines():
            for pattern in TOOLING:
                m = pattern.search(line)
                if m:
                    problems.append(f"cell {i} names {m.group(0)!r}: {line.strip()[:90]}")
                    break
            if INSTRUCTOR_PATHS.search(line):
                problems.append(f"cell {i} points at instructor files: {line.strip()[:90]}")
    assert not problems, f"{src.stem} (student edition):\n" + "\n".join(problems)


def test_every_lesson_is_in_the_student_edition(student_lessons):
    assert LESSON_SOURCES, "no lesson sources"
    assert sorted(student_lessons) == [f"{p.stem}.ipynb" for p in LESSON_SOURCES]
    for nb in student_lessons.values():
        nbformat.validate(nb)
        assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code")


# -- the course root -------------------------------------------------------------------

@pytest.fixture(scope="module")
def course(tmp_path_factory):
    out = tmp_path_factory.mktemp("course")
    report = editions.build_student(out)
    return out, report


def test_course_root_holds_student_lessons_and_released_exercises_only(course):
    out, report = course
    files = sorted(str(p.relative_to(out)) for p in out.rglob("*") if p.is_file())
    lessons = [f"{p.stem}.ipynb" for p in LESSON_SOURCES]
    exercises = [f"exercises/{a}/{a}.ipynb" for a in Course().assignments()]
    assert files == sorted([*lessons, *exercises, editions.MANIFEST])
    assert sorted(report["written"]) == sorted([*lessons, *exercises])
    for rel in exercises:
        text = (out / rel).read_text()
        nb = nbformat.reads(text, as_version=4)
        assert "BEGIN SOLUTION" not in text and "BEGIN HIDDEN TESTS" not in text, rel
        solutions = [c for c in nb.cells if c.metadata.get("nbgrader", {}).get("solution")]
        assert solutions, f"{rel} has no solution cells to fill in"
        stubs = [c for c in solutions if c.cell_type == "code"]
        assert all("raise NotImplementedError()" in c.source for c in stubs), rel


def test_release_is_the_one_nbgrader_writes(tmp_path):
    """The in-process release equals `nbgrader generate_assignment` (make release), so
    checksums in a student's notebook match the gradebook's."""
    pytest.importorskip("nbgrader")
    from splinelab_course.grading.release import release
    course = tmp_path / "exercises"
    shutil.copytree(editions.EXERCISES, course,
                    ignore=shutil.ignore_patterns("release", "autograded", "submitted",
                                                  "feedback", "gradebook.db", "*.csv"))
    name = "hermite_basis" if "hermite_basis" in Course().assignments() else \
        Course().assignments()[0]
    env_path = str(Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", "")
    old = os.environ["PATH"]
    os.environ["PATH"] = env_path  # nbgrader shells out to alembic
    try:
        (released,) = release(course, [name])
    finally:
        os.environ["PATH"] = old
    ours = json.loads(editions.released_exercises(course)[f"exercises/{name}/{name}.ipynb"])
    theirs = json.loads(released.read_text())
    # everything but the kernel's language_info, which the student's copy takes from the
    # kernel that will open it (nbgrader keeps the source's; checksums do not cover it)
    assert ours["metadata"].pop("language_info") == editions.for_this_kernel(
        nbformat.from_dict(theirs)).metadata["language_info"]
    theirs["metadata"].pop("language_info")
    assert ours == theirs


def test_rebuild_keeps_what_a_student_edited(tmp_path):
    out = tmp_path / "course"
    first = {"a.ipynb": "A1", "b.ipynb": "B1", "exercises/c/c.ipynb": "C1"}
    assert sorted(editions.install(first, out)["written"]) == sorted(first)
    (out / "a.ipynb").write_text("A1 with the student's work")
    (out / "exercises" / "c" / "c.ipynb").unlink()
    second = {"a.ipynb": "A2", "b.ipynb": "B2", "exercises/c/c.ipynb": "C2", "d.ipynb": "D2"}
    report = editions.install(second, out)
    assert report["kept"] == ["a.ipynb"]
    assert sorted(report["written"]) == ["b.ipynb", "d.ipynb", "exercises/c/c.ipynb"]
    assert (out / "a.ipynb").read_text() == "A1 with the student's work"
    assert (out / "b.ipynb").read_text() == "B2"          # untouched: updated
    assert (out / "exercises/c/c.ipynb").read_text() == "C2"  # deleted: restored
    # a file that was there before the first build is the student's, never overwritten
    (out / "e.ipynb").write_text("mine")
    assert editions.install({"e.ipynb": "E"}, out)["kept"] == ["e.ipynb"]
    assert (out / "e.ipynb").read_text() == "mine"
    assert editions.install(second, out)["unchanged"] == ["b.ipynb", "d.ipynb",
                                                          "exercises/c/c.ipynb"]


def test_running_a_notebook_is_not_editing_it(tmp_path):
    out = tmp_path / "course"
    v1 = notebooks.reads('# %% slideshow={"slide_type": "slide"}\nx = 1\n')
    editions.install({"l.ipynb": notebooks.render(v1)}, out)
    ran = nbformat.read(out / "l.ipynb", 4)   # the student ran it; JupyterLab saved it
    ran.cells[0].outputs = [nbformat.v4.new_output("stream", name="stdout", text="1\n")]
    ran.cells[0].execution_count = 1
    ran.cells[0].metadata["jupyter"] = {"source_hidden": True}
    nbformat.write(ran, out / "l.ipynb")
    v2 = notebooks.reads('# %% slideshow={"slide_type": "slide"}\nx = 2\n')
    assert editions.install({"l.ipynb": notebooks.render(v2)}, out)["written"] == ["l.ipynb"]
    assert nbformat.read(out / "l.ipynb", 4).cells[0].source == "x = 2"
    edited = nbformat.read(out / "l.ipynb", 4)
    edited.cells[0].source = "x = 2  # my note"
    nbformat.write(edited, out / "l.ipynb")
    v3 = notebooks.reads('# %% slideshow={"slide_type": "slide"}\nx = 3\n')
    assert editions.install({"l.ipynb": notebooks.render(v3)}, out)["kept"] == ["l.ipynb"]
    assert nbformat.read(out / "l.ipynb", 4).cells[0].source == "x = 2  # my note"


def test_nbgrader_validate_works_in_the_course_root(course):
    """What a student types in the lab's terminal: the stub fails, a solution passes."""
    out, _ = course
    nbgrader = Path(sys.executable).parent / "nbgrader"
    if not nbgrader.exists():
        pytest.fail("nbgrader is not installed (it is part of the lab extra)")
    name = "hermite_basis" if "hermite_basis" in Course().assignments() else \
        Course().assignments()[0]
    rel = f"exercises/{name}/{name}.ipynb"
    env = {**os.environ, "PATH": f"{nbgrader.parent}{os.pathsep}{os.environ['PATH']}"}
    stub = subprocess.run([str(nbgrader), "validate", rel], cwd=out, env=env,
                          capture_output=True, text=True, timeout=300)
    assert "NotImplementedError" in stub.stdout + stub.stderr, stub.stdout + stub.stderr
    # a student who writes the instructor's answers: copy the source's solution cells in
    source = nbformat.read(editions.EXERCISES / "source" / name / f"{name}.ipynb", 4)
    answers = {c.metadata["nbgrader"]["grade_id"]: c.source for c in source.cells
               if c.metadata.get("nbgrader", {}).get("solution")}
    nb = nbformat.read(out / rel, 4)
    for c in nb.cells:
        gid = c.metadata.get("nbgrader", {}).get("grade_id")
        if gid in answers:
            c.source = re.sub(r"^\s*### (BEGIN|END) SOLUTION\n?", "", answers[gid], flags=re.M)
    solved = out / "exercises" / name / "solved.ipynb"
    nbformat.write(nb, solved)
    try:
        ok = subprocess.run([str(nbgrader), "validate", str(solved.relative_to(out))], cwd=out,
                            env=env, capture_output=True, text=True, timeout=300)
    finally:
        solved.unlink()
    assert "Success! Your notebook passes all the tests." in ok.stdout, ok.stdout + ok.stderr


@pytest.mark.parametrize("line, bad", [
    ("The readout under the figure is what the browser test reads.", True),
    ("cells run in the course's automatic tests (`make test` runs nbval)", True),
    ("tests check that the two agree", True),
    ("CI runs every lesson", True),
    ("see tests/test_bezier.py", True),
    ("the flatness test decides when to stop subdividing", False),
    ("Open 00_course.ipynb from the file browser on the left.", False),
    ("Under each task is a test cell; passing the visible tests is necessary", False),
    ("M = sp.Matrix([[sol[ci] for ci in c]])", False),
])
def test_tooling_patterns(line, bad):
    assert any(p.search(line) for p in TOOLING) == bad


def test_student_notebooks_carry_the_kernels_language_info(course):
    """JupyterLab writes the kernel's language_info into a notebook when the kernel starts; the
    student's copies already hold it, so opening one does not mark it modified."""
    from ipykernel.ipkernel import IPythonKernel

    out, _ = course
    for path in sorted(out.rglob("*.ipynb")):
        assert json.loads(path.read_text())["metadata"]["language_info"] == \
            IPythonKernel.language_info, path.name
