"""Read lesson and exercise sources the way scripts/notebooks.py builds them."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import notebooks  # noqa: E402


def cells(path: Path) -> list[tuple[bool, str, str]]:
    """[(is_markdown, slide_type, source)] for every cell of a percent source."""
    nb = notebooks.read_source(path)
    return [(c.cell_type == "markdown", c.metadata["slideshow"]["slide_type"], c.source)
            for c in nb.cells]
