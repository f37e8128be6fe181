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
"""

from __future__ import annotations

from pathlib import Path

import jupytext
import nbformat

SLIDE_TYPES = {"slide", "subslide", "fragment", "-", "skip", "notes"}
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
        cell.id = f"c{i:03d}"
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    return nb


def render(nb: nbformat.NotebookNode) -> str:
    """The committed text of a notebook (nbformat's JSON plus a final newline)."""
    return nbformat.writes(nb) + "\n"


def build(pairs: list[tuple[Path, Path]], check: bool = False) -> list[Path]:
    """Write each target from its source; return the targets that were (or, with check, are) stale."""
    stale = []
    for src, out in pairs:
        text = render(read_source(src))
        if not out.exists() or out.read_text() != text:
            stale.append(out)
            if not check:
                out.parent.mkdir(parents=True, exist_ok=True)
                out.write_text(text)
    return stale
