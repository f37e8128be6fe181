"""Read lesson and exercise sources the way splinelab_course.notebooks builds them."""

from __future__ import annotations

from pathlib import Path

from splinelab_course import notebooks

ROOT = Path(__file__).resolve().parents[1]


def cells(path: Path) -> list[tuple[bool, str, str]]:
    """[(is_markdown, slide_type, source)] for every cell of a percent source."""
    nb = notebooks.read_source(path)
    return [(c.cell_type == "markdown", c.metadata["slideshow"]["slide_type"], c.source)
            for c in nb.cells]


# Lessons whose rewrite for issue 12 (student edition, checks as ✓ lines, released exercise
# pointers) has not landed yet: tests of that rewrite mark them xfail (non-strict, so a
# lesson that already passes shows as XPASS). Remove a lesson here once it is rewritten.
PENDING_REWRITE: set[str] = set()


def lesson_param(path: Path):
    """pytest.param for a lesson source, xfail while its rewrite is pending."""
    import pytest

    marks = [pytest.mark.xfail(reason="lesson rewrite for issue 12 pending", strict=False)] \
        if path.stem in PENDING_REWRITE else []
    return pytest.param(path, id=path.stem, marks=marks)
