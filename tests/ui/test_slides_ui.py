"""Real browser: a `make slides` deck works from disk with no network.

Builds lesson 03's deck (executed) with scripts/build_slides.py into a temp folder, opens it
in headless chromium via file://, and checks that no request leaves the disk, nothing fails
to load, reveal.js starts, MathJax typesets the math, every figure image decodes, and the
arrow key reveals fragments. A screenshot goes to build/ui/.
"""

from __future__ import annotations

import subprocess
import sys

import pytest
from ui_helpers import LESSONS, ROOT

DECK_LESSON = next(iter(sorted(LESSONS.glob("03_*.ipynb"))), None) or next(
    iter(sorted(LESSONS.glob("[0-9][0-9]_*.ipynb"))), None)


@pytest.fixture(scope="module")
def deck(tmp_path_factory):
    if DECK_LESSON is None:
        pytest.fail(f"no NN_*.ipynb lessons in {LESSONS}")
    out = tmp_path_factory.mktemp("deck")
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "build_slides.py"),
                           "--out", str(out), str(DECK_LESSON)],
                          capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert proc.returncode == 0, f"build_slides failed:\n{proc.stdout}\n{proc.stderr}"
    return out / f"{DECK_LESSON.stem}.slides.html"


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
