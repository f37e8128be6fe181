"""The explorers' browser path without a browser: scenes, backgrounds, pointer messages,
3-D views. (tests/ui drives the same path in a real browser.)"""

import io
import json
import time

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from figure_view_node import NODE, JsView  # noqa: E402
from PIL import Image  # noqa: E402

import splinelab.widgets as W  # noqa: E402
from splinelab.widgets.scene import background_png, scene  # noqa: E402
from splinelab_course import explorer_cases  # noqa: E402


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def ns():
    return explorer_cases.namespace()


class Sent:
    """Collects what the explorer sends to the browser: custom messages and frames."""

    def __init__(self, ex, monkeypatch):
        self.messages = []
        monkeypatch.setattr(ex.figure_view, "send", lambda msg, *a, **k: self.messages.append(msg))
        self.ex = ex

    @property
    def scene(self):
        return json.loads(self.ex.figure_view.scene)


def data_of(ex):
    return np.frombuffer(ex.figure_view.scene_data, dtype=np.float32)


def css_px(ex, xy, ax=None):
    ax = ex.ax if ax is None else ax
    x, y = ax.transData.transform(np.asarray(xy, float))
    return float(x), float(ex.fig.bbox.height - y)


def test_every_explorer_class_has_a_case():
    classes = {n for n in W.__all__ if isinstance(getattr(W, n), type)
               and issubclass(getattr(W, n), W.Explorer) and n != "Explorer"}
    assert classes == {name for name, *_ in explorer_cases.EXPLORERS}


@pytest.mark.parametrize("name", [c[0] for c in explorer_cases.EXPLORERS])
def test_every_explorer_sends_a_scene_and_a_background_when_displayed(name, ns):
    ex = explorer_cases.build(name, ns)
    assert ex.figure_view.scene == ""                 # nothing sent before display
    _ = ex.widget
    sc = json.loads(ex.figure_view.scene)
    w, h = sc["size"]
    assert (w, h) == (round(ex.fig.bbox.width), round(ex.fig.bbox.height))
    png = Image.open(io.BytesIO(ex.figure_view.background))
    assert png.size == (w, h)                         # never cropped: pixels line up
    n_items = sum(len(a.get("items", [])) for a in sc["axes"])
    assert n_items > 0
    buf = data_of(ex)
    for ax in sc["axes"]:
        for it in ax.get("items", []):
            if "o" in it:
                assert it["o"] < buf.size or buf.size == 0
    assert ("3d" in {a["kind"] for a in sc["axes"]}) == any(
        getattr(a, "name", "") == "3d" for a in ex.fig.axes)


def test_curve_pixels_are_where_matplotlib_puts_them_and_the_background_omits_them():
    ex = W.HermiteExplorer()
    _ = ex.widget
    sc = json.loads(ex.figure_view.scene)
    items = sc["axes"][0]["items"]
    lw = round(2.5 * 100 / 72, 2)                      # the curve: 2.5 pt at 100 dpi
    line = next(it for it in items if it["t"] == "line" and it.get("lw") == lw)
    pts = data_of(ex)[line["o"]:line["o"] + 2 * line["n"]].reshape(-1, 2)
    expected = np.array([css_px(ex, p) for p in ex.curve(np.linspace(0, 1, line["n"]))])
    np.testing.assert_allclose(pts, expected, atol=1e-3)
    bg = np.asarray(Image.open(io.BytesIO(ex.figure_view.background)).convert("RGB"), int)
    full = io.BytesIO()
    ex.fig.savefig(full, format="png", dpi=ex.fig.dpi)
    img = np.asarray(Image.open(full).convert("RGB"), int)
    blue = np.array([int(c * 255) for c in matplotlib.colors.to_rgb("C0")])

    def blue_pixels(a):
        return int((np.abs(a - blue).sum(axis=2) < 40).sum())

    assert blue_pixels(img) > 200 and blue_pixels(bg) == 0
    # the handles (red markers) are drawn in the browser too, with their labels
    texts = [it["s"].strip() for it in items if it["t"] == "text"]
    assert {"P0", "P1", "R0", "R1"} <= set(texts)


def test_a_browser_drag_moves_the_handle_sends_frames_and_acks_misses(monkeypatch):
    ex = W.HermiteExplorer()
    _ = ex.widget
    sent = Sent(ex, monkeypatch)
    p1 = ex.position("points", 1)
    x, y = ex.pixel_position("points", 1)
    ex._on_view_message(None, {"type": "press", "x": x, "y": y, "seq": 1}, [])
    assert ex._dragging == ("points", 1)
    # a press sends the drag's first frame: the state at the handle, with the Jacobian
    assert sent.scene["seq"] == 1 and "jac" in sent.scene
    np.testing.assert_allclose(sent.scene["anchor"], [x, y], atol=1e-3)
    target = p1 + [0.5, 0.4]
    tx, ty = css_px(ex, target)
    ex._on_view_message(None, {"type": "move", "x": tx, "y": ty, "seq": 2}, [])
    np.testing.assert_allclose(ex.values("points")[1], target, atol=1e-9)
    # the browser's prediction already shows the new state (a Hermite curve is linear in
    # P1): the kernel only says so, and sends no frame
    assert sent.messages[-1] == {"type": "ack", "seq": 2, "exact": True}
    assert sent.scene["seq"] == 1
    ex._on_view_message(None, {"type": "release", "x": tx, "y": ty, "seq": 3}, [])
    assert ex._dragging is None and "P1 = (3.500, 0.400)" in ex.readout.value
    # the release frame is the kernel's own, with no prediction attached
    assert sent.scene["seq"] == 3 and sent.scene["kernel_ms"] >= 0
    assert "jac" not in sent.scene and "anchor" not in sent.scene
    curve = [it for it in sent.scene["axes"][0]["items"] if it["t"] == "line"]
    assert any(it["n"] == len(ex.curve_line.get_xydata()) for it in curve)
    # a press on empty canvas grabs nothing: the next move changes nothing and is acked
    ex._on_view_message(None, {"type": "press", "x": 3.0, "y": 3.0, "seq": 4}, [])
    ex._on_view_message(None, {"type": "move", "x": 40.0, "y": 40.0, "seq": 5}, [])
    assert sent.messages[-1] == {"type": "ack", "seq": 5}
    np.testing.assert_allclose(ex.values("points")[1], target, atol=1e-9)


def test_the_readout_is_final_after_a_fast_browser_drag(monkeypatch):
    ex = W.SplineExplorer()
    _ = ex.widget
    Sent(ex, monkeypatch)
    x, y = ex.pixel_position("points", 2)
    ex._on_view_message(None, {"type": "press", "x": x, "y": y, "seq": 1}, [])
    for k in range(1, 30):                                 # faster than READOUT_INTERVAL_S
        ex._on_view_message(None, {"type": "move", "x": x + k, "y": y, "seq": 1 + k}, [])
    ex._on_view_message(None, {"type": "release", "x": x + 29, "y": y, "seq": 40}, [])
    assert W.fmt_point("P2", ex.values("points")[2]) in ex.readout.value


def test_view_follows_a_drag_that_leaves_a_handle_out_of_view():
    ex = W.HermiteExplorer()
    x1 = ex.ax.get_xlim()[1]
    ex.on_press(type("E", (), {"x": 0, "y": 0, "inaxes": ex.ax, "button": 1})())
    ex._dragging = ("points", 1)
    ex.on_motion(type("E", (), {"x": None, "y": None, "xdata": x1 + 3.0, "ydata": 0.5,
                                "inaxes": ex.ax, "button": 1})())
    ex.on_release(None)
    (a0, a1), (b0, b1) = ex.ax.get_xlim(), ex.ax.get_ylim()
    for name in ("points", "tangents"):
        for i in (0, 1):
            px, py = ex.position(name, i)
            assert a0 < px < a1 and b0 < py < b1, (name, i)


def painted_handles(ex) -> dict:
    """{label: (x, y)} of the handles in the kernel's last frame (CSS pixels)."""
    return {h[0]: (h[1], h[2]) for h in json.loads(ex.figure_view.scene)["handles"]}


# (case, controls, handle dragged, where the pointer goes): a point whose tangent handle
# rides past the edge (lesson 03's P1, right and down), a tangent handle itself, a point
# whose neighbour a C1 join moves the other way (P2 down, Q1 up), a plain point
PAST_THE_EDGE = [("HermiteExplorer", {}, "P1", (2000.0, 200.0)),
                 ("HermiteExplorer", {}, "P1", (380.0, 2000.0)),
                 ("HermiteExplorer", {}, "R1", (2000.0, 200.0)),
                 ("HermiteExplorer", {}, "R0", (-2000.0, 100.0)),
                 ("JunctionExplorer", {"join": "C1"}, "P2", (300.0, 2000.0)),
                 ("LocalControlExplorer", {}, "P3", (300.0, -2000.0))]


@pytest.mark.skipif(NODE is None, reason="node is needed to run figure_view.js")
@pytest.mark.parametrize("name,controls,label,target", PAST_THE_EDGE)
def test_a_drag_past_the_edge_keeps_every_handle_in_view_and_the_release_does_not_jump(
        name, controls, label, target, ns):
    """The browser (figure_view.js in node) drags a handle far past the axes' edge and lets
    go: every handle stays in the view during the drag, the view keeps its limits, and the
    dragged handle's position in the frame painted after the release is where the drag
    left it."""
    ex = explorer_cases.build(name, ns)
    view = JsView(ex)
    try:
        for control, value in controls.items():
            ex.controls[control].value = value
        set_name, i = ex.locate(label)
        x0, y0 = ex.pixel_position(set_name, i)
        limits = ex.ax.get_xlim(), ex.ax.get_ylim()
        view.pointer("pointerdown", x0, y0)
        view.deliver()
        for k in range(1, 13):
            view.pointer("pointermove", x0 + (target[0] - x0) * k / 12,
                         y0 + (target[1] - y0) * k / 12)
            view.timers()
            view.deliver()
            assert ex.handles_in_view(), f"{name}: a handle left the view at step {k}"
        time.sleep(0.15)           # past the browser's 100 ms between moves: the last move
        view.pointer("pointermove", *target)           # reaches the kernel before the release
        view.timers()
        view.deliver()
        # where the browser paints it now: the kernel's state of the last move (the browser
        # predicts it to PREDICTION_TOL, test_the_browser_prediction_... above)
        before = ex.pixel_position(set_name, i)
        assert np.hypot(before[0] - x0, before[1] - y0) > 20, "the drag went nowhere"
        view.pointer("pointerup", *target)
        view.timers()
        view.deliver()
        after = painted_handles(ex)[label]
        assert (ex.ax.get_xlim(), ex.ax.get_ylim()) == limits, f"{name}: the view was refit"
        assert np.hypot(after[0] - before[0], after[1] - before[1]) < 0.5, (
            f"{name}: {label} jumped from {before} to {after} on release")
        assert set(painted_handles(ex)) == set(ex.pixel_positions()), "a handle is off screen"
    finally:
        view.close()
        ex.close()
        plt.close("all")


def test_sticky_limits_change_only_when_needed():
    fig, ax = plt.subplots()
    ax.set_ylim(-1, 1)
    assert not W.Explorer.set_ylim_sticky(ax, -0.8, 0.9)      # fits and fills the range
    assert W.Explorer.set_ylim_sticky(ax, -0.1, 0.1)          # uses a tenth of it: shrink
    assert ax.get_ylim() == pytest.approx((-0.15, 0.15))
    assert W.Explorer.set_ylim_sticky(ax, -0.1, 0.5)          # leaves it: grow
    assert ax.get_ylim()[1] > 0.5


def test_3d_scene_and_orbit_messages(ns, monkeypatch):
    ex = explorer_cases.build("SubdivisionExplorer", ns)
    _ = ex.widget
    Sent(ex, monkeypatch)
    sc = json.loads(ex.figure_view.scene)
    (ax3,) = [a for a in sc["axes"] if a["kind"] == "3d"]
    poly = next(it for it in ax3["items"] if it["t"] == "poly3")
    assert len(poly["rings"]) == ex.mesh.n_faces
    cage = next(it for it in ax3["items"] if it["t"] == "seg3")
    assert len(cage["rings"]) == ex.control.n_edges
    rev = ax3["view"]["rev"]
    # the student orbits in the browser: the kernel adopts the view, the sliders follow,
    # and the next frame does not send the view back as a new revision
    ex._on_view_message(None, {"type": "view", "axes": ax3["i"], "elev": 40.0,
                               "azim": 10.0}, [])
    assert (ex.ax.elev, ex.ax.azim) == (40.0, 10.0)
    assert (ex.controls["elev"].value, ex.controls["azim"].value) == (40.0, 10.0)
    ex.controls["level"].value = 2
    sc = json.loads(ex.figure_view.scene)
    (ax3,) = [a for a in sc["axes"] if a["kind"] == "3d"]
    assert ax3["view"]["rev"] == rev
    # a slider moved in the kernel is a new revision the browser adopts
    ex.controls["azim"].value = 70.0
    sc = json.loads(ex.figure_view.scene)
    (ax3,) = [a for a in sc["axes"] if a["kind"] == "3d"]
    assert ax3["view"]["rev"] == rev + 1 and ax3["view"]["azim"] == 70.0


def test_control_net_reprojects_when_orbited(ns, monkeypatch):
    ex = explorer_cases.build("ControlNetExplorer", ns)
    _ = ex.widget
    Sent(ex, monkeypatch)
    before = ex.values("P").copy()
    i3 = ex.fig.axes.index(ex.ax3d)
    ex._on_view_message(None, {"type": "view", "axes": i3, "elev": 60.0, "azim": 20.0}, [])
    assert ex.view == (60.0, 20.0)
    np.testing.assert_allclose(ex.values("P"), ex.project(ex.net).reshape(-1, 2))
    assert not np.allclose(ex.values("P"), before)


def test_scene_of_a_plain_figure_keeps_styles():
    fig, ax = plt.subplots(figsize=(4, 3), dpi=100)
    ax.plot([0, 1], [0, 1], "r--", lw=2)
    ax.plot([0.5], [0.5], "s", ms=10, mfc="none", mec="b")
    sc, buf = scene(fig)
    line, marker = sc["axes"][0]["items"]
    assert line["color"].startswith("rgba(255,0,0") and line["dash"] and line["lw"] == \
        pytest.approx(2 * 100 / 72, abs=0.01)
    assert marker["marker"]["shape"] == "s" and marker["marker"]["fc"] is None
    assert "lw" not in marker
    png = Image.open(io.BytesIO(background_png(fig)))
    assert png.size == (400, 300)


def _overlaps(a, b) -> bool:
    return not (a.x1 <= b.x0 or b.x1 <= a.x0 or a.y1 <= b.y0 or b.y1 <= a.y0)


def test_lesson_08_labels_of_coincident_ends_do_not_overlap():
    ex = W.CoefficientExplorer()                       # its default joint is C0: n(1) = r(0)
    np.testing.assert_allclose(ex.position("ends", 0), ex.position("ends", 1))
    ex.canvas.draw()
    r = ex.canvas.get_renderer()
    n_box, r_box = (t.get_window_extent(r) for t in ex.handle_set("ends").texts)
    assert not _overlaps(n_box, r_box)
    assert ex.handle_set("ends").artist.get_marker() == "s"     # squares, as the lesson says


@pytest.mark.parametrize("name", ["MeshExplorer", "SubdivisionExplorer", "SurfaceExplorer"])
def test_3d_tick_labels_of_the_static_figure_do_not_overlap(name, ns):
    ex = explorer_cases.build(name, ns)
    ex.canvas.draw()
    r = ex.canvas.get_renderer()
    ax = next(a for a in ex.fig.axes if getattr(a, "name", "") == "3d")
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        boxes = [t.get_window_extent(r) for t in axis.get_ticklabels() if t.get_text()]
        assert 2 <= len(boxes) <= 6
        for i, a in enumerate(boxes):
            for b in boxes[i + 1:]:
                assert not _overlaps(a, b), (axis.axis_name, a, b)


def test_sliders_are_final_after_a_fast_browser_drag_of_a_tangent(monkeypatch):
    ex = W.HermiteExplorer()
    _ = ex.widget
    Sent(ex, monkeypatch)
    x, y = ex.pixel_position("tangents", 1)
    ex._on_view_message(None, {"type": "press", "x": x, "y": y, "seq": 1}, [])
    assert ex._dragging == ("tangents", 1)
    for k in range(1, 25):
        ex._on_view_message(None, {"type": "move", "x": x + 2 * k, "y": y, "seq": 1 + k}, [])
    ex._on_view_message(None, {"type": "release", "x": x + 48, "y": y, "seq": 30}, [])
    length, angle = ex.tangent_polar("tangents", 1)
    assert ex.controls["length1"].value == pytest.approx(length)
    assert ex.controls["angle1"].value == pytest.approx(angle)


def _frame(ex):
    sc = json.loads(ex.figure_view.scene)
    buf = data_of(ex)
    n = sc["jac"]["o"] if "jac" in sc else buf.size
    return sc, buf[:n].astype(float), buf[n:]


# explorers whose every moving artist is linear in the dragged handle (B·P with B fixed)
LINEAR = [("HermiteExplorer", "P0"), ("SplineExplorer", "P2"), ("CardinalExplorer", "P2"),
          ("WeightsExplorer", "P1"), ("SurfaceExplorer", "P1"), ("QueryExplorer", "3"),
          ("AnalyticExplorer", "C"), ("CoefficientExplorer", "n(1)")]


@pytest.mark.parametrize("name, label", LINEAR)
def test_the_browser_prediction_of_a_linear_drag_is_the_kernel_frame(name, label, ns,
                                                                        monkeypatch):
    """F(anchor) + J·(pointer - anchor), what figure_view.js paints before the kernel
    answers, equals the frame the kernel computes for that pointer (to float32 pixels)."""
    ex = explorer_cases.build(name, ns)
    _ = ex.widget
    Sent(ex, monkeypatch)
    x, y = ex.pixel_position(*ex.locate(label))
    ex._on_view_message(None, {"type": "press", "x": x, "y": y, "seq": 1}, [])
    sc0, base, jac = _frame(ex)
    assert "jac" in sc0 and jac.size == 2 * base.size
    jx, jy = jac[:base.size].astype(float), jac[base.size:].astype(float)
    assert np.nanmax(np.abs(jx)) > 0.1            # the drag moves something
    ax, ay = sc0["anchor"]
    for k, (px, py) in enumerate([(x + 25, y - 15), (x - 10, y + 30), (x + 40, y + 5)]):
        ex._on_view_message(None, {"type": "move", "x": px, "y": py, "seq": 2 + k}, [])
        sc, buf = ex.scene_frame()                  # the kernel's exact frame for the move
        exact = np.frombuffer(buf, dtype=np.float32).astype(float)
        assert exact.size == base.size
        predicted = base + jx * (px - ax) + jy * (py - ay)
        both = np.isfinite(exact) & np.isfinite(predicted)
        assert both.sum() > 0.9 * np.isfinite(exact).sum()
        np.testing.assert_allclose(predicted[both], exact[both], atol=0.02)


def test_the_jacobian_probes_leave_the_model_and_the_readout_alone(monkeypatch):
    ex = W.BezierExplorer([(0, 0), (1, 2), (2, -1), (4, 2)])
    _ = ex.widget
    Sent(ex, monkeypatch)
    before, readout = ex.values("points"), ex.readout.value
    x, y = ex.pixel_position("points", 2)
    ex._on_view_message(None, {"type": "press", "x": x, "y": y, "seq": 1}, [])
    assert "jac" in json.loads(ex.figure_view.scene)
    np.testing.assert_allclose(ex.values("points"), before, atol=1e-9)
    assert "P2" in ex.readout.value.split("<br>")[0] and ex.readout.value != readout
    assert "P2 = (2.000, -1.000)" in ex.readout.value.split("<br>")[0]   # not a probe


def test_a_mouse_drag_of_local_control_compares_with_the_curve_at_the_press(monkeypatch):
    ex = W.LocalControlExplorer(degree=3, knots="uniform")
    _ = ex.widget
    Sent(ex, monkeypatch)
    at_press = ex.curve_line.get_xydata().copy()
    x, y = ex.pixel_position("points", 3)
    ex._on_view_message(None, {"type": "press", "x": x, "y": y, "seq": 1}, [])
    for k in range(1, 4):
        ex._on_view_message(None, {"type": "move", "x": x + 10 * k, "y": y, "seq": 1 + k}, [])
    # the ghost is the shape before the drag, not the one before the last move
    np.testing.assert_allclose(ex.ghost_line.get_xydata(), at_press)
    assert ex.changed_segments == ex.support_segments(3)
    ex._on_view_message(None, {"type": "release", "x": x + 30, "y": y, "seq": 5}, [])
    ex.drag("points", 3, ex.values("points")[3] + [0.0, 0.1])     # Python: since last change
    assert ex.changed_segments == ex.support_segments(3)
    assert not np.allclose(ex.ghost_line.get_xydata(), at_press)


def test_an_explorer_carries_a_static_picture_and_readout_beside_its_widget(ns):
    """Where widgets do not render (offline decks, exported HTML) the output still shows
    the figure in its current state and the readout; the deck builder keeps that part."""
    import base64

    import nbformat

    from splinelab_course.slides.build import WIDGET_VIEW, staticize

    ex = explorer_cases.build("HermiteExplorer", ns)
    ex.drag("points", 1, (2.5, 1.0))
    bundle = ex._repr_mimebundle_()
    assert WIDGET_VIEW in bundle                       # JupyterLab shows the live widget
    png = Image.open(io.BytesIO(base64.b64decode(bundle["image/png"])))
    assert png.size == (round(ex.fig.bbox.width), round(ex.fig.bbox.height))
    x, y = ex.pixel_position("points", 1)              # P1 is drawn where it now is
    r, g, b = png.convert("RGB").getpixel((round(x), round(y)))
    assert r > 150 and g < 100 and b < 100, (r, g, b)  # the handle's red marker
    assert bundle["text/plain"] == ex.readout_text
    assert "P1 = (2.500, 1.000)" in bundle["text/html"] and 'alt="Hermite segment.' in \
        bundle["text/html"]
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("explorer")]
    nb.cells[0].outputs = [nbformat.v4.new_output("display_data", data=dict(bundle)),
                           nbformat.v4.new_output("display_data", data={
                               WIDGET_VIEW: {"model_id": "x"}, "text/plain": "VBox(...)"})]
    staticize(nb)
    (kept,) = nb.cells[0].outputs                      # a bare widget output is dropped
    assert WIDGET_VIEW not in kept["data"] and kept["data"]["image/png"] == bundle["image/png"]


LESSON_03 = "HermiteExplorer(p0=(0, 0), p1=(3, 0), v0=(3, 3), v1=(3, -3), show_blending=True, " \
    "figsize=(7.0, 3.2))"   # lesson 03's short figure: its x label "t" was cut to a "+"


@pytest.mark.parametrize("name", [c[0] for c in explorer_cases.EXPLORERS] + [LESSON_03])
def test_no_axis_label_or_title_is_cut_off_by_the_figure_edge(name, ns):
    ex = eval(name, ns) if "(" in name else explorer_cases.build(name, ns)  # noqa: S307
    renderer = ex.fig.canvas.get_renderer()
    ex.fig.draw(renderer)
    w, h = ex.fig.bbox.width, ex.fig.bbox.height
    for ax in ex.fig.axes:
        for text in (ax.xaxis.label, ax.yaxis.label, ax.title):
            if text.get_text() and text.get_visible():
                bb = text.get_window_extent(renderer)
                assert bb.x0 >= -0.5 and bb.y0 >= -0.5 and bb.x1 <= w + 0.5 and \
                    bb.y1 <= h + 0.5, f"{name}: {text.get_text()!r} is cut off at {bb.bounds}"
