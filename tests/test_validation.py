"""Bad input raises ValueError/TypeError naming the argument; inputs are never mutated."""

import numpy as np
import pytest

import splinelab as sl

an = sl.analytic
P2 = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]
T2 = [[1.0, 0.0], [1.0, 0.0], [1.0, 0.0]]

CASES = [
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
    (lambda: an.circle([0, 0], 0.0), ValueError, "radius"),
    (lambda: an.circle([0, 0], -1.0), ValueError, "radius"),
    (lambda: an.circle([0, 0], np.nan), ValueError, "radius"),
    (lambda: an.circle([0, 0], "1"), TypeError, "radius"),
    (lambda: an.circle([0, 0, 0, 0], 1.0), ValueError, "center"),
    (lambda: an.circle([0, np.nan], 1.0), ValueError, "center"),
    (lambda: an.circle([0, 0], 1.0, normal=[0, 0, 1]), ValueError, "normal"),
    (lambda: an.circle([0, 0, 0], 1.0, normal=[0, 0, 0]), ValueError, "normal"),
    (lambda: an.circle([0, 0, 0], 1.0, normal=[0, 1]), ValueError, "normal"),
    (lambda: an.circle([0, 0], 1.0, 2.0, 1.0), ValueError, "start"),
    (lambda: an.circle([0, 0], 1.0, 0.0, np.inf), ValueError, "end"),
    (lambda: an.ellipse([0, 0], -1.0, 1.0), ValueError, "a"),
    (lambda: an.ellipse([0, 0], 1.0, 0.0), ValueError, "b"),
    (lambda: an.ellipse([0, 0], 1.0, 1.0, rotation="x"), TypeError, "rotation"),
    (lambda: an.parabola([0, 0], 0.0), ValueError, "a"),
    (lambda: an.parabola([0, 0, 0, 0], 1.0), ValueError, "center|vertex"),
    (lambda: an.hyperbola([0, 0], 1.0, 1.0, branch=2), ValueError, "branch"),
    (lambda: an.line([0, 0], [0, 0]), ValueError, "p1"),
    (lambda: an.line([0, 0], [1, 1, 1]), ValueError, "p1.*dimension"),
    (lambda: an.line([0, 0]), ValueError, "p1|direction"),
    (lambda: an.line([0, 0], [1, 1], direction=[1, 0]), ValueError, "p1|direction"),
    (lambda: an.line([0, 0], direction=[0, 0]), ValueError, "direction"),
    (lambda: an.line([0, 0], direction=[1, 0, 0]), ValueError, "direction.*dimension"),
    (lambda: an.conic([[0, 0], [1, 0], [0, 1], [1, 2]]), ValueError, "points"),
]


@pytest.mark.parametrize("make, exc, match", CASES, ids=[str(i) for i in range(len(CASES))])
def test_bad_input_names_the_argument(make, exc, match):
    with pytest.raises(exc, match=match):
        make()


CURVES = [
    sl.Hermite([0, 0], [1, 1], [1, 0], [0, 1]),
    sl.HermiteSpline(P2, T2),
    sl.CubicSpline(P2),
    sl.CubicSpline(P2, "closed"),
    an.circle([0, 0], 1.0),
    an.parabola([0, 0], 1.0),
    sl.PiecewiseCurve([an.line([0, 0], [1, 0]), an.line([1, 0], [1, 1])]),
]


@pytest.mark.parametrize("curve", CURVES, ids=lambda c: type(c).__name__)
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
    circ = an.circle(center, 1.0, normal=normal)
    seg = an.line(center, direction=normal)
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
    (an.circle([0, 0, 0], 2.0), ["center", "normal", "matrix"]),
    (an.line([0, 0], [1, 1]), ["p0", "p1", "direction"]),
    (an.parabola([0, 0], 1.0), ["vertex", "axis"]),
])
def test_defining_data_is_read_only(curve, attrs):
    for name in attrs:
        value = getattr(curve, name)
        with pytest.raises(ValueError):
            value[...] = 0.0
        with pytest.raises(AttributeError):
            setattr(curve, name, value)
