"""The library's conventions (docs/architecture.md) checked on every public curve class at once.

curve(t): scalar -> (dim,), 1-D -> (m, dim), empty -> (0, dim); 2-D t and NaN raise;
outside the domain raises unless extrapolate=True (which derivatives keep); defining data
is read-only, named like the constructor arguments, and never aliases the caller's arrays.
"""

from __future__ import annotations

import inspect

import numpy as np
import pytest

import splinelab as sl
from splinelab.curves import analytic as an

P = np.random.default_rng(11).random((6, 2))
KNOTS = np.array([0, 0, 0, 0, 0.5, 0.7, 1, 1, 1, 1])

# name -> (builder taking the defining arrays, the arrays, attributes named like arguments)
FAMILIES = {
    "Bezier": (lambda p, **k: sl.Bezier(p, **k), [P[:4]], ["control_points", "degree"]),
    "RationalBezier": (lambda p, w, **k: sl.RationalBezier(p, w, **k), [P[:4], [1, 2, 1, 1]],
                       ["control_points", "weights", "degree"]),
    "BSpline": (lambda kv, p, **k: sl.BSpline(kv, p, 3, **k), [KNOTS, P],
                ["knots", "control_points", "degree"]),
    "NURBS": (lambda kv, p, w, **k: sl.NURBS(kv, p, w, 3, **k), [KNOTS, P, np.arange(1.0, 7)],
              ["knots", "control_points", "weights", "degree"]),
    "CatmullRom": (lambda p, **k: sl.CatmullRom(p, 0.5, **k), [P], ["points", "tension"]),
    "Hermite": (lambda a, b, c, d, **k: sl.Hermite(a, b, c, d, **k), [P[0], P[1], P[2], P[3]],
                ["p0", "p1", "v0", "v1", "geometry"]),
    "HermiteSpline": (lambda p, t, **k: sl.HermiteSpline(p, t, **k), [P, P[::-1]],
                      ["points", "tangents"]),
    "CubicSpline": (lambda p, e, **k: sl.CubicSpline(p, "clamped", e, **k), [P, P[:2]],
                    ["points", "end_tangents", "bc"]),
    "PowerCurve": (lambda c, **k: sl.PowerCurve(c, **k), [P[:3]], ["coefficients", "degree"]),
    "PolynomialSpline": (lambda c, b, **k: sl.PolynomialSpline(c, b, **k),
                         [P.reshape(2, 3, 2), [0.0, 1.0, 3.0]],
                         ["coefficients", "breaks", "degree"]),
    "PiecewiseCurve": (lambda p, **k: sl.PiecewiseCurve([sl.Bezier(p[:4]), sl.Bezier(p[3:])],
                                                        **k), [P], ["segments"]),
    "Line": (lambda a, b, **k: an.Line(a, b, **k), [P[0], P[1]], ["p0", "p1", "direction"]),
    "Circle": (lambda c, **k: an.Circle(c, 1.5, **k), [P[0]], ["center", "radius"]),
    "Ellipse": (lambda c, **k: an.Ellipse(c, 2.0, 1.0, 0.3, **k), [P[0]], ["center", "a", "b"]),
    "Parabola": (lambda v, **k: an.Parabola(v, 1.0, **k), [P[0]], ["vertex", "a", "axis"]),
    "Hyperbola": (lambda c, **k: an.Hyperbola(c, 1.0, 2.0, **k), [P[0]], ["center", "a", "b"]),
}


@pytest.mark.parametrize("name", FAMILIES)
def test_call_shapes_and_parameter_errors(name):
    build, arrays, _ = FAMILIES[name]
    c = build(*arrays)
    lo, hi = c.domain
    mid = 0.5 * (lo + hi)
    assert np.shape(c(mid)) == (c.dim,)
    assert np.shape(c(np.array([lo, mid, hi]))) == (3, c.dim)
    assert np.shape(c([mid])) == (1, c.dim)
    assert np.shape(c(np.array([]))) == (0, c.dim)
    for bad in (np.full((2, 2), mid), np.nan, hi + 1.0, lo - 1.0, np.inf):
        with pytest.raises(ValueError):
            c(bad)
    d = c.derivative()
    assert d.domain == c.domain and np.shape(d(mid)) == (c.dim,)


@pytest.mark.parametrize("name", FAMILIES)
def test_extrapolate_is_accepted_and_kept_by_derivatives(name):
    build, arrays, _ = FAMILIES[name]
    assert build(*arrays).extrapolate is False
    c = build(*arrays, extrapolate=True)
    lo, hi = c.domain
    outside = np.array([lo - 0.25, hi + 0.25])
    assert np.all(np.isfinite(c(outside)))
    for nu in (1, 2):
        d = c.derivative(nu)
        assert d.extrapolate is True
        assert np.all(np.isfinite(d(outside)))
    with pytest.raises(ValueError, match="NaN"):
        c(np.nan)


@pytest.mark.parametrize("name", FAMILIES)
def test_defining_data_is_read_only_and_never_aliased(name):
    build, arrays, attrs = FAMILIES[name]
    mine = [np.array(a, dtype=float) for a in arrays]
    c = build(*mine)
    t = np.linspace(*c.domain, 9)
    before = c(t).copy()
    snapshot = {a: np.array(getattr(c, a), dtype=object if a == "segments" else None)
                for a in attrs if a != "segments"}
    for a in mine:  # the caller mutates its arrays after construction
        a *= 3.0
        a += 1.0
    np.testing.assert_array_equal(c(t), before)
    for attr in attrs:
        value = getattr(c, attr)
        if isinstance(value, np.ndarray):
            assert not value.flags.writeable, f"{name}.{attr} is writeable"
            np.testing.assert_array_equal(value, snapshot[attr])
        with pytest.raises(AttributeError):
            setattr(c, attr, value)


def test_degree_is_the_parameter_name_everywhere():
    import splinelab.symbolic as S

    funcs = [sl.BSpline, sl.NURBS, sl.BSpline.uniform, sl.BSpline.clamped, sl.BSpline.periodic,
             sl.basis.bezier_matrix, sl.basis.bspline_matrix, sl.basis.bernstein,
             sl.basis.bspline_basis, sl.basis.find_span, sl.basis.power_basis,
             S.bezier_matrix, S.bspline_matrix, S.bernstein, S.cox_de_boor, S.power_matrix,
             S.bspline_to_bezier, S.conversion]
    for f in funcs:
        names = list(inspect.signature(f).parameters)
        assert "degree" in names, f
        assert not {"k", "order", "deg", "p"} & set(names), f
    pts = P[:5]
    assert sl.BSpline.uniform(pts, 2).degree == sl.BSpline.uniform(pts, degree=2).degree == 2
    kv = np.arange(8.0)
    a, b = sl.BSpline(kv, pts, 2), sl.BSpline(knots=kv, control_points=pts, degree=2)
    np.testing.assert_array_equal(a(np.linspace(2, 5, 7)), b(np.linspace(2, 5, 7)))


def test_operations_return_new_objects_of_the_documented_types():
    b = sl.Bezier(P[:4])
    left, right = b.split(0.4)
    assert type(left) is type(right) is sl.Bezier
    rb = sl.RationalBezier(P[:4], [1, 2, 1, 1])
    assert all(type(x) is sl.RationalBezier for x in rb.split(0.4))
    assert type(b.elevate()) is sl.Bezier and b.elevate() is not b and b.degree == 3
    bs = sl.BSpline.clamped(P, 3)
    refined = bs.insert_knot(0.3)
    assert type(refined) is sl.BSpline and refined is not bs and bs.n_ctrl == 6
    for pieces in (bs.to_bezier(), sl.CatmullRom(P).to_bezier()):
        assert all(type(x) is sl.Bezier and x.domain == (0.0, 1.0) for x in pieces)
    assert type(sl.NURBS.circle([0, 0], 1).insert_knot(0.3)) is sl.NURBS
    poly = b.flatten(1e-3)
    assert isinstance(poly, np.ndarray) and poly.ndim == 2 and poly.shape[1] == 2
    np.testing.assert_array_equal(b.control_points, P[:4])  # untouched by all of the above
