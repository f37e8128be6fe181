"""Real browser: the `make slides` decks work from disk with no network, and every slide fits.

Builds every lesson's deck (executed) once with `python -m splinelab_course slides` into a
temp folder (``SPLINELAB_DECKS=DIR`` measures decks built before, e.g. ``build/slides``),
opens them in headless chromium via file:// and checks:

- lesson 03's deck: no request leaves the disk, nothing fails to load, reveal.js starts,
  MathJax typesets the math, every figure image decodes, the arrow key reveals fragments;
- every deck, at 1280x720, every slide and every fragment state (splinelab_course.slides.fit): no
  content taller than the frame (nor once the presenter unfolds a slide's <details>), no
  code line cut at the right, no figure below the fold: 0 overflowing slides in every deck
  (before the lesson rewrites 195 of 245 slides overflowed); the failure lists each
  overflowing slide.

Screenshots go to build/ui/.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from ui_helpers import LESSONS, ROOT

from splinelab_course.slides import fit as deck_fit

LESSON_PATHS = sorted(LESSONS.glob("[0-9][0-9]_*.ipynb"))
DECK_LESSON = next(iter(sorted(LESSONS.glob("03_*.ipynb"))), None) or next(
    iter(LESSON_PATHS), None)


@pytest.fixture(scope="session")
def decks(tmp_path_factory):
    """The folder of every lesson's deck; a lesson whose deck failed to build has none."""
    if os.environ.get("SPLINELAB_DECKS"):
        return Path(os.environ["SPLINELAB_DECKS"]).resolve(), ""
    if not LESSON_PATHS:
        pytest.fail(f"no NN_*.ipynb lessons in {LESSONS}")
    out = tmp_path_factory.mktemp("decks")
    proc = subprocess.run([sys.executable, "-m", "splinelab_course", "slides",
                           "--out", str(out), *map(str, LESSON_PATHS)],
                          capture_output=True, text=True, timeout=3600, cwd=ROOT)
    return out, proc.stdout + proc.stderr


@pytest.fixture(scope="module")
def deck(decks):
    if DECK_LESSON is None:
        pytest.fail(f"no NN_*.ipynb lessons in {LESSONS}")
    out, log = decks
    path = out / f"{DECK_LESSON.stem}.slides.html"
    assert path.exists(), f"build_slides wrote no deck for {DECK_LESSON.name}:\n{log}"
    return path


@pytest.mark.parametrize("lesson", LESSON_PATHS, ids=[p.stem for p in LESSON_PATHS])
def test_every_slide_fits_1280x720(browser, decks, lesson, artifacts):
    out, log = decks
    path = out / f"{lesson.stem}.slides.html"
    assert path.exists(), f"build_slides wrote no deck for {lesson.name}:\n{log[-3000:]}"
    fits = deck_fit.measure_deck(browser, path)
    assert len(fits) > 1, f"{path.name}: reveal.js found {len(fits)} slide(s)"
    bad = [f for f in fits if f.overflows]
    (artifacts / f"deck-fit-{lesson.stem}.txt").write_text(
        "\n".join(f.line() for f in fits) + "\n")
    assert not bad, (f"{len(bad)} of {len(fits)} slides of {lesson.stem} overflow 1280x720:\n"
                     + "\n".join(f.line() for f in bad))


def test_deck_works_offline_in_the_browser(browser, deck, artifacts):
    context = browser.new_context(viewport={"width": 1280, "height": 720})
    page = context.new_page()
    requests, failed, errors = [], [], []
    page.on("request", lambda r: requests.append(r.url))
    page.on("requestfailed", lambda r: failed.append(f"{r.url}: {r.failure}"))
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    try:
        page.goto(deck.as_uri(), wait_until="load", timeout=60_000)
        page.wait_for_selector(".reveal.ready", timeout=60_000)
        math_in_source = "$" in deck.read_text(encoding="utf-8")
        if math_in_source:
            page.wait_for_selector(".MathJax_CHTML", state="attached", timeout=60_000)
        page.wait_for_timeout(1000)
        page.screenshot(path=str(artifacts / f"deck-{deck.stem}.png"))

        remote = [u for u in requests if not u.startswith(("file:", "data:", "blob:"))]
        assert not remote, f"the deck fetched from the network: {remote}"
        assert not failed, f"the deck failed to load: {failed}"
        assert not errors, f"JavaScript errors in the deck: {errors}"
        assert page.locator(".reveal .slides > section").count() > 1
        if math_in_source:
            assert page.locator(".MathJax_CHTML").count() > 0
            assert page.locator(".MathJax_Error, .mjx-merror").count() == 0
        broken = page.evaluate("""() => [...document.images]
            .filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src.slice(0, 80))""")
        assert not broken, f"images that did not load: {broken}"

        n_fragments = page.locator(".reveal .fragment").count()
        if n_fragments:
            page.locator(".reveal").click()
            steps = page.locator(".reveal section").count() + n_fragments
            for _ in range(steps):
                page.keyboard.press("ArrowRight")
                if page.locator(".reveal .fragment.visible").count():
                    break
            assert page.locator(".reveal .fragment.visible").count() > 0, \
                "the arrow key never revealed a fragment"
    finally:
        context.close()


MEASURED = '''\
# %% [markdown] slideshow={"slide_type": "slide"}
# # A slide that fits

# %% [markdown] slideshow={"slide_type": "slide"}
# # A slide far too tall
''' + "".join(f"#\n# line {i} of a long slide\n" for i in range(40)) + '''
# %% [markdown] slideshow={"slide_type": "slide"}
# # Code cut at the right

# %% slideshow={"slide_type": "-"}
x = ''' + " + ".join(f"{i}" for i in range(60)) + '''

# %% [markdown] slideshow={"slide_type": "slide"}
# # A figure below the fold

# %% slideshow={"slide_type": "fragment"}
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, ax = plt.subplots(figsize=(4, 9))
ax.plot([0, 1], [0, 1])

# %% [markdown] slideshow={"slide_type": "slide"}
# # Answers that fit only while folded
#
# <details><summary>Answers</summary>
#
''' + "".join(f"# {i}. answer line {i}\n" for i in range(1, 31)) + '''#
# </details>
'''


def test_deck_fit_sees_tall_cut_and_fold(browser, tmp_path):
    """The measurement itself: it passes a slide that fits and catches each kind of overflow."""
    import nbformat

    from splinelab_course import notebooks

    nb = tmp_path / "96_fit_under_test.ipynb"
    nbformat.write(notebooks.reads(MEASURED), nb)
    proc = subprocess.run([sys.executable, "-m", "splinelab_course", "slides",
                           "--out", str(tmp_path / "out"), str(nb)],
                          capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    fits = deck_fit.measure_deck(browser, tmp_path / "out" / "96_fit_under_test.slides.html")
    kinds = [sorted({p["kind"] for p in f.problems}) for f in fits]
    assert kinds[0] == [], fits[0].line()
    assert "tall" in kinds[1], fits[1].line()
    assert kinds[2] == ["cut"], fits[2].line()
    assert "fold" in kinds[3], fits[3].line()
    assert [p["f"] for p in fits[3].problems if p["kind"] == "fold"] == [0]  # after the click
    assert [(p["kind"], p["f"]) for p in fits[4].problems] == [("tall", deck_fit.DETAILS_OPEN)]
    assert len(fits) == 5 and fits[3].states == [-1, 0]
