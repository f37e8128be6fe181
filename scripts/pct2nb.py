"""Build lesson notebooks from their percent-format sources in lessons/src/.

A source file ``lessons/src/NN_topic.pct`` is a sequence of cells, each opened by a
header line::

    # %% [markdown] slide        <- markdown cell, slide_type "slide"
    # %% fragment                <- code cell, slide_type "fragment"

slide_type is one of slide, subslide, fragment, -, skip, notes. Markdown text is
written as is (no comment prefix). Outputs are empty, so the notebooks are committed
stripped. ``python scripts/pct2nb.py`` rebuilds every lesson; ``--check`` fails if a
committed notebook differs from its source.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
SLIDE_TYPES = {"slide", "subslide", "fragment", "-", "skip", "notes"}
HEADER = re.compile(r"^# %%(?P<md> \[markdown\])?(?: (?P<slide>\S+))?\s*$")


def parse(text: str, name: str = "<source>") -> nbformat.NotebookNode:
    nb = nbformat.v4.new_notebook()
    nb.metadata = {
        "kernelspec": {"display_name": "Python 3 (ipykernel)", "language": "python",
                       "name": "python3"},
        "language_info": {"name": "python"},
    }
    cells, current = [], None
    for lineno, line in enumerate(text.splitlines(), 1):
        m = HEADER.match(line)
        if m:
            slide = m.group("slide") or "-"
            if slide not in SLIDE_TYPES:
                raise ValueError(f"{name}:{lineno}: unknown slide type {slide!r}")
            current = {"md": bool(m.group("md")), "slide": slide, "lines": []}
            cells.append(current)
        elif current is None:
            if line.strip():
                raise ValueError(f"{name}:{lineno}: text before the first '# %%' header")
        else:
            current["lines"].append(line)
    for i, c in enumerate(cells):
        src = "\n".join(c["lines"]).strip("\n")
        meta = {"slideshow": {"slide_type": c["slide"]}}
        cell = (nbformat.v4.new_markdown_cell(src, metadata=meta) if c["md"]
                else nbformat.v4.new_code_cell(src, metadata=meta))
        cell.id = f"c{i:03d}"
        nb.cells.append(cell)
    return nb


def target_for(src: Path) -> Path:
    return ROOT / "lessons" / (src.stem + ".ipynb")


def render(src: Path) -> str:
    return nbformat.writes(parse(src.read_text(), str(src))) + "\n"


def main(argv: list[str]) -> int:
    check = "--check" in argv
    sources = sorted((ROOT / "lessons" / "src").glob("*.pct"))
    stale = []
    for src in sources:
        out = target_for(src)
        text = render(src)
        if check:
            if not out.exists() or out.read_text() != text:
                stale.append(out.name)
        else:
            out.write_text(text)
    if stale:
        print("out of date (run python scripts/pct2nb.py):", ", ".join(stale))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
