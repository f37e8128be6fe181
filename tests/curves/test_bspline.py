"""BSpline against scipy.interpolate.BSpline, de Boor, knot insertion and basis properties."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline as ScipyBSpline

import splinelab as sl


def random_spline(seed, degree, n_extra, repeated, dim=3):
    rng = np.random.default_rng(seed)
    n = degree + 1 + n_extra
    if repeated:
        knots = np.sort(rng.integers(0, 5, n + degree + 1).astype(float))
    else:
        knots = np.sort(rng.random(n + degree + 1))
    if not knots[degree] < knots[n]:
        knots[n:] += 1.0
    return knots, rng.normal(size=(n, dim)), rng


def interior_params(knots, degree, n, rng, m=200):
    lo, hi = knots[degree], knots[n]
    inner = knots[(knots >= lo) & (knots < hi)]
    return np.concatenate([rng.uniform(lo, hi, m), inner])


spline_args = dict(
    seed=st.integers(0, 2**32 - 1),
    degree=st.integers(0, 5),
    n_extra=st.integers(0, 8),
    repeated=st.booleans(),
)


@settings(max_examples=150, deadline=None)
@given(**spline_args)
def test_matches_scipy_values_and_derivatives(seed, degree, n_extra, repeated):
    knots, cp, rng = random_spline(seed, degree, n_extra, repeated)
    ours, ref = sl.BSpline(knots, cp, degree), ScipyBSpline(knots, cp, degree)
    t = interior_params(knots, degree, cp.shape[0], rng)
    scale = max(1.0, np.abs(cp).max())
    np.testing.assert_allclose(ours(t), ref(t), atol=1e-12 * scale, rtol=0)
    np.testing.assert_allclose(ours.de_boor(t), ref(t), atol=1e-12 * scale, rtol=0)
    for nu in range(1, degree + 1):
        want = ref(t, nu=nu)
        tol = 1e-12 * max(1.0, np.abs(want).max())
        np.testing.assert_allclose(ours.derivative(nu)(t), want, atol=tol, rtol=0)


@settings(max_examples=100, deadline=None)
@given(**spline_args, where=st.floats(0, 1))
def test_knot_insertion_reproduces_the_curve(seed, degree, n_extra, repeated, where):
    knots, cp, rng = random_spline(seed, degree, n_extra, repeated, dim=2)
    curve = sl.BSpline(knots, cp, degree)
    lo, hi = curve.domain
    x = lo + where * (hi - lo)
    room = degree - curve.multiplicity(x) if lo < x < hi else 0
    if degree == 0 or room <= 0:
        return
    refined = curve.insert_knot(x, times=room)
    assert refined.n_ctrl == curve.n_ctrl + room
    assert refined.multiplicity(x) == curve.multiplicity(x) + room
    t = interior_params(knots, degree, cp.shape[0], rng)
    np.testing.assert_allclose(refined(t), curve(t), atol=1e-12 * max(1, np.abs(cp).max()))
    assert curve.n_ctrl == cp.shape[0]  # the original is untouched


def test_degree_0_knot_insertion_splits_a_constant_piece():
    # N_{i,0} is the indicator of [u_i, u_{i+1}): a new knot inside span i repeats P_i
    curve = sl.BSpline([0.0, 1.0, 2.0, 3.0], [[0.0], [1.0], [2.0]], 0)
    refined = curve.insert_knot(1.5)
    np.testing.assert_array_equal(refined.knots, [0, 1, 1.5, 2, 3])
    np.testing.assert_array_equal(refined.control_points[:, 0], [0, 1, 1, 2])
    t = np.linspace(0, 3, 61)
    np.testing.assert_array_equal(refined(t), curve(t))
    with pytest.raises(ValueError, match="multiplicity"):
        refined.insert_knot(1.5)
    assert len(curve.to_bezier()) == 3


def test_knot_insertion_matches_the_hand_computed_case():
    # uniform cubic, insert t = 3.5 into span [3, 4): a_i = (3.5 - u_i) / 3 for i = 1, 2, 3
    pts = np.array([[0.0, 0], [1, 2], [3, 3], [4, 0], [6, 1]])
    curve = sl.BSpline.uniform(pts, 3)
    refined = curve.insert_knot(3.5)
    a = (3.5 - np.array([1.0, 2.0, 3.0])) / 3
    expected_mid = (1 - a)[:, None] * pts[0:3] + a[:, None] * pts[1:4]
    np.testing.assert_allclose(refined.control_points[1:4], expected_mid)
    np.testing.assert_allclose(refined.control_points[[0, 4, 5]], pts[[0, 3, 4]])


@settings(max_examples=100, deadline=None)
@given(**spline_args)
def test_basis_partition_of_unity_and_local_convex_hull(seed, degree, n_extra, repeated):
    knots, cp, rng = random_spline(seed, degree, n_extra, repeated, dim=2)
    curve = sl.BSpline(knots, cp, degree)
    t = interior_params(knots, degree, cp.shape[0], rng)
    basis = curve.basis(t)
    assert np.all(basis >= -1e-15)
    np.testing.assert_allclose(basis.sum(axis=1), 1.0, atol=1e-13)
    # at most degree + 1 consecutive basis functions are nonzero (local support)
    for row in basis:
        nz = np.flatnonzero(row > 0)
        assert nz.size <= degree + 1 and (nz.size == 0 or nz[-1] - nz[0] <= degree)
    np.testing.assert_allclose(basis @ cp, curve(t), atol=1e-12 * max(1, np.abs(cp).max()))


@settings(max_examples=60, deadline=None)
@given(**spline_args)
def test_affine_invariance(seed, degree, n_extra, repeated):
    knots, cp, rng = random_spline(seed, degree, n_extra, repeated)
    a, b = rng.normal(size=(3, 3)), rng.normal(size=3)
    t = interior_params(knots, degree, cp.shape[0], rng, m=50)
    moved = sl.BSpline(knots, cp @ a.T + b, degree)
    np.testing.assert_allclose(moved(t), sl.BSpline(knots, cp, degree)(t) @ a.T + b,
                               atol=1e-11 * max(1, np.abs(cp).max()))


def test_clamped_interpolates_ends_and_end_tangents():
    rng = np.random.default_rng(4)
    pts = rng.normal(size=(7, 3))
    for p in range(1, 6):
        curve = sl.BSpline.clamped(pts, p)
        assert curve.domain == (0.0, 1.0)
        np.testing.assert_allclose(curve(0.0), pts[0], atol=1e-14)
        np.testing.assert_allclose(curve(1.0), pts[-1], atol=1e-14)
        # Q'(0) = p (P1 - P0) / u_{p+1}
        h = curve.knots[p + 1]
        np.testing.assert_allclose(curve.derivative()(0.0), p * (pts[1] - pts[0]) / h,
                                   atol=1e-12)


def test_uniform_cubic_matches_the_basis_matrix():
    rng = np.random.default_rng(5)
    pts = rng.normal(size=(6, 2))
    curve = sl.BSpline.uniform(pts, 3)
    assert curve.domain == (3.0, 6.0)
    s = np.linspace(0, 1, 11)
    for seg in range(3):
        want = sl.basis.blending(sl.basis.BSPLINE, s) @ pts[seg:seg + 4]
        np.testing.assert_allclose(curve(seg + 3 + s), want, atol=1e-13)


def test_multiplicity_lowers_continuity():
    knots = np.array([0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 3], dtype=float)
    pts = np.random.default_rng(6).normal(size=(7, 2))
    curve = sl.BSpline(knots, pts, 3)
    assert curve.continuity_at(1.0) == 2 and curve.continuity_at(2.0) == 1
    eps = 1e-7
    d2 = curve.derivative(2)
    jump1 = np.abs(d2(1 + eps) - d2(1 - eps)).max()
    jump2 = np.abs(d2(2 + eps) - d2(2 - eps)).max()
    assert jump1 < 1e-5 < jump2  # C2 at the simple knot, only C1 at the double one


def test_periodic_closes_smoothly():
    pts = np.array([[1.0, 0], [0, 1], [-1, 0], [0, -1], [0.5, -0.5]])
    curve = sl.BSpline.periodic(pts, 3)
    lo, hi = curve.domain
    for nu in range(3):
        d = curve.derivative(nu)
        np.testing.assert_allclose(d(lo), d(hi), atol=1e-12)


def test_uniform_and_random_knots_locate_spans_alike():
    # the fast path must give the same result with breakpoint lookups of both kinds
    rng = np.random.default_rng(7)
    pts = rng.normal(size=(40, 3))
    uni = sl.BSpline.clamped(pts, 3)
    knots = np.r_[[0.0] * 4, np.sort(rng.random(36)), [1.0] * 4]
    rnd = sl.BSpline(knots, pts, 3)
    t = rng.random(5000)
    for c in (uni, rnd):
        ref = ScipyBSpline(c.knots, pts, 3)(t)
        np.testing.assert_allclose(c(t), ref, atol=1e-12)


@pytest.mark.parametrize(
    "args, match",
    [
        (([0, 1, 2], [[0, 0], [1, 1]], 3), "control points"),
        (([0, 1, 2, 3, 4], [[0, 0], [1, 1]], 1), "knots must have"),
        (([0, 2, 1, 3], [[0, 0], [1, 1]], 1), "nondecreasing"),
        (([0, 0, 0, 0], [[0, 0], [1, 1]], 1), "empty domain"),
        (([0, 1, np.nan, 3], [[0, 0], [1, 1]], 1), "knots"),
        (([0, 1, 2, 3], [[0, 0], [1, np.nan]], 1), "control_points"),
        (([0, 1, 2, 3], [[0, 0], [1, 1]], 1.5), "degree"),
        (([0, 1, 2, 3], [[0, 0], [1, 1]], -1), "degree"),
    ],
)
def test_bad_input(args, match):
    with pytest.raises((ValueError, TypeError), match=match):
        sl.BSpline(*args)


def test_domain_and_insertion_errors():
    curve = sl.BSpline.uniform(np.eye(4), 3)
    with pytest.raises(ValueError, match="domain"):
        curve(2.5)
    with pytest.raises(ValueError, match="NaN"):
        curve(np.nan)
    with pytest.raises(ValueError, match="outside the domain"):
        curve.insert_knot(10.0)
    with pytest.raises(ValueError, match="multiplicity"):
        curve.insert_knot(3.5, times=4)
    assert sl.BSpline(curve.knots, curve.control_points, 3, extrapolate=True)(2.5).shape == (4,)


@settings(max_examples=80, deadline=None)
@given(**spline_args)
def test_to_bezier_reproduces_every_span(seed, degree, n_extra, repeated):
    knots, cp, rng = random_spline(seed, degree, n_extra, repeated, dim=2)
    curve = sl.BSpline(knots, cp, degree)
    pieces = curve.to_bezier()
    spans = [(a, b) for a, b in zip(knots[degree:cp.shape[0]], knots[degree + 1:cp.shape[0] + 1])
             if a < b]
    assert len(pieces) == len(spans)
    s = np.linspace(0, 1, 11)[:-1]  # half-open: the curve may jump at a knot of multiplicity p+1
    scale = max(1.0, np.abs(cp).max())
    for piece, (a, b) in zip(pieces, spans):
        assert isinstance(piece, sl.Bezier) and piece.degree == degree
        assert piece.domain == (0.0, 1.0)
        np.testing.assert_allclose(piece(s), curve(a + (b - a) * s), atol=1e-11 * scale)


def test_bezier_is_the_single_span_case():
    # k = n + 1: a clamped B-spline with no interior knots is the Bézier curve of its points
    pts = np.random.default_rng(8).normal(size=(5, 3))
    curve = sl.BSpline.clamped(pts, 4)
    t = np.linspace(0, 1, 50)
    np.testing.assert_allclose(curve(t), sl.Bezier(pts)(t), atol=1e-13)
    (only,) = curve.to_bezier()
    np.testing.assert_allclose(only.control_points, pts, atol=1e-14)
