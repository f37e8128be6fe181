"""Real browser: every explorer class reacts to the mouse, and a 3-D view orbits.

One notebook holds one explorer of every class (splinelab_course/explorer_cases.py, the lessons'
figure sizes). After Run All, for each class with a draggable handle: press on the handle
(its pixel position comes from the readout, which the kernel writes), drag it, release, and
check what the student sees, with no count that depends on the machine's load: (1) held
still half way, the picture already shows the move, (2) after the release the kernel has
the handle under the pointer (the readout names it, its pixels are the pointer's), (3) the
painted frame is the kernel's own (frame number and CRC of its numbers). Then orbit the
subdivision surface: the picture turns and the kernel's azimuth slider follows. For every
class: a slider moved by keyboard (or a menu entry picked), then a handle moved (or the
view turned) by keyboard only: each ends in a painted frame equal to the kernel's (number,
CRC of its numbers), a changed canvas and, for a handle, a readout naming it; the canvas,
its live region and its sliders have accessible names. With prefers-reduced-motion the
motion player's ▶ is hidden and its frame slider steps. A last cell prints the kernel's
frames: every view painted exactly those. No page or console errors.
Screenshots go to build/ui/.
"""

from __future__ import annotations

import re
import time

import numpy as np
import pytest

from splinelab_course import explorer_cases  # noqa: E402
from splinelab_course.browser import (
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


# handles a drag moves along one axis only (0: x, 1: y), following the pointer on that one
CONSTRAINED = {"KnotVectorEditor": 0,     # a knot slides along the knot axis
               "CircleExplorer": 1}       # the arc's handle sets its height k


def drag_to(page, start, end, steps=12, pause_at=None):
    """Press at ``start``, move in ``steps`` steps to ``end`` (page CSS px), holding still
    after step ``pause_at`` until ``pause_at`` returns; release."""
    page.mouse.move(*start)
    page.mouse.down()
    for i in range(1, steps + 1):
        page.mouse.move(start[0] + (end[0] - start[0]) * i / steps,
                        start[1] + (end[1] - start[1]) * i / steps)
        page.wait_for_timeout(16)
        if pause_at is not None and i == steps // 2:
            pause_at()
    page.mouse.up()


@pytest.mark.parametrize("k, case", DRAGGED, ids=[c[0] for _, c in DRAGGED])
def test_drag_a_handle_and_the_kernel_and_the_picture_follow(explorers_page, k, case, artifacts):
    """What the student sees, however loaded the machine: held still half way, the picture
    already shows the handle moved; after the release the handle sits under the pointer
    (the kernel's position of it, the readout's pixels) and the painted frame is the
    kernel's own, number for number."""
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
    # toward the middle of the handle's axes: the handles that ride along stay in the view
    # (a drag that would push one out is held back, so its handle would lag the pointer)
    x0, y0, x1, y1 = next(a["bbox"] for a in page.evaluate(AXES_JS, k)
                          if a["kind"] != "3d" and a["bbox"][0] <= u <= a["bbox"][2]
                          and a["bbox"][1] <= v <= a["bbox"][3])
    du = 30.0 if u < (x0 + x1) / 2 else -30.0
    dv = 20.0 if v < (y0 + y1) / 2 else -20.0
    mid = {}

    def look_half_way():
        settle(page, k)
        mid["png"] = canvas.screenshot()

    drag_to(page, (left + u * zoom, top + v * zoom),
            (left + (u + du) * zoom, top + (v + dv) * zoom), pause_at=look_half_way)
    settle(page, k)
    after_info = page.evaluate(FIND_JS, k)
    after = canvas.screenshot()
    (artifacts / f"explorer-{name}-after.png").write_bytes(after)
    moved = pixel_difference(before, mid["png"])
    assert moved > 0.001, f"{name}: half way through the drag the picture had not moved"
    got = active_point(after_info["readout"])
    assert got is not None and got[0] == label, (
        f"{name}: the kernel did not see the drag of {label}: readout starts "
        f"{after_info['readout'].splitlines()[:1]}")
    at, pointer = np.array(after_info["pixels"][label]), np.array([u + du, v + dv])
    off = abs(at - pointer)[CONSTRAINED[name]] if name in CONSTRAINED else np.hypot(*(at - pointer))
    assert off < 2.0, f"{name}: {label} is at {at}, the pointer was released at {pointer}"
    shown = page.evaluate(PAINTED_JS, k)
    assert shown["painted"] and not shown["painted"]["predicted"], f"{name}: {shown}"
    assert (shown["painted"]["frame"], shown["painted"]["crc"]) == (
        shown["received"]["frame"], shown["received"]["crc"]), (
        f"{name}: the view paints {shown['painted']}, the kernel's frame is {shown['received']}")
    assert pixel_difference(before, after) > 0.002, f"{name}: the figure did not change"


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


# the control a case moves (ipywidgets description); default: its first slider, else its
# first menu. (A G1 join's ratio changes nothing while the join is free.)
CONTROL = {"JunctionExplorer": ("join", "C2"), "MotionPlayer": ("join", None),
           "FitExplorer": ("parameters", None), "ControlNetExplorer": ("i", None)}

PAINTED_JS = """
(k) => {
  const panel = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');
  const fig = [...panel.querySelectorAll('.splinelab-figure')][k];
  return {painted: fig.splinelabPainted(), received: fig.splinelabReceived()};
}
"""


def control_locator(box, description):
    controls = box.locator(".widget-slider, .widget-dropdown")
    if description is not None:
        return controls.filter(has=box.page.locator(".widget-label", has_text=re.compile(
            rf"^{re.escape(description)}$"))).first
    sliders = box.locator(".widget-slider")
    return sliders.first if sliders.count() else box.locator(".widget-dropdown").first


def move_control(ctl, entry=None) -> str:
    """Change a slider by keyboard (PageUp, or PageDown at its top) or pick another menu
    entry (``entry``, by default the first other one), as a student would; returns what
    was done."""
    if "widget-dropdown" in (ctl.get_attribute("class") or ""):
        select = ctl.locator("select")
        now = select.input_value()
        options = select.locator("option").all()
        values = [o.get_attribute("value") for o in options]
        labels = [o.inner_text() for o in options]
        new = values[labels.index(entry)] if entry else next(v for v in values if v != now)
        select.select_option(new)
        return f"menu {now!r} -> {new!r}"
    readout = ctl.locator(".widget-readout")
    old = readout.inner_text()
    handle = ctl.locator(".noUi-handle").first
    handle.focus()
    handle.press("PageUp")
    if readout.inner_text() == old:
        handle.press("PageDown")
    return f"slider {old} -> {readout.inner_text()}"


def wait_for_frame(page, k, after: int, timeout_s: float = 15.0) -> dict:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        got = page.evaluate(PAINTED_JS, k)
        if got["received"] and got["received"]["frame"] > after:
            return got
        page.wait_for_timeout(100)
    raise AssertionError(f"explorer {k}: no new frame from the kernel within {timeout_s:g} s")


A11Y_JS = """
(k) => {
  const panel = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');
  const fig = [...panel.querySelectorAll('.splinelab-figure')][k];
  const box = fig.closest('.widget-vbox');
  const c = fig.querySelector('canvas');
  const live = document.getElementById(c.getAttribute('aria-describedby'));
  return {label: c.getAttribute('aria-label'), focus: fig.splinelabFocus(),
          live: live ? {polite: live.getAttribute('aria-live'), text: live.textContent} : null,
          unnamed: [...box.querySelectorAll('[role=slider]')].filter(
              h => !(h.getAttribute('aria-label') || '').trim()).length,
          sliders: box.querySelectorAll('[role=slider]').length};
}
"""


@pytest.mark.parametrize("k, case", list(enumerate(CASES)), ids=[c[0] for c in CASES])
def test_a_control_and_the_keyboard_repaint_the_kernels_frame(explorers_page, k, case,
                                                              artifacts):
    """(1) A slider moved by keyboard (or a menu entry picked): the kernel sends a new frame,
    the page paints exactly that frame (its number and the CRC of its numbers), the canvas
    changes. (2) No mouse: focus the canvas, Tab to a handle, arrow keys move it (a 3-D view
    turns): the kernel saw the move (readout, frame) and the canvas repainted. The canvas,
    its live region and every slider have accessible names."""
    page = explorers_page
    name = case[0]
    fig = explorer_figure(page, k)
    fig.scroll_into_view_if_needed()
    settle(page, k, quiet_s=0.4)
    box = fig.locator("xpath=ancestor::div[contains(@class, 'widget-vbox')][1]")
    canvas = fig.locator("canvas")

    def painted_is_received(what, timeout_s=10.0):
        # the paint follows the frame's arrival by an animation frame: wait for it
        deadline = time.monotonic() + timeout_s
        got = page.evaluate(PAINTED_JS, k)
        while got["painted"]["frame"] != got["received"]["frame"] and \
                time.monotonic() < deadline:
            page.wait_for_timeout(100)
            got = page.evaluate(PAINTED_JS, k)
        painted, received = got["painted"], got["received"]
        assert not painted["predicted"], f"{name} ({what}): the last paint was a prediction"
        assert (painted["frame"], painted["crc"], painted["n"]) == (
            received["frame"], received["crc"], received["n"]), (
            f"{name} ({what}): the page paints frame {painted['frame']}, "
            f"the kernel sent {received['frame']}")
        return received["frame"]

    # (1) a control
    before_png = canvas.screenshot()
    frame0 = page.evaluate(PAINTED_JS, k)["received"]["frame"]
    description, entry = CONTROL.get(name, (None, None))
    what = move_control(control_locator(box, description), entry)
    wait_for_frame(page, k, frame0)
    settle(page, k, quiet_s=0.4)
    frame1 = painted_is_received(what)
    control_png = canvas.screenshot()
    (artifacts / f"explorer-{name}-control.png").write_bytes(control_png)
    changed = pixel_difference(before_png, control_png)
    assert changed > 0.0005, f"{name} ({what}): the canvas did not change ({changed:.3%})"

    # (2) the keyboard
    info = page.evaluate(FIND_JS, k)
    canvas.focus()
    a11y = page.evaluate(A11Y_JS, k)
    assert a11y["label"] and "interactive figure" in a11y["label"], a11y
    assert a11y["live"] and a11y["live"]["polite"] == "polite" and a11y["live"]["text"], a11y
    assert a11y["unnamed"] == 0 and a11y["sliders"] > 0 or name == "SplineExplorer", a11y
    focus = a11y["focus"]
    assert focus is not None, f"{name}: focusing the canvas selected nothing"
    if focus["label"] is not None and len(info["pixels"]) > 1:
        page.keyboard.press("Tab")                  # the next handle
        focus = page.evaluate(A11Y_JS, k)["focus"]
        assert focus["label"] is not None, f"{name}: Tab left the handles: {focus}"
    for _ in range(3):
        page.keyboard.press("ArrowRight")
    if focus["label"] is not None:
        page.keyboard.press("Shift+ArrowUp")
    wait_for_frame(page, k, frame1)
    settle(page, k, quiet_s=0.4)
    painted_is_received("keyboard")
    after = page.evaluate(FIND_JS, k)
    key_png = canvas.screenshot()
    (artifacts / f"explorer-{name}-keyboard.png").write_bytes(key_png)
    assert pixel_difference(control_png, key_png) > 0.0005, f"{name}: no repaint for the keys"
    if focus["label"] is not None:
        moved = active_point(after["readout"])
        assert moved is not None and moved[0] == focus["label"], (
            f"{name}: the kernel did not see {focus['label']} move: {after['readout'][:80]}")
        if focus["label"] in info["pixels"]:
            assert after["pixels"][focus["label"]] != info["pixels"][focus["label"]]
    assert page.evaluate(A11Y_JS, k)["live"]["text"], f"{name}: empty live region after the move"


def test_every_view_paints_the_kernels_current_frame(explorers_page):
    """After all the drags, orbits and controls: the kernel's own frames (printed by a cell)
    are the ones each view painted last."""
    import json

    page = explorers_page
    cells = page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook .jp-CodeCell")
    cell = cells.nth(cells.count() - 1)   # Shift+Enter adds a cell below: keep this one
    cell.scroll_into_view_if_needed()
    prompt = cell.locator(".jp-InputArea-prompt")
    old = prompt.inner_text()
    cell.locator(".jp-InputArea-editor").click()
    page.keyboard.press("Shift+Enter")
    out = cell.locator(".jp-OutputArea-output")
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        now = prompt.inner_text()
        if now != old and "*" not in now and out.count():
            break
        page.wait_for_timeout(200)
    text = out.first.inner_text()
    kernel = json.loads(text.removeprefix("FRAMES ").strip())
    assert len(kernel) == len(CASES)
    stale = []
    for k, (case, frame) in enumerate(zip(CASES, kernel, strict=True)):
        settle(page, k, quiet_s=0.3)
        painted = page.evaluate(PAINTED_JS, k)["painted"]
        if (painted["frame"], painted["crc"], painted["n"]) != (
                frame["frame"], frame["crc"], frame["n"]):
            stale.append(f"{case[0]}: painted {painted}, kernel {frame}")
    assert not stale, "views not showing the kernel's frame:\n" + "\n".join(stale)


def test_no_errors_in_the_page_after_every_drag_and_orbit(explorers_page):
    assert not explorers_page.page_errors, explorers_page.page_errors


FRAME = re.compile(r"frame = (\d+) of (\d+)")


def test_reduced_motion_hides_the_player_and_the_frame_slider_steps(explorers_page):
    """prefers-reduced-motion (playwright's emulation): the motion player's ▶ (the only
    explorer control that animates by itself) is not shown, nothing moves while the student
    waits, and the frame slider steps the camera one frame per key press, ending in the
    kernel's frame; without the preference the ▶ is back."""
    page = explorers_page
    k = next(i for i, c in enumerate(CASES) if c[0] == "MotionPlayer")
    fig = explorer_figure(page, k)
    fig.scroll_into_view_if_needed()
    box = fig.locator("xpath=ancestor::div[contains(@class, 'widget-vbox')][1]")
    play = box.locator(".splinelab-autoplay")
    assert play.is_visible(), "the ▶ control is not shown without reduced motion"
    page.emulate_media(reduced_motion="reduce")
    try:
        assert page.evaluate("matchMedia('(prefers-reduced-motion: reduce)').matches")
        assert play.is_hidden(), "with reduced motion the ▶ control is still shown"
        settle(page, k)
        start = int(FRAME.search(page.evaluate(FIND_JS, k)["readout"]).group(1))
        page.wait_for_timeout(1000)
        assert int(FRAME.search(page.evaluate(FIND_JS, k)["readout"]).group(1)) == start
        handle = control_locator(box, "frame").locator(".noUi-handle").first
        handle.focus()
        handle.press("ArrowLeft" if start > 0 else "ArrowRight")
        want = start - 1 if start > 0 else start + 1
        deadline = time.monotonic() + 15
        while (int(FRAME.search(page.evaluate(FIND_JS, k)["readout"]).group(1)) != want
               and time.monotonic() < deadline):
            page.wait_for_timeout(150)
        assert int(FRAME.search(page.evaluate(FIND_JS, k)["readout"]).group(1)) == want
        settle(page, k)
        shown = page.evaluate(PAINTED_JS, k)
        assert (shown["painted"]["frame"], shown["painted"]["crc"]) == (
            shown["received"]["frame"], shown["received"]["crc"]), shown
    finally:
        page.emulate_media(reduced_motion="no-preference")
    assert play.is_visible(), "the ▶ control did not come back"
