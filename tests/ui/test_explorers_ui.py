"""Real browser: every explorer class reacts to the mouse, and a 3-D view orbits.

One notebook holds one explorer of every class (tests/explorer_cases.py, the lessons'
figure sizes). After Run All, for each class with a draggable handle: press on the handle
(its pixel position comes from the readout, which the kernel writes), drag it, release, and
check that (1) the kernel saw it: the readout names the handle as the active one at a new
position, (2) the figure changed: the canvas pixels differ, (3) the kernel answered the
moves during the drag (frames, or acks saying the browser's prediction is exact), and (4)
the browser painted moves before the kernel answered (predicted from the drag Jacobian; the
old design waited for the kernel and fails this). Then orbit the subdivision surface: the
picture turns and the kernel's azimuth slider follows. No page or console errors.
Screenshots go to build/ui/.
"""

from __future__ import annotations

import re
import sys
import time
from pathlib import Path

import pytest
from ui_helpers import (
    AXES_JS,
    FIND_JS,
    STATS_JS,
    drag_loop,
    explorer_figure,
    open_notebook,
    pixel_difference,
    run_all,
    save_and_read,
    saved_errors,
    wait_until_done,
)

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import explorer_cases  # noqa: E402

POINT = re.compile(r"^\s*(\S+) = \(\s*(-?[\d.]+),\s*(-?[\d.]+)")
NAME = "all_explorers.ipynb"
CASES = explorer_cases.EXPLORERS


@pytest.fixture(scope="module")
def explorers_page(browser, lab, artifacts):
    import nbformat

    nbformat.write(nbformat.from_dict(explorer_cases.notebook(CASES)), lab.root_dir / NAME)
    context = browser.new_context(viewport={"width": 1400, "height": 1000},
                                  device_scale_factor=1)
    context.set_default_timeout(60_000)
    page = context.new_page()
    page.lab = lab
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(f"console {m.type}: {m.text}")
            if m.type == "error" else None)
    page.page_errors = errors
    open_notebook(page, lab, NAME)
    page.wait_for_timeout(1000)
    run_all(page)
    progress = wait_until_done(page, timeout_s=300)
    assert progress["done"] == progress["total"], f"not every cell ran: {progress}"
    bad = saved_errors(save_and_read(page, lab.root_dir / NAME))
    assert not bad, "errors while building the explorers:\n" + "\n".join(bad)
    yield page
    page.screenshot(path=str(artifacts / "all-explorers-final.png"), full_page=True)
    context.close()
    lab.shutdown_kernels()


def number(text: str) -> float:
    """A slider readout as a float (ipywidgets prints the Unicode minus sign)."""
    return float(text.replace("\u2212", "-"))


def active_point(readout: str):
    m = POINT.match(readout.splitlines()[0]) if readout else None
    return (m.group(1), float(m.group(2)), float(m.group(3))) if m else None


def settle(page, k, quiet_s=0.8, timeout_s=30.0):
    deadline, last, since = time.monotonic() + timeout_s, None, time.monotonic()
    while time.monotonic() < deadline:
        n = page.evaluate(STATS_JS, [k, 0, 0])["frames"]
        if n != last:
            last, since = n, time.monotonic()
        elif time.monotonic() - since > quiet_s:
            return
        page.wait_for_timeout(150)


DRAGGED = [(k, c) for k, c in enumerate(CASES) if c[2] is not None]


@pytest.mark.parametrize("k, case", DRAGGED, ids=[c[0] for _, c in DRAGGED])
def test_drag_a_handle_and_the_kernel_and_the_picture_follow(explorers_page, k, case, artifacts):
    page = explorers_page
    name, _, label, _ = case
    fig = explorer_figure(page, k)
    fig.scroll_into_view_if_needed()
    settle(page, k)
    info = page.evaluate(FIND_JS, k)
    assert label in info["pixels"], f"{name}: readout has no pixel position for {label}"
    canvas = fig.locator("canvas")
    before = canvas.screenshot()
    left, top, width, _ = info["rect"]
    zoom = width / info["size"][0]
    u, v = info["pixels"][label]
    t0, t1 = drag_loop(page, left + u * zoom, top + v * zoom, 40.0, seconds=1.0, loop=False)
    settle(page, k)
    after_info = page.evaluate(FIND_JS, k)
    after = canvas.screenshot()
    (artifacts / f"explorer-{name}-after.png").write_bytes(after)
    got = active_point(after_info["readout"])
    old = active_point(info["readout"]) if info["readout"].startswith(label + " ") else None
    assert got is not None and got[0] == label, (
        f"{name}: the kernel did not see the drag of {label}: readout starts "
        f"{after_info['readout'].splitlines()[:1]}")
    if old is not None:
        assert (got[1], got[2]) != (old[1], old[2]), f"{name}: {label} did not move"
    stats = page.evaluate(STATS_JS, [k, t0, t1])
    kernel_paints = [p for p in stats["paints"] if p["kernel"]]
    assert len(kernel_paints) >= 1, f"{name}: no kernel frame painted"
    # the kernel answered the moves: with a frame, or with "your prediction is exact"
    assert len(stats["exact"]) >= 5, f"{name}: the kernel confirmed {len(stats['exact'])} moves"
    # the browser painted the drag before the kernel answered: paints predicted from the
    # drag Jacobian, and pointer moves on screen sooner than the kernel's frames for them
    predicted = [p for p in stats["paints"] if p.get("predicted")]
    assert len(predicted) >= 5, f"{name}: only {len(predicted)} paints ahead of the kernel"
    first = sorted(ms for ms, local in stats["latencies"] if not local)
    exact = sorted(stats["exact"])
    assert first and exact and first[len(first) // 2] < exact[len(exact) // 2], (
        f"{name}: moves reached the screen no sooner than the kernel's frames")
    changed = pixel_difference(before, after)
    assert changed > 0.002, f"{name}: the figure did not change ({changed:.2%} of pixels)"


def test_orbit_a_3d_view(explorers_page, artifacts):
    page = explorers_page
    k = next(i for i, c in enumerate(CASES) if c[0] == "SubdivisionExplorer")
    fig = explorer_figure(page, k)
    fig.scroll_into_view_if_needed()
    settle(page, k)
    box = fig.locator("xpath=ancestor::div[contains(@class, 'widget-vbox')][1]")
    azimuth = box.locator(".widget-slider", has_text="azimuth").locator(".widget-readout")
    az_before = number(azimuth.inner_text())
    canvas = fig.locator("canvas")
    before = canvas.screenshot()
    info = page.evaluate(FIND_JS, k)
    (ax3,) = [a for a in page.evaluate(AXES_JS, k) if a["kind"] == "3d"]
    left, top, width, _ = info["rect"]
    zoom = width / info["size"][0]
    x0, y0, x1, y1 = ax3["bbox"]
    t0, t1 = drag_loop(page, left + zoom * (x0 + x1) / 2, top + zoom * (y0 + y1) / 2, 80.0,
                       seconds=1.0, loop=False)
    page.mouse.wheel(0, -200)
    settle(page, k)
    after = canvas.screenshot()
    (artifacts / "explorer-orbit-after.png").write_bytes(after)
    stats = page.evaluate(STATS_JS, [k, t0, t1])
    assert sum(1 for p in stats["paints"] if p["local"]) >= 3, "the view was not repainted"
    assert pixel_difference(before, after) > 0.01, "the 3-D picture did not turn"
    deadline = time.monotonic() + 10
    while number(azimuth.inner_text()) == az_before and time.monotonic() < deadline:
        page.wait_for_timeout(200)
    assert number(azimuth.inner_text()) != az_before, "the kernel's azimuth did not follow"
    assert not page.page_errors, page.page_errors


def test_no_errors_in_the_page_after_every_drag_and_orbit(explorers_page):
    assert not explorers_page.page_errors, explorers_page.page_errors
