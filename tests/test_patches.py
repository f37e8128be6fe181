"""Tensor-product patches against the tensor product of curve evaluations, and properties."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numeric_checks import finite_partial

import splinelab as sl
from splinelab.surfaces import BezierPatch, BicubicPatch, BSplinePatch, NURBSPatch

U = np.linspace(0, 1, 7)
V = np.linspace(0, 1, 9)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), nu=st.integers(1, 5), nv=st.integers(1, 5))
def test_bezier_patch_is_the_tensor_product_of_bezier_curves(seed, nu, nv):
    rng = np.random.default_rng(seed)
    net = rng.normal(size=(nu + 1, nv + 1, 3))
    patch = BezierPatch(net)
    assert (patch.degree_u, patch.degree_v) == (nu, nv)
    # evaluate each row as a Bézier curve in v, then the results as a curve in u
    rows = np.stack([sl.Bezier(net[i])(V) for i in range(nu + 1)])  # (nu+1, len(V), 3)
    want = np.stack([sl.Bezier(rows[:, j])(U) for j in range(V.size)], axis=1)
    np.testing.assert_allclose(patch(U, V), want, atol=1e-13)
    np.testing.assert_allclose(patch(U, V[:7], grid=False), np.diagonal(patch(U, V[:7])).T,
                               atol=1e-13)
    # corners interpolate; boundary and isoparametric curves are Bézier curves
    corners = {(0, 0): (0, 0), (-1, 0): (1, 0), (0, -1): (0, 1), (-1, -1): (1, 1)}
    for (i, j), (u, v) in corners.items():
        np.testing.assert_allclose(patch(u, v), net[i, j], atol=1e-14)
    np.testing.assert_allclose(patch.iso_u(0.3)(V), patch(0.3, V), atol=1e-13)
    np.testing.assert_allclose(patch.iso_v(0.6)(U), patch(U, 0.6), atol=1e-13)
    np.testing.assert_allclose(patch.boundary()[2](U), patch(U, 0.0), atol=1e-13)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_partials_and_normals(seed):
    rng = np.random.default_rng(seed)
    patch = BezierPatch(rng.normal(size=(4, 3, 3)))
    u, v = rng.uniform(0.1, 0.9, 2)
    for du, dv in [(1, 0), (0, 1), (1, 1), (2, 0), (0, 2)]:
        want = finite_partial(patch, u, v, du, dv)
        np.testing.assert_allclose(patch.derivative(du, dv)(u, v), want,
                                   atol=1e-5 * max(1, np.abs(want).max()))
    n = patch.normal(U, V)
    np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1.0, atol=1e-12)
    qu, qv = patch.derivative(1, 0)(U, V), patch.derivative(0, 1)(U, V)
    scale = np.linalg.norm(qu, axis=-1) * np.linalg.norm(qv, axis=-1)
    ok = scale > 1e-6
    assert np.all(np.abs(np.sum(n * qu, axis=-1))[ok] < 1e-10 * (1 + scale[ok]))
    assert np.all(np.abs(np.sum(n * qv, axis=-1))[ok] < 1e-10 * (1 + scale[ok]))


def test_normal_at_a_degenerate_corner():
    # collapse the v = 0 edge to one point (a triangle-like patch): Q_u = 0 along it
    rng = np.random.default_rng(1)
    net = rng.normal(size=(4, 4, 3))
    net[:, 0] = net[0, 0]
    patch = BezierPatch(net)
    np.testing.assert_allclose(patch.derivative(1, 0)(0.5, 0.0), 0, atol=1e-14)
    n0 = patch.normal(0.5, 0.0)
    near = patch.normal(0.5, 1e-6)
    np.testing.assert_allclose(np.linalg.norm(n0), 1.0)
    assert np.dot(n0, near) > 1 - 1e-4  # the limit of the normals as v -> 0+


def test_bspline_patch_matches_tensor_product_of_bspline_bases():
    rng = np.random.default_rng(2)
    ku = np.r_[0, 0, 0, 0, 0.4, 1, 1, 1, 1.0]
    kv = np.r_[0, 0, 0, 0.3, 0.3, 1, 1, 1.0]
    net = rng.normal(size=(5, 5, 3))
    patch = BSplinePatch(ku, kv, net, 3, 2)
    assert patch.domain == ((0.0, 1.0), (0.0, 1.0))
    rows = np.stack([sl.BSpline(kv, net[i], 2)(V) for i in range(5)])
    want = np.stack([sl.BSpline(ku, rows[:, j], 3)(U) for j in range(V.size)], axis=1)
    np.testing.assert_allclose(patch(U, V), want, atol=1e-13)
    np.testing.assert_allclose(patch.iso_u(0.45)(V), patch(0.45, V), atol=1e-13)
    np.testing.assert_allclose(patch.iso_v(0.2)(U), patch(U, 0.2), atol=1e-13)
    u, v = 0.55, 0.7
    for du, dv in [(1, 0), (0, 1), (1, 1)]:
        np.testing.assert_allclose(patch.derivative(du, dv)(u, v),
                                   finite_partial(patch, u, v, du, dv), atol=1e-5)


def test_bicubic_matrix_form_for_every_basis():
    rng = np.random.default_rng(3)
    g = rng.normal(size=(4, 4, 3))
    for name, m in [("bezier", sl.basis.BEZIER), ("hermite", sl.basis.HERMITE),
                    ("bspline", sl.basis.BSPLINE), ("catmull_rom", sl.basis.CATMULL_ROM)]:
        patch = BicubicPatch(g, name)
        uu = sl.basis.power_basis(3, U) @ m  # U·M
        vv = sl.basis.power_basis(3, V) @ m  # V·M
        want = np.einsum("ai,ijd,bj->abd", uu, g, vv)  # U·M·G·Mᵀ·Vᵀ per coordinate
        np.testing.assert_allclose(patch(U, V), want, atol=1e-12)
        np.testing.assert_allclose(patch.to_bezier()(U, V), want, atol=1e-12)
    # a Hermite patch interpolates its corner points and corner tangents
    h = BicubicPatch(g, "hermite")
    np.testing.assert_allclose(h(0, 0), g[0, 0]) and np.testing.assert_allclose(h(1, 1), g[1, 1])
    np.testing.assert_allclose(h.derivative(1, 0)(0, 0), g[2, 0], atol=1e-13)
    np.testing.assert_allclose(h.derivative(0, 1)(0, 0), g[0, 2], atol=1e-13)
    np.testing.assert_allclose(h.derivative(1, 1)(0, 0), g[2, 2], atol=1e-13)  # twist


def test_affine_invariance_and_convex_hull():
    rng = np.random.default_rng(4)
    net = rng.normal(size=(4, 4, 3))
    a, b = rng.normal(size=(3, 3)), rng.normal(size=3)
    np.testing.assert_allclose(BezierPatch(net @ a.T + b)(U, V), BezierPatch(net)(U, V) @ a.T + b,
                               atol=1e-12)
    # the patch lies inside the bounding box of its net (a consequence of the hull property)
    pts = BezierPatch(net).sample(30, 30).reshape(-1, 3)
    flat = net.reshape(-1, 3)
    assert np.all(pts >= flat.min(axis=0) - 1e-12) and np.all(pts <= flat.max(axis=0) + 1e-12)


def test_nurbs_patch_reproduces_a_cylinder_exactly():
    circle = sl.NURBS.circle([0.0, 0.0], 2.0)
    pts2 = circle.control_points
    net = np.stack([np.column_stack([pts2, np.full(9, z)]) for z in (0.0, 3.0)], axis=1)
    weights = np.stack([circle.weights, circle.weights], axis=1)
    patch = NURBSPatch(circle.knots, [0, 0, 1, 1], net, weights, 2, 1)
    p = patch(np.linspace(0, 1, 301), np.linspace(0, 1, 5))
    np.testing.assert_allclose(np.linalg.norm(p[..., :2], axis=-1), 2.0, atol=1e-14)
    n = patch.normal(np.linspace(0, 1, 50), np.array([0.5]))[:, 0]
    radial = patch(np.linspace(0, 1, 50), 0.5)[:, :2] / 2.0
    np.testing.assert_allclose(np.abs(np.sum(n[:, :2] * radial, axis=1)), 1.0, atol=1e-12)
    u, v = 0.37, 0.4
    for du, dv in [(1, 0), (2, 0), (1, 1)]:
        np.testing.assert_allclose(patch.derivative(du, dv)(u, v),
                                   finite_partial(patch, u, v, du, dv), atol=2e-5)


@pytest.mark.parametrize(
    "make, match",
    [
        (lambda: BezierPatch(np.zeros((3, 3))), "control_points"),
        (lambda: BezierPatch([[[0, 0, np.nan]]]), "NaN"),
        (lambda: BicubicPatch(np.zeros((3, 4, 3))), "geometry"),
        (lambda: BicubicPatch(np.zeros((4, 4, 3)), "cubic"), "basis"),
        (lambda: BSplinePatch([0, 0, 1, 1], [0, 0, 1, 1], np.zeros((2, 3, 3)), 1, 1), "knots_v"),
        (lambda: NURBSPatch([0, 0, 1, 1], [0, 0, 1, 1], np.zeros((2, 2, 3)),
                            [[1, 1], [1, 0]], 1, 1), "weights"),
        (lambda: BezierPatch(np.zeros((2, 2, 3)))(1.5, 0.5), "u="),
        (lambda: BezierPatch(np.zeros((2, 2, 3)))(0.5, np.nan), "v"),
        (lambda: BezierPatch(np.zeros((2, 2, 2))).normal(0.5, 0.5), "3D"),
    ],
)
def test_bad_input(make, match):
    with pytest.raises((ValueError, TypeError), match=match):
        make()


def test_extrapolate_must_be_a_flag():
    with pytest.raises(TypeError, match="extrapolate"):
        BezierPatch(np.zeros((2, 2, 3)), extrapolate="no")
    patch = BezierPatch(np.zeros((2, 2, 3)), extrapolate=True)
    assert patch(1.5, -0.5).shape == (3,)
