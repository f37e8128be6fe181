"""Formula surfaces, revolution and sweep: implicit equations, exact partials, frames."""

import numpy as np
import pytest
from numeric_checks import finite_partial

import splinelab as sl
from splinelab.surfaces.parametric import ellipsoid, revolution, sphere, sweep, torus

U = np.linspace(0, 2 * np.pi, 13)
V = np.linspace(-1.5, 1.5, 7)


@pytest.mark.parametrize("surface", [ellipsoid((1, 2, 3), 3, 2, 1), torus((0, 0, 1), 2, 0.5),
                                     sphere((0, 0, 0), 2)])
def test_formula_partials_match_finite_differences(surface):
    for du, dv in [(1, 0), (0, 1), (1, 1), (2, 0), (0, 2)]:
        want = finite_partial(surface, 0.7, 0.3, du, dv)
        np.testing.assert_allclose(surface.derivative(du, dv)(0.7, 0.3), want, atol=2e-6)


def test_implicit_equations():
    p = ellipsoid((1, 2, 3), 3, 2, 1)(U, V) - [1, 2, 3]
    np.testing.assert_allclose((p[..., 0] / 3) ** 2 + (p[..., 1] / 2) ** 2 + p[..., 2] ** 2, 1,
                               atol=1e-14)
    q = torus((0, 0, 0), 2, 0.5)(U, U)
    rho = np.hypot(q[..., 0], q[..., 1])
    np.testing.assert_allclose((rho - 2) ** 2 + q[..., 2] ** 2, 0.25, atol=1e-14)


def test_sphere_normals_are_radial_including_the_poles():
    s = sphere((0, 0, 0), 1.0)
    np.testing.assert_allclose(s.normal(U, V), s(U, V), atol=1e-14)
    np.testing.assert_allclose(s.derivative(1, 0)(0.3, np.pi / 2), 0, atol=1e-15)  # degenerate
    np.testing.assert_allclose(s.normal(0.3, np.pi / 2), [0, 0, 1], atol=1e-14)
    np.testing.assert_allclose(s.normal(0.3, -np.pi / 2), [0, 0, -1], atol=1e-14)


def test_revolution_of_a_profile():
    profile = sl.Bezier([[1.0, 0.0], [2.0, 1.0], [1.0, 2.0]])  # (radius, height)
    surf = revolution(profile)
    t = np.linspace(0, 1, 5)
    pts = surf(t, np.linspace(0, 2 * np.pi, 9))
    np.testing.assert_allclose(np.linalg.norm(pts[..., :2], axis=-1),
                               np.broadcast_to(profile(t)[:, :1], (5, 9)), atol=1e-14)
    np.testing.assert_allclose(pts[..., 2], np.broadcast_to(profile(t)[:, 1:], (5, 9)), atol=1e-14)
    for du, dv in [(1, 0), (0, 1), (1, 1), (0, 2)]:
        np.testing.assert_allclose(surf.derivative(du, dv)(0.4, 0.3),
                                   finite_partial(surf, 0.4, 0.3, du, dv), atol=2e-6)
    # a 3D curve about a tilted axis: every point keeps its distance to the axis
    curve = sl.Bezier([[1.0, 0, 0], [1, 1, 1], [0, 2, 1]])
    k = np.array([1.0, 1.0, 0.0]) / np.sqrt(2)
    tilted = revolution(curve, (0, 0, 0), k, np.pi)
    pts = tilted(t, np.linspace(0, np.pi, 7))
    dist = np.linalg.norm(pts - (pts @ k)[..., None] * k, axis=-1)
    np.testing.assert_allclose(dist, np.broadcast_to(
        np.linalg.norm(curve(t) - (curve(t) @ k)[:, None] * k, axis=1)[:, None], (5, 7)),
        atol=1e-14)


@pytest.mark.parametrize("frame", ["rmf", "frenet"])
def test_sweep_frames_and_partials(frame):
    path = sl.Bezier([[0.0, 0, 0], [1, 0, 1], [1, 1, 2], [0, 1, 3]])
    profile = sl.Bezier([[0.1, 0.0], [0.1, 0.1], [0.0, 0.1]])
    surf = sweep(profile, path, frame)
    t = np.linspace(0, 1, 40)
    tan, n, b = surf.frame(t)
    for x, y in [(tan, n), (tan, b), (n, b)]:
        np.testing.assert_allclose(np.sum(x * y, axis=1), 0, atol=1e-13)
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1, atol=1e-14)
    # profile points stay at their distance from the path
    s = np.linspace(0, 1, 6)
    d = np.linalg.norm(surf(s, t) - path(t)[None], axis=-1)
    np.testing.assert_allclose(d, np.broadcast_to(np.linalg.norm(profile(s), axis=1)[:, None],
                                                  (6, 40)), atol=1e-13)
    for du, dv in [(1, 0), (0, 1), (2, 0)]:
        np.testing.assert_allclose(surf.derivative(du, dv)(0.4, 0.3),
                                   finite_partial(surf, 0.4, 0.3, du, dv), atol=2e-6)
    with pytest.raises(ValueError, match="dv=2"):
        surf.derivative(0, 2)(0.4, 0.3)


def test_rotation_minimizing_frame_twists_less_than_frenet():
    # along a helix the Frenet normal turns about the tangent; the RMF does not:
    # its normal's rate of change is parallel to the tangent (N' = -(N·T')T)
    path = sl.Bezier([[1.0, 0, 0], [1, 1, 0.5], [-1, 1, 1], [-1, 0, 1.5]])
    rmf = sweep(sl.Bezier([[0.1, 0.0], [0.0, 0.1]]), path, "rmf")
    t = np.linspace(0.05, 0.95, 50)
    h = 1e-5
    _, n_plus, _ = rmf.frame(t + h)
    tan, _, b = rmf.frame(t)
    _, n_minus, _ = rmf.frame(t - h)
    dn = (n_plus - n_minus) / (2 * h)
    np.testing.assert_allclose(np.sum(dn * b, axis=1), 0, atol=1e-6)  # no twist about T


def test_bad_input():
    with pytest.raises(ValueError, match="rx"):
        ellipsoid((0, 0, 0), -1, 1, 1)
    with pytest.raises(ValueError, match="axis"):
        revolution(sl.Bezier([[1.0, 0], [1, 1]]), axis=(0, 0, 0))
    with pytest.raises(ValueError, match="profile"):
        sweep(sl.Bezier([[0.0, 0, 0], [1, 1, 1]]), sl.Bezier([[0.0, 0, 0], [1, 1, 1]]))
    with pytest.raises(ValueError, match="frame"):
        sweep(sl.Bezier([[0.0, 0], [1, 1]]), sl.Bezier([[0.0, 0, 0], [1, 1, 1]]), "twisty")
