"""splinelab.fit: interpolation, least squares and smoothing against scipy, the normal
equations, an independent dense solver, property tests and bad input."""

import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import make_interp_spline, make_lsq_spline

import splinelab as sl
import splinelab.fit as fit

T = np.linspace(0.0, 1.0, 301)


def data(seed, n=12, dim=2):
    """A random walk: distinct consecutive points, uneven spacing."""
    rng = np.random.default_rng(seed)
    return np.cumsum(rng.uniform(0.2, 1.0, size=(n, 1)) * rng.normal(size=(n, dim)), axis=0)


# ------------------------------------------------------------------ parametrizations, knots
def test_parameters_by_hand():
    q = np.array([[0, 0], [3, 4], [3, 5], [3, 14.0]])  # chords 5, 1, 9
    assert np.allclose(fit.parameters(q, "uniform"), [0, 1 / 3, 2 / 3, 1])
    assert np.allclose(fit.parameters(q, "chordal"), [0, 5 / 15, 6 / 15, 1])
    s = np.sqrt([5, 1, 9])
    assert np.allclose(fit.parameters(q, "centripetal"), np.r_[0, np.cumsum(s)] / s.sum())


def test_averaging_knots_by_hand():
    u = np.array([0, 0.1, 0.3, 0.6, 0.8, 1.0])  # n = 5, p = 3: interior u_4, u_5
    kv = fit.averaging_knots(u, 3)
    assert np.allclose(kv, [0, 0, 0, 0, (0.1 + 0.3 + 0.6) / 3, (0.3 + 0.6 + 0.8) / 3, 1, 1, 1, 1])
    assert np.array_equal(fit.averaging_knots(u, 1), np.r_[0, u, 1])  # degree 1: the params


def test_approximation_knots_by_hand():
    u = np.linspace(0, 1, 11)  # m = 10, n = 5, p = 2: d = 11/4, j = 1, 2, 3
    kv = fit.approximation_knots(u, 6, 2)
    d = 11 / 4
    want = []
    for j in (1, 2, 3):
        i = int(j * d)
        a = j * d - i
        want.append((1 - a) * u[i - 1] + a * u[i])
    assert np.allclose(kv, [0, 0, 0, *want, 1, 1, 1])
    assert kv.size == 6 + 2 + 1


@pytest.mark.parametrize("n_ctrl", [4, 5, 7, 11, 20])
def test_every_approximation_span_holds_a_parameter(n_ctrl):
    u = fit.parameters(data(3, n=20), "chordal")
    kv = fit.approximation_knots(u, n_ctrl, 3)
    for a, b in zip(kv[3:n_ctrl], kv[4:n_ctrl + 1], strict=True):
        assert a < b and np.any((u >= a) & (u <= b))


# ------------------------------------------------------------------ interpolation
@pytest.mark.parametrize("parametrization", fit.PARAMETRIZATIONS)
@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5])
def test_interpolation_matches_scipy_on_the_same_knots(parametrization, degree):
    q = data(degree, n=14, dim=3)
    curve = fit.interpolate(q, degree, parametrization=parametrization)
    u = fit.parameters(q, parametrization)
    ref = make_interp_spline(u, q, k=degree, t=curve.knots)
    assert isinstance(curve, sl.BSpline) and curve.degree == degree
    assert np.allclose(curve(T), ref(T), atol=1e-10, rtol=0)
    assert np.allclose(curve.control_points, ref.c, atol=1e-10, rtol=0)
    assert np.allclose(curve(u), q, atol=1e-12)  # passes through every point


def test_interpolation_with_scipys_not_a_knot_knots():
    q = data(7, n=10)
    u = fit.parameters(q)
    ref = make_interp_spline(u, q, k=3)  # scipy's default knots
    curve = fit.interpolate(q, 3, params=u, knots=ref.t)
    assert np.allclose(curve(T), ref(T), atol=1e-10, rtol=0)


@pytest.mark.parametrize("degree", [2, 3, 4, 5])
def test_interpolation_matrix_is_banded_with_semibandwidth_below_degree(degree):
    q = data(11, n=25)
    u = fit.parameters(q)
    n_mat = fit.collocation_matrix(u, fit.averaging_knots(u, degree), degree)
    lo, up = fit.bandwidth(n_mat, fit.BAND_RTOL)
    assert lo <= degree - 1 and up <= degree - 1
    # the band really carries the matrix: what lies outside it is rounding noise
    i, j = np.indices(n_mat.shape)
    assert np.abs(n_mat[(i - j > lo) | (j - i > up)]).max(initial=0) < 1e-13


def test_bandwidth_counts_diagonals():
    a = np.diag([1.0, 2, 3, 4]) + np.diag([5.0, 6], k=-2) + np.diag([1.0, 1, 1], k=1)
    assert fit.bandwidth(a) == (2, 1)
    assert fit.bandwidth(np.eye(3)) == (0, 0)


@pytest.mark.parametrize("lower,upper", [(0, 0), (1, 1), (2, 1), (1, 3)])
def test_solve_banded_matches_dense_solve(lower, upper):
    rng = np.random.default_rng(lower * 10 + upper)
    n = 12
    i, j = np.indices((n, n))
    a = np.where((i - j <= lower) & (j - i <= upper), rng.uniform(-1, 1, (n, n)), 0.0)
    a += np.diag(np.full(n, 4.0))  # diagonally dominant: no pivoting needed
    b = rng.normal(size=(n, 3))
    assert np.allclose(fit.solve_banded(a, b, lower, upper), np.linalg.solve(a, b), atol=1e-12)
    assert fit.solve_banded(a, b[:, 0], lower, upper).shape == (n,)


def test_interpolation_never_builds_the_dense_matrix(monkeypatch):
    def dense(*args, **kwargs):
        raise AssertionError("dense collocation matrix built")

    monkeypatch.setattr(fit, "collocation_matrix", dense)
    monkeypatch.setattr(fit, "bspline_basis", dense)
    q = data(12, n=2000)
    curve = fit.interpolate(q, 3)
    u = fit.parameters(q)
    assert np.allclose(curve(u[::97]), q[::97], atol=1e-9)


def test_solve_banded_pivots_and_reports_a_singular_matrix():
    # a zero on the diagonal is no obstacle (dense up to 128 unknowns, band LU with partial
    # pivoting above, where cyclic reduction's residual fails); a singular matrix is
    assert fit.solve_banded(np.array([[0.0, 1], [2, 0]]), [1.0, 4.0], 1, 1).tolist() == [2, 1]
    n = 301
    swap = np.diag(np.ones(n - 1), 1) + np.diag(np.ones(n - 1), -1)   # zero diagonal
    swap[-1, -1] = 1.0                                                # odd n: nonsingular
    b = np.random.default_rng(3).normal(size=(n, 2))
    assert np.abs(swap @ fit.solve_banded(swap, b, 1, 1) - b).max() < 1e-12
    with pytest.raises(ValueError, match="pivot"):
        fit.solve_banded(np.array([[1.0, 1], [1, 1]]), np.ones(2), 1, 1)
    with pytest.raises(ValueError, match="pivot"):
        fit.solve_banded(np.ones((200, 200)), np.ones(200), 1, 1)   # tridiagonal ones: singular


def _band_system(n, lower, upper, seed):
    rng = np.random.default_rng(seed)
    band = rng.uniform(-1, 1, (n, lower + upper + 1))
    band[:, lower] += 4.0                                     # diagonally dominant
    a = np.zeros((n, n))
    for i in range(n):
        for d in range(lower + upper + 1):
            if 0 <= i - lower + d < n:
                a[i, i - lower + d] = band[i, d]
    return band, a, rng.normal(size=(n, 3))


@pytest.mark.parametrize("n", [37, 65, 200, 1025])
@pytest.mark.parametrize("lower,upper", [(1, 1), (3, 3), (2, 4), (0, 2), (3, 0)])
def test_cyclic_reduction_matches_a_dense_solve(n, lower, upper):
    # 37 and 65 are solved densely, 200 and 1025 by levels of cyclic reduction (odd and
    # even block counts, padded last blocks)
    from splinelab._banded import solve_band

    band, a, b = _band_system(n, lower, upper, lower * 10 + upper + n)
    want = np.linalg.solve(a, b)
    assert np.abs(solve_band(band, b, lower, upper) - want).max() < 1e-12


def test_the_pivoting_fallback_matches_a_dense_solve():
    from splinelab._banded import _solve_pivoting

    band, a, b = _band_system(90, 2, 3, 5)
    values = np.array(band.T)
    for d in range(2):
        values[d, :2 - d] = 0.0
    for d in range(3, 6):
        values[d, 90 - d + 2:] = 0.0
    x = _solve_pivoting(values, np.arange(90) - 2, b, 2, 3)
    assert np.abs(x - np.linalg.solve(a, b)).max() < 1e-12


def _staircase_system(n, width, shifts, seed, zero_ends=True):
    """Random staircase rows (row i: values[:, i] at columns first_i ...), diagonally
    dominant, with exact zeros outside the matrix and, like clamped collocation rows, at the
    ends; the dense matrix alongside."""
    rng = np.random.default_rng(seed)
    first = np.arange(n) + rng.choice(shifts, size=n)
    values = rng.uniform(0.1, 1.0, (width, n))
    a = np.zeros((n, n))
    for i in range(n):
        for l in range(width):
            c = first[i] + l
            if not 0 <= c < n or (zero_ends and i in (0, n - 1) and c != i):
                values[l, i] = 0.0
                continue
            if c == i:
                values[l, i] += width
            a[i, c] = values[l, i]
    return values, first, a, rng.normal(size=(n, 3))


@pytest.mark.parametrize("n", [129, 200, 201, 1001])
@pytest.mark.parametrize("width,shifts", [(4, [-1, -2]), (2, [0, -1]), (3, [-1]), (6, [-2, -3])])
def test_staircase_solve_matches_a_dense_solve(n, width, shifts):
    # the band is trimmed to the nonzeros (the zero end rows' entries fall off it), odd and
    # even block counts, a padded last block
    from splinelab._banded import _bandwidth, solve_staircase

    values, first, a, b = _staircase_system(n, width, shifts, n + width)
    lower, upper = _bandwidth(values, first - np.arange(n))
    rows, cols = np.nonzero(a)
    assert (lower, upper) == (max(rows - cols), max(cols - rows))
    assert np.abs(solve_staircase(values, first, b) - np.linalg.solve(a, b)).max() < 1e-12


def test_cubic_interpolation_is_solved_with_blocks_of_two():
    # averaging knots: four nonzeros a row at two offsets, so the trimmed band is (2, 2);
    # the clamped end rows (1, 0, 0, 0) and (0, 0, 0, 1) alone would make it (3, 3)
    from splinelab._banded import _bandwidth

    u = fit.parameters(data(4, n=500), "centripetal")
    values, first = fit._collocation_rows(u, fit.averaging_knots(u, 3), 3, np.empty((4, 500)))
    assert _bandwidth(values, first - np.arange(500)) == (2, 2)


def test_the_fallback_and_the_refinement_paths_match_a_dense_solve(monkeypatch):
    # forced: a backward error no solve can meet sends every solve to the pivoting band LU;
    # a refinement threshold of zero refines every solve once
    from splinelab import _banded

    values, first, a, b = _staircase_system(300, 4, [-1, -2], 7)
    want = np.linalg.solve(a, b)
    calls = []
    pivoting = _banded._solve_pivoting
    monkeypatch.setattr(_banded, "_solve_pivoting", lambda *args: calls.append(1) or
                        pivoting(*args))
    monkeypatch.setattr(_banded, "BACKWARD_TOL", -1.0)
    assert np.abs(_banded.solve_staircase(values, first, b) - want).max() < 1e-12
    assert calls == [1]
    monkeypatch.setattr(_banded, "BACKWARD_TOL", 1e-12)
    monkeypatch.setattr(_banded, "REFINE_TOL", 0.0)
    reduce, levels = _banded._reduce, []
    monkeypatch.setattr(_banded, "_reduce", lambda *args: levels.append(1) or reduce(*args))
    assert np.abs(_banded.solve_staircase(values, first, b) - want).max() < 1e-12
    assert levels == [1, 1] and calls == [1]


def test_the_kept_workspace_does_not_leak_between_solves():
    # the workspace kept from one solve holds its numbers: a smaller, then a larger solve
    # (a new workspace), then the small one again, each against its dense solution
    from splinelab._banded import solve_staircase

    systems = [_staircase_system(n, 4, [-1, -2], n) for n in (2000, 500, 3001, 500)]
    for values, first, a, b in systems:
        assert np.abs(solve_staircase(values, first, b) - np.linalg.solve(a, b)).max() < 1e-11


def test_interpolation_at_10000_points_matches_scipy_to_1e_12():
    # the benchmark's case (benchmarks/bench_fit.py): the same curve as scipy's
    rng = np.random.default_rng(0)
    q = np.cumsum(rng.normal(size=(10000, 3)), axis=0)
    u = fit.parameters(q, "centripetal")
    kv = fit.averaging_knots(u, 3)
    curve = fit.interpolate(q, 3, params=u, knots=kv)
    t = np.linspace(0, 1, 5000)
    assert np.abs(curve(t) - make_interp_spline(u, q, k=3, t=kv)(t)).max() < 1e-12


@pytest.mark.parametrize("degree", [2, 3, 5, 7])
@pytest.mark.parametrize("spread", [0.0, 1.0])
def test_interpolation_at_2000_points_matches_scipy_to_1e_12(degree, spread):
    # cyclic reduction on a large totally positive collocation matrix, also with uneven
    # parameters (lognormal gaps, about three orders of magnitude): the same control points
    # as scipy's pivoting LAPACK solve, relative to their size
    rng = np.random.default_rng(degree)
    gaps = np.exp(spread * rng.normal(size=1999))
    u = np.concatenate([[0.0], np.cumsum(gaps)]) / gaps.sum()
    u[-1] = 1.0
    q = np.cumsum(rng.normal(size=(2000, 3)), axis=0)
    kv = fit.averaging_knots(u, degree)
    curve = fit.interpolate(q, degree, params=u, knots=kv)
    ref = make_interp_spline(u, q, k=degree, t=kv)
    scale = np.abs(ref.c).max()
    assert np.abs(curve.control_points - ref.c).max() < 1e-12 * scale
    assert np.abs(curve(u) - q).max() < 1e-12 * np.abs(q).max()


# ------------------------------------------------------------------ least squares
@pytest.mark.parametrize("degree", [1, 2, 3, 4])
@pytest.mark.parametrize("n_ctrl", [6, 9, 15])
def test_free_end_least_squares_matches_make_lsq_spline(degree, n_ctrl):
    q = data(n_ctrl + degree, n=30, dim=2)
    u = fit.parameters(q)
    curve = fit.least_squares(q, n_ctrl, degree, interpolate_ends=False)
    ref = make_lsq_spline(u, q, fit.approximation_knots(u, n_ctrl, degree), k=degree)
    assert np.allclose(curve(T), ref(T), atol=1e-10, rtol=0)


@pytest.mark.parametrize("ends", [True, False])
def test_least_squares_residual_is_orthogonal_to_the_free_basis_functions(ends):
    q = data(5, n=40, dim=3)
    u = fit.parameters(q, "centripetal")
    curve = fit.least_squares(q, 10, 3, parametrization="centripetal", interpolate_ends=ends)
    n_mat = fit.collocation_matrix(u, curve.knots, 3)
    free = n_mat[:, 1:-1] if ends else n_mat
    residual = q - curve(u)
    assert np.abs(free.T @ residual).max() < 1e-10 * np.abs(q).max()  # normal equations
    if ends:
        assert np.allclose(curve(0.0), q[0]) and np.allclose(curve(1.0), q[-1])
        assert np.abs(n_mat[:, [0]].T @ residual).max() > 1e-6  # the fixed ends are not free


def test_least_squares_equals_an_independent_dense_solve_of_the_normal_equations():
    q = data(9, n=25)
    u = fit.parameters(q)
    curve = fit.least_squares(q, 8, 3)
    n_mat = fit.collocation_matrix(u, curve.knots, 3)
    r = q - np.outer(n_mat[:, 0], q[0]) - np.outer(n_mat[:, -1], q[-1])
    inner = n_mat[:, 1:-1]
    p_inner = np.linalg.solve(inner.T @ inner, inner.T @ r)  # The NURBS Book eq. 9.66
    assert np.allclose(curve.control_points[1:-1], p_inner, atol=1e-10)


def test_error_falls_as_control_points_are_added_and_vanishes_at_interpolation():
    q = data(2, n=60)
    u = fit.parameters(q)
    # nested spaces (each knot vector refines the last): the residual can only fall
    kv = fit.approximation_knots(u, 5, 3)
    rss = []
    for _ in range(3):
        c = fit.least_squares(q, kv.size - 4, 3, knots=kv, interpolate_ends=False)
        rss.append(np.sum(fit.fit_error(c, q, u) ** 2))
        inner = np.unique(kv)
        kv = np.sort(np.r_[kv, (inner[:-1] + inner[1:]) / 2])
    assert np.all(np.diff(rss) < 0) and rss[0] > 1.5 * rss[-1]
    # as many control points as points, on the interpolation knots: least squares interpolates
    full = fit.least_squares(q, 60, 3, knots=fit.averaging_knots(u, 3))
    assert np.allclose(full(u), q, atol=1e-9)
    assert np.allclose(full.control_points, fit.interpolate(q).control_points, atol=1e-9)


# ------------------------------------------------------------------ smoothing
def test_smoothing_with_zero_penalty_is_least_squares():
    q = data(4, n=30)
    for ends in (True, False):
        a = fit.smoothing(q, 10, 0.0, interpolate_ends=ends)
        b = fit.least_squares(q, 10, interpolate_ends=ends)
        assert np.allclose(a.control_points, b.control_points, atol=1e-10)
    # one default for the one concept: both fits fix the ends unless told otherwise
    assert np.allclose(fit.smoothing(q, 10, 0.0).control_points,
                       fit.least_squares(q, 10).control_points, atol=1e-10)
    assert np.array_equal(fit.smoothing(q, 10, 5.0).control_points[[0, -1]], q[[0, -1]])


def test_smoothing_solves_the_penalized_normal_equations():
    q = data(6, n=30)
    u = fit.parameters(q)
    lam = 0.7
    curve = fit.smoothing(q, 12, lam, interpolate_ends=False)
    n_mat = fit.collocation_matrix(u, curve.knots, 3)
    d = fit.difference_matrix(12, 2)
    lhs = (n_mat.T @ n_mat + lam * d.T @ d) @ curve.control_points
    assert np.allclose(lhs, n_mat.T @ q, atol=1e-10)


def test_smoothing_with_fixed_ends_solves_the_inner_normal_equations():
    # P_0 = Q_0, P_n = Q_m; the gradient vanishes for the inner control points only
    q = data(6, n=30)
    u = fit.parameters(q)
    lam = 0.7
    curve = fit.smoothing(q, 12, lam)
    p = curve.control_points
    assert np.array_equal(p[[0, -1]], q[[0, -1]])
    n_mat = fit.collocation_matrix(u, curve.knots, 3)
    d = fit.difference_matrix(12, 2)
    gradient = (n_mat.T @ n_mat + lam * d.T @ d) @ p - n_mat.T @ q
    assert np.abs(gradient[1:-1]).max() < 1e-10
    assert np.abs(gradient[[0, -1]]).max() > 1e-3        # the ends are held, not optimal


def test_a_large_penalty_straightens_the_control_polygon():
    q = data(8, n=30)
    curve = fit.smoothing(q, 10, 1e9)
    second = np.diff(curve.control_points, n=2, axis=0)
    assert np.abs(second).max() < 1e-5 * np.abs(curve.control_points).max()
    rough = fit.smoothing(q, 10, 1e-3)
    assert np.abs(np.diff(rough.control_points, n=2, axis=0)).max() > 1e-2


def test_penalty_trades_roughness_for_residual_monotonically():
    q = data(1, n=40)
    u = fit.parameters(q)
    d = fit.difference_matrix(12, 2)
    res, rough = [], []
    for lam in (0.0, 0.01, 0.1, 1.0, 10.0):
        c = fit.smoothing(q, 12, lam)
        res.append(np.sum(fit.fit_error(c, q, u) ** 2))
        rough.append(np.sum((d @ c.control_points) ** 2))
    assert np.all(np.diff(res) >= -1e-12) and np.all(np.diff(rough) <= 1e-12)


def test_difference_matrix_rows():
    assert np.array_equal(fit.difference_matrix(4, 2), [[1, -2, 1, 0], [0, 1, -2, 1]])
    assert np.array_equal(fit.difference_matrix(3, 1), [[-1, 1, 0], [0, -1, 1]])


# ------------------------------------------------------------------ properties
points_st = st.integers(0, 2**32 - 1)


def random_affine(seed):
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(2, 2)) + 2 * np.eye(2)
    return a, rng.normal(size=2)


@settings(max_examples=40, deadline=None)
@given(seed=points_st, degree=st.integers(1, 4), n_extra=st.integers(0, 10))
def test_interpolation_reproduces_a_spline_in_its_space(seed, degree, n_extra):
    rng = np.random.default_rng(seed)
    n = degree + 1 + n_extra
    u = np.r_[0, np.sort(rng.uniform(0.05, 0.95, n - 2)), 1]
    u = np.unique(u)
    if u.size < degree + 1:
        return
    kv = fit.averaging_knots(u, degree)
    spline = sl.BSpline(kv, rng.normal(size=(u.size, 2)), degree)
    again = fit.interpolate(spline(u), degree, params=u)
    assert np.allclose(again.control_points, spline.control_points, atol=1e-8)


@settings(max_examples=40, deadline=None)
@given(seed=points_st, degree=st.integers(1, 3), n_ctrl=st.integers(4, 9))
def test_least_squares_reproduces_a_spline_in_its_space(seed, degree, n_ctrl):
    rng = np.random.default_rng(seed)
    u = np.linspace(0, 1, 30)
    kv = fit.approximation_knots(u, n_ctrl, degree)
    spline = sl.BSpline(kv, rng.normal(size=(n_ctrl, 3)), degree)
    for ends in (True, False):
        again = fit.least_squares(spline(u), n_ctrl, degree, params=u, interpolate_ends=ends)
        assert np.allclose(again.control_points, spline.control_points, atol=1e-8)


@settings(max_examples=30, deadline=None)
@given(seed=points_st, parametrization=st.sampled_from(["uniform", "centripetal", "chordal"]))
def test_fits_commute_with_rigid_motions_and_scaling(seed, parametrization):
    q = data(seed % 1000, n=15)
    ang = (seed % 628) / 100
    rot = np.array([[np.cos(ang), -np.sin(ang)], [np.sin(ang), np.cos(ang)]])
    a, b = 2.5 * rot, np.array([3.0, -1.0])
    for make in (lambda x: fit.interpolate(x, 3, parametrization=parametrization),
                 lambda x: fit.least_squares(x, 7, 3, parametrization=parametrization),
                 lambda x: fit.smoothing(x, 8, 0.5, parametrization=parametrization)):
        c, moved = make(q), make(q @ a.T + b)
        assert np.allclose(moved.control_points, c.control_points @ a.T + b, atol=1e-9)


@settings(max_examples=30, deadline=None)
@given(seed=points_st)
def test_fits_with_fixed_params_are_affine_invariant(seed):
    """Any affine map (shear too) commutes with the fit once the parameters are fixed: the
    control points are a linear function of the data whose rows sum to one."""
    q = data(seed % 1000, n=15)
    u = fit.parameters(q)
    a, b = random_affine(seed)
    for make in (lambda x: fit.interpolate(x, 3, params=u),
                 lambda x: fit.least_squares(x, 7, 3, params=u),
                 lambda x: fit.least_squares(x, 7, 3, params=u, interpolate_ends=False),
                 lambda x: fit.smoothing(x, 8, 0.5, params=u)):
        c, moved = make(q), make(q @ a.T + b)
        assert np.allclose(moved.control_points, c.control_points @ a.T + b, atol=1e-8)


def test_chordal_parameters_change_under_shear_so_the_fit_is_not_affine_invariant():
    q = data(3, n=12)
    shear = np.array([[1.0, 3.0], [0.0, 1.0]])
    c, moved = fit.interpolate(q), fit.interpolate(q @ shear.T)
    assert not np.allclose(moved.control_points, c.control_points @ shear.T, atol=1e-3)
    u = fit.parameters(q, "uniform")  # uniform parameters do not see the geometry
    assert np.allclose(fit.interpolate(q @ shear.T, params=u).control_points,
                       fit.interpolate(q, params=u).control_points @ shear.T)


# ------------------------------------------------------------------ imports and bad input
def test_fit_imports_numpy_only():
    code = ("import sys, splinelab.fit; "
            "print(sorted(m for m in ('scipy', 'sympy', 'matplotlib') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]"


Q = data(0, n=10)
U = fit.parameters(Q)


@pytest.mark.parametrize("call,exc,match", [
    (lambda: fit.parameters(Q, "arc"), ValueError, "parametrization"),
    (lambda: fit.parameters(Q, 2), ValueError, "parametrization"),
    (lambda: fit.parameters([[0, 0], [0, 0], [1, 1]], "chordal"), ValueError, "coincide"),
    (lambda: fit.parameters([[0, 0]]), ValueError, "points"),
    (lambda: fit.parameters("abc"), TypeError, "points"),
    (lambda: fit.parameters([[0, np.nan], [1, 1]]), ValueError, "points"),
    (lambda: fit.averaging_knots(U, 0), ValueError, "degree"),
    (lambda: fit.averaging_knots(U, 2.0), TypeError, "degree"),
    (lambda: fit.averaging_knots(U[:3], 3), ValueError, "params"),
    (lambda: fit.approximation_knots(U, 11, 3), ValueError, "n_ctrl"),
    (lambda: fit.approximation_knots(U, 3, 3), ValueError, "n_ctrl"),
    (lambda: fit.interpolate(Q, 0), ValueError, "degree"),
    (lambda: fit.interpolate(Q[:3], 3), ValueError, "points"),
    (lambda: fit.interpolate(Q, 3, parametrization="arc"), ValueError, "parametrization"),
    (lambda: fit.interpolate(Q, 3, params=U[::-1]), ValueError, "params"),
    (lambda: fit.interpolate(Q, 3, params=U[:-1]), ValueError, "params"),
    (lambda: fit.interpolate(Q, 3, params=U * 2), ValueError, "params"),
    (lambda: fit.interpolate(Q, 3, knots=np.r_[0, 0, 0, 0, 1, 1, 1, 1]), ValueError, "knots"),
    (lambda: fit.interpolate(Q, 3, knots=np.r_[[0] * 4, np.linspace(.1, .9, 6), [2] * 4]),
     ValueError, "knots"),
    (lambda: fit.interpolate(Q, 3, knots=np.r_[[0] * 4, [.01] * 6, [1] * 4]), ValueError,
     "knots: .*Schoenberg-Whitney"),
    (lambda: fit.solve_banded(np.eye(2), np.ones(3), 1, 1), ValueError, "rhs"),
    (lambda: fit.solve_banded(np.eye(2), np.ones(2), -1, 1), ValueError, "lower"),
    (lambda: fit.least_squares(Q, 11), ValueError, "n_ctrl"),
    (lambda: fit.least_squares(Q, 3), ValueError, "n_ctrl"),
    (lambda: fit.least_squares(Q, 5.5), TypeError, "n_ctrl"),
    (lambda: fit.least_squares(Q, 5, interpolate_ends=1), TypeError, "interpolate_ends"),
    (lambda: fit.least_squares(Q, 5, knots=[0, 0, 0, 0, 1, 1, 1, 1]), ValueError, "knots"),
    (lambda: fit.least_squares(Q, 6, knots=np.r_[[0] * 4, 0.001, 0.002, [1] * 4]),
     ValueError, "knot span"),
    (lambda: fit.smoothing(Q, 5, -1.0), ValueError, "lam"),
    (lambda: fit.smoothing(Q, 5, "big"), TypeError, "lam"),
    (lambda: fit.smoothing(Q, 5, 1.0, order=5), ValueError, "order"),
    (lambda: fit.smoothing(Q, 5, 1.0, order=-1), ValueError, "order"),
    (lambda: fit.smoothing(Q, 50, 1.0), ValueError, "n_ctrl"),
    (lambda: fit.difference_matrix(0), ValueError, "n_ctrl"),
    (lambda: fit.bandwidth(np.eye(2), rtol=-1), ValueError, "rtol"),
    (lambda: fit.solve_banded(np.ones((2, 3)), np.ones(2), 1, 1), ValueError, "square"),
    (lambda: fit.fit_error("curve", Q, U), TypeError, "curve"),
    (lambda: fit.fit_error(fit.interpolate(Q), Q[:, :1], U), ValueError, "points"),
    (lambda: fit.fit_error(fit.interpolate(Q), Q, U[:-1]), ValueError, "params"),
])
def test_bad_input_names_the_argument(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def test_kept_scratch_memory_is_never_shared_or_aliased():
    # an array is out of the pool while borrowed; a result never lives in kept memory: a
    # fit's control points and a basis evaluation stay as they were after later calls
    from splinelab import _workspace
    from splinelab.basis import find_span, nonzero_basis

    a = _workspace.borrow(1000)
    b = _workspace.borrow(1000)
    assert not np.shares_memory(a, b)
    _workspace.give_back(a)
    _workspace.give_back(b)
    c = _workspace.borrow(500)
    assert np.shares_memory(c, a) or np.shares_memory(c, b)
    _workspace.give_back(c)
    big = _workspace.borrow(_workspace.KEEP + 1)
    _workspace.give_back(big)
    assert all(w.size <= _workspace.KEEP for w in _workspace._POOL)
    assert len(_workspace._POOL) <= _workspace.POOL

    rng = np.random.default_rng(3)
    q1, q2 = (np.cumsum(rng.normal(size=(3000, 2)), axis=0) for _ in range(2))
    c1 = fit.interpolate(q1, 3)
    kept = c1.control_points.copy()
    u = np.linspace(0, 1, 2000)
    kv = c1.knots
    n1 = nonzero_basis(kv, 3, u, find_span(kv, 3, u))
    n1_kept = n1.copy()
    fit.interpolate(q2, 3)
    nonzero_basis(kv, 3, u[::-1].copy(), find_span(kv, 3, u[::-1].copy()))
    assert np.array_equal(c1.control_points, kept) and np.array_equal(n1, n1_kept)
    assert fit.fit_error(c1, q1, fit.parameters(q1)).max() < 1e-9
