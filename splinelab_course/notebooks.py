"""Notebook sources: jupytext percent files (``*.py``) -> stripped ``.ipynb`` notebooks.

Lessons (``lessons/src/NN_topic.py``) and exercises (``exercises/src/<assignment>.py``) are
written in jupytext's percent format. Each cell header carries the cell's metadata as
``key=JSON`` pairs, for example::

    # %% [markdown] slideshow={"slide_type": "slide"}
    # %% slideshow={"slide_type": "fragment"} tags=["check"]
    # %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "grade_id": "t1", ...}

Every cell must carry ``slideshow.slide_type``. The notebooks are written with empty outputs
and stable cell ids (``c000``, ``c001``, ...), so a rebuild changes nothing unless a source
changed, and a test can check that every committed notebook matches its source.

Cell roles that the editions (:mod:`splinelab_course.editions`) act on:

- ``slide_type: "notes"``: speaker notes; in the decks' speaker view (``Alt+S``) and in RISE, never
  in the student edition.
- tag ``check``: a code cell of executable checks (``splinelab.lesson.check...``) that a
  student reads as its ✓ result lines. It must be ``slide_type: "skip"`` (decks never show
  checks; :func:`reads` refuses anything else); the student edition collapses its code
  (``metadata.jupyter.source_hidden``).
- tag ``instructor``: a cell for the instructor edition only (full notebooks, decks, RISE).
- tag ``hide-input``: a code cell whose code the presenter does not show (plotting, table
  layout); decks show only its output. Notebooks (both editions) keep the code.
"""

from __future__ import annotations

import copy
from pathlib import Path

import jupytext
import nbformat

SLIDE_TYPES = {"slide", "subslide", "fragment", "-", "skip", "notes"}
CHECK_TAG = "check"            # executable checks: skipped in decks, collapsed for students
INSTRUCTOR_TAG = "instructor"  # instructor edition only
HIDE_INPUT_TAG = "hide-input"  # decks show the cell's output only
KERNELSPEC = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}


def read_source(path: Path) -> nbformat.NotebookNode:
    """The notebook a percent source file describes (see :func:`reads`)."""
    return reads(Path(path).read_text(encoding="utf-8"), str(path))


def reads(text: str, name: str = "<source>") -> nbformat.NotebookNode:
    """The notebook a percent source describes: stripped, with stable ids and a kernelspec."""
    nb = jupytext.reads(text, fmt="py:percent")
    nb.metadata = {"kernelspec": dict(KERNELSPEC), "language_info": {"name": "python"}}
    for i, cell in enumerate(nb.cells):
        slide = cell.metadata.get("slideshow", {}).get("slide_type")
        if slide not in SLIDE_TYPES:
            raise ValueError(f"{name}: cell {i} has slide_type {slide!r}; "
                             f"expected one of {sorted(SLIDE_TYPES)}")
        if CHECK_TAG in cell.metadata.get("tags", []):
            if cell.cell_type != "code" or slide != "skip":
                raise ValueError(f"{name}: cell {i} is tagged {CHECK_TAG!r}, so it must be a code "
                                 f'cell with slide_type "skip" (decks never show checks); '
                                 f"it is a {cell.cell_type} cell with slide_type {slide!r}")
        cell.id = f"c{i:03d}"
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    return nb


def is_notes(cell) -> bool:
    return cell.metadata.get("slideshow", {}).get("slide_type") == "notes"


def is_instructor_only(cell) -> bool:
    return is_notes(cell) or INSTRUCTOR_TAG in cell.metadata.get("tags", [])


def student_edition(nb: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """A copy of a lesson as students get it: no speaker notes, no cell tagged
    ``instructor``, and the code of every ``check`` cell collapsed (its ✓ lines stay visible).
    Slide metadata is kept (harmless in JupyterLab, and RISE still works on it)."""
    student = copy.deepcopy(nb)
    student.cells = [c for c in student.cells if not is_instructor_only(c)]
    for cell in student.cells:
        if CHECK_TAG in cell.metadata.get("tags", []):
            cell.metadata.setdefault("jupyter", {})["source_hidden"] = True
    return student


def render(nb: nbformat.NotebookNode) -> str:
    """The committed text of a notebook (nbformat's JSON plus a final newline)."""
    return nbformat.writes(nb) + "\n"


def build(pairs: list[tuple[Path, Path]], check: bool = False) -> list[Path]:
    """Write each target from its source; return the stale targets (with check: only list them)."""
    stale = []
    for src, out in pairs:
        text = render(read_source(src))
        if not out.exists() or out.read_text() != text:
            stale.append(out)
            if not check:
                out.parent.mkdir(parents=True, exist_ok=True)
                out.write_text(text)
    return stale
