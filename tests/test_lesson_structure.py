"""Every lesson has the parts docs/architecture.md (Lessons) asks of it.

Objectives; a SymPy derivation (topic lessons: every lesson after 00); assert cells that
make nbval a test (check calls, or asserts); an interactive widget from splinelab.widgets
under %matplotlib widget;
a "check yourself" section with answers in <details>; a pointer to an exercise that
exists in the nbgrader course; speaker notes; no network references (decks work offline).
"""

from __future__ import annotations

import re
from pathlib import Path

import lesson_sources
import pytest

ROOT = Path(__file__).resolve().parents[1]
LESSONS = sorted((ROOT / "lessons" / "src").glob("[0-9][0-9]_*.py"))
ASSIGNMENTS = {p.name for p in (ROOT / "exercises" / "source").iterdir() if p.is_dir()}


def split(path: Path):
    cells = lesson_sources.cells(path)
    md = "\n".join(t for is_md, _, t in cells if is_md)
    code = "\n".join(t for is_md, _, t in cells if not is_md)
    return cells, md, code


@pytest.mark.parametrize("path", LESSONS, ids=[p.stem for p in LESSONS])
def test_lesson_has_every_required_part(path):
    cells, md, code = split(path)
    assert re.search(r"objectives", md, re.I), "no objectives"
    assert re.search(r"^#+ .*check yourself", md, re.I | re.M), "no check-yourself section"
    assert "<details>" in md, "check-yourself answers belong in <details>"
    assert "%matplotlib widget" in code and "splinelab.widgets" in code, "no widget"
    claims = re.findall(r"^\s*assert\b|\bcheck(?:_close|_equal)?\(", code, re.M)
    assert len(claims) >= 10, "too few checks"
    if not path.stem.startswith("00_"):
        assert "sympy" in code, "topic lessons derive their results with SymPy"
    slides = [s for _, s, _ in cells]
    assert slides[0] == "slide" and "notes" in slides, "slide structure / speaker notes"


@pytest.mark.parametrize("path", LESSONS, ids=[p.stem for p in LESSONS])
def test_exercise_pointer_names_an_existing_assignment(path):
    _, md, code = split(path)
    explicit = set(re.findall(r"exercises/source/(\w+)", md + code))
    explicit |= set(re.findall(r"exercises/(\w+)/\1\.ipynb", md + code))
    mentioned = {a for a in ASSIGNMENTS if re.search(rf"\b{a}\b", md)}
    assert explicit | mentioned, "no pointer to an exercise"
    missing = explicit - ASSIGNMENTS
    assert not missing, f"points to assignments that do not exist: {sorted(missing)}"


@pytest.mark.parametrize("path", LESSONS, ids=[p.stem for p in LESSONS])
def test_no_network_references(path):
    text = path.read_text(encoding="utf-8")
    assert not re.search(r"https?://(?!127\.0\.0\.1|localhost)", text), \
        "lessons and their decks must work offline"
