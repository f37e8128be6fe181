"""Surface derivatives: a polynomial patch's partial is the patch of its differenced net
(control points, degrees and iso-curves of the partial); other surfaces return a partial
surface without control points. Checked against central differences of the surface."""

import numpy as np
import pytest
from numeric_checks import finite_partial

import splinelab as sl
from splinelab.surfaces import BezierPatch, BicubicPatch, BSplinePatch, NURBSPatch
from splinelab.surfaces.parametric import ellipsoid, revolution, sweep, torus

RNG = np.random.default_rng(16)
NET = RNG.normal(size=(4, 5, 3))
KU = [0, 0, 0, 0.4, 1, 1, 1]          # degree 2, 4 control points
KV = [0, 0, 0, 0, 0.5, 1, 1, 1, 1]    # degree 3, 5 control points


def _surfaces():
    return {
        "bezier": BezierPatch(NET),
        "bspline": BSplinePatch(KU, KV, NET, 2, 3),
        "bicubic-hermite": BicubicPatch(RNG.normal(size=(4, 4, 3)), "hermite"),
        "bicubic-bspline": BicubicPatch(RNG.normal(size=(4, 4, 3)), "bspline"),
        "nurbs": NURBSPatch(KU, KV, NET, RNG.uniform(0.5, 2.0, size=(4, 5)), 2, 3),
        "torus": torus(),
        "ellipsoid": ellipsoid(rx=2.0, ry=1.0, rz=0.5),
        "revolution": revolution(sl.Bezier([[1.0, 0.0], [2.0, 1.0], [1.0, 2.0]])),
        "sweep": sweep(sl.Bezier([[0.1, 0.0], [0.0, 0.1], [-0.1, 0.0]]),
                       sl.Bezier([[0.0, 0, 0], [1, 1, 0], [2, 0, 1], [3, 1, 1]])),
    }


SURFACES = _surfaces()
ORDERS = [(1, 0), (0, 1), (2, 0), (0, 2), (1, 1)]


def _inner(surface, n):
    """n interior parameters per direction, off the knots (central differences need smoothness)."""
    (u0, u1), (v0, v1) = surface.domain
    x = np.linspace(0, 1, n + 2)[1:-1] + 0.037
    return u0 + x * (u1 - u0), v0 + x * (v1 - v0)


@pytest.mark.parametrize("name", sorted(SURFACES))
@pytest.mark.parametrize("order", ORDERS)
def test_partial_matches_central_differences(name, order):
    s = SURFACES[name]
    if name == "sweep" and order[1] > 1:
        pytest.skip("a swept surface provides partials of order <= 1 along the path")
    d = s.derivative(*order)
    u, v = _inner(s, 4)
    h = 1e-3 * (s.domain[0][1] - s.domain[0][0])
    want = np.array([[finite_partial(s, a, b, *order, h=h) for b in v] for a in u])
    scale = max(1.0, np.abs(want).max())
    np.testing.assert_allclose(d(u, v), want, atol=1e-4 * scale)
    np.testing.assert_allclose(d(u, v[:4], grid=False), np.diagonal(d(u, v[:4])).T,
                               atol=1e-12 * scale)


@pytest.mark.parametrize("name", sorted(SURFACES))
@pytest.mark.parametrize("order", ORDERS)
def test_iso_curves_of_a_partial_are_its_own(name, order):
    s = SURFACES[name]
    if name == "sweep" and order[1] > 1:
        pytest.skip("a swept surface provides partials of order <= 1 along the path")
    d = s.derivative(*order)
    u, v = _inner(s, 5)
    if not hasattr(d, "iso_u"):
        # a partial surface without a family: no stale defining data to read
        assert not hasattr(d, "control_points") and not hasattr(d, "iso_v")
        return
    for u0 in u[[0, 3]]:
        np.testing.assert_allclose(d.iso_u(u0)(v), d(u0, v), atol=1e-11)
    for v0 in v[[1, 4]]:
        np.testing.assert_allclose(d.iso_v(v0)(u), d(u, v0), atol=1e-11)


def test_bezier_partial_is_the_differenced_net():
    d = BezierPatch(NET).derivative(1, 0)
    assert type(d) is BezierPatch and (d.degree_u, d.degree_v) == (2, 4)
    np.testing.assert_allclose(d.control_points, 3 * (NET[1:] - NET[:-1]), atol=1e-15)
    d2 = BezierPatch(NET).derivative(0, 2)
    np.testing.assert_allclose(d2.control_points,
                               12 * (NET[:, 2:] - 2 * NET[:, 1:-1] + NET[:, :-2]), atol=1e-14)
    # past the degree the partial is the zero patch
    zero = BezierPatch(NET).derivative(4, 0)
    assert zero.degree_u == 0 and not np.any(zero(np.linspace(0, 1, 3), 0.5))


def test_bspline_partial_keeps_family_and_domain():
    s = BSplinePatch(KU, KV, NET, 2, 3, extrapolate=True)
    d = s.derivative(1, 2)
    assert type(d) is BSplinePatch and (d.degree_u, d.degree_v) == (1, 1)
    assert d.domain == s.domain and d.extrapolate
    np.testing.assert_allclose(d.knots_u, KU[1:-1])
    np.testing.assert_allclose(d.knots_v, KV[2:-2])


def test_nurbs_partial_has_no_control_points_and_composes():
    s = SURFACES["nurbs"]
    d = s.derivative(1, 0).derivative(0, 1)
    assert not hasattr(d, "control_points") and not hasattr(d, "weights")
    np.testing.assert_allclose(d(0.3, 0.6), s.derivative(1, 1)(0.3, 0.6), atol=1e-12)
