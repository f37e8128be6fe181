"""Catmull–Rom/cardinal splines and Chaikin corner cutting."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import splinelab as sl


@settings(max_examples=80, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(4, 12), tension=st.floats(-1, 2))
def test_uniform_matches_the_cardinal_matrix_and_interpolates(seed, n, tension):
    rng = np.random.default_rng(seed)
    pts = rng.normal(size=(n, 3))
    curve = sl.CatmullRom(pts, tension)
    assert curve.domain == (0.0, n - 3.0)
    np.testing.assert_allclose(curve(np.arange(n - 2.0)), pts[1:-1], atol=1e-13)
    s = np.linspace(0, 1, 7)
    m = sl.basis.cardinal_matrix(tension)
    for i in range(n - 3):
        np.testing.assert_allclose(curve(i + s), sl.basis.blending(m, s) @ pts[i:i + 4],
                                   atol=1e-12)
    # C1 at every interior joint, tangent tension * (P[i+1] - P[i-1])
    d = curve.derivative()
    joints = np.arange(1.0, n - 3)
    np.testing.assert_allclose(d(joints - 1e-12), d(joints + 1e-12), atol=1e-9)
    np.testing.assert_allclose(d(joints), tension * (pts[3:-1] - pts[1:-3]), atol=1e-12)


def test_bezier_control_points_reproduce_each_segment():
    rng = np.random.default_rng(2)
    pts = rng.normal(size=(6, 2))
    for param in ("uniform", "centripetal", "chordal"):
        curve = sl.CatmullRom(pts, parametrization=param)
        nets = curve.bezier_control_points()
        s = np.linspace(0, 1, 9)
        for i, net in enumerate(nets):
            np.testing.assert_allclose(sl.basis.bernstein(3, s) @ net, curve(i + s), atol=1e-13)
    uniform = sl.CatmullRom(pts).bezier_control_points()
    # the conversion of [COS426]: inner Bézier points P_i + (P_{i+1} - P_{i-1}) / 6
    np.testing.assert_allclose(uniform[:, 1], pts[1:-2] + (pts[2:-1] - pts[:-3]) / 6)
    np.testing.assert_allclose(uniform[:, 2], pts[2:-1] - (pts[3:] - pts[1:-2]) / 6)


def test_no_convex_hull_property():
    # a sharp turn makes the uniform Catmull–Rom curve overshoot its four points' hull
    pts = np.array([[0.0, 0.0], [1.0, 0.0], [1.1, 0.0], [1.1, 1.0]])
    x = sl.CatmullRom(pts).sample(200)[:, 0]
    assert x.max() > pts[:, 0].max() + 1e-3


def self_intersects(poly):
    """Whether a polyline crosses itself (proper crossings of non-adjacent segments)."""
    a, b = poly[:-1], poly[1:]
    d = b - a
    i, j = np.triu_indices(len(a), k=2)
    den = d[i, 0] * d[j, 1] - d[i, 1] * d[j, 0]
    w = a[j] - a[i]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = (w[:, 0] * d[j, 1] - w[:, 1] * d[j, 0]) / den
        v = (w[:, 0] * d[i, 1] - w[:, 1] * d[i, 0]) / den
    return bool(np.any((den != 0) & (u > 0) & (u < 1) & (v > 0) & (v < 1)))


def test_centripetal_and_chordal_avoid_the_loop_of_uniform():
    # the same four points: a short middle chord between long outer ones makes the uniform
    # segment loop; chord-length knot spacing (alpha = 1/2, 1) removes the loop
    pts = np.array([[0.1, 0.5], [1.0, 2.0], [1.2, 2.2], [4.0, 3.9]])
    s = np.linspace(0, 1, 400)
    found = {p: self_intersects(sl.CatmullRom(pts, parametrization=p)(s))
             for p in ("uniform", "centripetal", "chordal")}
    assert found == {"uniform": True, "centripetal": False, "chordal": False}
    # the detector itself: a parabola does not cross itself, a bow tie does
    assert not self_intersects(np.column_stack([s, s**2]))
    assert self_intersects(np.array([[0, 0], [1, 1], [1, 0], [0, 1.0]]))


def test_bad_input():
    with pytest.raises(ValueError, match="points"):
        sl.CatmullRom([[0, 0], [1, 1], [2, 0]])
    with pytest.raises(ValueError, match="parametrization"):
        sl.CatmullRom(np.eye(4), parametrization="arc")
    with pytest.raises(TypeError, match="tension"):
        sl.CatmullRom(np.eye(4), tension="high")
    with pytest.raises(ValueError, match="coincide"):
        sl.CatmullRom([[0, 0], [1, 1], [1, 1], [2, 0]], parametrization="chordal")


def nearest_distance(curve, points, n=400001):
    from scipy.spatial import cKDTree

    return cKDTree(curve.sample(n)).query(points)[0]


def test_chaikin_converges_to_the_quadratic_bspline():
    rng = np.random.default_rng(9)
    pts = rng.normal(size=(6, 2))
    target = sl.BSpline.uniform(pts, 2)
    # interior vertices approach the curve about 4x closer per step
    errors = [nearest_distance(target, sl.chaikin(pts, k)[1:-1]).max() for k in range(1, 6)]
    assert all(b < a / 3 for a, b in zip(errors, errors[1:]))
    assert errors[-1] < 1e-3
    # the end vertices slide to the end edges' midpoints (the curve's ends), halving the gap
    gaps = [np.linalg.norm(sl.chaikin(pts, k)[0] - (pts[0] + pts[1]) / 2) for k in range(1, 6)]
    np.testing.assert_allclose(np.array(gaps[1:]) / gaps[:-1], 0.5)
    # the quadratic B-spline passes through the midpoints of the inner control-polygon edges
    mids = (pts[1:-2] + pts[2:-1]) / 2
    np.testing.assert_allclose(target(np.arange(3.0, 6.0)), mids, atol=1e-14)


def test_chaikin_closed_and_counts():
    square = np.array([[0.0, 0], [1, 0], [1, 1], [0, 1]])
    once = sl.chaikin(square, 1, closed=True)
    assert once.shape == (8, 2)
    np.testing.assert_allclose(once[:2], [[0.25, 0], [0.75, 0]])
    assert sl.chaikin(square, 3).shape == (2 * (2 * (2 * 3 - 1) - 1), 2)
    with pytest.raises(ValueError, match="iterations"):
        sl.chaikin(square, -1)
