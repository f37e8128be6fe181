"""NURBS: exact conics, rational derivatives, projective invariance, scipy on homogeneous data."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline as ScipyBSpline

import splinelab as sl
from splinelab.curves.homogeneous import projective_map


def test_circle_is_exact():
    c = sl.NURBS.circle([1.0, -2.0], 3.0)
    t = np.linspace(0, 1, 200001)
    r = np.linalg.norm(c(t) - [1.0, -2.0], axis=1)
    assert np.abs(r - 3.0).max() <= 1e-14 * 3.0
    np.testing.assert_allclose(c.curvature(t[::101]), 1 / 3, atol=1e-13)
    np.testing.assert_allclose(c.weights[1::2], np.sqrt(2) / 2)
    np.testing.assert_allclose(c(0.0), c(1.0), atol=1e-15)


@pytest.mark.parametrize("start, end", [(0.0, np.pi / 3), (0.5, 4.0), (-1.0, -3.0)])
def test_arcs_are_exact_and_end_where_asked(start, end):
    arc = sl.NURBS.arc([0.0, 0.0], 2.0, start, end)
    t = np.linspace(0, 1, 5001)
    np.testing.assert_allclose(np.linalg.norm(arc(t), axis=1), 2.0, atol=1e-14)
    np.testing.assert_allclose(arc(0.0), 2 * np.array([np.cos(start), np.sin(start)]), atol=1e-14)
    np.testing.assert_allclose(arc(1.0), 2 * np.array([np.cos(end), np.sin(end)]), atol=1e-14)
    angle = np.unwrap(np.arctan2(arc(t)[:, 1], arc(t)[:, 0]))
    assert np.all(np.diff(angle) * np.sign(end - start) > 0)  # monotone sweep


def test_conic_arcs_by_weight():
    # P0, P1, P2 = (1,0), (0,0), (0,1) with weights (1, w, 1): x = (1-t)^2/D, y = t^2/D,
    # D = (1-t)^2 + 2wt(1-t) + t^2, so x + y + 2w sqrt(xy) = 1, i.e. (x + y - 1)^2 = 4 w^2 x y.
    # As A x^2 + B xy + C y^2 + ...: A = C = 1, B = 2 - 4w^2, B^2 - 4AC = 16 w^2 (w^2 - 1).
    t = np.linspace(0, 1, 101)
    for w, sign in [(0.5, -1), (1.0, 0), (2.0, 1)]:
        x, y = sl.NURBS.conic_arc([1, 0], [0, 0], [0, 1], w)(t).T
        np.testing.assert_allclose((x + y - 1) ** 2, 4 * w**2 * x * y, atol=1e-14)
        assert np.sign(round((2 - 4 * w**2) ** 2 - 4, 12)) == sign
        np.testing.assert_allclose([x[50], y[50]], 1 / (2 + 2 * w), atol=1e-15)


def test_ellipse_exact():
    e = sl.NURBS.ellipse([1.0, 1.0], 3.0, 1.0, rotation=0.4)
    p = e(np.linspace(0, 1, 10001)) - 1.0
    c, s = np.cos(0.4), np.sin(0.4)
    u = p @ np.array([[c, -s], [s, c]])
    np.testing.assert_allclose((u[:, 0] / 3) ** 2 + u[:, 1] ** 2, 1.0, atol=1e-14)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), degree=st.integers(1, 4), extra=st.integers(0, 5))
def test_matches_scipy_on_homogeneous_coordinates(seed, degree, extra):
    rng = np.random.default_rng(seed)
    n = degree + 1 + extra
    knots = np.r_[[0.0] * degree, np.sort(rng.random(n - degree + 1)), [1.0] * degree]
    knots[degree], knots[n] = 0.0, 1.0
    pts, w = rng.normal(size=(n, 3)), rng.uniform(0.2, 3.0, n)
    curve = sl.NURBS(knots, pts, w, degree)
    ref = ScipyBSpline(knots, np.column_stack([pts * w[:, None], w]), degree)
    t = rng.random(300)
    h = ref(t)
    np.testing.assert_allclose(curve(t), h[:, :3] / h[:, 3:], atol=1e-12)
    # first derivative by the quotient rule (A/w)' = (A' w - A w') / w^2
    dh = ref(t, nu=1)
    want = (dh[:, :3] * h[:, 3:] - h[:, :3] * dh[:, 3:]) / h[:, 3:] ** 2
    np.testing.assert_allclose(curve.derivative()(t), want, rtol=1e-9, atol=1e-9)
    # second derivative against a central difference of the first
    eps = 1e-5
    tt = np.clip(t, 2 * eps, 1 - 2 * eps)
    tt = tt[np.abs(tt[:, None] - knots[None, :]).min(axis=1) > 3 * eps]  # Q'' jumps at knots
    fd = (curve.derivative()(tt + eps) - curve.derivative()(tt - eps)) / (2 * eps)
    np.testing.assert_allclose(curve.derivative(2)(tt), fd, rtol=1e-4, atol=1e-4 * np.abs(fd).max())


def test_basis_is_a_partition_of_unity_and_reduces_to_bspline():
    rng = np.random.default_rng(3)
    knots = np.r_[0, 0, 0, 0.3, 0.6, 1, 1, 1.0]
    pts = rng.normal(size=(5, 2))
    t = rng.random(100)
    curve = sl.NURBS(knots, pts, rng.uniform(0.5, 2, 5), 2)
    np.testing.assert_allclose(curve.basis(t).sum(axis=1), 1.0)
    np.testing.assert_allclose(curve.basis(t) @ pts, curve(t), atol=1e-13)
    flat = sl.NURBS(knots, pts, np.full(5, 7.0), 2)  # equal weights: a plain B-spline
    np.testing.assert_allclose(flat(t), sl.BSpline(knots, pts, 2)(t), atol=1e-14)


def test_perspective_invariance():
    rng = np.random.default_rng(11)
    persp = np.array([[1.0, 0.2, 0.1], [0.0, 0.9, -0.3], [0.15, 0.1, 1.0]])
    circle = sl.NURBS.circle([0.0, 0.0], 1.0)
    t = rng.random(500)
    mapped_net = circle.transform(persp)(t)
    mapped_samples = projective_map(circle(t), persp)
    np.testing.assert_allclose(mapped_net, mapped_samples, atol=1e-13)
    # a polynomial curve (all weights 1) mapped through its control points alone does not agree
    bs = sl.BSpline.clamped(circle.control_points, 2)
    naive = sl.BSpline(bs.knots, projective_map(bs.control_points, persp), 2)(t)
    assert np.abs(naive - projective_map(bs(t), persp)).max() > 1e-3


def test_knot_insertion_keeps_the_curve():
    c = sl.NURBS.circle([0.0, 0.0], 1.0)
    r = c.insert_knot(0.1, 2)
    t = np.linspace(0, 1, 777)
    np.testing.assert_allclose(r(t), c(t), atol=1e-14)


@pytest.mark.parametrize(
    "weights, match",
    [([1, 0, 1], "positive"), ([1, -1, 1], "positive"), ([1, np.nan, 1], "NaN"),
     ([1, 1], "one weight per control point")],
)
def test_bad_weights(weights, match):
    with pytest.raises(ValueError, match="weights"):
        sl.NURBS([0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], weights, 2)
    with pytest.raises(ValueError, match=match):
        sl.NURBS([0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], weights, 2)


def test_bad_circle_input():
    with pytest.raises(ValueError, match="radius"):
        sl.NURBS.circle([0, 0], -1)
    with pytest.raises(ValueError, match="center"):
        sl.NURBS.circle([0, 0, 0], 1)


@pytest.mark.parametrize("seed", range(6))
def test_to_bezier_gives_rational_pieces_that_reproduce_every_span(seed):
    rng = np.random.default_rng(seed)
    degree = int(rng.integers(1, 5))
    n = degree + 1 + int(rng.integers(0, 5))
    inner = np.sort(rng.random(n - degree - 1))
    knots = np.concatenate([np.zeros(degree + 1), inner, np.ones(degree + 1)])
    curve = sl.NURBS(knots, rng.normal(size=(n, 2)), rng.uniform(0.3, 3.0, n), degree)
    pieces = curve.to_bezier()
    spans = [(a, b) for a, b in zip(knots[degree:n], knots[degree + 1:n + 1]) if a < b]
    assert len(pieces) == len(spans)
    s = np.linspace(0, 1, 21)
    for piece, (a, b) in zip(pieces, spans):
        assert type(piece) is sl.RationalBezier and piece.degree == degree
        np.testing.assert_allclose(piece(s), curve(a + (b - a) * s), atol=1e-11)


def test_flattened_circle_stays_within_tol():
    circle = sl.NURBS.circle([1.0, -2.0], 2.0)
    for tol in (1e-2, 1e-4):
        poly = sl.ops.flatten(circle, tol)
        mids = 0.5 * (poly[1:] + poly[:-1])  # a chord is farthest from the arc at its middle
        assert np.abs(np.linalg.norm(poly - [1.0, -2.0], axis=1) - 2.0).max() < 1e-13
        assert (2.0 - np.linalg.norm(mids - [1.0, -2.0], axis=1)).max() <= tol
