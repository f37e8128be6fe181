"""Explorers of lessons 04-06 (BezierExplorer, CircleExplorer), driven without a browser.

Curves are checked against independent formulas (Bernstein sums with math.comb, de Casteljau
written out here, scipy's convex hull and scalar minimizer), not against the library's own
evaluation.
"""

from math import comb

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from scipy.optimize import minimize_scalar  # noqa: E402
from scipy.spatial import ConvexHull  # noqa: E402

# the widget tests' helpers and their no-full-draw fixture, shared rather than copied
from test_widgets import event, no_full_draw  # noqa: E402, F401, F811

from splinelab.geometry import polyline_error, sign_changes  # noqa: E402
from splinelab.widgets.bezier import (  # noqa: E402
    BezierExplorer,
    CircleExplorer,
    arc_control_points,
    circle_error,
    midpoint_k,
    minimax_k,
)


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def bernstein_sum(p, t):
    """sum_j P_j C(n,j) t^j (1-t)^(n-j), written out."""
    p = np.asarray(p, float)
    n = len(p) - 1
    t = np.atleast_1d(np.asarray(t, float))
    j = np.arange(n + 1)
    c = np.array([comb(n, i) for i in j], float)
    return (c * t[:, None] ** j * (1 - t[:, None]) ** (n - j)) @ p


def casteljau(p, t):
    levels = [np.asarray(p, float)]
    while len(levels[-1]) > 1:
        q = levels[-1]
        levels.append((1 - t) * q[:-1] + t * q[1:])
    return levels


PTS = [(0.0, 0.0), (1.0, 3.0), (2.5, -1.0), (4.0, 2.0), (5.0, 0.0)]


# -- BezierExplorer ------------------------------------------------------------------

def test_curve_and_construction_lines_match_hand_de_casteljau():
    e = BezierExplorer(PTS)
    e.controls["t"].value = 0.3
    t = np.linspace(0, 1, e.n_samples)
    np.testing.assert_allclose(e.curve_line.get_xydata(), bernstein_sum(PTS, t), atol=1e-13)
    levels = casteljau(PTS, 0.3)
    assert len(e.level_lines) == len(PTS) - 2          # the intermediate levels
    for line, lv in zip(e.level_lines, levels[1:-1], strict=True):
        np.testing.assert_allclose(line.get_xydata(), lv, atol=1e-14)
        assert line.get_visible()
    np.testing.assert_allclose(e.marker.get_xydata(), levels[-1], atol=1e-14)
    q = levels[-1][0]
    assert f"t = 0.300; Q(t) = ({q[0]:.3f}, {q[1]:.3f})" in e.readout_text
    e.toggle("construction", False)
    assert not any(line.get_visible() for line in e.level_lines)


def test_split_polygons_reproduce_the_two_halves():
    e = BezierExplorer(PTS, split=True, t=0.4)
    left, right = e.split_polygons
    s = np.linspace(0, 1, 50)
    np.testing.assert_allclose(bernstein_sum(left, s), bernstein_sum(PTS, 0.4 * s), atol=1e-13)
    np.testing.assert_allclose(bernstein_sum(right, s), bernstein_sum(PTS, 0.4 + 0.6 * s),
                               atol=1e-13)
    np.testing.assert_allclose(e.left_line.get_xydata(), left)
    assert e.left_line.get_visible() and e.right_line.get_visible()


def test_hull_is_scipy_hull_and_contains_the_curve():
    e = BezierExplorer(PTS, hull=True)
    hull = ConvexHull(np.array(PTS))
    got = {tuple(np.round(v, 12)) for v in e.hull_patch.get_xy()}
    assert got == {tuple(np.round(np.array(PTS)[i], 12)) for i in hull.vertices}
    # every curve sample on the inner side of every hull facet
    q = bernstein_sum(PTS, np.linspace(0, 1, 300))
    assert np.all(q @ hull.equations[:, :2].T + hull.equations[:, 2] <= 1e-12)
    assert e.hull_patch.get_visible()


def test_flatten_within_tolerance_and_fewer_segments_for_looser_tol():
    e = BezierExplorer(PTS, flatten=True)
    counts = []
    for lt in (-3.0, -2.0, -1.0):
        e.controls["log_tol"].value = lt
        tol = 10.0**lt
        v = e.flat_line.get_xydata()
        # brute-force distance from dense curve samples to every polyline segment
        q = bernstein_sum(PTS, np.linspace(0, 1, 1500))
        best = np.full(len(q), np.inf)
        for a, b in zip(v[:-1], v[1:], strict=True):      # one segment at a time
            u = np.clip((q - a) @ (b - a) / ((b - a) @ (b - a)), 0, 1)
            best = np.minimum(best, np.linalg.norm(q - (a + u[:, None] * (b - a)), axis=1))
        worst = best.max()
        assert worst <= tol
        assert np.isclose(polyline_error(e.curve, v, 1500), worst, rtol=1e-9, atol=1e-15)
        counts.append(len(v) - 1)
        assert f"segments = {len(v) - 1}" in e.readout_text
    assert counts[0] > counts[1] > counts[2]


def test_elevated_polygon_is_the_same_curve():
    e = BezierExplorer(PTS)
    e.controls["elevate"].value = 3
    poly = e.elevated_line.get_xydata()
    assert len(poly) == len(PTS) + 3 and e.elevated_line.get_visible()
    s = np.linspace(0, 1, 80)
    np.testing.assert_allclose(bernstein_sum(poly, s), bernstein_sum(PTS, s), atol=1e-13)
    assert "elevated to degree 7" in e.readout_text


@pytest.mark.parametrize("n_points", [2, 3, 9])
def test_any_degree_and_mouse_drag(no_full_draw, n_points):  # noqa: F811
    rng = np.random.default_rng(n_points)
    pts = rng.uniform(-2, 2, size=(n_points, 2))
    e = BezierExplorer(pts, show_basis=True)
    calls = no_full_draw(e)
    assert len(e.basis_lines) == n_points
    t = np.linspace(0, 1, e.n_samples)
    assert np.allclose(sum(line.get_ydata() for line in e.basis_lines), 1.0)   # partition
    j = n_points - 1
    start = e.position("points", j)
    target = start + (0.5, -0.25)
    e.on_press(event(e, start))
    e.on_motion(event(e, target))
    e.on_release(event(e, target))
    pts[j] = target
    np.testing.assert_allclose(e.values("points"), pts, atol=1e-9)
    np.testing.assert_allclose(e.curve_line.get_xydata(), bernstein_sum(pts, t), atol=1e-9)
    assert f"degree = {n_points - 1}" in e.readout_text
    assert calls["idle"] >= 1


def test_line_crossings_count_sign_changes_and_obey_variation_diminishing():
    rng = np.random.default_rng(7)
    for _ in range(8):
        pts = rng.uniform(-1, 1, size=(6, 2))
        a, b = rng.uniform(-1, 1, size=(2, 2))
        e = BezierExplorer(pts, line=[a, b])
        d = b - a
        q = bernstein_sum(pts, np.linspace(0, 1, 20001))
        dense = sign_changes(d[0] * (q[:, 1] - a[1]) - d[1] * (q[:, 0] - a[0]))
        poly = sign_changes(d[0] * (pts[:, 1] - a[1]) - d[1] * (pts[:, 0] - a[0]))
        assert e.crossings == (dense, poly)
        assert e.crossings[0] <= e.crossings[1]
        assert f"line crosses curve {dense} times, polygon {poly} times" in e.readout_text
        plt.close(e.fig)


def test_bad_input():
    with pytest.raises(ValueError, match="points"):
        BezierExplorer([(0.0, 0.0)])
    with pytest.raises(ValueError, match="points"):
        BezierExplorer([(0.0, 0.0, 1.0), (1.0, 1.0, 1.0)])
    with pytest.raises(ValueError, match="name"):
        BezierExplorer().toggle("wiggle")


# -- CircleExplorer ------------------------------------------------------------------

def radial_error(theta, k, t):
    """Independent: the arc from angle 0 to θ built by hand, |Q(t)| - 1."""
    p = np.array([[1, 0], [1, k], [np.cos(theta) + k * np.sin(theta),
                                     np.sin(theta) - k * np.cos(theta)],
                  [np.cos(theta), np.sin(theta)]])
    return np.linalg.norm(bernstein_sum(p, t), axis=1) - 1


def test_midpoint_rule_puts_the_midpoint_on_the_circle():
    for n in range(2, 13):
        th = 2 * np.pi / n
        assert abs(radial_error(th, midpoint_k(th), [0.5])[0]) < 1e-14
        np.testing.assert_allclose(arc_control_points(th, 0.3)[1], (1, 0.3))
    assert np.isclose(midpoint_k(np.pi / 2), 4 * (np.sqrt(2) - 1) / 3, rtol=1e-15)


def test_quarter_circle_error_and_explorer_readout():
    e = CircleExplorer()
    k = 4 * (np.sqrt(2) - 1) / 3
    assert np.isclose(e.k, k)
    err = radial_error(np.pi / 2, k, np.linspace(0, 1, 20001))
    assert np.isclose(e.max_error, err.max(), rtol=1e-5)
    assert 2.7e-4 < e.max_error < 2.75e-4 and err.min() > -1e-15   # never inside the circle
    assert "arcs = 4; k = 0.552285" in e.readout_text
    ang, errs = circle_error(4, k)
    assert np.isclose(np.abs(errs).max(), e.max_error)
    np.testing.assert_allclose(e.error_line.get_xydata()[:, 1].max(), errs.max())


def test_minimax_k_equioscillates_and_matches_scipy():
    for n in (3, 4, 6):
        th = 2 * np.pi / n
        t = np.linspace(0, 1, 20001)
        res = minimize_scalar(lambda k, th=th, t=t: np.abs(radial_error(th, k, t)).max(),
                              bounds=(0.9 * midpoint_k(th), midpoint_k(th)), method="bounded",
                              options={"xatol": 1e-12})
        km = minimax_k(th)
        assert abs(km - res.x) < 1e-7
        e = radial_error(th, km, t)
        assert np.isclose(e.max(), -e.min(), rtol=1e-4)
    ex = CircleExplorer(rule="minimax")
    assert np.isclose(ex.k, 0.5519150244935, atol=1e-9)
    assert 1.95e-4 < ex.max_error < 1.97e-4


def test_error_falls_like_n_to_the_minus_six_with_arcs():
    e = CircleExplorer()
    errs = {}
    for n in (4, 8):
        e.controls["arcs"].value = n
        assert np.isclose(e.k, 4 / 3 * np.tan(np.pi / (2 * n)))
        errs[n] = e.max_error
    assert 55 < errs[4] / errs[8] < 70          # doubling n divides the error by about 2^6


def test_dragging_the_handle_sets_k_and_switches_to_manual(no_full_draw):  # noqa: F811
    e = CircleExplorer()
    calls = no_full_draw(e)
    start = e.position("handle", 0)
    e.on_press(event(e, start))
    e.on_motion(event(e, (1.3, 0.6)))             # off the tangent: projected back onto it
    e.on_release(event(e, (1.3, 0.6)))
    assert np.isclose(e.k, 0.6, atol=1e-9) and e.controls["rule"].value == "manual"
    np.testing.assert_allclose(e.position("handle", 0), (1.0, e.k))
    assert np.isclose(e.controls["k"].value, e.k, atol=1e-5)
    err = radial_error(np.pi / 2, e.k, np.linspace(0, 1, 5001))
    assert np.isclose(e.max_error, np.abs(err).max(), rtol=1e-4)
    e.controls["k"].value = e.k + 1e-6            # a snapping echo: ignored
    assert np.isclose(e.k, 0.6, atol=1e-9)
    e.controls["rule"].value = "midpoint"
    assert np.isclose(e.k, midpoint_k(np.pi / 2))
    assert calls["idle"] >= 2
    with pytest.raises(ValueError, match="rule"):
        CircleExplorer(rule="best")
