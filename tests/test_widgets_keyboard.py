"""Explorers without a mouse or sight: keyboard operation, accessible name, live region.

figure_view.js runs in node (figure_view_node) wired to the kernel object: Tab selects a
handle, an arrow key moves it, and the kernel sees exactly a drag (press, move, release) of
that handle; on a 3-D view the arrow keys orbit. The canvas has an accessible name and a
polite live region that says the state, at most once a second and at once after a move.
tests/ui/test_explorers_ui.py does the same in a real browser.
"""


import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from figure_view_node import NODE, JsView, kernel_frame  # noqa: E402

from splinelab_course import explorer_cases  # noqa: E402

pytestmark = pytest.mark.skipif(NODE is None, reason="node is needed to run figure_view.js")
STEP = 4.0   # KEY_STEP_PX of figure_view.js


@pytest.fixture(scope="module")
def ns():
    return explorer_cases.namespace()


def canvas_and_live(view):
    dom = view.dom()
    canvas = next(e for e in dom if e["tag"] == "CANVAS")
    live = next(e for e in dom if "splinelab-live" in e["cls"])
    return canvas, live


def kernel_handles(ex):
    import json

    return json.loads(ex.figure_view.scene)["handles"]


@pytest.mark.parametrize("name", [c[0] for c in explorer_cases.EXPLORERS])
def test_keyboard_moves_a_handle_or_turns_the_view_as_a_drag_would(name, ns):
    ex = explorer_cases.build(name, ns)
    view = JsView(ex)
    try:
        canvas, live = canvas_and_live(view)
        assert canvas["tabIndex"] == 0 and canvas["attrs"]["role"] == "application"
        assert canvas["attrs"]["aria-label"].startswith(ex.accessible_name.split(":")[0])
        assert live["attrs"]["aria-live"] == "polite"
        assert canvas["attrs"]["aria-describedby"] == live["attrs"]["id"]
        assert live["text"] == ex.figure_view.description != ""
        view.focus()
        handles = kernel_handles(ex)
        if handles:
            # Tab to the second handle (the first when there is one), then one step right
            k = min(1, len(handles) - 1)
            for _ in range(k):
                view.key("Tab")
            label, x, y, _text = handles[k]
            set_name, i = ex.locate(label)
            before = ex.position(set_name, i)
            px_before = ex.pixel_position(set_name, i)
            view.key("ArrowRight")
            assert view.deliver() == 3        # press, move, release: the drag messages
            assert ex.active == (set_name, i), f"{name}: the kernel moved {ex.active}"
            moved = ex.position(set_name, i)
            assert not np.allclose(moved, before), f"{name}: {label} did not move"
            px = ex.pixel_position(set_name, i)
            if ex._sets[set_name].__class__.__name__ == "HandleSet" and not ex.follow_handles:
                # a free point follows the step exactly (snapped or clamped ones need not)
                if abs(px[1] - px_before[1]) < 1e-6:
                    assert px[0] - px_before[0] == pytest.approx(STEP, abs=0.05)
            assert ex.readout_text.startswith(label + " ")
        else:
            # a 3-D view only: the arrow key orbits, the kernel hears the new view
            az0 = {i: dict(v) for i, v in ex._views3d.items()}
            view.key("ArrowRight")
            assert view.deliver() >= 1
            assert {i: v["azim"] for i, v in ex._views3d.items()} != {
                i: v["azim"] for i, v in az0.items()}, f"{name}: the view did not turn"
        painted = view.painted()
        assert (painted["frame"], painted["crc"]) == (kernel_frame(ex.figure_view)["frame"],
                                                      kernel_frame(ex.figure_view)["crc"])
        # a move ends: the live region says the new state (or the new view) at once
        _, live = canvas_and_live(view)
        if handles:
            assert live["text"] == ex.figure_view.description
        else:
            assert live["text"].startswith("view: elevation ") and "azimuth" in live["text"]
    finally:
        view.close()
        ex.close()
        plt.close("all")


def test_tab_steps_through_handles_then_leaves_and_shift_moves_ten_steps(ns):
    ex = explorer_cases.build("HermiteExplorer", ns)
    view = JsView(ex)
    try:
        view.focus()
        n = len(kernel_handles(ex))
        assert n == 4                                      # P0, P1, R0, R1
        for _ in range(n - 1):
            view.key("Tab")
        label, *_ = kernel_handles(ex)[n - 1]
        set_name, i = ex.locate(label)
        x0, y0 = ex.pixel_position(set_name, i)
        view.key("ArrowUp", shift=True)
        view.deliver()
        x1, y1 = ex.pixel_position(set_name, i)
        assert (x1 - x0, y1 - y0) == pytest.approx((0.0, -10 * STEP), abs=0.05)
        view.key("Tab")                                    # past the last: focus leaves
        assert not view.kernel_messages or view.deliver() == 0
        view.key("ArrowUp")                                # nothing selected: no move
        assert view.deliver() == 0
    finally:
        view.close()
        ex.close()


def test_the_live_region_changes_at_most_once_a_second(ns):
    ex = explorer_cases.build("HermiteExplorer", ns)
    view = JsView(ex)
    try:
        _, live = canvas_and_live(view)
        first = live["text"]
        ex.controls["t"].value = 0.7                      # a slider: not a move's end
        view.sync()
        ex.controls["t"].value = 0.9
        _, live = canvas_and_live(view)
        assert live["text"] == first                      # held back (< 1 s since the last)
        view.timers()                                     # the trailing update
        _, live = canvas_and_live(view)
        assert "t = 0.900" in live["text"] and live["text"] == ex.figure_view.description
    finally:
        view.close()
        ex.close()


def test_a_handle_dragged_past_the_edge_stays_in_view_under_the_pointer(ns):
    """The browser holds a drag inside its axes: the handle stops at the edge, visible and
    under the pointer, and the release leaves it there (no refit jump)."""
    ex = explorer_cases.build("HermiteExplorer", ns)
    view = JsView(ex)
    try:
        x, y = ex.pixel_position("points", 0)
        (bx0, by0, bx1, by1) = next(a["bbox"] for a in view_axes(ex) if a["i"] == 0)
        view.pointer("pointerdown", x, y)
        view.deliver()
        for k in range(1, 6):                       # far beyond the left and bottom edges
            view.pointer("pointermove", x - 80 * k, y + 80 * k)
            view.deliver()
        view.pointer("pointerup", x - 400, y + 400)
        view.deliver()
        px, py = ex.pixel_position("points", 0)
        held = (bx0 + 0.06 * (bx1 - bx0), by1 - 0.06 * (by1 - by0))   # the inset corner
        assert (px, py) == pytest.approx(held, abs=0.6)
        (x0, x1), (y0, y1) = ex.ax.get_xlim(), ex.ax.get_ylim()
        for label in ("P0", "R0"):
            p = ex.position(*ex.locate(label))
            assert x0 < p[0] < x1 and y0 < p[1] < y1, label
        painted = view.painted()
        assert painted["crc"] == kernel_frame(ex.figure_view)["crc"]
    finally:
        view.close()
        ex.close()


def view_axes(ex):
    import json

    return json.loads(ex.figure_view.scene)["axes"]
