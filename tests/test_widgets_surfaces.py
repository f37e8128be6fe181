"""Surface explorers: view rotation, generating-curve sliders and drags, the control-net
editor (sliders and drags in the projected view), all driven from Python."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from mpl_toolkits.mplot3d import proj3d  # noqa: E402

import splinelab as sl  # noqa: E402
from splinelab.surfaces import BezierPatch  # noqa: E402
from splinelab.widgets.surfaces import (  # noqa: E402
    ControlNetExplorer,
    SurfaceExplorer,
    view_axes,
    wireframe_segments,
)

NET = np.random.default_rng(0).normal(size=(4, 4, 3))
PROFILE = np.array([[1.0, 0.0], [1.5, 0.5], [0.5, 1.0], [1.0, 1.5]])


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def revolve(points, angle):
    curve = sl.Bezier(np.column_stack([points[:, 0], np.zeros(len(points)), points[:, 1]]))
    return sl.surfaces.revolution(curve, (0, 0, 0), (0, 0, 1), angle)


def independent_revolution(points, angle, nu, nv):
    """Rotate the profile's samples about z by hand."""
    xy = sl.Bezier(points)(np.linspace(0, 1, nu))
    th = np.linspace(0, angle, nv)
    return np.stack([xy[:, :1] * np.cos(th), xy[:, :1] * np.sin(th),
                     np.repeat(xy[:, 1:], nv, axis=1)], axis=-1)


def test_view_axes_are_matplotlibs_orthographic_screen_axes():
    ex = ControlNetExplorer(NET)
    for elev, azim in ((25, -60), (70, 10), (-30, 135)):
        ex.set_view(elev, azim)
        e1, e2, e3 = view_axes(elev, azim)
        assert np.allclose(np.array([e1, e2, e3]) @ np.array([e1, e2, e3]).T, np.eye(3))
        m = ex.ax3d.get_proj()
        pts = NET.reshape(-1, 3)
        sx, sy, _ = proj3d.proj_transform(pts[:, 0], pts[:, 1], pts[:, 2], m)
        ours = ex.project(pts)
        # an orthographic view: screen coordinates are an affine, axis-aligned image of ours
        for k, s in enumerate((sx, sy)):
            fit = np.polyfit(ours[:, k], s, 1)
            assert fit[0] > 0 and np.allclose(np.polyval(fit, ours[:, k]), s, atol=1e-9)


def test_surface_explorer_sliders_and_drags_rebuild_the_surface():
    ex = SurfaceExplorer(revolve, PROFILE, {"angle": (0.5, 2 * np.pi, 2 * np.pi)},
                         curve=sl.Bezier, nu=9, nv=11)
    np.testing.assert_allclose(ex.grid, independent_revolution(PROFILE, 2 * np.pi, 9, 11),
                               atol=1e-12)
    ex.set_param("angle", 3.0)
    assert ex.param_values == {"angle": 3.0}
    ex.drag("P", 1, (2.0, 0.25))
    want = PROFILE.copy()
    want[1] = (2.0, 0.25)
    np.testing.assert_allclose(ex.grid, independent_revolution(want, 3.0, 9, 11), atol=1e-12)
    segs = wireframe_segments(ex.grid)
    assert segs.shape == (9 + 11, 11, 3)
    np.testing.assert_allclose(segs[0], ex.grid[0])
    np.testing.assert_allclose(segs[9, :9], ex.grid[:, 0])
    assert "angle = 3.000" in ex.readout_text and "P1 = (2.000, 0.250)" in ex.readout_text
    ex.set_view(60, 15)
    assert (ex.ax3d.elev, ex.ax3d.azim) == (60, 15)
    assert ex.controls["elev"].value == 60
    ex.controls["azim"].value = -100.0                  # the slider turns the view too
    assert ex.ax3d.azim == -100


def test_control_net_sliders_move_the_selected_point():
    ex = ControlNetExplorer(NET, nu=7, nv=7)
    ex.controls["i"].value = 2
    ex.controls["j"].value = 1
    assert ex.sel == (2, 1)
    assert ex.controls["x"].value == pytest.approx(NET[2, 1, 0])
    ex.controls["z"].value = 3.0
    want = NET.copy()
    want[2, 1, 2] = 3.0
    np.testing.assert_allclose(ex.net, want)
    s = np.linspace(0, 1, 7)
    np.testing.assert_allclose(ex.grid, BezierPatch(want)(s, s), atol=1e-12)
    assert "selected P21 in 3-D = (" in ex.readout_text and ", 3.000)" in ex.readout_text
    assert np.array_equal(NET, np.random.default_rng(0).normal(size=(4, 4, 3)))  # input kept


def test_drag_in_the_projected_view_moves_parallel_to_the_screen():
    ex = ControlNetExplorer(NET)
    ex.set_view(35, 20)
    before = ex.net.copy()
    xy = ex.position("P", 6)                            # P12
    ex.drag("P", 6, xy + np.array([0.4, -0.25]))
    d = ex.net - before
    assert np.flatnonzero(np.abs(d).sum(-1)).tolist() == [6]
    e1, e2, e3 = view_axes(35, 20)
    assert d[1, 2] @ e3 == pytest.approx(0.0, abs=1e-12)
    assert (d[1, 2] @ e1, d[1, 2] @ e2) == pytest.approx((0.4, -0.25))
    assert ex.sel == (1, 2) and ex.controls["y"].value == pytest.approx(ex.net[1, 2, 1])
    # turning the view keeps the net and re-projects the handles
    ex.set_view(-10, 100)
    np.testing.assert_allclose(ex.net, before + d)
    np.testing.assert_allclose(ex.position("P", 6), ex.project(ex.net[1, 2]))


def test_control_net_drag_through_mouse_events():
    from types import SimpleNamespace

    ex = ControlNetExplorer(NET)
    ex.canvas.draw()                                     # Agg: establish the transforms
    px = ex.ax.transData.transform(ex.position("P", 0))

    def ev(p):
        d = ex.ax.transData.inverted().transform(p)
        return SimpleNamespace(x=p[0], y=p[1], xdata=d[0], ydata=d[1], inaxes=ex.ax, button=1)

    ex.on_press(ev(px))
    ex.on_motion(ev(px + np.array([15.0, 10.0])))
    ex.on_release(ev(px + np.array([15.0, 10.0])))
    moved = np.flatnonzero(np.abs(ex.net - NET).sum(-1))
    assert moved.tolist() == [0] and ex.sel == (0, 0)


def test_bad_net():
    with pytest.raises(ValueError, match="net"):
        ControlNetExplorer(np.zeros((3, 3, 2)))


def test_tessellation_explorer_cracks_and_stitching():
    from splinelab.surfaces import AdaptiveTessellation
    from splinelab.widgets.surfaces import TessellationExplorer

    rng = np.random.default_rng(2)
    a, b = rng.normal(size=(2, 4, 4, 3))
    b[0] = a[-1]
    ex = TessellationExplorer(BezierPatch(a), BezierPatch(b), tol_a=0.0, tol_b=-2.0)
    ref = AdaptiveTessellation([a, b], [1.0, 0.01])
    assert [len(x) for x in ex.tess.leaves] == [len(x) for x in ref.leaves]
    assert ex.crack == pytest.approx(ref.cracks().max()) and ex.crack > 0
    assert f"widest crack = {ex.crack:.4f}" in ex.readout_text
    ex.controls["stitch"].value = True
    v, f = ref.mesh(stitch=True)
    assert len(ex.faces) == len(f) and "(stitched)" in ex.readout_text
    ex.controls["tol_a"].value = -2.0                     # both fine: fewer T-junctions
    assert len(ex.tess.leaves[0]) > len(ref.leaves[0])
