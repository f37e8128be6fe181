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
