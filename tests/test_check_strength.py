"""Every check prints only what it tests (CONTRIBUTING.md, "Checks"): a claim about every
instance rests on a wide sample, a stated finite set or a SymPy identity, and no check compares
a quantity with itself. The rules read the lesson sources with ast (tests/check_strength.py);
the small lessons below show that each rule can fail."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import lesson_sources
import pytest
from check_strength import Lesson, code_of

ROOT = Path(__file__).resolve().parents[1]
SOURCES = sorted((ROOT / "lessons" / "src").glob("[0-9][0-9]_*.py"))


@lru_cache(maxsize=None)
def lesson(path: Path) -> Lesson:
    return Lesson(code_of([src for md, _, src in lesson_sources.cells(path) if not md]))


def read(code: str) -> Lesson:
    return Lesson(code_of([code]))


@pytest.mark.parametrize("path", SOURCES, ids=[p.stem for p in SOURCES])
def test_universal_claims_rest_on_a_wide_sample_or_a_proof(path):
    assert lesson(path).weak_universal_claims() == []


@pytest.mark.parametrize("path", SOURCES, ids=[p.stem for p in SOURCES])
def test_a_tendency_is_printed_with_its_frequency(path):
    assert lesson(path).tendencies_without_frequency() == []


@pytest.mark.parametrize("path", SOURCES, ids=[p.stem for p in SOURCES])
def test_no_check_is_a_tautology(path):
    assert lesson(path).tautologies() == []


def test_every_lesson_has_checks_the_reader_finds():
    found = {p.stem: len(list(lesson(p).checks())) for p in SOURCES}
    assert all(n >= 5 for n in found.values()), found


# -- the rules fail where they should ----------------------------------------------------

@pytest.mark.parametrize("code", [
    # two values stand for "every length below the cusp"
    "ok = [f(4.0), f(12.6)]\ncheck(not any(ok), 'below the cusp the curve never crosses itself')",
    # one polygon for a claim about all polygons
    "q = rng.normal(size=(7, 2))\ncheck(grows(q), 'the distance grows for all polygons')",
    # a loop over three cases, claim says always
    "r = []\nfor x in (1, 2, 3):\n    r.append(x > 0)\ncheck(all(r), 'always positive')",
])
def test_a_universal_claim_on_few_instances_is_found(code):
    assert len(read(code).weak_universal_claims()) == 1


@pytest.mark.parametrize("code", [
    "ts = np.linspace(0, 1, 400)\ncheck(np.all(f(ts) > 0), 'f is positive at every sample')",
    "qs = [rng.normal(size=(7, 2)) for _ in range(200)]\ncheck(all(g(q) for q in qs), 'all hold')",
    "t = sp.Symbol('t')\ncheck_equal(sp.sin(t)**2 + sp.cos(t)**2, 1, 'for every t')",
    "check(all(h(n) for n in (2, 3, 5)), 'every degree n = 2, 3, 5')",   # names its set
    "check(p(x), 'P₀ is on the curve')",                                   # not universal
])
def test_a_sampled_proved_or_counted_claim_passes(code):
    assert read(code).weak_universal_claims() == []


@pytest.mark.parametrize("code", [
    "check_close(a(t), a(t), 'a agrees with itself')",
    "check(x.sum() == x.sum(), 'same sum')",
    "check_equal((2**3 - 1) - (2**1 - 1), 6, 'answer: 6 extra vertices')",
    "n = 12\ncheck_equal(n, 12, 'twelve knots')",
    "check(len([1, 2, 3, 4]) <= 4, 'at most four spans changed')",
    "seg = range(4)\ncheck(len(seg) <= 4, 'at most four segments')",
])
def test_a_tautology_is_found(code):
    assert len(read(code).tautologies()) >= 1


@pytest.mark.parametrize("code", [
    "check_close(a(t), b(t), 'a and b agree')",
    "check_equal(curve.knots.size, 12, 'twelve knots')",
    "check(len(changed) <= 4, 'at most four spans changed')",
    "n = len(pts)\ncheck_equal(n, 12, 'twelve points')",
])
def test_a_real_comparison_is_not_a_tautology(code):
    assert read(code).tautologies() == []


def test_a_failing_check_shown_on_purpose_and_float_rounding_are_not_tautologies():
    shown = ("try:\n    check_equal(2 + 2, 5, '2 + 2 = 5')\nexcept CheckFailed as exc:\n"
             "    print(exc)")
    assert read(shown).tautologies() == []
    assert read("check(0.1 + 0.2 != 0.3, 'binary floats round')").tautologies() == []
    unguarded = "check_equal(2 + 2, 4, '2 + 2 = 4')"
    assert len(read(unguarded).tautologies()) == 1


def test_a_tendency_needs_its_frequency():
    assert len(read("check(g > 0, 'a higher degree tends to move the curve away')")
               .tendencies_without_frequency()) == 1
    assert len(read("check(g > 0, 'most lines cross the polygon more often')")
               .tendencies_without_frequency()) == 1
    assert read("check(0 < k < 50, f'a tendency: it fails for {k} of 100 polygons')"
                ).tendencies_without_frequency() == []
    assert read("check(a <= b, 'the line crosses the curve no more often, at most 4 times')"
                ).tendencies_without_frequency() == []
