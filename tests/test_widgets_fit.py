"""The fitting explorer of lesson 20, driven without a browser: its curve is the library's fit
of the dragged data, checked against scipy on the same knots."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from scipy.interpolate import make_interp_spline, make_lsq_spline  # noqa: E402
from test_widgets import event, no_full_draw  # noqa: E402, F401

import splinelab.fit as fit  # noqa: E402
from splinelab.widgets import FitExplorer  # noqa: E402


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def test_mouse_drag_moves_a_data_point_and_the_interpolant_follows(no_full_draw):  # noqa: F811
    ex = FitExplorer(method="interpolate")
    no_full_draw(ex)
    q = ex.values("data")
    target = q[4] + (0.3, 0.8)
    ex.on_press(event(ex, q[4]))
    ex.on_motion(event(ex, target))
    ex.on_release(event(ex, target))
    q2 = ex.values("data")
    assert np.allclose(q2[4], target, atol=1e-9) and np.allclose(q2[[0, 5]], q[[0, 5]])
    u = fit.parameters(q2, "chordal")
    ref = make_interp_spline(u, q2, k=3, t=ex.curve.knots)
    t = np.linspace(0, 1, 50)
    assert np.allclose(ex.curve(t), ref(t), atol=1e-10)
    assert np.allclose(ex.curve(u), q2, atol=1e-12) and ex.errors.max() < 1e-12
    assert "largest error = 0.0000" in ex.readout_text


def test_least_squares_controls_and_residual_lines():
    ex = FitExplorer(method="least squares", n_ctrl=5)
    q = ex.values("data")
    assert ex.curve.n_ctrl == 5
    ex.controls["n_ctrl"].value = 8
    assert ex.curve.n_ctrl == 8
    u = ex.params
    assert np.allclose(ex.curve(0.0), q[0]) and np.allclose(ex.curve(1.0), q[-1])
    inner = fit.collocation_matrix(u, ex.curve.knots, 3)[:, 1:-1]
    assert np.abs(inner.T @ (q - ex.curve(u))).max() < 1e-10  # normal equations
    xs, ys = ex.residual_line.get_data()
    assert len(xs) == 3 * len(q)  # one segment per data point
    assert np.allclose(np.column_stack([xs, ys])[1::3], ex.curve(u))
    ex.controls["parametrization"].value = "uniform"
    assert np.allclose(ex.params, np.linspace(0, 1, len(q)))


def test_smoothing_slider_matches_the_free_end_least_squares_limit():
    ex = FitExplorer(method="smoothing", n_ctrl=7, log_lam=-4.0)
    q, u = ex.values("data"), ex.params
    ref = make_lsq_spline(u, q, ex.curve.knots, k=3)
    assert np.allclose(ex.curve.control_points, ref.c, atol=1e-2)  # λ = 1e-4: almost LS
    assert np.allclose(ex.curve.control_points,
                       fit.smoothing(q, 7, 1e-4, interpolate_ends=False).control_points)
    ex.controls["log_lam"].value = 4.0
    second = np.diff(ex.curve.control_points, n=2, axis=0)
    assert np.abs(second).max() < 0.02  # a strong penalty straightens the polygon
    assert "λ = 1e+04" in ex.readout_text


def test_coincident_points_give_a_message_not_an_exception():
    ex = FitExplorer(method="interpolate")
    ex.drag("data", 3, ex.values("data")[2])
    assert ex.curve is None and "coincide" in ex.readout_text
    ex.drag("data", 3, ex.values("data")[2] + 0.5)
    assert ex.curve is not None


@pytest.mark.parametrize("kwargs,match", [
    ({"method": "spline"}, "method"), ({"parametrization": "arc"}, "parametrization"),
    ({"n_ctrl": 2}, "n_ctrl"), ({"n_ctrl": 99}, "n_ctrl"),
])
def test_bad_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        FitExplorer(**kwargs)


def test_the_view_holds_the_data_and_the_first_control_polygon():
    ex = FitExplorer()  # its first control polygon overshoots the data
    (x0, x1), (y0, y1) = ex.ax.get_xlim(), ex.ax.get_ylim()
    for xy in np.vstack([ex.values("data"), ex.curve.control_points]):
        assert x0 < xy[0] < x1 and y0 < xy[1] < y1
