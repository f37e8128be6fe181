"""lessons/ERRATA.md: one well-formed table of corrections whose sources are its bibliography
entries and whose lessons exist."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TEXT = (ROOT / "lessons" / "ERRATA.md").read_text(encoding="utf-8")


def rows(section):
    return [[c.strip() for c in line.strip().strip("|").split("|")]
            for line in section.splitlines() if re.match(r"^\| \d+ \|", line)]


def test_sources_are_bibliography_keys_and_lessons_exist():
    bib = TEXT.split("## Corrections")[0]
    keys = set(re.findall(r"^\| ([A-Z]{3}) \|", bib, re.M))
    assert keys == {"STU", "CAD", "COS", "SKI", "UCT"}
    entries = rows(TEXT.split("## Corrections")[1])
    assert [int(r[0]) for r in entries] == list(range(1, len(entries) + 1))
    lessons = {p.name[:2] for p in (ROOT / "lessons").glob("[0-9][0-9]_*.ipynb")}
    for number, source, place, says, right, lesson in entries:
        assert source in keys, number
        assert place and says and right, number
        cited = re.findall(r"\d\d", lesson)
        assert cited and set(cited) <= lessons, (number, lesson)


def test_the_four_corrections_issue_15_names_are_listed():
    for fragment in ("[3, -6, 3, 0]", "$P_{n+1}$", "at most as many times",
                     "repeats the $C^1$ definition"):
        assert fragment in TEXT, fragment


def test_the_corrections_issue_24_adds_are_listed_with_their_lessons():
    """Each entry issue 24 added or corrected, by a fragment of its row and the lesson cited."""
    entries = {r[3]: r for r in rows(TEXT.split("## Corrections")[1])}
    expected = {
        "$N_{i,1} = 1$ for $t_i \\le t \\le t_{i+1}$": "10",
        "form a straight line": "08",
        "the knots are “n+4”": "11",
        "Hermite and Bezier curves interpolate the points": "04",
        "\"Local control\"": "15",
        "so lies inside the convex hull": "12",
        "early 70's": "04",
        "\"C 1 continuity\"": "07",
    }
    for fragment, lesson in expected.items():
        hits = [r for says, r in entries.items() if fragment in says]
        assert len(hits) == 1, fragment
        assert hits[0][5] == lesson, (fragment, hits[0][5])
    kr4 = [r for r in entries.values() if "kR_4" in r[2]]
    assert [r[5] for r in kr4] == ["08"]
    assert "the condition for curvature continuity" not in TEXT   # the old, wrong #21
    assert "DTU" in TEXT.split("## Corrections")[0]


def test_lesson_21_counts_the_entries():
    n = len(rows(TEXT.split("## Corrections")[1]))
    lesson = (ROOT / "lessons" / "src" / "21_families_compared.py").read_text(encoding="utf-8")
    assert f"({n} entries," in lesson
