"""Hermite and HermiteSpline against scipy's CubicHermiteSpline, plus interpolation properties."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import splinelab as sl

coord = st.floats(-100, 100, allow_nan=False, allow_infinity=False)


def point_sets(n_min=2, n_max=8):
    return st.tuples(st.integers(n_min, n_max), st.integers(1, 3)).flatmap(
        lambda shape: st.tuples(arrays(float, shape, elements=coord),
                                arrays(float, shape, elements=coord)))


@settings(max_examples=50, deadline=None)
@given(point_sets(2, 2))
def test_hermite_matches_scipy(pt):
    from scipy.interpolate import CubicHermiteSpline

    points, tangents = pt
    h = sl.Hermite(points[0], points[1], tangents[0], tangents[1])
    ref = CubicHermiteSpline([0.0, 1.0], points, tangents)
    t = np.linspace(0, 1, 11)
    scale = 1 + np.abs(points).max() + np.abs(tangents).max()
    for nu in range(4):
        np.testing.assert_allclose(h.derivative(nu)(t), ref(t, nu), atol=1e-12 * scale)


@settings(max_examples=50, deadline=None)
@given(point_sets(2, 8))
def test_hermite_spline_matches_scipy(pt):
    from scipy.interpolate import CubicHermiteSpline

    points, tangents = pt
    s = sl.HermiteSpline(points, tangents)
    n = len(points)
    ref = CubicHermiteSpline(np.arange(n, dtype=float), points, tangents)
    t = np.linspace(0, n - 1, 7 * n)
    scale = 1 + np.abs(points).max() + np.abs(tangents).max()
    assert s.domain == (0.0, n - 1.0)
    for nu in range(3):
        np.testing.assert_allclose(s.derivative(nu)(t), ref(t, nu), atol=1e-11 * scale)


@settings(max_examples=60, deadline=None)
@given(point_sets(2, 8))
def test_hermite_spline_interpolates_points_and_tangents(pt):
    points, tangents = pt
    s = sl.HermiteSpline(points, tangents)
    knots = np.arange(len(points), dtype=float)
    scale = 1 + np.abs(points).max() + np.abs(tangents).max()
    np.testing.assert_allclose(s(knots), points, atol=1e-12 * scale)
    np.testing.assert_allclose(s.derivative()(knots), tangents, atol=1e-12 * scale)
    # both one-sided limits at every interior joint agree (C1 by construction)
    eps = 1e-7
    for i in range(1, len(points) - 1):
        left = (s(i - eps) - s(i - 2 * eps)) / eps
        right = (s(i + 2 * eps) - s(i + eps)) / eps
        np.testing.assert_allclose(left, right, atol=1e-4 * scale)


@settings(max_examples=40, deadline=None)
@given(point_sets(2, 6), st.integers(0, 2**31 - 1))
def test_hermite_spline_affine_invariance(pt, seed):
    """Q(A p + b, A r) = A Q(p, r) + b: tangents take the linear part only."""
    points, tangents = pt
    dim = points.shape[1]
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(dim, dim))
    b = rng.normal(size=dim)
    t = np.linspace(0, len(points) - 1, 23)
    moved = sl.HermiteSpline(points @ a.T + b, tangents @ a.T)
    scale = (1 + np.abs(points).max() + np.abs(tangents).max()) * (1 + np.abs(a).max())
    np.testing.assert_allclose(moved(t), sl.HermiteSpline(points, tangents)(t) @ a.T + b,
                               atol=1e-11 * scale)


def test_hermite_by_hand():
    # blending functions at t = 1/2: H0 = H1 = 1/2, H2 = 1/8, H3 = -1/8 (2t^3-3t^2+1, ...)
    h = sl.Hermite([0.0, 0.0], [4.0, 2.0], [8.0, 0.0], [0.0, 8.0])
    np.testing.assert_allclose(h(0.5), 0.5 * np.array([0, 0]) + 0.5 * np.array([4, 2])
                               + np.array([8, 0]) / 8 - np.array([0, 8]) / 8)


def test_hermite_attributes_and_geometry():
    h = sl.Hermite([0, 1], [2, 3], [4, 5], [6, 7])
    np.testing.assert_array_equal(h.geometry, [[0, 1], [2, 3], [4, 5], [6, 7]])
    np.testing.assert_array_equal(h.p0, [0, 1])
    np.testing.assert_array_equal(h.p1, [2, 3])
    np.testing.assert_array_equal(h.v0, [4, 5])
    np.testing.assert_array_equal(h.v1, [6, 7])
    assert h.domain == (0.0, 1.0) and h.dim == 2
    with pytest.raises(AttributeError):
        h.p0 = [1, 1]
    with pytest.raises(ValueError):
        h.geometry[0, 0] = 5.0  # read-only
    # the coefficients are M_H·G: the matrix form ([CAD] Eq. 2.39)
    np.testing.assert_allclose(h.coefficients[0], sl.basis.HERMITE @ h.geometry)


def test_hermite_derivative_matrix_form():
    """Q'(t) = T·M'·G with the basis' derivative matrix ([CAD] Eq. 2.42)."""
    h = sl.Hermite([1.0, -2.0, 0.5], [3.0, 1.0, 2.0], [0.0, 4.0, -1.0], [2.0, -3.0, 1.0])
    t = np.linspace(0, 1, 9)
    expected = sl.basis.power_basis(3, t) @ sl.basis.HERMITE_DERIVATIVE @ h.geometry
    np.testing.assert_allclose(h.derivative()(t), expected, atol=1e-13)


def test_hermite_spline_attributes():
    pts = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]])
    tan = np.array([[1.0, 0.0], [1.0, 1.0], [0.0, -1.0]])
    s = sl.HermiteSpline(pts, tan)
    np.testing.assert_array_equal(s.points, pts)
    np.testing.assert_array_equal(s.tangents, tan)
    assert s.n_segments == 2 and s.degree == 3
    assert isinstance(sl.Hermite([0], [1], [0], [0]), sl.HermiteSpline)


def test_hermite_spline_to_bezier_is_the_conversion_of_each_segment():
    """Segment i of a Hermite spline is the cubic Bézier P_i, P_i + R_i/3, P_{i+1} -
    R_{i+1}/3, P_{i+1} (the Hermite-to-Bézier conversion, lesson 04)."""
    pts = np.array([[0.0, 0], [1, 1], [3, 0], [4, 2]])
    tan = np.array([[1.0, 0], [1, 1], [0, -1], [2, 0]])
    pieces = sl.HermiteSpline(pts, tan).to_bezier()
    assert len(pieces) == 3 and all(type(b) is sl.Bezier for b in pieces)
    for i, b in enumerate(pieces):
        want = [pts[i], pts[i] + tan[i] / 3, pts[i + 1] - tan[i + 1] / 3, pts[i + 1]]
        np.testing.assert_allclose(b.control_points, want, atol=1e-14)
