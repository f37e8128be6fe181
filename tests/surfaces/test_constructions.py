"""Constructions: the two-patch cylinder (exact NURBS and cubic Bézier with its radial error,
checked against SymPy) and the exact sphere from eight rational patches."""

import numpy as np
import pytest

import splinelab as sl
from splinelab.surfaces import (
    cylinder_bezier,
    cylinder_nurbs,
    cylinder_radial_error,
    patch_junction,
    sphere_patches,
)

U = np.linspace(0, 1, 31)


@pytest.mark.parametrize(("r", "h"), [(1.0, 1.0), (2.5, 0.4)])
def test_nurbs_cylinder_is_exact_and_closed(r, h):
    c = np.array([1.0, -2.0, 0.5])
    a, b = cylinder_nurbs(r, h, c)
    for p in (a, b):
        q = p(U, U) - c
        np.testing.assert_allclose(np.hypot(q[..., 0], q[..., 1]), r, atol=1e-12)
        np.testing.assert_allclose(q[0, :, 2], np.linspace(0, h, 31), atol=1e-12)
    # the first half's bottom edge is the exact NURBS semicircle (independent curve class)
    arc = sl.NURBS.arc((0.0, 0.0), r, 0.0, np.pi)
    np.testing.assert_allclose(a(U, 0.0)[:, :2] - c[:2], arc(U), atol=1e-12)
    # together the halves cover every angle: a takes y >= 0, b y <= 0
    assert np.all((a(U, U) - c)[..., 1] >= -1e-12) and np.all((b(U, U) - c)[..., 1] <= 1e-12)
    # both seams are C1 (the arc is parametrized symmetrically)
    assert patch_junction(a, b, "u1", "u0").C == 1
    assert patch_junction(b, a, "u1", "u0").C == 1


def test_bezier_cylinder_control_points_and_half_turn():
    a, b = cylinder_bezier(2.0, 3.0)
    p = a.control_points
    np.testing.assert_allclose(p[:, 0, :2], [[2, 0], [2, 8 / 3], [-2, 8 / 3], [-2, 0]])
    np.testing.assert_allclose(p[0, :, 2], [0, 1, 2, 3])
    np.testing.assert_allclose(b.control_points[..., :2], -p[..., :2])
    np.testing.assert_allclose(b.control_points[..., 2], p[..., 2])
    for j in (patch_junction(a, b), patch_junction(b, a)):
        assert (j.C, j.G) == (1, 1)


def test_bezier_cylinder_radial_error_matches_sympy():
    sp = pytest.importorskip("sympy")
    t, k = sp.symbols("t"), sp.Rational(4, 3)
    x = (1 - t) ** 3 + 3 * t * (1 - t) ** 2 - 3 * t**2 * (1 - t) - t**3
    y = 3 * t * (1 - t) ** 2 * k + 3 * t**2 * (1 - t) * k
    rho2 = sp.expand(x**2 + y**2)
    crit = [s for s in sp.Poly(sp.diff(rho2, t), t).nroots() if abs(sp.im(s)) < 1e-14
            and 0 < sp.re(s) < 1]
    worst = max(float(sp.sqrt(rho2.subs(t, sp.re(s)))) for s in crit) - 1
    for r in (1.0, 3.0):
        hi, lo = cylinder_radial_error(cylinder_bezier(r, 1.0)[0], r)
        assert hi == pytest.approx(worst, abs=1e-7)
        assert lo == pytest.approx(0.0, abs=1e-12)        # exact at t = 0, 1/2, 1
    assert 0.018 < worst < 0.0185


def test_sphere_patches_are_exact_with_outward_unit_normals():
    c = np.array([0.5, 0.0, -1.0])
    patches = sphere_patches(1.5, c)
    assert len(patches) == 8
    octants = set()
    for p in patches:
        q = p(U, U) - c
        np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1.5, atol=1e-12)
        n = p.normal(U, U)              # includes the degenerate pole edge
        np.testing.assert_allclose(n, q / 1.5, atol=1e-9)
        octants.add(tuple(np.sign(q[15, 15]).astype(int)))
    assert len(octants) == 8
    # neighbours meet with one tangent plane (around each hemisphere and at the equator)
    for i in range(4):       # north runs counter-clockwise, south (flipped in u) clockwise
        assert patch_junction(patches[i], patches[(i + 1) % 4], "u1", "u0").G == 1
        assert patch_junction(patches[4 + i], patches[4 + (i - 1) % 4], "u1", "u0").G == 1
    for i in range(4):
        assert patch_junction(patches[i], patches[4 + i], "v0", "v0").G == 1


def test_bad_input():
    with pytest.raises(ValueError, match="radius"):
        cylinder_nurbs(-1.0, 1.0)
    with pytest.raises(ValueError, match="height"):
        cylinder_bezier(1.0, 0.0)
    with pytest.raises(ValueError, match="center"):
        sphere_patches(1.0, (0.0, 0.0))
