"""Exercise sources: ``src/<a>.py`` (jupytext percent, nbgrader metadata in the cell headers)
built into the instructor notebooks ``source/<a>/<a>.ipynb``, with the metadata checked."""

from __future__ import annotations

from pathlib import Path

import nbformat

from .. import notebooks
from ..layout import EXERCISES, Course


def check_roles(nb: nbformat.NotebookNode, name: str = "<source>") -> nbformat.NotebookNode:
    """Check the nbgrader metadata of a source notebook: unique ids, points on test cells only,
    every solution cell marked with ``### BEGIN SOLUTION``."""
    ids = set()
    for cell in nb.cells:
        meta = cell.metadata.get("nbgrader")
        if meta is None:
            continue
        grade_id = meta.get("grade_id")
        if grade_id in ids:
            raise ValueError(f"{name}: duplicate grade_id {grade_id!r}")
        ids.add(grade_id)
        if ("points" in meta) != bool(meta.get("grade")):
            raise ValueError(f"{name}: points are given exactly for graded cells ({grade_id})")
        if meta.get("solution") and "### BEGIN SOLUTION" not in cell.source:
            raise ValueError(f"{name}: solution cell {grade_id!r} lacks ### BEGIN SOLUTION")
    return nb


# JupyterLab's Run All goes on past a cell with this tag when it raises: a failed check does not
# keep the student from seeing the results of the later tasks' checks
KEEP_RUNNING = "raises-exception"


def keep_running_past_tests(nb: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """Tag every graded test cell ``raises-exception`` (the grader ignores tags)."""
    for cell in nb.cells:
        meta = cell.metadata.get("nbgrader", {})
        if meta.get("grade") and not meta.get("solution"):
            tags = cell.metadata.setdefault("tags", [])
            if KEEP_RUNNING not in tags:
                tags.append(KEEP_RUNNING)
    return nb


def parse_source(path: Path) -> nbformat.NotebookNode:
    """An exercise's percent source -> its instructor notebook (nbgrader metadata checked,
    test cells tagged so that Run All reports every check)."""
    return keep_running_past_tests(check_roles(notebooks.read_source(path), str(path)))


def build(course: Path = EXERCISES, check: bool = False) -> list[str]:
    """Write source/<a>/<a>.ipynb from src/<a>.py; with check, only list stale ones."""
    stale = []
    layout = Course(course)
    for a in layout.assignments():
        text = notebooks.render(parse_source(layout.src / f"{a}.py"))
        out = layout.source(a)
        if not out.exists() or out.read_text() != text:
            stale.append(a)
            if not check:
                out.parent.mkdir(parents=True, exist_ok=True)
                out.write_text(text)
    return stale
