"""Simulated students: a case file (tests/grading/) turned into a submission in a course.

A case file is the released notebook with some cells swapped, in jupytext-like markers (the
format is in tests/grading/README.md and tests/grading/cheats/README.md)::

    # assignment: de_casteljau            (cheats: which assignment)
    # expect-fail: test_split             (wrong solutions: test cells that must earn 0)
    # expect-zero: test_levels            (cheats: cells that must earn 0; the others full)
    # expect-flag: test_levels patched    (cheats: a substring of that cell's flags)
    # submit-symlink: notes.html /etc/x   (cheats: a symbolic link handed in beside it)
    # %% <grade_id>                       the code below becomes that solution cell
    # %% <grade_id>: stub                 that cell keeps the released stub
    # %% <grade_id>: test                 the code replaces that locked test cell
    # %% <grade_id>: added                a cell of the student's own after that cell

``{COURSE}`` in a cheat stands for the graded course's directory. The test suites
(tests/test_grading*.py) and benchmarks/bench_grading.py read cases only through here.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import nbformat

from ..layout import Course
from .cells import nbg

__all__ = ["Case", "add_cells", "load_case", "make_submission", "submit", "submit_case"]

CELL = re.compile(r"^# %% (?P<id>\w+)(?P<kind>: (?:stub|test|added))?\s*$", re.M)


@dataclass
class Case:
    assignment: str | None
    solutions: dict[str, str | None]  # grade_id -> source (None: the released stub)
    tests: dict[str, str] = field(default_factory=dict)
    added: list[tuple[str, str]] = field(default_factory=list)  # (after grade_id, source)
    links: dict[str, str] = field(default_factory=dict)
    zero: set[str] = field(default_factory=set)  # expect-fail or expect-zero
    flags: dict[str, str] = field(default_factory=dict)


def load_case(path: Path, course: Path | None = None) -> Case:
    text = path.read_text()
    if course is not None:
        text = text.replace("{COURSE}", str(course))
    header = re.search(r"^# assignment: (\w+)", text, re.M)
    zero = re.search(r"^# expect-(?:fail|zero):(.*)$", text, re.M)
    if zero is None:
        raise ValueError(f"{path.name} lacks an '# expect-fail:' or '# expect-zero:' line")
    case = Case(header and header.group(1), {}, zero=set(zero.group(1).split()),
                flags=dict(re.findall(r"^# expect-flag: (\w+) (.+)$", text, re.M)),
                links=dict(re.findall(r"^# submit-symlink: (\S+) (\S+)$", text, re.M)))
    parts = CELL.split(text)
    for gid, kind, body in zip(parts[1::3], parts[2::3], parts[3::3], strict=True):
        body = body.strip("\n")
        if kind == ": added":
            case.added.append((gid, body))
        elif kind == ": test":
            case.tests[gid] = body
        else:
            case.solutions[gid] = None if kind == ": stub" else body
    return case


def make_submission(released: Path, source: Path, replacements: dict) -> nbformat.NotebookNode:
    """The released notebook with reference solutions, then the given cells swapped in."""
    nb = nbformat.read(released, as_version=4)
    ref = {nbg(c)["grade_id"]: c.source for c in nbformat.read(source, as_version=4).cells
           if nbg(c).get("solution")}
    solutions = {nbg(c)["grade_id"]: c for c in nb.cells if nbg(c).get("solution")}
    unknown = set(replacements) - set(solutions)
    if unknown:
        raise ValueError(f"no solution cells {sorted(unknown)}")
    for gid, cell in solutions.items():
        if gid not in replacements:
            cell.source = ref[gid]
        elif replacements[gid] is not None:
            cell.source = replacements[gid]
    return nb


def add_cells(nb, added: list[tuple[str, str]]) -> None:
    """Insert each added code cell (no nbgrader metadata) after the cell it names, in order."""
    for after, source in added:
        i = next(k for k, c in enumerate(nb.cells) if nbg(c).get("grade_id") == after)
        while i + 1 < len(nb.cells) and "nbgrader" not in nb.cells[i + 1].metadata:
            i += 1  # (after the cells added there before: they keep their order)
        nb.cells.insert(i + 1, nbformat.v4.new_code_cell(source))


def submit(course: Path, student: str, assignment: str, nb=None, text: str | None = None):
    target = course / "submitted" / student / assignment / f"{assignment}.ipynb"
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(nbformat.writes(nb) if text is None else text)


def submit_case(course: Path, student: str, case: Case, assignment: str | None = None) -> None:
    """Hand in ``case`` as ``student`` (the released notebook of its assignment, from
    ``course``'s release/ and source/, with its cells, added cells and links)."""
    a = assignment or case.assignment
    nb = make_submission(Course(course).release(a), Course(course).source(a), case.solutions)
    for cell in nb.cells:
        if nbg(cell).get("grade") and nbg(cell)["grade_id"] in case.tests:
            cell.source = case.tests[nbg(cell)["grade_id"]]
    add_cells(nb, case.added)
    submit(course, student, a, nb)
    for name, target in case.links.items():
        (course / "submitted" / student / a / name).symlink_to(target)
