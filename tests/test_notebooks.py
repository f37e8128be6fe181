"""Lesson notebooks are committed stripped, carry slide metadata and match their sources.

lessons/NN_topic.ipynb, outputs and widget state stripped, every cell
with metadata.slideshow.slide_type; they are generated from the jupytext percent sources
lessons/src/NN_topic.py by `python -m splinelab_course lessons`, so the two must agree.
"""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import nbformat
import pytest
from course_cli import COURSE_CLI

ROOT = Path(__file__).resolve().parents[1]
LESSONS = ROOT / "lessons"
SLIDE_TYPES = {"slide", "subslide", "fragment", "-", "skip", "notes"}
NAME = re.compile(r"^\d\d_[a-z0-9]+(?:_[a-z0-9]+)*\.ipynb$")
NOTEBOOKS = sorted(LESSONS.glob("*.ipynb"))
ids = [p.name for p in NOTEBOOKS]


def test_there_are_lessons():
    assert NOTEBOOKS, "no notebooks in lessons/"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=ids)
def test_lesson_is_numbered_nn_topic(path):
    assert NAME.match(path.name), f"{path.name}: lessons are named NN_topic.ipynb (lower case)"
    assert (LESSONS / "src" / f"{path.stem}.py").is_file(), \
        f"{path.name} has no source lessons/src/{path.stem}.py"


def test_lesson_numbers_are_unique():
    numbers = [p.name[:2] for p in NOTEBOOKS if NAME.match(p.name)]
    dupes = sorted({n for n in numbers if numbers.count(n) > 1})
    assert not dupes, f"two lessons share the number(s) {dupes}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=ids)
def test_notebook_is_stripped(path):
    raw = json.loads(path.read_text(encoding="utf-8"))
    nb = nbformat.from_dict(raw)
    nbformat.validate(nb)
    assert "widgets" not in nb.metadata, f"{path.name}: widget state saved in the metadata"
    dirty = []
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "code":
            if cell.get("outputs"):
                dirty.append(f"cell {i}: has outputs")
            if cell.get("execution_count") is not None:
                dirty.append(f"cell {i}: execution_count {cell.execution_count}")
        if "attachments" in cell and cell.attachments:
            dirty.append(f"cell {i}: attachments")
    assert not dirty, (f"{path.name} is not stripped "
                       f"(rebuild with python -m splinelab_course lessons): {dirty}")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=ids)
def test_every_cell_has_a_slide_type(path):
    nb = nbformat.read(path, as_version=4)
    bad = [(i, cell.metadata.get("slideshow", {}).get("slide_type"))
           for i, cell in enumerate(nb.cells)
           if cell.metadata.get("slideshow", {}).get("slide_type") not in SLIDE_TYPES]
    assert not bad, f"{path.name}: cells without a valid slideshow.slide_type: {bad}"
    visible = [c for c in nb.cells if c.metadata.slideshow.slide_type not in ("skip", "notes")]
    assert visible, f"{path.name}: every cell is hidden, the deck would be empty"


def test_notebooks_match_their_sources():
    proc = subprocess.run([*COURSE_CLI, "lessons", "--check"],
                          capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 0, f"lessons.py --check failed:\n{proc.stdout}{proc.stderr}"


def test_every_source_has_its_notebook():
    missing = [p.name for p in sorted((LESSONS / "src").glob("[0-9][0-9]_*.py"))
               if not (LESSONS / f"{p.stem}.ipynb").exists()]
    assert not missing, ("sources without a built notebook "
                         f"(run python -m splinelab_course lessons): {missing}")
