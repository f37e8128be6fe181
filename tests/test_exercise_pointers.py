"""One source of truth for which exercise goes with which lesson: exercises/README.md's table.

The table (columns ``assignment | lesson | tasks``; a lesson cell is a number such as ``03``, a
range ``14–16`` or a list ``14, 16``) pairs every assignment with its lessons. Each lesson must
name exactly the assignments the table pairs with it, in released form as the student's course
root holds them (``exercises/<a>/<a>.ipynb``), and never the instructor's sources. Every lesson
from 01 on has a graded exercise, except those listed in NO_EXERCISE; those (the course
introduction) may name other lessons' assignments as examples, but only ones in the table.
"""

from __future__ import annotations

import re
from pathlib import Path

import lesson_sources
import pytest
from lesson_sources import lesson_param

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "exercises" / "README.md"
LESSONS = sorted((ROOT / "lessons" / "src").glob("[0-9][0-9]_*.py"))
ASSIGNMENTS = sorted(p.stem for p in (ROOT / "exercises" / "src").glob("*.py"))
# lessons without a graded exercise, and why
NO_EXERCISE = {"00": "the course itself", "21": "an appendix"}
RELEASED = re.compile(r"exercises/([a-z0-9_]+)/([a-z0-9_]+)\.ipynb")
INSTRUCTOR = re.compile(r"exercises/(?:source|src|release)/")


def lesson_numbers(cell: str) -> set[str]:
    """'03' -> {'03'}; '14–16' -> {'14', '15', '16'}; '14, 16' -> {'14', '16'}."""
    out = set()
    for part in re.split(r"\s*,\s*", cell.strip()):
        m = re.fullmatch(r"(\d{2})(?:\s*[–-]\s*(\d{2}))?", part)
        if not m:
            raise ValueError(f"exercises/README.md: lesson column {cell!r} is not NN, NN–MM "
                             "or a comma list")
        lo, hi = int(m.group(1)), int(m.group(2) or m.group(1))
        out.update(f"{n:02d}" for n in range(lo, hi + 1))
    return out


def table(text: str) -> dict[str, set[str]]:
    """{assignment: lesson numbers} from the README's assignment | lesson | tasks table."""
    rows = [line for line in text.splitlines() if line.startswith("|")]
    header = [c.strip().lower() for c in rows[0].strip("|").split("|")]
    if header[:2] != ["assignment", "lesson"] or not header[2].startswith("tasks"):
        raise ValueError(f"exercises/README.md: table header {header} is not "
                         "assignment | lesson | tasks")
    pairs: dict[str, set[str]] = {}
    for line in rows[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        name = cells[0].strip("`")
        if name in pairs:
            raise ValueError(f"exercises/README.md: {name} has two rows")
        pairs[name] = lesson_numbers(cells[1])
    return pairs


PAIRS = table(README.read_text(encoding="utf-8"))


def named(path: Path) -> tuple[set[str], list[str]]:
    """(assignments a lesson names in released form, lines naming instructor paths)."""
    names, bad = set(), []
    for is_md, _, text in lesson_sources.cells(path):
        for line in text.splitlines():
            if INSTRUCTOR.search(line):
                bad.append(line.strip()[:100])
            if is_md:
                names.update(a for a, b in RELEASED.findall(line) if a == b)
    return names, bad


def test_table_parser():
    pairs = table("| assignment | lesson | tasks (points) |\n| --- | --- | --- |\n"
                  "| `a` | 03 | x |\n| `b` | 14–16 | y |\n| `c` | 01, 18 | z |\n")
    assert pairs == {"a": {"03"}, "b": {"14", "15", "16"}, "c": {"01", "18"}}
    with pytest.raises(ValueError, match="lesson column"):
        table("| assignment | lesson | tasks |\n| --- | --- | --- |\n| `a` | three | x |\n")


def test_table_lists_every_exercise_once():
    assert sorted(PAIRS) == ASSIGNMENTS, (
        "exercises/README.md's table and exercises/src/ disagree: "
        f"only in the table {sorted(set(PAIRS) - set(ASSIGNMENTS))}, "
        f"without a row {sorted(set(ASSIGNMENTS) - set(PAIRS))}")


def test_every_paired_lesson_exists():
    numbers = {p.name[:2] for p in LESSONS}
    orphans = {a: sorted(ls - numbers) for a, ls in PAIRS.items() if ls - numbers}
    assert not orphans, f"the table pairs assignments with lessons that do not exist: {orphans}"


@pytest.mark.parametrize("path", [lesson_param(p) for p in LESSONS])
def test_lesson_names_exactly_its_released_exercises(path):
    number = path.name[:2]
    expected = {a for a, ls in PAIRS.items() if number in ls}
    if number not in NO_EXERCISE:
        assert expected, (f"lesson {path.stem} has no graded exercise: pair one with it in "
                          "exercises/README.md")
    names, bad = named(path)
    assert not bad, f"{path.stem} points at instructor paths: {bad}"
    if number in NO_EXERCISE:
        unknown = sorted(names - set(PAIRS))
        assert not unknown, f"{path.stem} names assignments not in the table: {unknown}"
        return
    assert names == expected, (
        f"{path.stem} names {sorted(names)} but exercises/README.md pairs it with "
        f"{sorted(expected)} (name each as exercises/<a>/<a>.ipynb)")
