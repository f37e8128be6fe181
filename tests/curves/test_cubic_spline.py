"""CubicSpline against scipy.interpolate.CubicSpline, C2 joints, the tridiagonal solvers."""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import splinelab as sl
from splinelab._banded import solve_cyclic, solve_tridiagonal

coord = st.floats(-100, 100, allow_nan=False, allow_infinity=False)


def points(n_min=2, n_max=12):
    return st.tuples(st.integers(n_min, n_max), st.integers(1, 3)).flatmap(
        lambda shape: arrays(float, shape, elements=coord))


def _scale(p):
    return 1.0 + np.abs(p).max()


@settings(max_examples=60, deadline=None)
@given(points(2, 12))
def test_natural_matches_scipy(p):
    from scipy.interpolate import CubicSpline

    n = len(p)
    ours = sl.CubicSpline(p, "natural")
    ref = CubicSpline(np.arange(n, dtype=float), p, bc_type="natural")
    t = np.linspace(0, n - 1, 9 * n)
    for nu in range(4):
        np.testing.assert_allclose(ours.derivative(nu)(t), ref(t, nu), atol=1e-10 * _scale(p))


@settings(max_examples=60, deadline=None)
@given(points(2, 12), st.integers(0, 2**31 - 1))
def test_clamped_matches_scipy(p, seed):
    from scipy.interpolate import CubicSpline

    n, dim = p.shape
    ends = np.random.default_rng(seed).normal(scale=10, size=(2, dim))
    ours = sl.CubicSpline(p, "clamped", end_tangents=ends)
    ref = CubicSpline(np.arange(n, dtype=float), p, bc_type=((1, ends[0]), (1, ends[1])))
    t = np.linspace(0, n - 1, 9 * n)
    for nu in range(3):
        np.testing.assert_allclose(ours.derivative(nu)(t), ref(t, nu),
                                   atol=1e-10 * (_scale(p) + np.abs(ends).max()))


@settings(max_examples=60, deadline=None)
@given(points(3, 12))
def test_closed_matches_scipy_periodic(p):
    from scipy.interpolate import CubicSpline

    n = len(p)
    if np.array_equal(p[0], p[-1]):
        p = p.copy()
        p[-1] += 1.0
    ours = sl.CubicSpline(p, "closed")
    ref = CubicSpline(np.arange(n + 1, dtype=float), np.vstack([p, p[:1]]), bc_type="periodic")
    assert ours.domain == (0.0, float(n))
    t = np.linspace(0, n, 9 * n)
    for nu in range(3):
        np.testing.assert_allclose(ours.derivative(nu)(t), ref(t, nu), atol=1e-10 * _scale(p))


@settings(max_examples=60, deadline=None)
@given(points(3, 12), st.sampled_from(["natural", "clamped", "closed"]))
def test_c2_at_every_joint(p, bc):
    """Left and right limits of Q, Q', Q'' agree at every joint (one-sided, numerically)."""
    if bc == "closed" and np.array_equal(p[0], p[-1]):
        return
    ends = np.ones((2, p.shape[1])) if bc == "clamped" else None
    s = sl.CubicSpline(p, bc, end_tangents=ends)
    n_joints = s.n_segments - 1
    scale = _scale(p)
    for i in range(1, n_joints + 1):
        # each segment's own polynomial at its end (left) vs the next one's start (right)
        for nu in range(3):
            d = s.derivative(nu)
            left = d.coefficients[i - 1]  # local s = 1 of segment i-1
            left_value = np.sum(left * (1.0 ** np.arange(left.shape[0] - 1, -1, -1))[:, None],
                                axis=0)
            right_value = d.coefficients[i][-1]  # local s = 0 of segment i
            np.testing.assert_allclose(left_value, right_value, atol=1e-9 * scale)
            # and as limits of evaluation from both sides
            np.testing.assert_allclose(d(i - 1e-9), d(i + 1e-9), atol=1e-6 * scale)
    if bc == "closed":  # the closing joint at t = n meets t = 0
        for nu in range(3):
            d = s.derivative(nu)
            np.testing.assert_allclose(d(s.domain[1]), d(0.0), atol=1e-9 * scale)


@settings(max_examples=40, deadline=None)
@given(points(2, 10))
def test_interpolates_points_and_notes_system(p):
    s = sl.CubicSpline(p)
    np.testing.assert_allclose(s(np.arange(len(p), dtype=float)), p, atol=1e-12 * _scale(p))
    r = s.tangents
    # interior rows: R_{i-1} + 4R_i + R_{i+1} = 3(P_{i+1} - P_{i-1})   ([CAD] Eq. 2.45)
    np.testing.assert_allclose(r[:-2] + 4 * r[1:-1] + r[2:], 3 * (p[2:] - p[:-2]),
                               atol=1e-10 * _scale(p))
    # natural ends: Q''(0) = 0 and Q''(n-1) = 0
    d2 = s.derivative(2)
    np.testing.assert_allclose(d2(np.array([0.0, len(p) - 1.0])), 0.0, atol=1e-10 * _scale(p))


def test_eq_2_45_by_hand():
    """Three points, clamped: R_1 = (3(P_2 - P_0) - R_0 - R_2)/4 ([CAD] Eq. 2.45)."""
    p = np.array([[0.0, 0.0], [1.0, 2.0], [4.0, 1.0]])
    ends = np.array([[1.0, 0.0], [0.0, -1.0]])
    s = sl.CubicSpline(p, "clamped", ends)
    np.testing.assert_allclose(s.tangents[1], (3 * (p[2] - p[0]) - ends[0] - ends[1]) / 4)
    np.testing.assert_allclose(s.tangents[[0, 2]], ends)


def test_two_point_natural_is_the_chord():
    s = sl.CubicSpline([[0.0, 0.0], [2.0, 4.0]])
    t = np.linspace(0, 1, 5)
    np.testing.assert_allclose(s(t), np.column_stack([2 * t, 4 * t]), atol=1e-14)


@settings(max_examples=40, deadline=None)
@given(points(3, 8), st.integers(0, 2**31 - 1), st.sampled_from(["natural", "closed"]))
def test_affine_invariance(p, seed, bc):
    if bc == "closed" and np.array_equal(p[0], p[-1]):
        return
    dim = p.shape[1]
    rng = np.random.default_rng(seed)
    a, b = rng.normal(size=(dim, dim)), rng.normal(size=dim)
    q = p @ a.T + b
    assume(not (bc == "closed" and np.array_equal(q[0], q[-1])))
    s = sl.CubicSpline(p, bc)
    t = np.linspace(*s.domain, 31)
    moved = sl.CubicSpline(q, bc)
    np.testing.assert_allclose(moved(t), s(t) @ a.T + b,
                               atol=1e-10 * _scale(p) * (1 + np.abs(a).max() + np.abs(b).max()))


def test_attributes():
    p = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]])
    ends = np.array([[1.0, 0.0], [1.0, 0.0]])
    s = sl.CubicSpline(p, bc="clamped", end_tangents=ends)
    assert s.bc == "clamped" and not s.closed
    np.testing.assert_array_equal(s.points, p)
    np.testing.assert_array_equal(s.end_tangents, ends)
    assert s.tangents.shape == p.shape and not s.tangents.flags.writeable
    assert isinstance(s, sl.HermiteSpline)
    c = sl.CubicSpline(p, bc="closed")
    assert c.closed and c.end_tangents is None and c.n_segments == 4
    np.testing.assert_allclose(c(4.0), p[0], atol=1e-14)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 30), st.integers(1, 3), st.integers(0, 2**31 - 1))
def test_thomas_matches_dense_solve(n, k, seed):
    rng = np.random.default_rng(seed)
    lo, up = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
    diag = 2.5 + rng.uniform(0, 1, n)  # diagonally dominant
    rhs = rng.normal(size=(n, k))
    dense = np.diag(diag) + np.diag(lo[1:], -1) + np.diag(up[:-1], 1)
    np.testing.assert_allclose(solve_tridiagonal(lo, diag, up, rhs),
                               np.linalg.solve(dense, rhs), atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(st.integers(3, 30), st.integers(0, 2**31 - 1))
def test_cyclic_matches_dense_solve(n, seed):
    rng = np.random.default_rng(seed)
    lo, up = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
    diag = 2.5 + rng.uniform(0, 1, n)
    rhs = rng.normal(size=(n, 2))
    dense = np.diag(diag) + np.diag(lo[1:], -1) + np.diag(up[:-1], 1)
    dense[0, -1], dense[-1, 0] = lo[0], up[-1]
    np.testing.assert_allclose(solve_cyclic(lo, diag, up, rhs), np.linalg.solve(dense, rhs),
                               atol=1e-12)
    np.testing.assert_allclose(solve_cyclic(lo, diag, up, rhs[:, 0]),
                               np.linalg.solve(dense, rhs[:, 0]), atol=1e-12)


def test_large_spline_is_linear_time_and_accurate():
    from scipy.interpolate import CubicSpline

    rng = np.random.default_rng(7)
    p = np.cumsum(rng.normal(size=(20000, 2)), axis=0)
    s = sl.CubicSpline(p)
    ref = CubicSpline(np.arange(len(p), dtype=float), p, bc_type="natural")
    t = rng.uniform(0, len(p) - 1, 5000)
    np.testing.assert_allclose(s(t), ref(t), atol=1e-8 * np.abs(p).max())


@pytest.mark.parametrize("bc", ["natural", "closed", "clamped"])
def test_bc_is_case_sensitive_and_known(bc):
    kwargs = {"end_tangents": [[1, 0], [0, 1]]} if bc == "clamped" else {}
    assert sl.CubicSpline([[0, 0], [1, 0], [1, 1]], bc, **kwargs).bc == bc
    with pytest.raises(ValueError, match="bc"):
        sl.CubicSpline([[0, 0], [1, 0], [1, 1]], bc.upper(), **kwargs)
