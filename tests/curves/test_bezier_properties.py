"""Hypothesis property tests: every Bézier property [CAD] lists (Farin ch. 4)."""

from __future__ import annotations

from math import comb

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import splinelab as sl

coord = st.floats(-10, 10, allow_nan=False, allow_infinity=False)
params = arrays(float, st.integers(1, 30), elements=st.floats(0, 1))


@st.composite
def control_points(draw, dim=None, min_degree=1, max_degree=8):
    n = draw(st.integers(min_degree, max_degree))
    d = dim or draw(st.integers(1, 3))
    return draw(arrays(float, (n + 1, d), elements=coord))


SETTINGS = settings(max_examples=60, deadline=None)


@SETTINGS
@given(control_points())
def test_endpoint_interpolation(p):
    c = sl.Bezier(p)
    assert np.allclose(c(0.0), p[0]) and np.allclose(c(1.0), p[-1])


@SETTINGS
@given(control_points())
def test_end_tangents(p):
    n = len(p) - 1
    d = sl.Bezier(p).derivative()
    assert np.allclose(d(0.0), n * (p[1] - p[0]), atol=1e-9)
    assert np.allclose(d(1.0), n * (p[-1] - p[-2]), atol=1e-9)


@SETTINGS
@given(st.integers(0, 25), params)
def test_partition_of_unity_and_nonnegativity(n, t):
    b = sl.basis.bernstein(n, t)
    assert np.all(b >= 0) and np.allclose(b.sum(axis=1), 1.0)


@settings(max_examples=30, deadline=None)
@given(st.integers(1, 15))
def test_basis_function_peaks_at_i_over_n(n):
    t = np.linspace(0, 1, 20 * n + 1)  # contains every i/n exactly
    b = sl.basis.bernstein(n, t)
    assert np.allclose(t[np.argmax(b, axis=0)], np.arange(n + 1) / n)


@SETTINGS
@given(control_points(dim=2), params)
def test_convex_hull_via_delaunay(p, t):
    spatial = pytest.importorskip("scipy.spatial")
    rng = np.random.default_rng(0)
    p = p + 1e-3 * rng.standard_normal(p.shape)  # avoid degenerate (collinear) hulls
    samples = sl.Bezier(p)(t)
    try:
        tri = spatial.Delaunay(p)
    except spatial.QhullError:
        return
    inside = tri.find_simplex(samples, tol=1e-9) >= 0
    # points within rounding of the hull boundary: accept if the hull equations say so
    eq = spatial.ConvexHull(p).equations
    slack = np.max(samples @ eq[:, :-1].T + eq[:, -1], axis=1) <= 1e-9 * (1 + np.abs(p).max())
    assert np.all(inside | slack)


@SETTINGS
@given(control_points(), params)
def test_convex_hull_as_barycentric_weights(p, t):
    # Q(t) = sum_j B_j(t) P_j with B_j >= 0 summing to one: a convex combination
    b = sl.basis.bernstein(len(p) - 1, t)
    assert np.all(b >= 0) and np.allclose(b.sum(axis=1), 1)
    assert np.allclose(b @ p, sl.Bezier(p)(t), atol=1e-9)


def _polygon_crossings(poly, a, d, eps):
    """Sign changes of the signed distance to the line; values within eps count as zero."""
    f = d[0] * (poly[:, 1] - a[1]) - d[1] * (poly[:, 0] - a[0])
    s = np.sign(np.where(np.abs(f) <= eps, 0.0, f))
    s = s[s != 0]
    return int(np.count_nonzero(s[1:] != s[:-1]))


@settings(max_examples=100, deadline=None)
@given(control_points(dim=2, max_degree=7), arrays(float, 4, elements=st.floats(-1, 1)))
def test_variation_diminishing(p, line):
    a, d = line[:2] * 10, line[2:]
    if np.hypot(*d) < 1e-3:
        return
    c = sl.Bezier(p)
    t = np.linspace(0, 1, 4001)
    eps = 1e-9 * (1 + np.abs(p).max() + np.abs(a).max())
    curve_crossings = _polygon_crossings(c(t), a, d, eps)  # sign changes along the curve
    assert curve_crossings <= _polygon_crossings(p, a, d, eps)


@SETTINGS
@given(control_points(), params)
def test_symmetry_under_reversal(p, t):
    assert np.allclose(sl.Bezier(p[::-1])(t), sl.Bezier(p)(1 - t), atol=1e-9)


@SETTINGS
@given(control_points(dim=2), arrays(float, (2, 2), elements=st.floats(-3, 3)),
       arrays(float, 2, elements=coord), params)
def test_affine_invariance(p, a, b, t):
    c = sl.Bezier(p)
    mapped = sl.ops.transform(c, a, b)
    assert np.allclose(mapped(t), c(t) @ a.T + b, atol=1e-8)
    assert np.allclose(mapped(t), sl.ops.transform_samples(c, a, t, b), atol=1e-8)


def test_perspective_breaks_polynomial_but_not_rational_curves():
    p = np.array([[0.0, 0], [1, 2], [3, -1], [4, 1]])
    m = np.array([[1.0, 0, 0], [0, 1, 0], [0.3, 0.1, 1]])  # a perspective map
    t = np.linspace(0, 1, 101)
    poly = sl.Bezier(p)
    assert np.abs(sl.ops.transform(poly, m)(t) - sl.ops.transform_samples(poly, m, t)).max() > 1e-2
    rat = sl.RationalBezier(p, [1.0, 2.0, 0.5, 1.0])
    assert np.allclose(sl.ops.transform(rat, m)(t), sl.ops.transform_samples(rat, m, t),
                       atol=1e-12)


@SETTINGS
@given(arrays(float, 2, elements=coord), arrays(float, 2, elements=coord),
       st.integers(1, 10), params)
def test_linear_precision(a, b, n, t):
    # evenly spaced collinear control points give Q(t) = a + t (b - a) exactly
    p = a + np.linspace(0, 1, n + 1)[:, None] * (b - a)
    assert np.allclose(sl.Bezier(p)(t), a + t[:, None] * (b - a), atol=1e-9)


@SETTINGS
@given(control_points(dim=2, min_degree=2))
def test_closed_curve_by_coincident_ends(p):
    p = p.copy()
    p[-1] = p[0]
    c = sl.Bezier(p)
    assert np.allclose(c(0.0), c(1.0))


@SETTINGS
@given(control_points(dim=2, min_degree=2), st.integers(1, 4))
def test_coincident_points_pull_the_curve(p, extra):
    # Repeating P_k r times gives it the blending weight W_r(t) = sum of r consecutive
    # B_{j,n}(t). Degree elevation shows W_r <= W_(r+1) pointwise (the elevated block
    # coefficients lie in [0, 1] inside one more index), and Q - P_k = (1 - W)(R - P_k)
    # with R a convex combination of the other points bounds |Q - P_k| by (1 - W) max|P - P_k|.
    k = len(p) // 2
    t = np.linspace(0, 1, 501)
    spread = np.linalg.norm(p - p[k], axis=1).max()
    prev = None
    for r in range(1, extra + 2):
        q = np.insert(p, k, np.repeat(p[k:k + 1], r - 1, axis=0), axis=0)
        w = sl.basis.bernstein(len(q) - 1, t)[:, k:k + r].sum(axis=1)
        dist = np.linalg.norm(sl.Bezier(q)(t) - p[k], axis=1)
        assert np.all(dist <= (1 - w) * spread + 1e-9)
        if prev is not None:
            assert np.all(w >= prev - 1e-12) and w.max() > prev.max()
        prev = w


@SETTINGS
@given(control_points(min_degree=1), st.data())
def test_global_control(p, data):
    # moving one control point moves every point of the curve strictly inside (0, 1)
    j = data.draw(st.integers(0, len(p) - 1))
    delta = np.zeros_like(p)
    delta[j] = 1.0
    t = np.linspace(0.01, 0.99, 99)
    diff = sl.Bezier(p + delta)(t) - sl.Bezier(p)(t)
    n = len(p) - 1
    expected = comb(n, j) * t**j * (1 - t) ** (n - j)  # = B_{j,n}(t) > 0
    assert np.allclose(diff, expected[:, None] * delta[j], atol=1e-9)
    # strictly nonzero wherever B_{j,n}(t) is above the rounding level of the curve values
    visible = expected > 1e-12 * max(1.0, np.abs(p).max())
    assert visible.any() and np.all(np.abs(diff[visible, 0]) > 0)


@SETTINGS
@given(control_points(), st.floats(0, 1), params)
def test_split_property(p, s, t):
    c = sl.Bezier(p)
    a, b = c.split(s)
    assert np.allclose(a(t), c(s * t), atol=1e-8)
    assert np.allclose(b(t), c(s + (1 - s) * t), atol=1e-8)


@SETTINGS
@given(control_points(), st.integers(1, 3), params)
def test_elevation_property(p, k, t):
    c = sl.Bezier(p)
    assert np.allclose(c.elevate(k)(t), c(t), atol=1e-8)
