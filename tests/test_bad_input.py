"""Bad input raises ValueError/TypeError naming the argument, across families; inputs are
never mutated and defining data are read-only.

Each row is (label, call, exception type, text the message must contain). The rows cover
constructors, evaluation, operations (split, flatten, arc length, nearest, intersect,
trim, transform) and the join builders, so a regression to a bare IndexError,
ZeroDivisionError, LinAlgError, a numpy message that names nothing, or a silent NaN fails.
`test_fuzz_public_api.py` throws generated bad arguments at the same API with a time limit.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import splinelab as sl
from splinelab import continuity, ops
from splinelab.curves import analytic as an

P = np.random.default_rng(7).random((6, 2))
P3 = np.random.default_rng(8).random((4, 3))
KN = np.arange(10.0)


def bez():
    return sl.Bezier(P[:4])


CONSTRUCTORS = [
    ("Bezier empty", lambda: sl.Bezier(np.empty((0, 2))), ValueError, "control_points"),
    ("Bezier None", lambda: sl.Bezier(None), TypeError, "control_points"),
    ("Bezier str", lambda: sl.Bezier("abc"), TypeError, "control_points"),
    ("Bezier bool array", lambda: sl.Bezier(np.ones((3, 2), bool)), TypeError, "control_points"),
    ("Bezier ragged", lambda: sl.Bezier([[0, 0], [1]]), ValueError, "control_points"),
    ("Bezier complex", lambda: sl.Bezier([[1j, 0], [1, 1]]), TypeError, "control_points"),
    ("Bezier NaN", lambda: sl.Bezier([[0, np.nan], [1, 1]]), ValueError, "control_points"),
    ("Bezier 3-D array", lambda: sl.Bezier(np.ones((2, 2, 2))), ValueError, "control_points"),
    ("Bezier extrapolate str", lambda: sl.Bezier(P, extrapolate="no"), TypeError, "extrapolate"),
    ("Bezier extrapolate 1", lambda: sl.Bezier(P, extrapolate=1), TypeError, "extrapolate"),
    ("Bezier extrapolate None", lambda: sl.Bezier(P, extrapolate=None), TypeError,
     "extrapolate"),
    ("RationalBezier zero weight", lambda: sl.RationalBezier(P[:3], [1, 0, 1]), ValueError,
     "weights"),
    ("RationalBezier negative weight", lambda: sl.RationalBezier(P[:3], [1, -1, 1]),
     ValueError, "weights"),
    ("RationalBezier weight count", lambda: sl.RationalBezier(P[:3], [1, 1]), ValueError,
     "weights"),
    ("RationalBezier weights str", lambda: sl.RationalBezier(P[:3], "abc"), TypeError,
     "weights"),
    ("RationalBezier weights None", lambda: sl.RationalBezier(P[:3], None), TypeError,
     "weights"),
    ("RationalBezier weights ragged", lambda: sl.RationalBezier(P[:3], [1, [1, 2], 1]),
     ValueError, "weights"),
    ("RationalBezier weights bool", lambda: sl.RationalBezier(P[:3], [True] * 3), TypeError,
     "weights"),
    ("RationalBezier weights 2-D", lambda: sl.RationalBezier(P[:3], [[1, 1, 1]]), ValueError,
     "weights"),
    ("BSpline degree too high", lambda: sl.BSpline(KN, P[:3], 6), ValueError, "degree"),
    ("BSpline degree str", lambda: sl.BSpline(KN, P, "3"), TypeError, "degree"),
    ("BSpline degree float", lambda: sl.BSpline(KN, P, 3.0), TypeError, "degree"),
    ("BSpline degree bool", lambda: sl.BSpline(KN, P, True), TypeError, "degree"),
    ("BSpline degree None", lambda: sl.BSpline(KN, P, None), TypeError, "degree"),
    ("BSpline degree negative", lambda: sl.BSpline(KN, P, -1), ValueError, "degree"),
    ("BSpline knots short", lambda: sl.BSpline(KN[:-1], P, 3), ValueError, "knots"),
    ("BSpline knots long", lambda: sl.BSpline(np.arange(11.0), P, 3), ValueError, "knots"),
    ("BSpline knots decreasing", lambda: sl.BSpline(KN[::-1], P, 3), ValueError, "knots"),
    ("BSpline knots NaN", lambda: sl.BSpline(np.where(KN == 4, np.nan, KN), P, 3), ValueError,
     "knots"),
    ("BSpline knots None", lambda: sl.BSpline(None, P, 3), TypeError, "knots"),
    ("BSpline knots str", lambda: sl.BSpline("0123456789", P, 3), TypeError, "knots"),
    ("BSpline empty domain", lambda: sl.BSpline([0] * 7 + [1] * 3, P, 3), ValueError, "domain"),
    ("BSpline.uniform too few", lambda: sl.BSpline.uniform(P[:2], 3), ValueError, "degree"),
    ("BSpline.clamped too few", lambda: sl.BSpline.clamped(P[:2], 3), ValueError, "degree"),
    ("BSpline.periodic too few", lambda: sl.BSpline.periodic(P[:2], 3), ValueError, "degree"),
    ("NURBS zero weight", lambda: sl.NURBS(KN, P, [1, 1, 0, 1, 1, 1], 3), ValueError, "weights"),
    ("NURBS negative weight", lambda: sl.NURBS(KN, P, [1, 1, -2, 1, 1, 1], 3), ValueError,
     "weights"),
    ("NURBS NaN weight", lambda: sl.NURBS(KN, P, [1, 1, np.nan, 1, 1, 1], 3), ValueError,
     "weights"),
    ("NURBS weight count", lambda: sl.NURBS(KN, P, [1, 1, 1], 3), ValueError, "weights"),
    ("NURBS knots length", lambda: sl.NURBS(KN[:8], P, np.ones(6), 3), ValueError, "knots"),
    ("NURBS.circle radius 0", lambda: sl.NURBS.circle([0, 0], 0), ValueError, "radius"),
    ("NURBS.circle 3-D center", lambda: sl.NURBS.circle([0, 0, 0], 1), ValueError, "center"),
    ("NURBS.conic_arc weight 0", lambda: sl.NURBS.conic_arc([0, 0], [1, 1], [2, 0], 0),
     ValueError, "weight"),
    ("CatmullRom 3 points", lambda: sl.CatmullRom(P[:3]), ValueError, "points"),
    ("CatmullRom tension str", lambda: sl.CatmullRom(P, "a"), TypeError, "tension"),
    ("CatmullRom tension NaN", lambda: sl.CatmullRom(P, np.nan), ValueError, "tension"),
    ("CatmullRom parametrization list", lambda: sl.CatmullRom(P, parametrization=["x"]),
     ValueError, "parametrization"),
    ("CatmullRom centripetal duplicates",
     lambda: sl.CatmullRom(np.vstack([P[:2], P[1:]]), parametrization="centripetal"),
     ValueError, "points"),
    ("HermiteSpline tangent dim", lambda: sl.HermiteSpline(P, np.ones((6, 3))), ValueError,
     "tangents"),
    ("HermiteSpline tangent count", lambda: sl.HermiteSpline(P, np.ones((5, 2))), ValueError,
     "tangents"),
    ("Hermite dims", lambda: sl.Hermite([0, 0], [1, 1, 1], [0, 0], [0, 0]), ValueError, "p1"),
    ("CubicSpline bc", lambda: sl.CubicSpline(P, "foo"), ValueError, "bc"),
    ("CubicSpline clamped without tangents", lambda: sl.CubicSpline(P, "clamped"), ValueError,
     "end_tangents"),
    ("CubicSpline one point", lambda: sl.CubicSpline(P[:1]), ValueError, "points"),
    ("PowerCurve empty", lambda: sl.PowerCurve([]), ValueError, "coefficients"),
    ("PolynomialSpline 2-D", lambda: sl.PolynomialSpline(np.ones((2, 3))), ValueError,
     "coefficients"),
    ("PolynomialSpline str", lambda: sl.PolynomialSpline("abc"), TypeError, "coefficients"),
    ("PolynomialSpline ragged", lambda: sl.PolynomialSpline([[[1, 2]], [[1]]]), TypeError,
     "coefficients"),
    ("PolynomialSpline breaks length", lambda: sl.PolynomialSpline(np.ones((2, 3, 2)), [0, 1]),
     ValueError, "breaks"),
    ("PolynomialSpline breaks str", lambda: sl.PolynomialSpline(np.ones((2, 3, 2)), "abc"),
     TypeError, "breaks"),
    ("PolynomialSpline breaks order", lambda: sl.PolynomialSpline(np.ones((2, 3, 2)), [0, 2, 1]),
     ValueError, "breaks"),
    ("PiecewiseCurve empty", lambda: sl.PiecewiseCurve([]), ValueError, "segments"),
    ("PiecewiseCurve dims", lambda: sl.PiecewiseCurve([sl.Bezier(P[:2]), sl.Bezier(P3)]),
     ValueError, "segments"),
    ("Line equal points", lambda: an.Line([0, 0], [0, 0]), ValueError, "p1"),
    ("Circle negative radius", lambda: an.Circle([0, 0], -1), ValueError, "radius"),
    ("Circle start > end", lambda: an.Circle([0, 0], 1, 2, 1), ValueError, "start"),
    ("Hyperbola branch 2", lambda: an.Hyperbola([0, 0], 1, 1, branch=2), ValueError, "branch"),
    ("Hyperbola branch str", lambda: an.Hyperbola([0, 0], 1, 1, branch="1"), ValueError,
     "branch"),
    ("Hyperbola branch float", lambda: an.Hyperbola([0, 0], 1, 1, branch=1.0), TypeError,
     "branch"),
    ("AnalyticCurve matrix shape", lambda: an.AnalyticCurve([[1, 2]], an._CIRCULAR, 0, 1),
     ValueError, "matrix"),
    ("conic 4 points", lambda: an.conic_through_points(P[:4]), ValueError, "points"),
]


def _evaluation_rows():
    curves = {
        "Bezier": bez(), "BSpline": sl.BSpline.clamped(P, 3), "NURBS": sl.NURBS.circle([0, 0], 1),
        "CatmullRom": sl.CatmullRom(P), "CubicSpline": sl.CubicSpline(P),
        "Circle": an.Circle([0, 0], 1.0),
    }
    rows = []
    for name, c in curves.items():
        lo, hi = c.domain
        rows += [
            (f"{name}(None)", lambda c=c: c(None), TypeError, "t"),
            (f"{name}(str)", lambda c=c: c("0.5"), TypeError, "t"),
            (f"{name}(True)", lambda c=c: c(True), TypeError, "t"),
            (f"{name}(2-D t)", lambda c=c, lo=lo: c(np.full((2, 2), lo)), ValueError, "t"),
            (f"{name}(NaN)", lambda c=c: c(np.nan), ValueError, "NaN"),
            (f"{name}(outside)", lambda c=c, hi=hi: c(hi + 1), ValueError, "outside the domain"),
            (f"{name}(inf)", lambda c=c: c(np.inf), ValueError, "finite"),
        ]
    return rows


def _extrapolating_rows():
    """Extrapolation continues the formulas, but inf or NaN never give a silent NaN."""
    curves = {
        "Bezier": sl.Bezier(P[:3], extrapolate=True),
        "BSpline": sl.BSpline.clamped(P, 3, extrapolate=True),
        "Circle": an.Circle([0, 0], 1.0, extrapolate=True),
        "CatmullRom": sl.CatmullRom(P, extrapolate=True),
        "NURBS": sl.NURBS.circle([0, 0], 1, extrapolate=True),
    }
    rows = []
    for name, c in curves.items():
        rows += [(f"{name} extrapolating (inf)", lambda c=c: c(np.inf), ValueError, "finite"),
                 (f"{name} extrapolating (-inf)", lambda c=c: c([0.5, -np.inf]), ValueError,
                  "finite"),
                 (f"{name} extrapolating (NaN)", lambda c=c: c(np.nan), ValueError, "NaN")]
    # w(t) = 1 + 2t vanishes at t = -1/2 (exactly representable): a pole, not a silent inf
    pole_b = sl.RationalBezier([[0, 0], [1, 1]], [1, 3], extrapolate=True)
    pole_n = sl.NURBS([0, 0, 1, 1], [[0, 0], [1, 1]], [1, 3], 1, extrapolate=True)
    for name, c in (("RationalBezier", pole_b), ("NURBS", pole_n)):
        rows += [(f"{name} at a pole of w", lambda c=c: c(-0.5), ValueError, "weight"),
                 (f"{name}' at a pole of w", lambda c=c: c.derivative()([0.2, -0.5]),
                  ValueError, "weight")]
    return rows


OPERATIONS = [
    ("split t > 1", lambda: bez().split(1.5), ValueError, "t"),
    ("split t < 0", lambda: bez().split(-0.1), ValueError, "t"),
    ("split NaN", lambda: bez().split(np.nan), ValueError, "t"),
    ("split str", lambda: bez().split("a"), TypeError, "t"),
    ("RationalBezier split t > 1", lambda: sl.RationalBezier(P[:3], [1, 2, 1]).split(2.0),
     ValueError, "t"),
    ("de_casteljau array", lambda: bez().de_casteljau([0.1, 0.2]), TypeError, "t"),
    ("elevate float", lambda: bez().elevate(1.0), TypeError, "times"),
    ("elevate negative", lambda: bez().elevate(-1), ValueError, "times"),
    ("flatten tol 0", lambda: bez().flatten(0), ValueError, "tol"),
    ("flatten tol < 0", lambda: bez().flatten(-1e-3), ValueError, "tol"),
    ("flatten tol NaN", lambda: bez().flatten(np.nan), ValueError, "tol"),
    ("flatten tol bool", lambda: bez().flatten(True), TypeError, "tol"),
    ("ops.flatten tol 0", lambda: ops.flatten(sl.CubicSpline(P), 0), ValueError, "tol"),
    ("ops.flatten not a curve", lambda: ops.flatten(P, 1e-3), TypeError, "curve"),
    ("arc_length t0 > t1", lambda: ops.arc_length(bez(), 0.8, 0.2), ValueError, "t0"),
    ("Bezier.arc_length t0 > t1", lambda: bez().arc_length(0.8, 0.2), ValueError, "t0"),
    ("arc_length outside", lambda: ops.arc_length(bez(), 0, 2), ValueError, "t0/t1"),
    ("arc_length_parametrize tol 0 (used to loop)",
     lambda: ops.arc_length_parametrize(bez(), tol=0), ValueError, "tol"),
    ("arc_length_parametrize tol < 0 (used to loop)",
     lambda: ops.arc_length_parametrize(bez(), tol=-1.0), ValueError, "tol"),
    ("nearest n_samples str", lambda: ops.nearest(bez(), [0, 0], n_samples="a"), TypeError,
     "n_samples"),
    ("nearest n_samples 1", lambda: ops.nearest(bez(), [0, 0], n_samples=1), ValueError,
     "n_samples"),
    ("nearest wrong dim", lambda: bez().nearest([1, 2, 3]), ValueError, "point"),
    ("nearest scalar point", lambda: bez().nearest(1.0), ValueError, "point"),
    ("nearest None", lambda: ops.nearest(bez(), None), TypeError, "point"),
    ("intersect 2D vs 3D", lambda: ops.intersect(bez(), sl.Bezier(P3)), ValueError, "dimension"),
    ("intersect flat <= 0", lambda: ops.intersect(bez(), bez(), flat=0), ValueError, "flat"),
    ("intersect max_depth float", lambda: ops.intersect(bez(), bez(), max_depth=2.5), TypeError,
     "max_depth"),
    ("intersect not a curve", lambda: ops.intersect(bez(), P), TypeError, "b"),
    ("intersect_line 3-D point", lambda: bez().intersect_line([0, 0, 0], [1, 0, 0]),
     ValueError, "p"),
    ("intersect_line zero direction", lambda: bez().intersect_line([0, 0], [0, 0]),
     ValueError, "d"),
    ("intersect_line 3-D curve", lambda: sl.Bezier(P3).intersect_line([0, 0], [1, 0]),
     ValueError, "dim"),
    ("inflections 3-D", lambda: sl.Bezier(P3).inflections(), ValueError, "dim"),
    ("trim reversed", lambda: ops.trim(bez(), 0.5, 0.2), ValueError, "t0"),
    ("trim outside", lambda: ops.trim(bez(), 0.2, 1.5), ValueError, "t1"),
    ("segment not a curve", lambda: ops.segment("curve", [0.5]), TypeError, "curve"),
    ("segment not increasing", lambda: ops.segment(bez(), [0.6, 0.3]), ValueError, "t"),
    ("transform matrix shape", lambda: ops.transform(bez(), np.eye(4)), ValueError, "matrix"),
    ("transform projective polynomial",
     lambda: ops.transform(sl.CubicSpline(P), [[1, 0, 0], [0, 1, 0], [0.1, 0, 1]]),
     ValueError, "projective"),
    ("insert_knot outside", lambda: sl.BSpline.clamped(P, 3).insert_knot(2.0), ValueError, "t"),
    ("insert_knot NaN", lambda: sl.BSpline.clamped(P, 3).insert_knot(np.nan), ValueError, "t"),
    ("insert_knot too often", lambda: sl.BSpline.clamped(P, 3).insert_knot(0.5, 4), ValueError,
     "times"),
    ("NURBS.transform shape", lambda: sl.NURBS.circle([0, 0], 1).transform(np.eye(4)),
     ValueError, "matrix"),
    ("derivative nu float", lambda: bez().derivative(1.5), TypeError, "nu"),
    ("derivative nu < 0", lambda: bez().derivative(-1), ValueError, "nu"),
    ("sample n = 1", lambda: bez().sample(1), ValueError, "n"),
    ("tangent at a cusp", lambda: sl.Bezier([[0, 0], [1, 1], [1, 1], [0, 0]]).tangent(0.5),
     ValueError, "tangent"),
    ("chaikin iterations < 0", lambda: sl.chaikin(P, -1), ValueError, "iterations"),
    ("basis.bernstein degree str", lambda: sl.basis.bernstein("3", 0.5), TypeError, "degree"),
    ("basis.bspline_basis outside", lambda: sl.basis.bspline_basis(KN[:8], 3, 10.0), ValueError,
     "outside"),
    ("basis.conversion unknown", lambda: sl.basis.conversion("foo", "bezier"), ValueError,
     "basis"),
    ("basis.derivative_matrix str", lambda: sl.basis.derivative_matrix("abc"), TypeError,
     "matrix"),
]

JOINS = [
    ("join_c1 with a RationalBezier",
     lambda: continuity.join_c1(bez(), sl.RationalBezier(P[:4], [1, 2, 1, 1])), TypeError, "b"),
    ("join_c1 with a BSpline", lambda: continuity.join_c1(bez(), sl.BSpline.clamped(P, 3)),
     TypeError, "b"),
    ("join_g1 k = 0", lambda: continuity.join_g1(bez(), bez(), 0), ValueError, "k"),
    ("join_g1 k str", lambda: continuity.join_g1(bez(), bez(), "1"), TypeError, "k"),
    ("join dims", lambda: continuity.join_c1(bez(), sl.Bezier(P3)), ValueError, "dimension"),
    ("join_c2 degree too low", lambda: continuity.join_c2(bez(), sl.Bezier(P[:2])), ValueError,
     "degree"),
    ("junction tol 0", lambda: continuity.junction(bez(), bez(), tol=0), ValueError, "tol"),
    ("junction dims", lambda: continuity.junction(bez(), sl.Bezier(P3)), ValueError, "dimension"),
    ("junctions of a Bezier", lambda: continuity.junctions(bez()), TypeError, "piecewise"),
]

ROWS = CONSTRUCTORS + _evaluation_rows() + _extrapolating_rows() + OPERATIONS + JOINS


@pytest.mark.parametrize("label,call,exc,text", ROWS, ids=[r[0] for r in ROWS])
def test_bad_input_raises_a_named_error(label, call, exc, text):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RuntimeWarning would mean a NaN was computed first
        with pytest.raises(exc) as info:
            call()
    assert type(info.value) in (ValueError, TypeError)
    assert text in str(info.value), f"{label}: message {info.value!r} should mention {text!r}"


def test_every_curve_constructor_accepts_extrapolate_and_derivatives_keep_it():
    builds = [
        lambda **k: sl.BSpline.periodic(P, 3, **k),
        lambda **k: sl.NURBS.arc([0, 0], 1.0, 0.0, 1.0, **k),
        lambda **k: sl.NURBS.circle([0, 0], 1.0, **k),
        lambda **k: sl.NURBS.ellipse([0, 0], 2.0, 1.0, **k),
        lambda **k: sl.NURBS.conic_arc([0, 0], [1, 1], [2, 0], 0.5, **k),
    ]
    for build in builds:
        assert build().extrapolate is False
        c = build(extrapolate=True)
        lo, hi = c.domain
        assert c.extrapolate is True and c.derivative(2).extrapolate is True
        assert np.all(np.isfinite(c(hi + 0.25 * (hi - lo))))


def test_join_builders_keep_the_extrapolate_flag_of_b():
    b = sl.Bezier(P[2:], extrapolate=True)
    for joined in (continuity.join_c0(bez(), b), continuity.join_c1(bez(), b),
                   continuity.join_c2(bez(), b), continuity.join_g2(bez(), b, 2.0, 0.1)):
        assert type(joined) is sl.Bezier and joined.extrapolate is True


# -- named arguments, parameters, aliasing and read-only data -------------------------------
P2 = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]
T2 = [[1.0, 0.0], [1.0, 0.0], [1.0, 0.0]]

NAMED_CASES = [
    # (callable, exception, argument named in the message)
    (lambda: sl.HermiteSpline(np.zeros((3, 2, 2)), np.zeros((3, 2, 2))), ValueError, "points"),
    (lambda: sl.HermiteSpline([[0, 0], [1]], T2[:2]), ValueError, "points.*ragged"),
    (lambda: sl.HermiteSpline([[0, 0], [1, np.nan]], T2[:2]), ValueError, "points.*NaN"),
    (lambda: sl.HermiteSpline([[0, 0], [1, np.inf]], T2[:2]), ValueError, "points"),
    (lambda: sl.HermiteSpline([[0, 0]], [[1, 0]]), ValueError, "points.*at least 2"),
    (lambda: sl.HermiteSpline("points", T2), TypeError, "points"),
    (lambda: sl.HermiteSpline([["a", "b"], ["c", "d"]], T2[:2]), (TypeError, ValueError), "points"),
    (lambda: sl.HermiteSpline(P2, [[1, 0, 0]] * 3), ValueError, "tangents.*dimension"),
    (lambda: sl.HermiteSpline(P2, T2[:2]), ValueError, "tangents.*shape"),
    (lambda: sl.HermiteSpline(P2, [[1, 0], [np.nan, 0], [0, 0]]), ValueError, "tangents"),
    (lambda: sl.Hermite([0, 0], [1, 1, 1], [0, 0], [0, 0]), ValueError, "p1.*dimension"),
    (lambda: sl.Hermite([[0, 0]], [1, 1], [0, 0], [0, 0]), ValueError, "p0"),
    (lambda: sl.Hermite([0, 0], [1, 1], [np.nan, 0], [0, 0]), ValueError, "v0"),
    (lambda: sl.Hermite([0, 0], [1, 1], [0, 0], [0]), ValueError, "v1"),
    (lambda: sl.CubicSpline(P2, "natral"), ValueError, "bc"),
    (lambda: sl.CubicSpline(P2, None), ValueError, "bc"),
    (lambda: sl.CubicSpline(P2, "clamped"), ValueError, "end_tangents"),
    (lambda: sl.CubicSpline(P2, "clamped", [[1, 0]]), ValueError, "end_tangents.*shape"),
    (lambda: sl.CubicSpline(P2, "clamped", [[1, 0]] * 3), ValueError, "end_tangents.*shape"),
    (lambda: sl.CubicSpline(P2, "clamped", [[1, 0, 0]] * 2), ValueError, "end_tangents.*dimension"),
    (lambda: sl.CubicSpline(P2, "clamped", [[1, 0], [np.nan, 0]]), ValueError, "end_tangents"),
    (lambda: sl.CubicSpline(P2, "natural", [[1, 0]] * 2), ValueError, "end_tangents"),
    (lambda: sl.CubicSpline([[0, 0]]), ValueError, "points.*at least 2"),
    (lambda: sl.CubicSpline([[0, 0], [1, 1]], "closed"), ValueError, "points.*at least 3"),
    (lambda: sl.CubicSpline(P2 + P2[:1], "closed"), ValueError, "points.*repeat"),
    (lambda: sl.CubicSpline([[0, 0], [1, 1, 1], [2, 2]]), ValueError, "points.*ragged"),
    (lambda: sl.CubicSpline([[0, 0], [np.nan, 1], [2, 2]]), ValueError, "points.*NaN"),
    (lambda: sl.PowerCurve([[1, np.nan]]), ValueError, "coefficients"),
    (lambda: sl.PowerCurve(np.zeros((2, 2, 2))), ValueError, "coefficients"),
    (lambda: an.Circle([0, 0], 0.0), ValueError, "radius"),
    (lambda: an.Circle([0, 0], -1.0), ValueError, "radius"),
    (lambda: an.Circle([0, 0], np.nan), ValueError, "radius"),
    (lambda: an.Circle([0, 0], "1"), TypeError, "radius"),
    (lambda: an.Circle([0, 0, 0, 0], 1.0), ValueError, "center"),
    (lambda: an.Circle([0, np.nan], 1.0), ValueError, "center"),
    (lambda: an.Circle([0, 0], 1.0, normal=[0, 0, 1]), ValueError, "normal"),
    (lambda: an.Circle([0, 0, 0], 1.0, normal=[0, 0, 0]), ValueError, "normal"),
    (lambda: an.Circle([0, 0, 0], 1.0, normal=[0, 1]), ValueError, "normal"),
    (lambda: an.Circle([0, 0], 1.0, 2.0, 1.0), ValueError, "start"),
    (lambda: an.Circle([0, 0], 1.0, 0.0, np.inf), ValueError, "end"),
    (lambda: an.Ellipse([0, 0], -1.0, 1.0), ValueError, "a"),
    (lambda: an.Ellipse([0, 0], 1.0, 0.0), ValueError, "b"),
    (lambda: an.Ellipse([0, 0], 1.0, 1.0, rotation="x"), TypeError, "rotation"),
    (lambda: an.Parabola([0, 0], 0.0), ValueError, "a"),
    (lambda: an.Parabola([0, 0, 0, 0], 1.0), ValueError, "center|vertex"),
    (lambda: an.Hyperbola([0, 0], 1.0, 1.0, branch=2), ValueError, "branch"),
    (lambda: an.Line([0, 0], [0, 0]), ValueError, "p1"),
    (lambda: an.Line([0, 0], [1, 1, 1]), ValueError, "p1.*dimension"),
    (lambda: an.Line([0, 0]), ValueError, "p1|direction"),
    (lambda: an.Line([0, 0], [1, 1], direction=[1, 0]), ValueError, "p1|direction"),
    (lambda: an.Line([0, 0], direction=[0, 0]), ValueError, "direction"),
    (lambda: an.Line([0, 0], direction=[1, 0, 0]), ValueError, "direction.*dimension"),
    (lambda: an.conic_through_points([[0, 0], [1, 0], [0, 1], [1, 2]]), ValueError, "points"),
]


@pytest.mark.parametrize("make, exc, match", NAMED_CASES,
                         ids=[str(i) for i in range(len(NAMED_CASES))])
def test_bad_input_names_the_argument(make, exc, match):
    with pytest.raises(exc, match=match):
        make()


PARAMETER_CURVES = [
    sl.Hermite([0, 0], [1, 1], [1, 0], [0, 1]),
    sl.HermiteSpline(P2, T2),
    sl.CubicSpline(P2),
    sl.CubicSpline(P2, "closed"),
    an.Circle([0, 0], 1.0),
    an.Parabola([0, 0], 1.0),
    sl.PiecewiseCurve([an.Line([0, 0], [1, 0]), an.Line([1, 0], [1, 1])]),
]


@pytest.mark.parametrize("curve", PARAMETER_CURVES, ids=lambda c: type(c).__name__)
@pytest.mark.parametrize("t, exc, match", [
    (lambda lo, hi: hi + 1.0, ValueError, r"t=.* is outside the domain"),
    (lambda lo, hi: lo - 0.5, ValueError, "outside the domain"),
    (lambda lo, hi: np.array([lo, hi + 2.0]), ValueError, "outside the domain"),
    (lambda lo, hi: np.nan, ValueError, "t contains NaN"),
    (lambda lo, hi: np.array([lo, np.nan]), ValueError, "t contains NaN"),
    (lambda lo, hi: np.full((2, 2), lo), ValueError, "t must be a scalar or a 1-D array"),
    (lambda lo, hi: "0.5", TypeError, "t must be a number"),
    (lambda lo, hi: np.inf, ValueError, "t"),
])
def test_bad_parameters(curve, t, exc, match):
    with pytest.raises(exc, match=match):
        curve(t(*curve.domain))


def test_inputs_are_not_mutated_or_aliased():
    pts = np.array(P2)
    tan = np.array(T2)
    ends = np.array([[1.0, 0.0], [0.0, 1.0]])
    keep = pts.copy(), tan.copy(), ends.copy()
    curves = [sl.HermiteSpline(pts, tan), sl.CubicSpline(pts, "clamped", ends),
              sl.CubicSpline(pts, "closed"), sl.CubicSpline(pts)]
    h = sl.Hermite(pts[0], pts[1], tan[0], tan[1])
    center, normal = np.array([1.0, 2.0, 3.0]), np.array([0.0, 0.0, 2.0])
    circ = an.Circle(center, 1.0, normal=normal)
    seg = an.Line(center, direction=normal)
    t = np.linspace(0, 1, 5)
    t_keep = t.copy()
    before = [c(t) for c in curves] + [h(t), circ(t), seg(t)]
    np.testing.assert_array_equal(t, t_keep)
    for a, b in zip((pts, tan, ends), keep, strict=True):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(normal, [0.0, 0.0, 2.0])
    # later changes to the inputs do not reach the curves
    pts += 10.0
    tan *= -3.0
    ends[:] = 7.0
    center[:] = 0.0
    normal[:] = [1.0, 0.0, 0.0]
    after = [c(t) for c in curves] + [h(t), circ(t), seg(t)]
    for x, y in zip(before, after, strict=True):
        np.testing.assert_array_equal(x, y)


@pytest.mark.parametrize("curve, attrs", [
    (sl.HermiteSpline(P2, T2), ["points", "tangents", "coefficients", "breaks"]),
    (sl.CubicSpline(P2, "clamped", [[1, 0], [0, 1]]), ["points", "tangents", "end_tangents"]),
    (sl.Hermite([0, 0], [1, 1], [1, 0], [0, 1]), ["p0", "p1", "v0", "v1", "geometry"]),
    (an.Circle([0, 0, 0], 2.0), ["center", "normal", "matrix"]),
    (an.Line([0, 0], [1, 1]), ["p0", "p1", "direction"]),
    (an.Parabola([0, 0], 1.0), ["vertex", "axis"]),
])
def test_defining_data_is_read_only(curve, attrs):
    for name in attrs:
        value = getattr(curve, name)
        with pytest.raises(ValueError):
            value[...] = 0.0
        with pytest.raises(AttributeError):
            setattr(curve, name, value)
