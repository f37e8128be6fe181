"""splinelab.widgets: callbacks driven without a browser, through synthetic mouse events."""

import re
from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import scipy.interpolate as si  # noqa: E402

from splinelab import basis, palette  # noqa: E402
from splinelab.plot import set_line_data  # noqa: E402
from splinelab.widgets import Explorer, HermiteExplorer, SplineExplorer, fmt_point  # noqa: E402

POINT = re.compile(r"(\w+) = \((-?\d+\.\d{3}), (-?\d+\.\d{3})\)")


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


@pytest.fixture
def no_full_draw(monkeypatch):
    """Forbid canvas.draw() on explorers made in the test; count draw_idle calls."""
    calls = {"idle": 0}

    def make(explorer):
        def boom(*a, **k):
            raise AssertionError("canvas.draw() called on the drag path")

        def idle(*a, **k):
            calls["idle"] += 1

        monkeypatch.setattr(explorer.canvas, "draw", boom)
        monkeypatch.setattr(explorer.canvas, "draw_idle", idle)
        return calls

    return make


def event(ex, xy=None, *, px=None, button=1, inaxes=True):
    """A mouse event at data point ``xy`` (or display pixel ``px``) on the explorer's axes."""
    if px is None:
        px = ex.ax.transData.transform(np.asarray(xy, float))
    data = ex.ax.transData.inverted().transform(px)
    return SimpleNamespace(x=float(px[0]), y=float(px[1]), xdata=float(data[0]),
                           ydata=float(data[1]), inaxes=ex.ax if inaxes else None,
                           button=button)


def hermite_samples(g, t):
    """Independent evaluation: T·M_H·G with T built by hand."""
    T = np.column_stack([t**3, t**2, t, np.ones_like(t)])
    return T @ basis.HERMITE @ g


def parsed(text):
    return {m.group(1): (float(m.group(2)), float(m.group(3))) for m in POINT.finditer(text)}


# -- Hermite explorer ------------------------------------------------------------------

def test_mouse_drag_moves_point_updates_curve_and_readout(no_full_draw):
    ex = HermiteExplorer()
    calls = no_full_draw(ex)
    before = ex.readout.value
    p1 = ex.position("points", 1)
    ex.on_press(event(ex, p1))
    assert ex._dragging == ("points", 1)
    target = np.array([2.25, 0.75])
    ex.on_motion(event(ex, target))
    ex.on_release(event(ex, target))
    np.testing.assert_allclose(ex.values("points")[1], target)
    np.testing.assert_allclose(ex.curve(1.0), target)
    g = np.array([[0, 0], target, [3, 3], [3, -3]])
    np.testing.assert_allclose(np.column_stack(ex.curve_line.get_data()),
                               hermite_samples(g, np.linspace(0, 1, ex.n_samples)), atol=1e-12)
    assert ex.readout.value != before
    assert ex.readout_text.splitlines()[0] == "P1 = (2.250, 0.750)"
    assert parsed(ex.readout_text)["P1"] == (2.25, 0.75)
    marker = np.column_stack(ex._sets["points"].artist.get_data())
    np.testing.assert_allclose(marker[1], target)
    assert calls["idle"] >= 1
    # after release, motion does nothing
    ex.on_motion(event(ex, [9, 9]))
    np.testing.assert_allclose(ex.values("points")[1], target)


def test_drag_tangent_handle_sets_r_from_handle_position(no_full_draw):
    ex = HermiteExplorer(handle_scale=0.5)
    no_full_draw(ex)
    h = ex.position("tangents", 0)
    np.testing.assert_allclose(h, np.array([0, 0]) + 0.5 * np.array([3, 3]))
    ex.on_press(event(ex, h))
    assert ex._dragging == ("tangents", 0)
    ex.on_motion(event(ex, [1.0, -0.5]))
    np.testing.assert_allclose(ex.values("tangents")[0], [2.0, -1.0])
    np.testing.assert_allclose(ex.curve.derivative()(0.0), [2.0, -1.0])
    assert ex.readout_text.splitlines()[0] == "R0 = (2.000, -1.000)"
    # the length/angle sliders follow the drag
    assert ex.controls["length0"].value == pytest.approx(np.hypot(2, 1))
    assert ex.controls["angle0"].value == pytest.approx(np.degrees(np.arctan2(-1, 2)))
    # the stem is drawn from P0 to the handle
    stem = np.column_stack(ex._sets["tangents"].stems.get_data())
    np.testing.assert_allclose(stem[1], [1.0, -0.5])


def test_length_and_direction_change_separately():
    ex = HermiteExplorer(v0=(3.0, 4.0))
    ex.set_tangent("tangents", 0, length=10.0)
    np.testing.assert_allclose(ex.values("tangents")[0], [6.0, 8.0])
    ex.set_tangent("tangents", 0, angle=90.0)
    np.testing.assert_allclose(ex.values("tangents")[0], [0.0, 10.0], atol=1e-12)
    # sliders drive the same callbacks (as the browser does)
    ex.controls["length1"].value = 2.0
    assert ex.tangent_polar("tangents", 1)[0] == pytest.approx(2.0)
    assert ex.tangent_polar("tangents", 1)[1] == pytest.approx(-45.0)
    ex.controls["angle1"].value = 180.0
    np.testing.assert_allclose(ex.curve.derivative()(1.0), [-2.0, 0.0], atol=1e-12)
    with pytest.raises(ValueError, match="tangent set"):
        ex.set_tangent("points", 0, length=1)
    with pytest.raises(ValueError, match="length"):
        ex.set_tangent("tangents", 0, length=-1)


def test_slider_snapping_echo_does_not_move_the_tangent():
    """The browser rounds a slider to its step and sends that back: R must not change."""
    ex = HermiteExplorer(v0=(3.0, 3.0))
    r0 = ex.values("tangents")[0]
    snapped = round(np.hypot(3, 3) / ex.LENGTH_STEP) * ex.LENGTH_STEP   # 4.24 for 4.2426...
    ex.controls["length0"].value = snapped
    np.testing.assert_array_equal(ex.values("tangents")[0], r0)
    ex.controls["angle0"].value = 45.0 + 0.4 * ex.ANGLE_STEP
    np.testing.assert_array_equal(ex.values("tangents")[0], r0)
    ex.controls["length0"].value = snapped + 3 * ex.LENGTH_STEP          # a real move does
    assert ex.tangent_polar("tangents", 0)[0] == pytest.approx(snapped + 3 * ex.LENGTH_STEP)


def test_t_slider_moves_marker_and_blending_cursor():
    ex = HermiteExplorer(show_blending=True)
    ex.controls["t"].value = 0.25
    np.testing.assert_allclose(np.column_stack(ex.marker.get_data())[0], ex.curve(0.25))
    assert list(ex.blend_cursor.get_xdata()) == [0.25, 0.25]
    assert "t = 0.250" in ex.readout_text
    ys = np.array([line.get_ydata() for line in ex.blend_lines])
    np.testing.assert_allclose(ys.sum(axis=0)[:1], 1.0)  # H0 + H1 = 1; H2(0) = H3(0) = 0


def test_hit_testing_nearest_within_radius_and_nothing_outside():
    ex = HermiteExplorer(p0=(0, 0), p1=(3, 0), v0=(3, 3), v1=(3, -3))
    r = ex.pick_radius
    for name, i in [("points", 0), ("points", 1), ("tangents", 0), ("tangents", 1)]:
        px = ex.ax.transData.transform(ex.position(name, i))
        for ang in np.linspace(0, 2 * np.pi, 8, endpoint=False):
            off = 0.9 * r * np.array([np.cos(ang), np.sin(ang)])
            assert ex.hit_test(*(px + off)) == (name, i)
            far = (r + 1.5) * np.array([np.cos(ang), np.sin(ang)])
            assert ex.hit_test(*(px + far)) is None
    # two handles close together: the nearer one wins
    ex.drag("tangents", 0, ex.position("points", 0) + [0.02, 0])  # handle almost on P0
    a = ex.ax.transData.transform(ex.position("points", 0))
    b = ex.ax.transData.transform(ex.position("tangents", 0))
    assert 0 < np.hypot(*(b - a)) < r
    assert ex.hit_test(*(a + 0.2 * (b - a))) == ("points", 0)
    assert ex.hit_test(*(a + 0.8 * (b - a))) == ("tangents", 0)
    # presses that miss, use another button or land outside the axes grab nothing
    ex.on_press(event(ex, [10, 10]))
    assert ex._dragging is None
    ex.on_press(event(ex, ex.position("points", 1), button=3))
    assert ex._dragging is None
    ex.on_press(event(ex, ex.position("points", 1), inaxes=False))
    assert ex._dragging is None


def test_motion_outside_axes_uses_pixel_coordinates():
    ex = HermiteExplorer()
    ex.on_press(event(ex, ex.position("points", 0)))
    target = np.array([-1.0, 0.5])
    ev = event(ex, target, inaxes=False)
    ev.xdata = ev.ydata = None
    ex.on_motion(ev)
    np.testing.assert_allclose(ex.values("points")[0], target)


def test_drag_validates_input():
    ex = HermiteExplorer()
    with pytest.raises(ValueError, match="name"):
        ex.drag("nope", 0, (0, 0))
    with pytest.raises(ValueError, match="index"):
        ex.drag("points", 5, (0, 0))
    with pytest.raises(ValueError, match="xy"):
        ex.drag("points", 0, (np.nan, 0))


def test_pixel_position_matches_rendered_image():
    """The pixel position of a handle is where the Agg renderer paints it (y from the top)."""
    ex = HermiteExplorer()
    ex.fig.set_dpi(100)
    ex.canvas.draw()
    img = np.asarray(ex.canvas.buffer_rgba())[:, :, :3].astype(int)
    red = np.array([int(c * 255) for c in matplotlib.colors.to_rgb(palette.CONTROL_POINTS)])
    for i in (0, 1):
        x, y = ex.pixel_position("points", i)
        patch = img[int(y) - 2:int(y) + 3, int(x) - 2:int(x) + 3]
        assert np.abs(patch - red).sum(axis=2).min() < 30, (i, x, y)
    # a HiDPI screen doubles the figure dpi: CSS pixel positions must not change
    before = ex.pixel_positions()
    ex.canvas._set_device_pixel_ratio(2)
    assert ex.canvas.device_pixel_ratio == 2
    after = ex.pixel_positions()
    for k in before:
        np.testing.assert_allclose(after[k], before[k])
    # and hit-testing works in the doubled device pixels
    px = ex.ax.transData.transform(ex.position("points", 1))
    assert ex.hit_test(*(px + [15, 0])) == ("points", 1)  # 15 device px = 7.5 CSS px
    # the readout carries the same positions for a browser test
    assert '"P1": [' in ex.readout.value.replace("&quot;", '"')


def test_widget_layout_and_display():
    import ipywidgets as w

    ex = HermiteExplorer()
    box = ex.widget
    assert isinstance(box, w.VBox)
    assert box.children[-1] is ex.readout
    assert "splinelab-readout" in ex.readout._dom_classes
    flat = [c for row in box.children[1:-1] for c in row.children]
    assert set(flat) == set(ex.controls.values())
    ex.close()


def test_first_update_does_not_draw_before_display(monkeypatch):
    """Building an explorer must not render the figure (ipympl would then show it blank)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    def boom(self, *a, **k):
        raise AssertionError("figure drawn during construction")

    monkeypatch.setattr(FigureCanvasAgg, "draw", boom)
    ex = HermiteExplorer(show_blending=True)
    SplineExplorer()
    ex.pixel_positions()


# -- spline explorer -------------------------------------------------------------------

POINTS = np.array([(0, 0), (1, 2), (3, 2.5), (4, 0.5), (6, 1.5)], float)


def _scipy_curve(points, bc, ends=None):
    n = len(points)
    if bc == "closed":
        closed = np.vstack([points, points[:1]])
        return si.CubicSpline(np.arange(n + 1), closed, bc_type="periodic"), n
    bc_type = "natural" if bc == "natural" else ((1, ends[0]), (1, ends[1]))
    return si.CubicSpline(np.arange(n), points, bc_type=bc_type), n - 1


@pytest.mark.parametrize("bc", ["natural", "clamped", "closed"])
def test_spline_explorer_matches_scipy_after_drag(bc, no_full_draw):
    ends = [(1.0, 3.0), (2.0, -1.0)]
    ex = SplineExplorer(POINTS, bc=bc, end_tangents=ends)
    no_full_draw(ex)
    ex.on_press(event(ex, ex.position("points", 2)))
    ex.on_motion(event(ex, [2.5, 3.5]))
    ex.on_release(None)
    pts = POINTS.copy()
    pts[2] = [2.5, 3.5]
    ref, hi = _scipy_curve(pts, bc, np.array(ends))
    t = np.linspace(0, hi, ex.n_samples)
    np.testing.assert_allclose(np.column_stack(ex.curve_line.get_data()), ref(t), atol=1e-9)
    assert parsed(ex.readout_text)["P2"] == (2.5, 3.5)
    assert f"bc = {bc}" in ex.readout_text
    # tangent ticks show the solved tangents
    ticks = np.column_stack(ex.tangent_lines.get_data()).reshape(-1, 3, 2)
    np.testing.assert_allclose((ticks[:, 1] - ticks[:, 0]) / ex.handle_scale,
                               ref(np.arange(len(pts)), 1), atol=1e-9)


def test_spline_bc_dropdown_shows_end_tangent_handles_only_when_clamped():
    ex = SplineExplorer(POINTS)
    r0 = ex.position("end_tangents", 0)
    px = ex.ax.transData.transform(r0)
    assert not ex._sets["end_tangents"].visible
    assert ex.hit_test(*px) != ("end_tangents", 0)
    ex.controls["bc"].value = "clamped"
    assert ex.curve.bc == "clamped"
    assert ex.hit_test(*px) == ("end_tangents", 0)
    ex.drag("end_tangents", 1, ex.position("points", 4) + [1.0, 0.0])
    np.testing.assert_allclose(ex.curve.derivative()(4.0), [3.0, 0.0], atol=1e-12)
    assert "R4 = (3.000, 0.000)" in ex.readout_text
    ex.set_bc("closed")
    assert ex.curve.domain == (0.0, 5.0)
    assert "R4" not in ex.readout_text
    with pytest.raises(ValueError, match="bc"):
        ex.set_bc("periodic")


# -- the base is meant to be extended ------------------------------------------------

class PolylineExplorer(Explorer):
    """A minimal subclass: the polyline through draggable points (what Bézier/B-spline
    explorers build on)."""

    def __init__(self, pts):
        super().__init__()
        (self.line,) = self.ax.plot([], [])
        self.add_points("ctrl", pts, labels=[f"B{i}" for i in range(len(pts))])
        self.add_slider("w", "w", 0, 1, 0.5, integer=False)
        self.recomputes = 0
        self.finish()

    def recompute(self):
        self.recomputes += 1
        set_line_data(self.line, self.values("ctrl"))

    def state_lines(self):
        return [f"w = {self.controls['w'].value:.2f}"]


def test_subclass_gets_dragging_sliders_and_readout_for_free(no_full_draw):
    ex = PolylineExplorer([[0, 0], [1, 1], [2, 0]])
    calls = no_full_draw(ex)
    n = ex.recomputes
    ex.controls["w"].value = 0.75
    assert ex.recomputes == n + 1 and "w = 0.75" in ex.readout_text
    assert ex.locate("B2") == ("ctrl", 2)
    ex.drag(*ex.locate("B2"), (2, 1))
    np.testing.assert_allclose(np.column_stack(ex.line.get_data())[2], [2, 1])
    assert ex.readout_text.startswith("B2 = (2.000, 1.000)")
    assert calls["idle"] == 2
    with pytest.raises(ValueError, match="label"):
        ex.locate("Z9")


def test_fmt_point_is_stable():
    assert fmt_point("P1", [1.25, 0.5]) == "P1 = (1.250, 0.500)"
    assert fmt_point("P0", [-0.0, -1e-9]) == "P0 = (0.000, 0.000)"


def test_tangent_sliders_show_what_the_readout_says():
    """One formatting: the angle slider (step and readout format 0.1°) and the readout
    agree to the digit, and so do the length slider (0.01) and |R|."""
    ex = HermiteExplorer(v0=(1.0, 2.0))            # angle 63.43°, length 2.236
    angle, length = ex.controls["angle0"], ex.controls["length0"]
    assert angle.readout_format == ".1f" and angle.step == pytest.approx(0.1)
    shown = f"{round(angle.value / angle.step) * angle.step:.1f}"   # the browser snaps
    assert f"angle R0 = {shown}°" in ex.readout_text and shown == "63.4"
    assert f"|R0| = {length.value:{length.readout_format}}" in ex.readout_text
