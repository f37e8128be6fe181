"""The numeric mirror (splinelab.basis, float64) equals the exact SymPy derivations."""

from __future__ import annotations

import itertools
import random

import numpy as np
import pytest
import sympy as sp

import splinelab as sl
import splinelab.basis as nb
import splinelab.symbolic as S

t = sp.Symbol("t")
RNG_TENSION = random.Random(1234).uniform(-1.0, 2.0)
TENSIONS = [0, 0.5, 1, 0.25, -0.3, RNG_TENSION]


def as_float(m: sp.Matrix) -> np.ndarray:
    return np.array(m.tolist(), dtype=float)


def assert_same(numeric, exact, tol=1e-13):
    numeric = np.asarray(numeric)
    expected = as_float(exact)
    assert numeric.shape == expected.shape
    scale = max(1.0, np.abs(expected).max())
    np.testing.assert_allclose(numeric, expected, rtol=0, atol=tol * scale)


def test_line_hermite_and_derivative():
    assert_same(nb.LINE, S.line_matrix())
    assert_same(nb.line_matrix(), S.line_matrix())
    assert_same(nb.HERMITE, S.hermite_matrix())
    assert_same(nb.hermite_matrix(), S.hermite_matrix())
    assert_same(nb.HERMITE_DERIVATIVE, S.hermite_derivative_matrix())
    assert_same(nb.hermite_derivative_matrix(), S.hermite_derivative_matrix())


@pytest.mark.parametrize("degree", range(1, 11))
def test_bezier(degree):
    assert_same(nb.bezier_matrix(degree), S.bezier_matrix(degree))


def test_cubic_constants():
    assert_same(nb.BEZIER, S.bezier_matrix(3))
    assert_same(nb.BSPLINE, S.bspline_matrix(3))
    assert_same(nb.CATMULL_ROM, S.cardinal_matrix(sp.Rational(1, 2)))


@pytest.mark.parametrize("degree", range(1, 6))
def test_bspline(degree):
    assert_same(nb.bspline_matrix(degree), S.bspline_matrix(degree))


@pytest.mark.parametrize("tension", TENSIONS)
def test_cardinal(tension):
    assert_same(nb.cardinal_matrix(tension), S.cardinal_matrix(tension))


@pytest.mark.parametrize("degree", [1, 3, 6])
def test_derivative_matrix_any_basis(degree):
    for m in (S.bezier_matrix(degree), S.bspline_matrix(degree)):
        assert_same(nb.derivative_matrix(as_float(m)), S.derivative_matrix(m))


@pytest.mark.parametrize("source,target", list(itertools.permutations(S.BASES, 2)))
@pytest.mark.parametrize("tension", [0.5, 1, RNG_TENSION, 0])
def test_conversions(source, target, tension):
    if target == "cardinal" and tension == 0:
        with pytest.raises(ValueError, match="singular"):
            S.conversion(source, target, tension)
        with pytest.raises(ValueError, match="tension"):
            nb.conversion(source, target, tension)
        return
    assert_same(nb.conversion(source, target, tension), S.conversion(source, target, tension),
                tol=1e-12)


def test_blending_values():
    pts = [sp.Rational(k, 9) for k in range(10)]
    for m in (S.hermite_matrix(), S.bezier_matrix(4), S.bspline_matrix(2), S.cardinal_matrix()):
        b = S.blending(m)
        exact = sp.Matrix([[bj.subs(t, x) for bj in b] for x in pts])
        assert_same(nb.blending(as_float(m), np.array(pts, dtype=float)), exact)


@pytest.mark.parametrize("degree", [0, 1, 2, 5, 10, 20])
def test_bernstein_values(degree):
    pts = [sp.Rational(k, 13) for k in range(14)] + [sp.Rational(-1, 3), sp.Rational(5, 4)]
    exact = sp.Matrix([[S.bernstein(degree, i, t).subs(t, x) for i in range(degree + 1)]
                       for x in pts]) if degree else sp.ones(len(pts), 1)
    got = nb.bernstein(degree, np.array(pts, dtype=float))
    np.testing.assert_allclose(got, as_float(exact), rtol=1e-13, atol=1e-15)


KNOT_VECTORS = [
    ([0, 0, 0, 0, 1, 2, 3, 3, 3, 3], 3),
    ([0, 0, 1, 1, 2, 4, 4], 1),
    ([0, 1, 2, 3, 4, 5, 6, 7], 2),
    ([0, 0, 0, sp.Rational(1, 2), sp.Rational(1, 2), 2, 3, 3, 3], 2),
    ([-1, 0, 1, 1, 1, 2, 3, 5, 8], 3),
    ([0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1], 5),
    ([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12], 4),
    ([0, 0, 1, 2, 3], 0),
]


@pytest.mark.parametrize("knots,degree", KNOT_VECTORS)
def test_bspline_basis_values(knots, degree):
    n_ctrl = len(knots) - degree - 1
    lo, hi = sp.Rational(knots[degree]), sp.Rational(knots[n_ctrl])
    pts = [lo + (hi - lo) * sp.Rational(k, 17) for k in range(17)]   # inside [lo, hi)
    exact = sp.Matrix([[S.cox_de_boor(knots, i, degree, t).subs(t, x) for i in range(n_ctrl)]
                       for x in pts])
    kf = np.array(knots, dtype=float)
    got = nb.bspline_basis(kf, degree, np.array(pts, dtype=float))
    np.testing.assert_allclose(got, as_float(exact), rtol=0, atol=1e-13)
    # the right end belongs to the last nonempty span: compare with that span's polynomials
    last = max(s for s in range(degree, n_ctrl) if knots[s] < knots[s + 1])
    end = [S.cox_de_boor_piece(knots, i, degree, last, t).subs(t, hi) if last - degree <= i <= last
           else 0 for i in range(n_ctrl)]
    np.testing.assert_allclose(nb.bspline_basis(kf, degree, float(hi))[0],
                               np.array(end, dtype=float), rtol=0, atol=1e-13)


# -- the curve classes use the derived conversions ------------------------------------

GEOMETRY = np.random.default_rng(99).uniform(-2, 2, (9, 3))


@pytest.mark.parametrize("tension", TENSIONS)
def test_cardinal_segments_in_bezier_form_match_the_derived_conversion(tension):
    curve = sl.CatmullRom(GEOMETRY, tension)
    conv = as_float(S.conversion("cardinal", "bezier", tension))
    want = np.stack([conv @ GEOMETRY[i:i + 4] for i in range(GEOMETRY.shape[0] - 3)])
    assert_same_array(curve.bezier_control_points(), want)
    if tension == 0.5:
        conv_cr = as_float(S.catmull_rom_to_bezier())
        assert_same_array(curve.bezier_control_points()[0], conv_cr @ GEOMETRY[:4])
    for piece, net in zip(curve.to_bezier(), want, strict=True):
        assert_same_array(piece.control_points, net)


@pytest.mark.parametrize("degree", range(1, 6))
def test_uniform_bspline_to_bezier_matches_the_derived_conversion(degree):
    curve = sl.BSpline.uniform(GEOMETRY, degree)
    conv = as_float(S.bspline_to_bezier(degree))
    pieces = curve.to_bezier()
    assert len(pieces) == GEOMETRY.shape[0] - degree
    for i, piece in enumerate(pieces):
        assert_same_array(piece.control_points, conv @ GEOMETRY[i:i + degree + 1], tol=1e-12)
    # and the segment matrix: the power form of span i is M_bspline · G_i
    m = as_float(S.bspline_matrix(degree))
    power = curve.to_power()
    for i in range(power.n_segments):
        assert_same_array(power.coefficients[i], m @ GEOMETRY[i:i + degree + 1], tol=1e-12)


@pytest.mark.parametrize("degree", range(1, 11))
def test_bezier_power_form_is_the_derived_basis_matrix(degree):
    pts = np.vstack([GEOMETRY, GEOMETRY[:2]])[: degree + 1]
    assert_same_array(sl.PowerCurve.from_bezier(sl.Bezier(pts)).coefficients,
                      as_float(S.bezier_matrix(degree)) @ pts, tol=1e-12)


def test_bezier_from_hermite_matches_the_derived_conversion():
    p0, p1, v0, v1 = GEOMETRY[:4]
    want = as_float(S.hermite_to_bezier()) @ GEOMETRY[:4]
    assert_same_array(sl.Bezier.from_hermite(p0, p1, v0, v1).control_points, want)
    hermite = sl.Hermite(p0, p1, v0, v1)
    assert_same_array(hermite.coefficients[0], as_float(S.hermite_matrix()) @ GEOMETRY[:4])


def assert_same_array(numeric, expected, tol=1e-13):
    numeric, expected = np.asarray(numeric), np.asarray(expected)
    assert numeric.shape == expected.shape
    scale = max(1.0, np.abs(expected).max())
    np.testing.assert_allclose(numeric, expected, rtol=0, atol=tol * scale)
