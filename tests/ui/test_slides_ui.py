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
  overflowing slide;
- every deck: axe-core (WCAG 2.0/2.1 A and AA) over all its slides at once, in reveal.js's
  print view, and its HTML's language, title, alt texts and heading order.

Screenshots go to build/ui/.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import pytest
from axe_audit import audit, failing, report

from splinelab_course.browser import LESSONS, ROOT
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


class _Structure(HTMLParser):
    """The <html lang>, every <img> alt and the heading levels of a page, in order."""

    def __init__(self):
        super().__init__()
        self.lang, self.alts, self.headings, self.title = None, [], [], False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "html":
            self.lang = a.get("lang")
        elif tag == "img":
            self.alts.append((a.get("alt") or "").strip())
        elif tag == "title":
            self.title = True
        elif re.fullmatch(r"h[1-6]", tag):
            self.headings.append(int(tag[1]))


@pytest.mark.parametrize("lesson", LESSON_PATHS, ids=[p.stem for p in LESSON_PATHS])
def test_every_deck_has_a_language_alt_texts_and_ordered_headings(decks, lesson):
    """WCAG 3.1.1 (lang), 2.4.2 (a title), 1.1.1 (every picture has a text alternative), 1.3.1
    (one h1 first, and headings never skip a level going down: h1 -> h3 is refused), read from
    each deck's HTML."""
    out, log = decks
    path = out / f"{lesson.stem}.slides.html"
    assert path.exists(), f"the deck builder wrote no deck for {lesson.name}:\n{log[-3000:]}"
    page = _Structure()
    page.feed(path.read_text(encoding="utf-8"))
    assert page.lang == "en" and page.title, (page.lang, page.title)
    assert all(page.alts), f"{path.name}: {page.alts.count('')} of {len(page.alts)} pictures " \
                           "have no alt text"
    jumps = [(a, b) for a, b in zip(page.headings, page.headings[1:], strict=False) if b > a + 1]
    assert page.headings and page.headings[0] == 1 and page.headings.count(1) == 1 \
        and not jumps, \
        f"{path.name}: headings skip levels {jumps} (sequence {page.headings[:40]})"


MATHJAX_IDLE = ("window.MathJax && MathJax.Hub && MathJax.Hub.queue.running == 0"
                " && MathJax.Hub.queue.pending == 0")


# reveal.js's print view: every slide laid out on one page, each once with all its fragments
# shown (pdfSeparateFragments=false; by default each fragment state is a page of its own)
PRINT_VIEW = "?print-pdf&pdfSeparateFragments=false"
LAID_OUT_JS = """() => {
  const content = [...document.querySelectorAll('.reveal .slides section')]
    .filter(s => !s.querySelector('section') && s.innerHTML.trim());
  const shown = (el) => { const r = el.getBoundingClientRect(), cs = getComputedStyle(el);
    return r.width > 0 && r.height > 0 && cs.visibility === 'visible'; };
  return {slides: content.length,
          off_page: content.filter(s => !s.closest('.pdf-page') || !shown(s)).length,
          hidden: content.filter(s => s.closest('[hidden], [aria-hidden="true"]')).length,
          fragments_not_shown: [...document.querySelectorAll('.reveal .fragment')]
            .filter(f => getComputedStyle(f).opacity !== '1' || !shown(f)).length,
          closed_details: document.querySelectorAll('.reveal details:not([open])').length};
}"""


def print_view(browser, path: Path):
    """(context, page): the deck's print view with MathJax done and every <details> open (what
    the presenter unfolds is audited too)."""
    context = browser.new_context(viewport={"width": 1280, "height": 720})
    page = context.new_page()
    page.goto(path.as_uri() + PRINT_VIEW, wait_until="load", timeout=60_000)
    page.wait_for_selector(".reveal.ready", timeout=60_000)
    page.wait_for_selector(".reveal .pdf-page", state="attached", timeout=60_000)
    page.wait_for_function(MATHJAX_IDLE, timeout=60_000)
    page.evaluate("() => document.querySelectorAll('.reveal details').forEach(d => d.open = true)")
    return context, page


@pytest.mark.parametrize("lesson", LESSON_PATHS, ids=[p.stem for p in LESSON_PATHS])
def test_every_deck_has_no_serious_axe_violations(browser, decks, lesson, artifacts):
    """axe-core (WCAG 2.0/2.1 A and AA, colour contrast included) over every slide of every deck
    at once: in reveal.js's print view, which lays out every slide with all its fragments, none
    hidden from assistive technology (checked first), and every <details> open. One audit a deck
    (1-3 s here) instead of one a slide."""
    out, log = decks
    path = out / f"{lesson.stem}.slides.html"
    assert path.exists(), f"the deck builder wrote no deck for {lesson.name}:\n{log[-3000:]}"
    context, page = print_view(browser, path)
    try:
        laid = page.evaluate(LAID_OUT_JS)
        violations = audit(page, ["body"])
        page.screenshot(path=str(artifacts / f"deck-print-{lesson.stem}.png"))
    finally:
        context.close()
    assert laid["slides"] > 1 and laid["off_page"] == laid["hidden"] == 0 \
        and laid["fragments_not_shown"] == laid["closed_details"] == 0, \
        f"{path.name}: the print view does not show every slide to the audit: {laid}"
    print(report(path.name, violations) or f"{path.name}: no axe-core violations")
    bad = failing(violations)
    assert not bad, f"{path.name}: serious or critical axe-core violations:\n" \
                    + report(path.name, bad)


PROBES_JS = """() => {
  const probe = (where, html) => { where.insertAdjacentHTML('beforeend', html); };
  const slides = [...document.querySelectorAll('.reveal .slides section')]
    .filter(s => !s.querySelector('section') && s.innerHTML.trim());
  const last = slides[slides.length - 1];
  probe(last, '<p id="probe-last" style="color:#c8c8c8">grey on white, 1.7:1</p>'
              + '<img id="probe-img" src="data:image/gif;base64,R0lGODlhAQABAAAAACw=">');
  probe(document.querySelector('.reveal .fragment'),
        '<p id="probe-fragment" style="color:#c8c8c8">in a fragment</p>');
  probe(document.querySelector('.reveal details'),
        '<p id="probe-details" style="color:#c8c8c8">in the answers</p>');
}"""


def test_the_deck_audit_sees_the_last_slide_fragments_and_answers(browser, deck):
    """The audit above can fail: low-contrast text put on the last slide, inside a fragment and
    inside a check-yourself answer, and a picture without alt on the last slide, are each
    reported (the picture only because the print view hides no slide from assistive
    technology: reveal.js leaves all but the first aria-hidden)."""
    context, page = print_view(browser, deck)
    try:
        page.evaluate(PROBES_JS)
        found = {v["id"]: " ".join(n["target"] for n in v["nodes"])
                 for v in audit(page, ["body"])}
    finally:
        context.close()
    for probe in ("#probe-last", "#probe-fragment", "#probe-details"):
        assert probe in found.get("color-contrast", ""), (probe, found)
    assert "#probe-img" in found.get("image-alt", ""), found


# every single-character shortcut reveal.js 4 and its notes plugin bind (pause, fullscreen,
# overview, speaker notes, jump to slide, vim-style moves, help)
CHARACTER_KEYS = ["b", ".", ",", "/", ";", "v", "f", "o", "s", "g", "a", "n", "p", "h", "j", "k",
                  "l", "?", "B", "S", "O"]
DECK_STATE_JS = """() => {
  const reveal = document.querySelector('.reveal');
  return {slide: (document.querySelector('.reveal .slide-number') || {textContent: ''})
            .textContent.replace(/\\s+/g, ""),
          hash: location.hash, paused: reveal.classList.contains('paused'),
          overview: reveal.classList.contains('overview'),
          help: document.querySelector('.reveal .overlay') !== null,
          jump: document.querySelector('.reveal .jump-to-slide') !== null,
          fullscreen: document.fullscreenElement !== null};
}"""


def open_deck(browser, deck):
    """A 1280x720 context and its page with ``deck`` loaded and its slide number shown."""
    context = browser.new_context(viewport={"width": 1280, "height": 720})
    page = context.new_page()
    try:
        page.goto(deck.as_uri(), wait_until="load", timeout=60_000)
        page.wait_for_selector(".reveal.ready", timeout=60_000)
        page.wait_for_function("document.querySelector('.reveal .slide-number')")
    except Exception:
        context.close()
        raise
    return context, page


def test_deck_character_keys_need_alt_and_the_navigation_keys_still_work(browser, deck):
    """WCAG 2.1.4: no bare printable key does anything in a deck (every reveal.js one-key
    shortcut, the speaker notes' S included: no pop-up); with Alt held they work (Alt+B
    pauses, Alt+O opens the overview); the arrows, Page Up/Down, Space, Home and End move as
    before; ``?letterKeys=true`` brings the bare keys back."""
    context, page = open_deck(browser, deck)
    state = lambda: page.evaluate(DECK_STATE_JS)  # noqa: E731
    try:
        first = state()
        assert first["slide"] and first["slide"].startswith("1"), first
        for key in CHARACTER_KEYS:
            page.keyboard.press(key)
            page.wait_for_timeout(50)
            assert state() == first, f"the bare key {key!r} did something: {state()}"
        assert len(context.pages) == 1, "a bare key opened a window (the speaker view)"

        for forward, back in [("ArrowRight", "ArrowLeft"), ("PageDown", "PageUp"),
                              ("Space", "Shift+Space"), ("ArrowDown", "ArrowUp")]:
            page.keyboard.press(forward)
            moved = state()
            assert moved["hash"] != first["hash"], f"{forward} did not move: {moved}"
            page.keyboard.press(back)
            assert state()["hash"] == first["hash"], f"{back} did not move back: {state()}"
        page.keyboard.press("End")
        last = state()
        assert last["slide"] != first["slide"], f"End did not move: {last}"
        page.keyboard.press("Home")
        assert state()["slide"] == first["slide"], f"Home did not move back: {state()}"

        page.keyboard.press("Alt+b")
        assert state()["paused"], "Alt+B did not pause"
        page.keyboard.press("Alt+b")
        assert not state()["paused"], "Alt+B did not resume"
        page.keyboard.press("Alt+o")
        assert state()["overview"], "Alt+O did not open the overview"
        page.keyboard.press("Escape")
        assert not state()["overview"], "Escape did not close the overview"

        page.goto(deck.as_uri() + "?letterKeys=true", wait_until="load", timeout=60_000)
        page.wait_for_selector(".reveal.ready", timeout=60_000)
        page.keyboard.press("b")
        assert state()["paused"], "?letterKeys=true did not bring the bare B back"
    finally:
        context.close()


def test_the_speaker_view_passes_on_no_character_key(browser, deck):
    """WCAG 2.1.4 in reveal.js's speaker view too (the presenter's window, Alt+S, forwards
    every key to the deck as a bare key code): a bare B, O, F or . pressed there leaves the
    deck as it was; the right and left arrows pressed there still move it (the control)."""
    context, page = open_deck(browser, deck)
    state = lambda: page.evaluate(DECK_STATE_JS)  # noqa: E731
    try:
        with context.expect_page(timeout=30_000) as popup:
            page.keyboard.press("Alt+s")
        notes = popup.value
        # (its slide is a copy of the deck in an iframe; file:// frames are opaque origins)
        notes.frame_locator("#current-slide iframe").locator(".reveal.ready").wait_for(
            timeout=60_000)
        notes.wait_for_timeout(500)
        first = state()
        for key in ["b", "o", "f", "."]:
            notes.keyboard.press(key)
            page.wait_for_timeout(400)
            assert state() == first, f"{key!r} in the speaker view did something: {state()}"
        notes.keyboard.press("ArrowRight")
        page.wait_for_function(f"location.hash !== {first['hash']!r}", timeout=10_000)
        notes.keyboard.press("ArrowLeft")
        page.wait_for_function(f"location.hash === {first['hash']!r}", timeout=10_000)
    finally:
        context.close()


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
            # every formula carries assistive MathML, the part a screen reader speaks
            page.wait_for_function(MATHJAX_IDLE, timeout=60_000)
            speechless = page.evaluate("""() => [...document.querySelectorAll('.MathJax_CHTML')]
                .filter(m => !m.querySelector('.MJX_Assistive_MathML math')).length""")
            assert speechless == 0, f"{speechless} formulas have no assistive MathML"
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
