"""splinelab.ops.intersect on every family with a Bézier form (exact hulls from
`curves._pieces`), against crossings of dense polylines found independently here."""

from __future__ import annotations

import numpy as np
import pytest

import splinelab as sl
from splinelab import ops


def polyline_crossings(a, b, m=1500):
    """Crossing points of the two curves' dense polylines (segment-segment tests, 2D)."""
    p = a(np.linspace(*a.domain, m))
    q = b(np.linspace(*b.domain, m))
    p0, dp = p[:-1, None], np.diff(p, axis=0)[:, None]
    q0, dq = q[None, :-1], np.diff(q, axis=0)[None]
    den = dp[..., 0] * dq[..., 1] - dp[..., 1] * dq[..., 0]
    w = q0 - p0
    with np.errstate(divide="ignore", invalid="ignore"):
        u = (w[..., 0] * dq[..., 1] - w[..., 1] * dq[..., 0]) / den
        v = (w[..., 0] * dp[..., 1] - w[..., 1] * dp[..., 0]) / den
    i, j = np.nonzero((u >= 0) & (u < 1) & (v >= 0) & (v < 1))
    return p[i] + u[i, j, None] * (p[i + 1] - p[i])


def merged(points, tol):
    out = []
    for x in points:
        if all(np.linalg.norm(x - y) > tol for y in out):
            out.append(x)
    return np.array(out).reshape(-1, 2)


def random_spline(seed, n=12, degree=3):
    return sl.BSpline.clamped(np.random.default_rng(seed).uniform(-1, 1, (n, 2)), degree)


@pytest.mark.parametrize("seed", range(6))
def test_bspline_pairs_match_dense_polyline_crossings_and_are_symmetric(seed):
    a, b = random_spline(seed), random_spline(100 + seed, n=9, degree=2)
    hits = ops.intersect(a, b)
    np.testing.assert_allclose(a(hits[:, 0]), b(hits[:, 1]), atol=1e-9)
    ref = merged(polyline_crossings(a, b), 1e-3)
    assert len(hits) == len(ref)
    for x in a(hits[:, 0]) if len(hits) else []:
        assert np.linalg.norm(ref - x, axis=1).min() < 1e-3      # polyline error ~ h^2
    swapped = ops.intersect(b, a)[:, ::-1]
    np.testing.assert_allclose(swapped[np.argsort(swapped[:, 0])], hits, atol=1e-9)


def test_nurbs_circle_and_bspline_and_catmull_rom_crossings():
    circle = sl.NURBS.circle((0.0, 0.0), 1.0)
    line = sl.BSpline.clamped([[-2.0, 0.3], [0.0, 0.3], [2.0, 0.3]], 1)
    hits = ops.intersect(circle, line)
    x = np.sqrt(1 - 0.3**2)
    got = np.sort(circle(hits[:, 0])[:, 0])
    np.testing.assert_allclose(got, [-x, x], atol=1e-12)        # y = 0.3 meets x^2 + y^2 = 1
    cr = sl.CatmullRom(np.random.default_rng(2).uniform(-1, 1, (10, 2)))
    spline = random_spline(4)
    hits = ops.intersect(cr, spline)
    ref = merged(polyline_crossings(cr, spline), 1e-3)
    assert len(hits) == len(ref) > 0
    np.testing.assert_allclose(cr(hits[:, 0]), spline(hits[:, 1]), atol=1e-9)


def test_tangential_contact_of_a_multi_span_bspline_is_found_once():
    # y = x^2 on [-1, 1] as a quadratic Bézier, knots inserted: three spans of one parabola
    parabola = sl.BSpline.clamped([[-1.0, 1.0], [0.0, -1.0], [1.0, 1.0]], 2)
    spans = parabola.insert_knot(0.3).insert_knot(0.75)
    axis = sl.BSpline.clamped([[-2.0, 0.0], [2.0, 0.0]], 1)
    for curve in (parabola, spans):
        hit = ops.intersect(curve, axis)
        assert hit.shape == (1, 2)
        np.testing.assert_allclose(curve(hit[0, 0]), [0.0, 0.0], atol=1e-6)
    # tangent at a knot: the touching point is a span boundary
    at_knot = parabola.insert_knot(0.5)
    hit = ops.intersect(at_knot, axis)
    assert hit.shape == (1, 2) and abs(hit[0, 0] - 0.5) < 1e-6
    # lifted by 1e-3 the curves do not meet
    above = sl.BSpline.clamped([[-2.0, -1e-3], [2.0, -1e-3]], 1)
    assert ops.intersect(spans, above).shape == (0, 2)


def test_curves_far_apart_and_3d_bsplines():
    a = random_spline(1)
    far = sl.BSpline.clamped(np.random.default_rng(3).uniform(5, 6, (8, 2)), 3)
    assert ops.intersect(a, far).shape == (0, 2)
    rng = np.random.default_rng(9)
    c = sl.BSpline.clamped(rng.normal(size=(10, 3)), 3)
    p, d = c(0.37), np.array([0.2, 0.9, -0.4])
    line = sl.BSpline.clamped([p - d, p + d], 1)
    hits = ops.intersect(c, line)
    assert np.any(np.all(np.isclose(hits, [0.37, 0.5], atol=1e-10), axis=1))
