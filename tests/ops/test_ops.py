"""splinelab.ops against hand derivations, dense sampling and scipy."""

from __future__ import annotations

import numpy as np
import pytest

import splinelab as sl
from splinelab import ops

RNG = np.random.default_rng(7)
S = np.linspace(0, 1, 101)


class Wave(sl.Curve):
    """Q(t) = (t, sin(3 t)) on [0, 2], a non-polynomial curve for the generic code paths."""

    def __init__(self, order=0):
        super().__init__((0.0, 2.0), 2)
        self._order = order

    def _evaluate(self, t):
        x = [t, np.ones_like(t), np.zeros_like(t), np.zeros_like(t)][min(self._order, 3)]
        y = 3.0**self._order * np.sin(3 * t + self._order * np.pi / 2)
        return np.column_stack([x, y])

    def _derivative(self):
        return Wave(self._order + 1)


# y = x^2 and y = 1 - x^2 on x in [-1, 1], both with x = 2 s - 1 (hand-derived Bernstein
# coefficients: y(0) = y(1) = 1 with middle coefficient -1 gives (2s - 1)^2; the second has
# y(0) = y(1) = 0 and y(1/2) = c/2 = 1)
UP = sl.Bezier([[-1, 1], [0, -1], [1, 1]])
DOWN = sl.Bezier([[-1, 0], [0, 2], [1, 0]])


# -- trimming ------------------------------------------------------------------------

@pytest.mark.parametrize("t0,t1", [(0.0, 1.0), (0.2, 0.7), (0.5, 1.0), (0.0, 0.01)])
def test_trim_bezier_is_the_reparametrized_curve_and_two_splits(t0, t1):
    c = sl.Bezier(RNG.uniform(-1, 1, (6, 3)))
    piece = ops.trim(c, t0, t1)
    assert isinstance(piece, sl.Bezier) and piece.degree == 5
    assert np.allclose(piece(S), c(t0 + (t1 - t0) * S), atol=1e-13)
    left, _ = c.split(t1)
    if t0 > 0:
        _, twice = left.split(t0 / t1)
        assert np.allclose(twice.control_points, piece.control_points, atol=1e-12)


def test_trim_rational_power_and_piecewise_stay_in_their_family():
    r = sl.RationalBezier([[1, 0], [1, 1], [0, 1]], [1, np.sqrt(0.5), 1])
    rp = ops.trim(r, 0.25, 0.8)
    assert isinstance(rp, sl.RationalBezier)
    assert np.allclose(rp(S), r(0.25 + 0.55 * S), atol=1e-14)
    assert np.allclose(np.linalg.norm(rp(S), axis=1), 1, atol=1e-15)

    pc = sl.PowerCurve(RNG.uniform(-1, 1, (5, 2)))
    pp = ops.trim(pc, 0.3, 0.9)
    assert type(pp) is sl.PowerCurve
    assert np.allclose(pp(S), pc(0.3 + 0.6 * S), atol=1e-13)
    # hand check of the binomial re-expansion: t^2 on [1/2, 1] is (1/2 + s/2)^2
    sq = ops.trim(sl.PowerCurve([[1.0], [0.0], [0.0]]), 0.5, 1.0)
    assert np.allclose(sq.coefficients[:, 0], [0.25, 0.5, 0.25])

    spline = sl.PolynomialSpline(RNG.uniform(-1, 1, (4, 4, 2)), [0, 1, 2.5, 3, 4])
    # random segments do not join, so compare off the last point: there the trimmed
    # piece ends on the left limit while the original jumps to the next segment
    sp = ops.trim(spline, 0.5, 3.0)
    assert isinstance(sp, sl.PolynomialSpline) and sp.n_segments == 3
    assert np.allclose(sp(S[:-1]), spline(0.5 + 2.5 * S[:-1]), atol=1e-12)
    assert np.allclose(ops.trim(spline, 1.0, 2.5)(S[:-1]), spline(1 + 1.5 * S[:-1]), atol=1e-12)


def test_trim_generic_curve_and_chain_rule():
    w = Wave()
    piece = ops.trim(w, 0.5, 1.5)
    assert isinstance(piece, ops.Reparametrized)
    assert np.allclose(piece(S), w(0.5 + S))
    h = 1e-6
    s = np.linspace(0.1, 0.9, 9)
    fd = (piece(s + h) - piece(s - h)) / (2 * h)
    assert np.allclose(piece.derivative()(s), fd, atol=1e-7)
    assert np.allclose(ops.trim(w, 0.0, 1.0).derivative(2)(s), w.derivative(2)(s))


def test_segment_and_bad_intervals():
    c = sl.Bezier(RNG.uniform(-1, 1, (4, 2)))
    parts = ops.segment(c, [0.2, 0.6])
    assert len(parts) == 3
    for part, (a, b) in zip(parts, [(0, 0.2), (0.2, 0.6), (0.6, 1)], strict=True):
        assert np.allclose(part(S), c(a + (b - a) * S), atol=1e-13)
    with pytest.raises(ValueError, match="t0"):
        ops.trim(c, 0.7, 0.2)
    with pytest.raises(ValueError, match="t1"):
        ops.trim(c, 0.2, 1.7)
    with pytest.raises(ValueError, match="increasing"):
        ops.segment(c, [0.6, 0.2])
    with pytest.raises(TypeError, match="curve"):
        ops.trim([[0, 0]], 0, 1)


# -- intersections ------------------------------------------------------------------

def test_two_parabolas_meet_at_hand_derived_points():
    hits = ops.intersect(UP, DOWN)
    x = np.array([-1, 1]) / np.sqrt(2)  # x^2 = 1 - x^2
    s = (x + 1) / 2
    assert hits.shape == (2, 2)
    assert np.allclose(hits[:, 0], s, atol=1e-12) and np.allclose(hits[:, 1], s, atol=1e-12)
    assert np.allclose(UP(hits[:, 0]), np.column_stack([x, [0.5, 0.5]]), atol=1e-12)


def test_bezier_circle_arc_and_exact_circle_against_the_diagonal():
    k = 4 * (np.sqrt(2) - 1) / 3
    arc = sl.Bezier([[1, 0], [1, k], [k, 1], [0, 1]])
    diag = sl.Bezier([[0, 0], [2, 2]])
    hit = ops.intersect(arc, diag)
    assert hit.shape == (1, 2) and abs(hit[0, 0] - 0.5) < 1e-12  # symmetry about y = x
    p = arc(hit[0, 0])
    assert abs(p[0] - p[1]) < 1e-12 and abs(np.hypot(*p) - 1) < 1e-15 + 1e-12  # midpoint exact
    exact = sl.RationalBezier([[1, 0], [1, 1], [0, 1]], [1, np.sqrt(0.5), 1])
    hit = ops.intersect(exact, diag)
    assert np.allclose(exact(hit[0, 0]), [np.sqrt(0.5)] * 2, atol=1e-14)
    assert np.allclose(diag(hit[0, 1]), [np.sqrt(0.5)] * 2, atol=1e-14)


def test_tangential_touch_is_found_once_and_no_intersection_is_empty():
    touch = ops.intersect(UP, sl.Bezier([[-1, 0], [1, 0]]))  # y = x^2 touches y = 0 at x = 0
    assert touch.shape == (1, 2) and np.allclose(touch, [[0.5, 0.5]], atol=1e-6)
    miss = ops.intersect(UP, sl.Bezier([[-1, -0.1], [1, -0.1]]))
    assert miss.shape == (0, 2)
    # two circles-as-parabolas touching at their apexes: y = x^2 and y = -x^2
    apex = ops.intersect(UP, sl.Bezier([[-1, -1], [0, 1], [1, -1]]))
    assert apex.shape == (1, 2) and np.allclose(apex, [[0.5, 0.5]], atol=1e-6)


def test_generic_curves_and_3d_and_many_crossings():
    generic = ops.intersect(ops.Reparametrized(UP, 0, 1), ops.Reparametrized(DOWN, 0, 1))
    assert np.allclose(generic, ops.intersect(UP, DOWN), atol=1e-10)
    # sin(3t) crosses y = 0 at t = k pi / 3 on [0, 2]: t = 0, 1.047
    axis = sl.Bezier([[-1, 0], [3, 0]])
    hits = ops.intersect(Wave(), axis)
    assert np.allclose(hits[:, 0], [0, np.pi / 3], atol=1e-10)
    # a 3D curve and a line through one of its points
    c = sl.Bezier(RNG.uniform(-1, 1, (5, 3)))
    p, d = c(0.3), np.array([0.3, -0.2, 0.9])
    line = sl.Bezier([p - 2 * d, p + 2 * d])
    hits = ops.intersect(c, line)
    assert np.any(np.all(np.isclose(hits, [0.3, 0.5], atol=1e-10), axis=1))
    # random cubic pairs: every reported pair is a true intersection; sign changes of
    # the line-crossing count agree with intersect_line for straight lines
    for _ in range(10):
        a = sl.Bezier(RNG.uniform(-1, 1, (4, 2)))
        q, v = RNG.uniform(-0.5, 0.5, 2), RNG.uniform(-1, 1, 2)
        seg = sl.Bezier([q - 5 * v, q + 5 * v])
        hits = ops.intersect(a, seg)
        assert np.allclose(a(hits[:, 0]) if len(hits) else np.empty((0, 2)),
                           seg(hits[:, 1]) if len(hits) else np.empty((0, 2)), atol=1e-9)
        assert np.allclose(np.sort(hits[:, 0]), a.intersect_line(q, v), atol=1e-7)
    with pytest.raises(ValueError, match="dimension"):
        ops.intersect(UP, c)


# -- transformations ----------------------------------------------------------------

AFFINE = (np.array([[0.8, -0.6], [0.5, 1.2]]), np.array([2.0, -1.0]))
PERSPECTIVE = np.array([[1.0, 0.2, 0.0], [0.0, 1.0, 0.5], [0.3, -0.2, 1.0]])


@pytest.mark.parametrize("curve", [
    sl.Bezier([[0, 0], [1, 2], [3, -1], [4, 1]]),
    sl.RationalBezier([[0, 0], [1, 2], [3, -1], [4, 1]], [1, 3, 0.5, 1]),
    sl.PowerCurve([[1, 0], [0, 2], [1, 1]]),
    sl.PolynomialSpline(np.arange(12.0).reshape(2, 3, 2) / 10, [0, 1, 3]),
    Wave(),
], ids=["bezier", "rational", "power", "spline", "generic"])
def test_affine_maps_agree_with_mapped_samples(curve):
    a, b = AFFINE
    t = curve.parameters(57)
    mapped = ops.transform(curve, a, b)
    assert type(mapped) is type(curve) or isinstance(curve, Wave)
    assert np.allclose(mapped(t), ops.transform_samples(curve, a, t, b), atol=1e-12)
    h = np.eye(3)
    h[:2, :2], h[:2, 2] = a, b
    assert np.allclose(ops.transform(curve, h)(t), mapped(t), atol=1e-12)
    # derivative of the image = A times the derivative
    assert np.allclose(mapped.derivative()(t), curve.derivative()(t) @ a.T, atol=1e-9)


def test_projective_maps_polynomial_mismatch_rational_and_generic_match():
    pts = [[0, 0], [1, 2], [3, -1], [4, 1]]
    t = np.linspace(0, 1, 101)
    poly = sl.Bezier(pts)
    gap = np.abs(ops.transform(poly, PERSPECTIVE)(t) - ops.transform_samples(poly, PERSPECTIVE, t))
    assert gap.max() > 1e-2
    rat = sl.RationalBezier(pts, [1, 1, 1, 1])  # the same curve, written rationally
    assert np.allclose(rat(t), poly(t))
    image = ops.transform(rat, PERSPECTIVE)
    assert isinstance(image, sl.RationalBezier)
    assert np.allclose(image(t), ops.transform_samples(poly, PERSPECTIVE, t), atol=1e-12)
    wave = ops.transform(Wave(), PERSPECTIVE)
    tw = np.linspace(0.1, 1.9, 40)
    assert np.allclose(wave(tw), ops.transform_samples(Wave(), PERSPECTIVE, tw))
    h = 1e-6
    assert np.allclose(wave.derivative()(tw), (wave(tw + h) - wave(tw - h)) / (2 * h), atol=1e-6)
    with pytest.raises(ValueError, match="projective"):
        ops.transform(sl.PowerCurve([[1, 0], [0, 1]]), PERSPECTIVE)
    with pytest.raises(ValueError, match="matrix"):
        ops.transform(poly, np.eye(4))


def _random_bspline(rng, degree, repeated):
    n = degree + 1 + int(rng.integers(0, 6))
    if repeated:
        knots = np.sort(rng.integers(0, 4, n + degree + 1).astype(float))
    else:
        knots = np.sort(rng.random(n + degree + 1))
    if not knots[degree] < knots[n]:
        knots[n:] += 1.0
    return sl.BSpline(knots, rng.normal(size=(n, 2)), degree)


@pytest.mark.parametrize("degree", range(6))
@pytest.mark.parametrize("repeated", [False, True])
def test_trim_bspline_and_nurbs_stay_in_their_family(degree, repeated):
    rng = np.random.default_rng(100 * degree + repeated)
    s = np.linspace(0, 1, 41)[:-1]  # half-open: a knot of multiplicity p + 1 may jump at t1
    for _ in range(15):
        c = _random_bspline(rng, degree, repeated)
        lo, hi = c.domain
        kv = c.knots
        ends = np.concatenate([kv[(kv >= lo) & (kv <= hi)], rng.uniform(lo, hi, 3)])
        t0, t1 = np.sort(rng.choice(ends, 2, replace=False))
        if t0 == t1:
            continue
        piece = ops.trim(c, t0, t1)
        assert type(piece) is sl.BSpline and piece.degree == degree
        assert piece.domain == (0.0, 1.0)
        np.testing.assert_allclose(piece(s), c(t0 + (t1 - t0) * s), atol=1e-11)
        # clamped: the ends interpolate the curve (for degree >= 1, where it is continuous)
        if degree and c.continuity_at(t0) >= 0 and c.continuity_at(t1) >= 0:
            np.testing.assert_allclose(piece.control_points[[0, -1]], c([t0, t1]), atol=1e-11)
        weights = rng.uniform(0.5, 2.0, c.n_ctrl)
        rational = sl.NURBS(c.knots, c.control_points, weights, degree)
        rpiece = ops.trim(rational, t0, t1)
        assert type(rpiece) is sl.NURBS and rpiece.domain == (0.0, 1.0)
        np.testing.assert_allclose(rpiece(s), rational(t0 + (t1 - t0) * s), atol=1e-11)


def test_trim_nurbs_circle_is_still_exact():
    circle = sl.NURBS.circle([1.0, 2.0], 3.0)
    arc = ops.trim(circle, 0.1, 0.63)
    assert isinstance(arc, sl.NURBS)
    radius = np.linalg.norm(arc(S) - [1.0, 2.0], axis=1)
    assert np.abs(radius - 3.0).max() <= 1e-14 * 3
    assert np.allclose(arc(S), circle(0.1 + 0.53 * S), atol=1e-14)


def test_bspline_and_nurbs_transforms_stay_in_the_spline_family():
    a, b = AFFINE
    bs = sl.BSpline.clamped(RNG.random((7, 2)), 3)
    t = bs.parameters(57)
    image = ops.transform(bs, a, b)
    assert type(image) is sl.BSpline
    assert np.allclose(image(t), ops.transform_samples(bs, a, t, b), atol=1e-13)
    # a projective image of a B-spline is exactly the NURBS on M·(P, 1)
    projected = ops.transform(bs, PERSPECTIVE)
    assert type(projected) is sl.NURBS
    assert np.allclose(projected(t), ops.transform_samples(bs, PERSPECTIVE, t), atol=1e-13)
    circle = sl.NURBS.circle([0.0, 0.0], 1.0)
    for m in (PERSPECTIVE, np.block([[a, b[:, None]], [np.zeros((1, 2)), np.ones((1, 1))]])):
        mapped = ops.transform(circle, m)
        assert type(mapped) is sl.NURBS
        assert np.allclose(mapped(S), ops.transform_samples(circle, m, S), atol=1e-13)


# -- arc length ---------------------------------------------------------------------

# quad asked for 1e-14 reports that round-off stops it short; the assert holds it to 1e-12
@pytest.mark.filterwarnings("ignore:The occurrence of roundoff error")
def test_arc_length_of_exact_quarter_circle_and_generic_curve_vs_quad():
    integrate = pytest.importorskip("scipy.integrate")
    quarter = sl.RationalBezier([[1, 0], [1, 1], [0, 1]], [1, np.sqrt(0.5), 1])
    assert abs(ops.arc_length(quarter) - np.pi / 2) <= 1e-12
    ref, _ = integrate.quad(lambda t: np.sqrt(1 + 9 * np.cos(3 * t) ** 2), 0.3, 1.9,
                            epsabs=1e-14, epsrel=1e-14, limit=200)
    assert abs(ops.arc_length(Wave(), 0.3, 1.9) - ref) <= 1e-12 * ref
    assert ops.arc_length(Wave(), 1.0, 1.0) == 0.0
    with pytest.raises(ValueError, match="t0"):
        ops.arc_length(Wave(), 1.5, 1.0)


def test_arc_length_parametrization_has_unit_speed():
    c = sl.Bezier([[0, 0], [0.2, 2], [3, 2.5], [4, 0]])
    arc = ops.arc_length_parametrize(c)
    assert abs(arc.length - c.arc_length()) <= 1e-12
    s = np.linspace(0, arc.length, 41)
    assert np.allclose(arc(s[[0, -1]]), c(np.array([0.0, 1.0])), atol=1e-12)
    # length from 0 to t(s) is s
    lengths = [c.arc_length(0, t) for t in arc.parameter(s[1:-1])]
    assert np.allclose(lengths, s[1:-1], atol=1e-11)
    assert np.allclose(np.linalg.norm(arc.derivative()(s), axis=1), 1)
    h = 1e-5
    inner = s[1:-1]
    fd = (arc(inner + h) - arc(inner - h)) / (2 * h)
    assert np.allclose(arc.derivative()(inner), fd, atol=1e-6)
    # |d2Q/ds2| is the curvature
    assert np.allclose(np.linalg.norm(arc.derivative(2)(inner), axis=1),
                       c.curvature(arc.parameter(inner)), rtol=1e-8)
    with pytest.raises(ValueError, match="s"):
        arc(arc.length * 1.1)


# -- flatten and nearest ------------------------------------------------------------

def test_flatten_generic_within_tolerance_and_delegates_for_bezier():
    w = Wave()
    for tol in (1e-2, 1e-3):
        poly = ops.flatten(w, tol)
        dense = w(np.linspace(0, 2, 20001))
        a, ab = poly[:-1], np.diff(poly, axis=0)
        worst = 0.0
        for chunk in np.array_split(dense, 40):  # exact point-to-segment distances
            rel = chunk[:, None] - a[None]
            u = np.clip(np.sum(rel * ab, axis=2) / np.sum(ab * ab, axis=1), 0, 1)
            dist = np.linalg.norm(rel - u[..., None] * ab, axis=2).min(axis=1)
            worst = max(worst, dist.max())
        assert worst <= tol
    assert len(ops.flatten(w, 1e-2)) < len(ops.flatten(w, 1e-4))
    c = sl.Bezier([[0, 0], [1, 2], [2, 0]])
    assert np.array_equal(ops.flatten(c, 1e-3), c.flatten(1e-3))


def test_nearest_generic_vs_dense_sampling():
    w = Wave()
    t = np.linspace(0, 2, 400001)
    dense = w(t)
    for p in RNG.uniform(-1, 3, (15, 2)):
        tt, q, d = ops.nearest(w, p)
        assert abs(d - np.linalg.norm(dense - p, axis=1).min()) <= 1e-6
        assert np.allclose(q, w(tt))


def test_operations_dispatch_to_family_methods_so_subclasses_keep_them():
    """ops.trim / ops.transform call the family's _trim / _transform: a subclass of a
    family (here of Bezier) gets the exact family result, not the generic wrapper."""

    class Tagged(sl.Bezier):
        pass

    c = Tagged([[0, 0], [1, 2], [3, 1]])
    piece = ops.trim(c, 0.2, 0.6)
    assert isinstance(piece, sl.Bezier)
    s = np.linspace(0, 1, 7)
    np.testing.assert_allclose(piece(s), c(0.2 + 0.4 * s), atol=1e-14)
    moved = ops.transform(c, np.eye(2), [1.0, 2.0])
    assert isinstance(moved, sl.Bezier)
    np.testing.assert_allclose(moved.control_points, c.control_points + [1.0, 2.0])


def test_bspline_has_transform_and_curves_do_not_import_ops():
    import ast
    import pathlib

    b = sl.BSpline.clamped([[0, 0], [1, 2], [3, 1], [4, 0]], 2)
    rot = np.array([[0.0, -1.0], [1.0, 0.0]])
    t = np.linspace(0, 1, 9)
    np.testing.assert_allclose(b.transform(rot)(t), b(t) @ rot.T, atol=1e-14)
    persp = np.array([[1.0, 0, 0], [0, 1, 0], [0.2, 0.1, 1]])
    image = b.transform(persp)
    assert isinstance(image, sl.NURBS)
    np.testing.assert_allclose(image(t), ops.transform_points(b(t), persp), atol=1e-12)
    for path in pathlib.Path(sl.__file__).parent.joinpath("curves").glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                assert "ops" not in (node.module or "").split("."), path
