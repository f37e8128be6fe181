"""Do the slides fit? ``python -m splinelab_course deck-fit build/slides/NN_topic.slides.html``

Opens each deck from ``file://`` in headless Chromium (Debian's ``/usr/bin/chromium`` through
Playwright, ``--no-sandbox``) at 1280x720, walks every slide and every fragment state with
reveal.js's own ``Reveal.next()``, waits for MathJax to finish typesetting, and measures what
the audience would see:

- ``tall``: the slide's content is taller than the reveal.js frame (the deck's configured
  height, 700 px; ``scrollHeight`` of the slide against the frame), or some of it ends below
  the visible frame;
- ``cut``: text (a code line, an output line, an equation) ends past the visible right edge
  of the box that clips or scrolls it, or past the frame: the line is cut or needs a
  horizontal scroll bar; a box that scrolls vertically inside the slide counts as ``tall``
  ("inner scroll");
- ``fold``: a figure (``img``, ``svg``, ``canvas``) ends below or right of the visible frame.

A code or output box (``pre``, ``code``) whose ``scrollWidth`` exceeds its ``clientWidth``
counts as ``cut`` too. A slide with closed ``<details>`` (the answers of
"check yourself") is measured once more with them open: what the presenter unfolds must fit.

One line per slide ("03_hermite 4.0 ok" or "03_hermite 5.1 OVERFLOW tall 1340/700 px ...",
indices are reveal's h.v), a per-deck and a total count of overflowing slides; the exit status
is 1 if any slide overflows in any fragment state (2 if a deck cannot be opened).
``--json FILE`` writes every measurement. To try one lesson quickly::

    python -m splinelab_course slides 03_hermite.ipynb   # -> build/slides/03_hermite.slides.html
    python -m splinelab_course deck-fit build/slides/03_hermite.slides.html

With no arguments it measures every ``build/slides/NN_*.slides.html``.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from dataclasses import asdict, dataclass, field
from pathlib import Path

from ..layout import BUILD

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]
VIEWPORT = {"width": 1280, "height": 720}
TOLERANCE_PX = 2  # sub-pixel rounding of scaled layouts

# Runs in the page for the current slide and fragment state; lengths in slide (CSS) pixels,
# i.e. before reveal.js scales the 960x700 frame to the window.
MEASURE_JS = """
(tol) => {
  const slide = Reveal.getCurrentSlide();
  const cfg = Reveal.getConfig();
  const scale = Reveal.getScale() || 1;
  const frame = document.querySelector('.reveal .slides').getBoundingClientRect();
  const visBottom = Math.min(frame.bottom, window.innerHeight);
  const visRight = Math.min(frame.right, window.innerWidth);
  const idx = Reveal.getIndices();
  const figures = [...slide.querySelectorAll('img, svg, canvas')];
  const label = (el) => {
    if (figures.includes(el)) return 'figure ' + (figures.indexOf(el) + 1);
    const t = (el.innerText || el.tagName).trim().split('\\n')[0];
    return t.slice(0, 50);
  };
  // notes are for the speaker view; a fragment not shown yet is measured when it is shown
  // and the body of a closed <details> is measured in the slide's "details open" state
  const folded = (el) => {
    const d = el.closest('details:not([open])');
    return d !== null && el.closest('summary') === null && el !== d;
  };
  const hidden = (el) => el.closest('aside.notes, .fragment:not(.visible)') !== null
                         || folded(el);
  let bottom = frame.top, right = frame.left;
  for (const el of slide.querySelectorAll('*')) {
    if (el.closest('aside.notes') || folded(el)) continue;
    const r = el.getBoundingClientRect();
    if (r.width === 0 && r.height === 0) continue;
    bottom = Math.max(bottom, r.bottom);
    right = Math.max(right, r.right);
  }
  const problems = [];
  const contentH = Math.max(slide.scrollHeight, (bottom - frame.top) / scale);
  if (contentH > cfg.height + tol || bottom > visBottom + tol) {
    problems.push({kind: 'tall', size: Math.round(contentH), frame: cfg.height,
                   what: 'content ' + Math.round(contentH) + '/' + cfg.height + ' px'});
  }
  const clips = (v) => v === 'auto' || v === 'scroll' || v === 'hidden' || v === 'clip';
  const inMath = (el) =>
    el.closest('.MathJax_CHTML, .MathJax, .MathJax_Display, mjx-container') !== null;
  // text cut at the right: a text node that ends past the visible right edge of the nearest
  // box that clips or scrolls it, or past the frame
  const clipRight = new Map();
  const visibleRight = (el) => {
    if (clipRight.has(el)) return clipRight.get(el);
    let edge = visRight;
    if (el !== slide && el.parentElement) {
      edge = visibleRight(el.parentElement);
      if (!inMath(el) && clips(getComputedStyle(el).overflowX)) {  // MathJax clips its own struts
        const r = el.getBoundingClientRect();
        edge = Math.min(edge, r.left + (el.clientLeft + el.clientWidth) * scale);
      }
    }
    clipRight.set(el, edge);
    return edge;
  };
  const walker = document.createTreeWalker(slide, NodeFilter.SHOW_TEXT);
  const cutBlocks = new Set();
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    const el = node.parentElement;
    if (!node.textContent.trim() || !el || hidden(el)) continue;
    const range = document.createRange();
    range.selectNodeContents(node);
    let right = -Infinity;
    for (const r of range.getClientRects()) if (r.width > 0) right = Math.max(right, r.right);
    if (right === -Infinity) continue;
    const edge = visibleRight(el);
    if (right > edge + tol) {
      const block = el.closest('pre, p, li, td, th, h1, h2, h3, h4, .jp-OutputArea-output') || el;
      if (cutBlocks.has(block)) continue;
      cutBlocks.add(block);
      const over = Math.round((right - edge) / scale);
      const text = node.textContent.trim().slice(0, 30);
      problems.push({kind: 'cut', size: over, frame: 0,
                     what: over + ' px past the edge at "' + text + '" in "' + label(block) + '"'});
    }
  }
  // a code or output box wider than it shows: cut, or scrolls sideways (text that merely
  // runs past a box that does not clip is measured against the frame above)
  for (const el of slide.querySelectorAll('pre, code')) {
    if (hidden(el) || inMath(el) || el.clientWidth === 0) continue;
    if (el.scrollWidth > el.clientWidth + tol) {
      const over = el.scrollWidth - el.clientWidth;
      problems.push({kind: 'cut', size: over, frame: 0,
                     what: over + ' px wider than its box: "' + label(el) + '"'});
    }
  }
  // a box that scrolls vertically inside the slide hides part of its content
  for (const el of slide.querySelectorAll('*')) {
    if (hidden(el) || inMath(el)) continue;
    if (clips(getComputedStyle(el).overflowY) && el.scrollHeight > el.clientHeight + tol
        && el.clientHeight > 0) {
      problems.push({kind: 'tall', size: el.scrollHeight, frame: el.clientHeight,
                     what: 'inner scroll ' + el.scrollHeight + '/' + el.clientHeight + ' px "'
                           + label(el) + '"'});
    }
  }
  for (const el of slide.querySelectorAll('img, svg, canvas')) {
    if (hidden(el) || inMath(el)) continue;
    const r = el.getBoundingClientRect();
    if (r.width === 0 && r.height === 0) continue;
    if (r.bottom > visBottom + tol || r.right > visRight + tol) {
      const end = Math.round((r.bottom - frame.top) / scale);
      problems.push({kind: 'fold', size: end, frame: cfg.height,
                     what: label(el) + ' ends at ' + end + '/' + cfg.height + ' px'});
    }
  }
  // de-duplicate nested hits (a .highlight inside a pre, ...)
  const seen = new Set();
  const unique = problems.filter(p => {
    const k = p.kind + '|' + p.what.replace(/^[0-9\\/]+ px /, '');
    if (seen.has(k)) return false;
    seen.add(k);
    return true;
  });
  return {h: idx.h, v: idx.v || 0, f: (idx.f === undefined ? -1 : idx.f),
          problems: unique};
}
"""

MATHJAX_IDLE_JS = """
() => new Promise(resolve => {
  if (!window.MathJax || !MathJax.Hub) { resolve(); return; }
  MathJax.Hub.Queue(() => resolve());
})
"""


# A slide's closed <details> (the answers of "check yourself") opened, and closed again
OPEN_DETAILS_JS = """
() => {
  const closed = [...Reveal.getCurrentSlide().querySelectorAll('details:not([open])')];
  closed.forEach(d => { d.open = true; d.dataset.deckFitOpened = '1'; });
  return closed.length;
}
"""
CLOSE_DETAILS_JS = """
() => Reveal.getCurrentSlide().querySelectorAll('details[data-deck-fit-opened]')
  .forEach(d => { d.open = false; delete d.dataset.deckFitOpened; })
"""
DETAILS_OPEN = -2  # the fragment index recorded for the "details open" state


def _key(problem: dict) -> tuple[str, str]:
    """The same problem in another fragment state: kind plus what, without the sizes."""
    if problem["kind"] == "tall" and problem["what"].startswith("content "):
        return ("tall", "")
    return (problem["kind"], re.sub(r"(\d+/\d+ px |^\d+ px | ends at \d+/\d+ px$)", "",
                                    problem["what"]))


@dataclass
class SlideFit:
    deck: str
    h: int
    v: int
    states: list[int] = field(default_factory=list)       # fragment indices visited
    problems: list[dict] = field(default_factory=list)

    def add(self, problems: list[dict], fragment: int) -> None:
        """Merge one fragment state's problems, keeping the worst size of each."""
        index = {_key(p): i for i, p in enumerate(self.problems)}
        for p in problems:
            i = index.get(_key(p))
            if i is None:
                index[_key(p)] = len(self.problems)
                self.problems.append({**p, "f": fragment})
            elif p["size"] > self.problems[i]["size"]:
                self.problems[i] = {**p, "f": fragment}

    @property
    def overflows(self) -> bool:
        return bool(self.problems)

    def line(self) -> str:
        head = f"{self.deck} {self.h}.{self.v}"
        if not self.problems:
            return f"{head} ok"
        parts = []
        for p in self.problems:
            state = ("" if p["f"] == -1 else " [details open]" if p["f"] == DETAILS_OPEN
                     else f" [fragment {p['f']}]")
            parts.append(f"{p['kind']} {p['what']}{state}")
        return f"{head} OVERFLOW " + "; ".join(parts)


def _settle(page) -> None:
    page.evaluate(MATHJAX_IDLE_JS)
    page.wait_for_timeout(60)
    page.evaluate(MATHJAX_IDLE_JS)


def measure_deck(browser, deck: Path, timeout_ms: int = 60_000) -> list[SlideFit]:
    """Every slide of ``deck`` with the problems seen in any of its fragment states."""
    deck = Path(deck).resolve()
    name = deck.name.removesuffix(".slides.html")
    context = browser.new_context(viewport=VIEWPORT, device_scale_factor=1)
    page = context.new_page()
    try:
        page.goto(deck.as_uri(), wait_until="load", timeout=timeout_ms)
        page.wait_for_selector(".reveal.ready", timeout=timeout_ms)
        # the deck loads reveal.js as a require.js module; fetch the same (cached) instance
        page.evaluate("""() => new Promise(ok => require(["vendor/reveal.js/dist/reveal.js"],
                                                         R => { window.Reveal = R; ok(); }))""")
        page.wait_for_function("() => window.Reveal && Reveal.isReady()", timeout=timeout_ms)
        page.evaluate("() => Reveal.slide(0, 0, -1)")
        _settle(page)
        slides: dict[tuple[int, int], SlideFit] = {}
        seen_states = set()
        while True:
            m = page.evaluate(MEASURE_JS, TOLERANCE_PX)
            key, state = (m["h"], m["v"]), (m["h"], m["v"], m["f"])
            if state in seen_states:
                break  # Reveal.next() did not move: the last fragment of the last slide
            seen_states.add(state)
            fit = slides.setdefault(key, SlideFit(name, *key))
            fit.states.append(m["f"])
            fit.add(m["problems"], m["f"])
            if page.evaluate(OPEN_DETAILS_JS):  # answers the presenter unfolds must fit too
                _settle(page)
                fit.add(page.evaluate(MEASURE_JS, TOLERANCE_PX)["problems"], DETAILS_OPEN)
                page.evaluate(CLOSE_DETAILS_JS)
            page.evaluate("() => Reveal.next()")
            _settle(page)
        return [slides[k] for k in sorted(slides)]
    finally:
        context.close()


def default_decks() -> list[Path]:
    return sorted((BUILD / "slides").glob("[0-9][0-9]_*.slides.html"))


def launch(playwright):
    return playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS,
                                      headless=True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("decks", nargs="*", type=Path,
                    help="*.slides.html decks (default: build/slides/NN_*.slides.html)")
    ap.add_argument("--json", type=Path, help="write every measurement to this file")
    ap.add_argument("-q", "--quiet", action="store_true", help="print only overflowing slides")
    args = ap.parse_args(argv)
    decks = args.decks or default_decks()
    if not decks:
        print("deck-fit: no decks given and none in build/slides/ (run make slides)",
              file=sys.stderr)
        return 2
    from playwright.sync_api import sync_playwright

    results: list[SlideFit] = []
    status = 0
    with sync_playwright() as p:
        browser = launch(p)
        try:
            for deck in decks:
                try:
                    fits = measure_deck(browser, deck)
                except Exception as exc:  # noqa: BLE001 - report the deck and go on
                    print(f"deck-fit: cannot measure {deck}: {exc}", file=sys.stderr)
                    status = 2
                    continue
                results.extend(fits)
                for fit in fits:
                    if fit.overflows or not args.quiet:
                        print(fit.line(), flush=True)
                bad = sum(f.overflows for f in fits)
                print(f"{fits[0].deck if fits else deck.name}: {bad} of {len(fits)} slides "
                      "overflow", flush=True)
        finally:
            browser.close()
    total_bad = sum(f.overflows for f in results)
    print(f"deck-fit: {total_bad} overflowing slides of {len(results)} in {len(decks)} decks")
    if args.json:
        args.json.write_text(json.dumps([asdict(f) for f in results], indent=1) + "\n")
    if status:
        return status
    return 1 if total_bad else 0


if __name__ == "__main__":
    sys.exit(main())
