"""Bezier and RationalBezier against independent references: exact rational de Casteljau,
the `bezier` package, finite differences, power form, scipy quadrature, dense sampling."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

import splinelab as sl
from splinelab import _bernstein as bern

RNG = np.random.default_rng(1234)


def exact_de_casteljau(points, t):
    """Exact rational de Casteljau (integer numerators over powers of two), rounded once."""
    return bern.exact_evaluate(points, t)


def test_exact_reference_against_fractions_directly():
    pts = RNG.uniform(-1, 1, (6, 2))
    for t in (0.0, 0.1, 1 / 3, 0.75, 1.0):
        tt = Fraction(t)
        level = [[Fraction(x) for x in p] for p in pts]
        while len(level) > 1:
            level = [[(1 - tt) * a + tt * b for a, b in zip(p, q, strict=True)]
                     for p, q in zip(level[:-1], level[1:], strict=True)]
        assert np.array_equal(exact_de_casteljau(pts, t)[0], [float(x) for x in level[0]])


def random_curve(degree, dim=2, rng=RNG):
    return sl.Bezier(rng.uniform(-1, 1, (degree + 1, dim)))


# -- evaluation -------------------------------------------------------------------

def test_degree_20_matches_exact_rational_de_casteljau_and_power_form_does_not():
    pts = RNG.uniform(-1, 1, (21, 3))
    curve = sl.Bezier(pts)
    t = np.concatenate([np.linspace(0, 1, 301), RNG.random(200)])
    exact = exact_de_casteljau(pts, t)
    scale = np.abs(pts).max()
    assert np.abs(curve(t) - exact).max() <= 1e-14 * scale
    power = sl.PowerCurve.from_bezier(curve)  # same polynomial, monomial basis
    assert np.abs(power(t) - exact).max() > 1e-11 * scale  # cancellation in the power form


def _fraction_de_casteljau(points, t):
    """Exact de Casteljau on Fraction control points at the exact value of float t."""
    tt = Fraction(float(t))
    level = [list(p) for p in points]
    while len(level) > 1:
        level = [[(1 - tt) * a + tt * b for a, b in zip(p, q, strict=True)]
                 for p, q in zip(level[:-1], level[1:], strict=True)]
    return [float(x) for x in level[0]]


def test_degree_20_derivatives_and_split_pieces_match_exact_rational_arithmetic():
    pts = RNG.uniform(-1, 1, (21, 3))
    curve = sl.Bezier(pts)
    t = np.concatenate([np.linspace(0, 1, 21), RNG.random(20)])
    exact = [[Fraction(float(x)) for x in p] for p in pts]
    for nu in (1, 2, 3):  # exact hodograph: n (P_{j+1} - P_j), applied nu times
        m = len(exact) - 1
        exact = [[m * (b - a) for a, b in zip(p, q, strict=True)]
                 for p, q in zip(exact[:-1], exact[1:], strict=True)]
        want = np.array([_fraction_de_casteljau(exact, x) for x in t])
        got = curve.derivative(nu)(t)
        assert np.abs(got - want).max() <= 1e-14 * np.abs(want).max(), nu
    s = np.linspace(0, 1, 17)
    frac = [[Fraction(float(x)) for x in p] for p in pts]
    for cut in (0.3, 0.5, RNG.random()):
        left, right = curve.split(cut)
        assert type(left) is type(right) is sl.Bezier and left.degree == right.degree == 20
        want_l = exact_de_casteljau(pts, cut * s)  # Q(cut·s), exact to the rounded parameter
        want_r = exact_de_casteljau(pts, cut + (1 - cut) * s)
        assert np.abs(left(s) - want_l).max() <= 1e-14
        assert np.abs(right(s) - want_r).max() <= 1e-14
        # the control points themselves: edges of the exact de Casteljau triangle
        tt = Fraction(float(cut))
        level, edge_l, edge_r = frac, [frac[0]], [frac[-1]]
        while len(level) > 1:
            level = [[(1 - tt) * a + tt * b for a, b in zip(p, q, strict=True)]
                     for p, q in zip(level[:-1], level[1:], strict=True)]
            edge_l.append(level[0])
            edge_r.append(level[-1])
        assert np.abs(left.control_points - np.array(edge_l, dtype=float)).max() <= 1e-14
        assert np.abs(right.control_points - np.array(edge_r[::-1], dtype=float)).max() <= 1e-14
        # and the derivative of a piece is the chain-rule-scaled derivative of the whole
        d_exact = exact_de_casteljau(bern.hodograph(pts), cut * s) * cut
        assert np.abs(left.derivative()(s) - d_exact).max() <= 1e-13


def test_evaluation_agrees_with_bezier_package_and_de_casteljau():
    bezier = pytest.importorskip("bezier")
    for degree in (1, 2, 3, 5, 9, 20):
        pts = RNG.uniform(-2, 2, (degree + 1, 3))
        t = RNG.random(500)
        ours = sl.Bezier(pts)(t)
        ref = bezier.Curve(np.asfortranarray(pts.T), degree).evaluate_multi(t).T
        dc = bern.de_casteljau_many(pts, t)
        assert np.allclose(ours, ref, atol=1e-12)
        assert np.allclose(ours, dc, atol=1e-14)


def test_long_parameter_arrays_cross_block_boundaries():
    curve = random_curve(4, 3)
    t = RNG.random(200_003)
    idx = RNG.integers(0, t.size, 300)
    assert np.allclose(curve(t)[idx], bern.de_casteljau_many(curve.control_points, t[idx]),
                       atol=1e-14)


def test_scalar_and_array_shapes_degree_zero_and_one():
    c0 = sl.Bezier([[2.0, 3.0]])
    assert c0.degree == 0 and np.allclose(c0(0.3), [2, 3]) and c0(np.zeros(4)).shape == (4, 2)
    assert np.allclose(c0.derivative()(0.5), 0)
    line = sl.Bezier([[0, 0], [2, 4]])
    assert np.allclose(line(0.25), [0.5, 1.0])


def test_de_casteljau_levels_and_last_level_is_the_point():
    curve = random_curve(4, 2)
    levels = curve.de_casteljau(0.3)
    assert [lv.shape for lv in levels] == [(5, 2), (4, 2), (3, 2), (2, 2), (1, 2)]
    # hand rule for level 1
    assert np.allclose(levels[1], 0.7 * curve.control_points[:-1] + 0.3 * curve.control_points[1:])
    assert np.allclose(levels[-1][0], exact_de_casteljau(curve.control_points, 0.3)[0])


def test_bad_input():
    with pytest.raises(ValueError, match="control_points"):
        sl.Bezier([[0, 0], [1, np.nan]])
    with pytest.raises(ValueError, match="control_points"):
        sl.Bezier(np.zeros((2, 2, 2)))
    with pytest.raises(ValueError, match="t"):
        sl.Bezier([[0, 0], [1, 1]])(1.5)
    assert np.allclose(sl.Bezier([[0, 0], [1, 1]], extrapolate=True)(2.0), [2, 2])
    with pytest.raises(ValueError, match="t"):
        sl.Bezier([[0, 0], [1, 1]]).split(-0.1)
    with pytest.raises(TypeError, match="times"):
        sl.Bezier([[0, 0], [1, 1]]).elevate(1.5)
    with pytest.raises(ValueError, match="tol"):
        sl.Bezier([[0, 0], [1, 1]]).flatten(0)


def test_control_points_read_only_and_input_not_aliased():
    pts = np.array([[0.0, 0], [1, 1], [2, 0]])
    curve = sl.Bezier(pts)
    pts[0, 0] = 99
    assert curve.control_points[0, 0] == 0
    with pytest.raises(ValueError):
        curve.control_points[0, 0] = 1


# -- operations --------------------------------------------------------------------

@pytest.mark.parametrize("t", [0.0, 0.3, 0.5, 0.91, 1.0])
def test_split_reproduces_the_curve(t):
    curve = random_curve(5, 3)
    left, right = curve.split(t)
    s = np.linspace(0, 1, 101)
    assert isinstance(left, sl.Bezier) and left.degree == 5
    assert np.allclose(left(s), curve(t * s), atol=1e-14)
    assert np.allclose(right(s), curve(t + (1 - t) * s), atol=1e-14)


def test_elevate_preserves_the_curve_and_reverse():
    curve = random_curve(4, 2)
    s = np.linspace(0, 1, 201)
    up = curve.elevate(3)
    assert up.degree == 7 and np.allclose(up(s), curve(s), atol=1e-14)
    assert np.allclose(curve.reverse()(s), curve(1 - s), atol=1e-14)


def test_derivatives_vs_finite_differences_and_power_form():
    curve = random_curve(6, 3)
    t = np.linspace(0.05, 0.95, 50)
    h = 1e-6
    fd = (curve(t + h) - curve(t - h)) / (2 * h)
    d1 = curve.derivative()
    assert isinstance(d1, sl.Bezier) and d1.degree == 5
    assert np.allclose(d1(t), fd, atol=1e-7)
    power = sl.PowerCurve.from_bezier(curve)
    for nu in range(0, 8):
        assert np.allclose(curve.derivative(nu)(t), power.derivative(nu)(t), atol=1e-9)
    assert np.allclose(curve.derivative(7)(t), 0)


def test_power_and_hermite_conversions():
    curve = random_curve(5, 2)
    (back,) = sl.PowerCurve.from_bezier(curve).to_bezier()
    assert np.allclose(back.control_points, curve.control_points, atol=1e-12)
    p0, p1, v0, v1 = [1.0, 0], [3, 1], [0, 2], [1, -1]
    cubic = sl.Bezier.from_hermite(p0, p1, v0, v1)
    assert np.allclose(cubic.control_points, [[1, 0], [1, 2 / 3], [8 / 3, 4 / 3], [3, 1]])
    assert np.allclose(cubic(0), p0) and np.allclose(cubic(1), p1)
    assert np.allclose(cubic.derivative()(0), v0) and np.allclose(cubic.derivative()(1), v1)
    with pytest.raises(TypeError, match="curve"):
        sl.PowerCurve.from_bezier(sl.PowerCurve.from_bezier(curve))


def _distance_to_polyline(points, poly):
    """Distance of each point to the polyline (chunked over the points)."""
    chunks = range(0, len(points), 500)
    return np.concatenate([_dist_chunk(points[i:i + 500], poly) for i in chunks])


def _dist_chunk(points, poly):
    a, b = poly[:-1], poly[1:]
    ab = b - a
    den = np.maximum(np.sum(ab * ab, axis=1), 1e-300)
    rel = points[:, None, :] - a[None]
    u = np.clip(np.sum(rel * ab[None], axis=2) / den, 0, 1)
    return np.min(np.linalg.norm(rel - u[..., None] * ab[None], axis=2), axis=1)


@pytest.mark.parametrize("tol", [1e-1, 1e-2, 1e-3, 1e-4])
def test_flatten_stays_within_tolerance_both_ways(tol):
    curve = sl.Bezier([[0, 0], [1, 3], [2, -3], [3, 2], [4, 0]])
    poly = curve.flatten(tol)
    dense = curve(np.linspace(0, 1, 20001))
    assert np.allclose(poly[0], curve(0)) and np.allclose(poly[-1], curve(1))
    assert _distance_to_polyline(dense, poly).max() <= tol
    # every polyline point is near the curve too (densely sample the polyline)
    spatial = pytest.importorskip("scipy.spatial")
    u = np.linspace(0, 1, 21)[:, None, None]
    on_poly = (poly[:-1] + u * (poly[1:] - poly[:-1])).reshape(-1, 2)
    d, _ = spatial.cKDTree(dense).query(on_poly)
    gap = np.linalg.norm(np.diff(dense, axis=0), axis=1).max()
    assert d.max() <= tol + gap / 2  # slack: the samples are gap apart


def test_flatten_fewer_points_for_looser_tolerance_and_straight_line_is_two_points():
    curve = random_curve(5, 3)
    counts = [len(curve.flatten(tol)) for tol in (1e-1, 1e-2, 1e-3, 1e-4, 1e-5)]
    assert counts == sorted(counts) and counts[0] < counts[-1]
    line = sl.Bezier([[0, 0], [1, 1], [2, 2], [3, 3]])
    assert len(line.flatten(1e-9)) == 2


def test_bounding_box_exact_vs_dense_sampling():
    for _ in range(20):
        curve = random_curve(int(RNG.integers(1, 8)), 3)
        box = curve.bounding_box()
        dense = curve(np.linspace(0, 1, 100001))
        assert np.all(box[0] <= dense.min(axis=0) + 1e-12)
        assert np.all(box[1] >= dense.max(axis=0) - 1e-12)
        assert np.allclose(box, [dense.min(axis=0), dense.max(axis=0)], atol=1e-8)


# quad asked for 1e-14 reports that round-off stops it short; the assert holds it to 1e-12
@pytest.mark.filterwarnings("ignore:The occurrence of roundoff error")
def test_arc_length_vs_scipy_quad_and_line():
    integrate = pytest.importorskip("scipy.integrate")
    curve = random_curve(5, 3)
    speed = lambda t: np.linalg.norm(curve.derivative()(t))  # noqa: E731
    ref, _ = integrate.quad(speed, 0.2, 0.9, epsabs=1e-14, epsrel=1e-14, limit=200)
    assert abs(curve.arc_length(0.2, 0.9) - ref) <= 1e-12 * max(1, ref)
    line = sl.Bezier([[0, 0], [1, 1], [3, 3]])  # non-uniform speed along a segment
    assert abs(line.arc_length() - 3 * np.sqrt(2)) <= 1e-13


def test_nearest_vs_dense_sampling_including_endpoints():
    curve = sl.Bezier([[0, 0], [1, 2], [2, -1], [3, 1]])
    dense_t = np.linspace(0, 1, 200001)
    dense = curve(dense_t)
    for p in RNG.uniform(-2, 5, (30, 2)).tolist() + [[-5, -5], [10, 1]]:
        t, q, d = curve.nearest(p)
        dd = np.linalg.norm(dense - p, axis=1)
        assert d <= dd.min() + 1e-12
        assert abs(d - dd.min()) <= 1e-6
        assert np.allclose(q, curve(t)) and abs(np.linalg.norm(q - p) - d) <= 1e-12
    assert curve.nearest([-5, -5])[0] == 0.0 and curve.nearest([10, 1])[0] == 1.0


def test_inflections_of_an_s_curve():
    # symmetric S: control points (0,0), (1,1), (2,-1), (3,0); by symmetry the
    # inflection is at t = 1/2 (x'y''-y'x'' is odd about t = 1/2)
    s_curve = sl.Bezier([[0, 0], [1, 1], [2, -1], [3, 0]])
    assert np.allclose(s_curve.inflections(), [0.5])
    # hand derivation for (0,0),(0,1),(1,1),(1,0)... is a C-shape: no inflection
    assert sl.Bezier([[0, 0], [0, 1], [1, 1], [1, 0]]).inflections().size == 0
    # random planar cubics: the cross product changes sign at each reported parameter
    for _ in range(20):
        c = random_curve(int(RNG.integers(3, 7)))
        d1, d2 = c.derivative(), c.derivative(2)
        t = np.linspace(0, 1, 20001)
        cross = d1(t)[:, 0] * d2(t)[:, 1] - d1(t)[:, 1] * d2(t)[:, 0]
        changes = t[1:][np.sign(cross[1:]) != np.sign(cross[:-1])]
        found = c.inflections()
        assert len(found) == len(changes)
        assert np.allclose(found, changes, atol=1e-4)


def test_intersect_line_vs_dense_sampling_and_tangency():
    for _ in range(20):
        c = random_curve(int(RNG.integers(1, 7)))
        p, d = RNG.uniform(-1, 1, 2), RNG.uniform(-1, 1, 2)
        t = np.linspace(0, 1, 100001)
        q = c(t) - p
        f = d[0] * q[:, 1] - d[1] * q[:, 0]
        expected = t[1:][np.sign(f[1:]) != np.sign(f[:-1])]
        found = c.intersect_line(p, d)
        assert len(found) == len(expected)
        assert np.allclose(found, expected, atol=1e-4)
        pts = c(found) - p if len(found) else np.empty((0, 2))
        assert np.allclose(d[0] * pts[:, 1] - d[1] * pts[:, 0], 0, atol=1e-12)
    parabola = sl.Bezier([[0, 0], [1, 2], [2, 0]])  # apex (1, 1) at t = 1/2
    assert np.allclose(parabola.intersect_line([0, 1], [1, 0]), [0.5], atol=1e-7)
    assert parabola.intersect_line([0, 1.01], [1, 0]).size == 0
    with pytest.raises(ValueError, match="dim 2"):
        random_curve(3, 3).intersect_line([0, 0, 0], [1, 0, 0])
    with pytest.raises(ValueError, match="d must"):
        parabola.intersect_line([0, 0], [0, 0])


def test_bernstein_roots_against_numpy():
    for _ in range(50):
        n = int(RNG.integers(1, 9))
        r = np.sort(RNG.uniform(-0.5, 1.5, n))
        power = np.poly(r)[:, None]  # highest first
        found = bern.roots(bern.from_power(power)[:, 0])
        inside = r[(r >= 0) & (r <= 1)]
        # roots closer than the isolation width merge: compare after merging
        assert np.allclose(found, bern._dedupe(inside, 1e-9), atol=1e-8)


# -- rational ----------------------------------------------------------------------

def test_rational_quarter_circle_is_exact():
    q = sl.RationalBezier([[1, 0], [1, 1], [0, 1]], [1, np.sqrt(2) / 2, 1])
    t = np.linspace(0, 1, 100001)
    assert np.abs(np.linalg.norm(q(t), axis=1) - 1).max() <= 1e-15
    assert q.degree == 2 and np.allclose(q.weights, [1, np.sqrt(2) / 2, 1])


def test_rational_derivatives_vs_finite_differences():
    q = sl.RationalBezier(RNG.uniform(-1, 1, (5, 3)), RNG.uniform(0.3, 3, 5))
    t = np.linspace(0.05, 0.95, 40)
    h = 1e-5
    for nu in (1, 2, 3):
        lower = q.derivative(nu - 1)
        fd = (lower(t + h) - lower(t - h)) / (2 * h)
        assert np.allclose(q.derivative(nu)(t), fd, rtol=1e-5, atol=1e-5)


def test_rational_with_unit_weights_is_polynomial_and_operations():
    pts = RNG.uniform(-1, 1, (4, 2))
    q = sl.RationalBezier(pts, np.ones(4))
    s = np.linspace(0, 1, 50)
    assert np.allclose(q(s), sl.Bezier(pts)(s))
    w = sl.RationalBezier(pts, [1, 2, 0.5, 1.5])
    a, b = w.split(0.4)
    assert np.allclose(a(s), w(0.4 * s)) and np.allclose(b(s), w(0.4 + 0.6 * s))
    assert np.allclose(w.elevate(2)(s), w(s)) and np.allclose(w.reverse()(s), w(1 - s))
    assert np.allclose(w.de_casteljau(0.3)[-1][0], w(0.3))
    poly = w.flatten(1e-4)
    assert _distance_to_polyline(w(np.linspace(0, 1, 5001)), poly).max() <= 1e-4


@pytest.mark.parametrize("weights", [[1, 0, 1], [1, -1, 1], [1, 1]])
def test_rational_bad_weights(weights):
    with pytest.raises(ValueError, match="weights"):
        sl.RationalBezier([[1, 0], [1, 1], [0, 1]], weights)
