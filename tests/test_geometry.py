"""Frenet frame, signed curvature, torsion: closed forms, SymPy, Frenet–Serret by differences."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import splinelab as sl
from splinelab import geometry as geo

finite = st.floats(-5, 5, allow_nan=False, allow_infinity=False)


class Helix(sl.Curve):
    """r(t) = (a cos t, a sin t, b t): the closed-form test curve (independent of power form)."""

    def __init__(self, a, b, nu=0):
        self.a, self.b, self.nu = a, b, nu
        self._domain = (0.0, 4 * np.pi)
        self._dim = 3

    def _evaluate(self, t):
        ph = t + self.nu * np.pi / 2
        z = self.b * t if self.nu == 0 else np.full_like(t, self.b if self.nu == 1 else 0.0)
        return np.stack([self.a * np.cos(ph), self.a * np.sin(ph), z], axis=1)

    def _derivative(self):
        return Helix(self.a, self.b, self.nu + 1)


@settings(max_examples=60, deadline=None)
@given(st.floats(0.1, 5), st.floats(-5, 5), st.floats(0, 4 * np.pi))
def test_helix_curvature_and_torsion_closed_forms(a, b, t):
    h = Helix(a, b)
    assert np.isclose(h.curvature(t), a / (a**2 + b**2), rtol=1e-12)
    assert np.isclose(h.torsion(t), b / (a**2 + b**2), rtol=1e-12, atol=1e-15)
    assert np.isclose(np.linalg.norm(geo.curvature_vector(h, t)), a / (a**2 + b**2))


def _random_cubic(rng, dim):
    return sl.PowerCurve(rng.normal(size=(4, dim)))


@pytest.mark.parametrize("seed", range(10))
def test_frenet_frame_orthonormal_right_handed(seed):
    rng = np.random.default_rng(seed)
    c = _random_cubic(rng, 3)
    t = np.linspace(0, 1, 17)
    T, N, B = c.frenet(t)
    F = np.stack([T, N, B], axis=1)  # (m, 3, 3), rows T, N, B
    assert np.allclose(F @ F.transpose(0, 2, 1), np.eye(3), atol=1e-12)
    assert np.allclose(np.linalg.det(F), 1.0)
    d1, d2 = c.derivative(1)(t), c.derivative(2)(t)
    assert np.allclose(np.sum(T * d1, axis=1), np.linalg.norm(d1, axis=1))
    # the osculating plane: r'' lies in span(T, N) and has a positive N component
    assert np.allclose(np.sum(B * d2, axis=1), 0, atol=1e-10)
    assert np.all(np.sum(N * d2, axis=1) > 0)


@pytest.mark.parametrize("seed", range(5))
def test_frenet_serret_equations_by_central_differences(seed):
    # dT/ds = κN, dN/ds = -κT + τB, dB/ds = -τN, with d/ds = (1/|r'|) d/dt
    rng = np.random.default_rng(100 + seed)
    c = _random_cubic(rng, 3)
    t = np.linspace(0.2, 0.8, 7)
    h = 1e-5
    Tp, Np, Bp = c.frenet(t + h)
    Tm, Nm, Bm = c.frenet(t - h)
    T, N, B = c.frenet(t)
    speed = c.speed(t)[:, None]
    kap, tau = c.curvature(t)[:, None], c.torsion(t)[:, None]
    dT, dN, dB = ((p - m) / (2 * h) / speed for p, m in ((Tp, Tm), (Np, Nm), (Bp, Bm)))
    assert np.allclose(dT, kap * N, atol=1e-5 * (1 + np.abs(kap).max()))
    assert np.allclose(dN, -kap * T + tau * B, atol=1e-5 * (1 + np.abs(kap).max()))
    assert np.allclose(dB, -tau * N, atol=1e-5 * (1 + np.abs(tau).max()))


def test_torsion_matches_sympy_for_a_polynomial_curve():
    t = sp.symbols("t")
    coeffs = [[1, -2, 3], [2, 1, -1], [0, 3, 2], [1, 1, 1]]  # rows t^3, t^2, t, 1
    r = sp.Matrix([sum(coeffs[i][j] * t ** (3 - i) for i in range(4)) for j in range(3)])
    d1, d2, d3 = r.diff(t), r.diff(t, 2), r.diff(t, 3)
    cr = d1.cross(d2)
    tau = sp.lambdify(t, cr.dot(d3) / cr.dot(cr))
    kap = sp.lambdify(t, sp.sqrt(cr.dot(cr)) / sp.sqrt(d1.dot(d1)) ** 3)
    c = sl.PowerCurve(coeffs)
    for tv in np.linspace(0, 1, 9):
        assert np.isclose(c.torsion(tv), tau(tv), rtol=1e-12)
        assert np.isclose(c.curvature(tv), kap(tv), rtol=1e-12)


def test_planar_curve_in_3d_has_zero_torsion_and_line_raises():
    c = sl.PowerCurve([[1, 2, 0], [0, -1, 0], [3, 0, 0], [0, 0, 1]])
    assert np.allclose(c.torsion(np.linspace(0, 1, 5)), 0)
    assert np.allclose(np.abs(c.frenet(0.3)[2]), [0, 0, 1])
    line = sl.PowerCurve([[1, 2, 3], [0, 0, 0]])
    with pytest.raises(ValueError, match="curvature vanishes"):
        line.torsion(0.5)
    with pytest.raises(ValueError, match="curvature vanishes"):
        line.frenet(0.5)


def test_signed_curvature_of_circles_both_ways():
    # quadratic-free check: a circle of radius R as an exact analytic Curve
    class Circle(sl.Curve):
        def __init__(self, R, sign, nu=0):
            self.R, self.s, self.nu = R, sign, nu
            self._domain, self._dim = (0.0, 6.0), 2

        def _evaluate(self, t):
            ph = self.s * t + self.nu * np.pi / 2
            return self.R * self.s**self.nu * np.stack([np.cos(ph), np.sin(ph)], axis=1)

        def _derivative(self):
            return Circle(self.R, self.s, self.nu + 1)

    t = np.linspace(0, 6, 13)
    ccw, cw = Circle(2.0, 1), Circle(2.0, -1)
    assert np.allclose(ccw.signed_curvature(t), 0.5)
    assert np.allclose(cw.signed_curvature(t), -0.5)
    T, N = ccw.frenet(t)
    assert np.allclose(N, -ccw(t) / 2.0)  # left normal points to the centre on a ccw circle


@settings(max_examples=50, deadline=None)
@given(st.lists(finite, min_size=8, max_size=8), st.floats(0, 1))
def test_2d_frame_and_signed_curvature_consistent(vals, t):
    c = sl.PowerCurve(np.reshape(vals, (4, 2)))
    d1 = c.derivative(1)(t)
    assume(np.linalg.norm(d1) > 1e-3)
    T, N = c.frenet(t)
    assert np.isclose(np.dot(T, N), 0, atol=1e-12)
    assert np.isclose(np.cross(np.append(T, 0), np.append(N, 0))[2], 1.0)  # N = T turned +90°
    ks = c.signed_curvature(t)
    d2 = c.derivative(2)(t)
    # both the cross product and the projection r'' - (r''·T)T cancel when r'' is nearly
    # parallel to r': absolute rounding ~ eps·|r''|/|r'|^2, so the bound scales with that
    scale = np.linalg.norm(d2) / np.dot(d1, d1)
    kv = np.linalg.norm(geo.curvature_vector(c, t))
    assert np.isclose(abs(ks), kv, rtol=1e-12, atol=1e-14 * scale)
    assert np.isclose(abs(ks), c.curvature(t), rtol=1e-12, atol=1e-14 * scale)
    assert np.allclose(geo.curvature_vector(c, t), ks * N, atol=1e-9 * (1 + abs(ks)))
    assert np.isclose(geo.curvature_binormal(c, t), ks)


def test_curvature_binormal_is_kappa_times_B():
    c = sl.PowerCurve([[1, -2, 3], [2, 1, -1], [0, 3, 2], [1, 1, 1]])
    t = np.linspace(0, 1, 6)
    _, _, B = c.frenet(t)
    assert np.allclose(geo.curvature_binormal(c, t), c.curvature(t)[:, None] * B)


def test_bad_input_raises():
    cusp = sl.PowerCurve([[1, 0], [0, 1], [0, 0], [0, 0]])  # (t^3, t^2): r'(0) = 0
    with pytest.raises(ValueError, match="tangent vector vanishes"):
        cusp.frenet(0.0)
    with pytest.raises(ValueError, match="tangent vector vanishes"):
        cusp.signed_curvature(0.0)
    c3 = sl.PowerCurve([[1, 0, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(ValueError, match="2D"):
        c3.signed_curvature(0.5)
    c4 = sl.PowerCurve(np.eye(4))
    with pytest.raises(ValueError, match="curve"):
        c4.frenet(0.5)
    with pytest.raises(ValueError, match="3D"):
        cusp.torsion(0.5)
    with pytest.raises(ValueError, match="outside the domain"):
        c3.torsion(2.0)


def test_segment_distances_hand_values():
    a, b = np.array([0.0, 0.0]), np.array([2.0, 0.0])
    pts = np.array([[1.0, 1.0], [-3.0, 4.0], [5.0, -4.0], [0.5, 0.0]])
    # above the middle, past a (3-4-5 triangle), past b, on the segment
    assert np.allclose(geo.segment_distances(pts, a, b), [1.0, 5.0, 5.0, 0.0])
    assert np.allclose(geo.segment_distances(pts, a, a), np.linalg.norm(pts, axis=1))


def test_cross_is_explicit_in_2d_and_numpy_in_3d():
    u, v = np.array([[1.0, 2.0], [3.0, -1.0]]), np.array([[4.0, 5.0], [0.5, 2.0]])
    np.testing.assert_array_equal(geo.cross(u, v), [1 * 5 - 2 * 4, 3 * 2 - (-1) * 0.5])
    np.testing.assert_array_equal(geo.cross([1.0, 0, 0], [0, 1.0, 0]), [0, 0, 1])
    with pytest.raises(ValueError, match="2-D or two 3-D"):
        geo.cross([1.0, 2.0], [1.0, 2.0, 3.0])


def test_planar_quantities_raise_no_deprecation_warning():
    """NumPy 2 deprecates np.cross on 2-vectors; pyproject turns splinelab's
    DeprecationWarnings into errors, and these calls take the 2-D paths."""
    import warnings

    arc = sl.Bezier([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
    t = np.linspace(0, 1, 5)
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)
        geo.signed_curvature(arc, t)
        geo.curvature_binormal(arc, t)
        sl.continuity.cross_curvature_condition(arc, arc.split(0.5)[0])
        kappa = geo.signed_curvature_from(arc.derivative(1)(t), arc.derivative(2)(t))
    # the parabola x = 2t, y = 2t(1-t) turns right: kappa_s = -4·2/|r'|^3 < 0
    np.testing.assert_allclose(kappa, -8 / np.hypot(2, 2 - 4 * t) ** 3)
