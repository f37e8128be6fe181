"""The picture always shows the kernel's state, whichever way the state changed.

For every explorer class (splinelab_course/explorer_cases.py) and every control it has (found by
walking its widget tree, so a new control cannot escape), change the control from the
kernel, then check what the front end (figure_view.js, run in node by figure_view_node)
painted last: the kernel's newest frame, number for number (CRC-32 of the float32 buffer),
and that frame is the figure as it is now (a scene computed afresh, the background of the
current limits). The same for a call from code (``drag``) and for a view rendered later
(a re-rendered output). tests/ui/test_explorers_ui.py does the same in a real browser.
"""

import json
import zlib

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402
from figure_view_node import NODE, JsView, kernel_frame  # noqa: E402

from splinelab_course import explorer_cases  # noqa: E402

pytestmark = pytest.mark.skipif(NODE is None, reason="node is needed to run figure_view.js")


@pytest.fixture(scope="module")
def ns():
    return explorer_cases.namespace()


def value_widgets(widget):
    """Every widget with a ``value`` in a widget tree, depth first (readouts excluded)."""
    import ipywidgets as w

    out = []
    if isinstance(widget, w.ValueWidget) and not isinstance(widget, w.HTML):
        out.append(widget)
    for child in getattr(widget, "children", ()):
        out += value_widgets(child)
    return out


def controls_of(ex) -> list[tuple[str, object]]:
    """(name, widget) of every control of an explorer: the registered ones and any other
    value widget its layout shows (a control outside the registry fails here)."""
    names = {id(c): n for n, c in ex.controls.items()}
    shown = value_widgets(ex.widget)
    unregistered = [type(c).__name__ for c in shown if id(c) not in names]
    assert not unregistered, f"controls outside Explorer.controls: {unregistered}"
    return list(ex.controls.items())


def another_value(control):
    """A valid value different from the control's current one."""
    v = control.value
    if isinstance(v, bool):
        return not v
    if hasattr(control, "_options_values"):
        others = [o for o in control._options_values if o != v]
        return others[0] if others else v
    lo, hi = control.min, control.max
    step = getattr(control, "step", None) or (hi - lo) / 100
    if isinstance(v, int):
        return v + 1 if v + 1 <= hi else v - 1
    target = v + 0.3 * (hi - lo) if v + 0.3 * (hi - lo) <= hi else v - 0.3 * (hi - lo)
    return lo + round((target - lo) / step) * step


def assert_truthful(view: JsView, what: str) -> dict:
    """What the view painted last is the kernel's newest frame, and that frame is the
    figure's current state."""
    ex = view.ex
    painted, kernel = view.painted(), kernel_frame(ex.figure_view)
    assert painted is not None and not painted["predicted"], f"{what}: nothing painted"
    assert (painted["crc"], painted["n"]) == (kernel["crc"], kernel["n"]), (
        f"{what}: the view paints other numbers than the kernel's frame")
    assert kernel["frame"] is None or painted["frame"] == kernel["frame"], (
        f"{what}: the view paints frame {painted['frame']}, the kernel's is {kernel['frame']}")
    from splinelab.widgets.scene import background_signature

    data, buf = ex.scene_frame()
    sent = json.loads(ex.figure_view.scene)
    assert zlib.crc32(buf) & 0xFFFFFFFF == kernel["crc"], f"{what}: figure moved after its frame"
    assert [a["items"] for a in data["axes"]] == [a["items"] for a in sent["axes"]], what
    assert ex._background_key[0] == background_signature(ex.fig), f"{what}: stale background"
    return kernel


# settings under which a control has an effect (k is the ratio of a G1 join, ...)
MATTERS_WHEN = {
    ("AnalyticExplorer", "b"): {"kind": "ellipse"},
    ("JunctionExplorer", "k"): {"join": "G1"},
    ("JunctionExplorer", "beta2"): {"join": "G2"},
    ("JunctionExplorer", "comb_size"): {"combs": True},
    ("MotionPlayer", "k"): {"join": "G1"},
    ("FitExplorer", "n_ctrl"): {"method": "least squares"},
    ("FitExplorer", "log_lam"): {"method": "smoothing"},
}


def visible(ex):
    """What the student sees: the frame (without its counters) and the readout."""
    sc = json.loads(ex.figure_view.scene)
    return ({k: v for k, v in sc.items() if k not in ("seq", "frame", "kernel_ms")},
            ex.figure_view.scene_data, ex.figure_view.background_id, ex.readout.value)


CASES = [c[0] for c in explorer_cases.EXPLORERS]


@pytest.mark.parametrize("name", CASES)
def test_every_control_ends_in_the_frame_the_view_paints(name, ns):
    ex = explorer_cases.build(name, ns)
    view = JsView(ex)
    try:
        assert_truthful(view, f"{name} as displayed")
        controls = controls_of(ex)
        assert controls, f"{name} has no controls"
        initial = {cname: control.value for cname, control in controls}
        unchanged = []
        for cname, control in controls:
            for other, value in MATTERS_WHEN.get((name, cname), {}).items():
                ex.controls[other].value = value
                assert_truthful(view, f"{name}.{other} = {value!r}")
            before = visible(ex)
            new = another_value(control)
            assert new != control.value, f"{name}.{cname}: no other value to try"
            control.value = new
            assert_truthful(view, f"{name}.{cname} = {new!r}")
            if visible(ex) == before and control.layout.display != "none":
                unchanged.append(cname)
        # and each control shown changes what the student sees (picture or readout)
        assert not unchanged, f"{name}: changing {unchanged} changed nothing on screen"
        # back to the start, control by control (what a check cell that cleans up does)
        for cname, value in initial.items():
            ex.controls[cname].value = value
            assert_truthful(view, f"{name}.{cname} restored")
        # a call from code moves a handle: the same rule
        label = next((c[2] for c in explorer_cases.EXPLORERS if c[0] == name), None)
        if label is not None:
            set_name, i = ex.locate(label)
            before = kernel_frame(ex.figure_view)
            ex.drag(set_name, i, ex.position(set_name, i) + 0.1)
            assert assert_truthful(view, f"{name}.drag({label})")["crc"] != before["crc"]
        # a view rendered later (an output re-rendered, a second view) shows the same frame
        later = view.fresh_view()
        assert view.painted_by(later)["crc"] == kernel_frame(ex.figure_view)["crc"]
    finally:
        view.close()
        ex.close()
        plt.close("all")


def test_a_cell_that_changes_the_figure_itself_ends_in_a_frame(ns):
    """A notebook cell that moves artists or limits without asking for a frame (no
    ``update``): the cell's end (IPython's post_execute) sends one."""
    from splinelab.widgets.transport import after_cell

    ex = explorer_cases.build("HermiteExplorer", ns)
    view = JsView(ex)
    try:
        before = kernel_frame(ex.figure_view)
        ex.curve_line.set_data([0, 1, 2], [0, 1, 0])
        ex.ax.set_xlim(-2, 6)
        assert kernel_frame(ex.figure_view) == before     # nothing sent during the cell
        after_cell()
        assert assert_truthful(view, "a cell's own changes")["frame"] == before["frame"] + 1
        after_cell()                                       # nothing changed: no new frame
        assert kernel_frame(ex.figure_view)["frame"] == before["frame"] + 1
    finally:
        view.close()
        ex.close()


@pytest.mark.parametrize("name", CASES)
def test_restoring_puts_back_what_a_check_cell_changed_and_paints_it(name, ns):
    """A check cell that moves every control, drags a handle and changes the view inside
    ``restoring()`` leaves the explorer as the student saw it: the same readout, controls
    and frame, and the view paints that frame."""
    ex = explorer_cases.build(name, ns)
    view = JsView(ex)
    try:
        built = ex.seen_state()
        label = next((c[2] for c in explorer_cases.EXPLORERS if c[0] == name), None)
        with ex.restoring():
            for cname, value in [(c, v) for k, want in MATTERS_WHEN.items() if k[0] == name
                                 for c, v in want.items()]:
                ex.controls[cname].value = value
            for control in ex.controls.values():
                control.value = another_value(control)
            if label is not None:
                set_name, i = ex.locate(label)
                ex.drag(set_name, i, ex.position(set_name, i) + 0.7)
            ex.ax.set_xlim(-9.0, 9.0)
            changed = ex.seen_state()
        assert changed != built, f"{name}: the block changed nothing, so proves nothing"
        assert ex.seen_state() == built, f"{name}: restoring() left the explorer changed"
        assert_truthful(view, f"{name} restored")
        assert view.painted()["crc"] == kernel_frame(ex.figure_view)["crc"]
    finally:
        view.close()
        ex.close()
        plt.close("all")
