"""One API across the families: split, flatten and to_bezier as methods of every family with
a Bézier form, the B-spline queries on NURBS, conversions on the target class, and internal
results built without re-validation (the trusted constructors)."""

from __future__ import annotations

import ast
import pathlib

import numpy as np
import pytest

import splinelab as sl
from splinelab import ops
from splinelab.curves import base, bspline

RNG = np.random.default_rng(22)
S = np.linspace(0.0, 1.0, 41)


def _bspline(degree=3, n=7, dim=2):
    inner = np.sort(RNG.uniform(0.1, 0.9, n - degree - 1))
    knots = np.r_[[0.0] * (degree + 1), inner, [1.0] * (degree + 1)]
    return sl.BSpline(knots, RNG.normal(size=(n, dim)), degree)


def _nurbs():
    b = _bspline()
    return sl.NURBS(b.knots, b.control_points, RNG.uniform(0.5, 2.0, b.n_ctrl), b.degree)


@pytest.mark.parametrize("make", [_bspline, _nurbs])
def test_split_pieces_are_the_curve_on_each_side(make):
    curve = make()
    t = 0.37
    left, right = curve.split(t)
    assert type(left) is type(curve) and type(right) is type(curve)
    assert left.domain == right.domain == (0.0, 1.0)
    assert np.allclose(left(S), curve(t * S), atol=1e-12)
    assert np.allclose(right(S), curve(t + (1 - t) * S), atol=1e-12)
    with pytest.raises(ValueError, match="t"):
        curve.split(1.0)                                   # an end is no split point


def test_every_bezier_form_family_has_split_flatten_to_bezier():
    curves = [sl.Bezier([[0, 0], [1, 2], [2, 0]]),
              sl.RationalBezier([[0, 0], [1, 2], [2, 0]], [1, 3, 1]),
              _bspline(), _nurbs(), sl.CatmullRom(RNG.normal(size=(6, 2))),
              sl.CubicSpline(RNG.normal(size=(5, 2))), sl.PowerCurve([[1, 0], [0, 1], [0, 0]])]
    for c in curves:
        for method in ("flatten", "to_bezier"):
            assert callable(getattr(c, method)), (type(c).__name__, method)
        line = c.flatten(1e-4)
        assert np.allclose(line[0], c(c.domain[0])) and np.allclose(line[-1], c(c.domain[1]))
        # the polyline follows the curve: every sample lies within tol of it
        assert sl.geometry.polyline_error(c, line, 400) <= 1e-4 * (1 + 1e-9)
        pieces = c.to_bezier()
        starts = [p(0.0) for p in pieces]
        assert np.allclose(starts[0], c(c.domain[0]))
    for c in (curves[0], curves[1], curves[2], curves[3]):
        assert callable(c.split)


def test_bezier_to_bezier_is_a_copy_of_itself():
    q = sl.Bezier([[0, 0], [1, 2], [3, 1]])
    (copy,) = q.to_bezier()
    assert copy is not q and np.array_equal(copy.control_points, q.control_points)


def test_nurbs_answers_the_bspline_queries():
    c = sl.NURBS.circle((0.0, 0.0), 2.0)
    assert c.n_ctrl == 9 and c.multiplicity(0.5) == 2 and c.multiplicity(0.1) == 0
    assert c.continuity_at(0.5) == 0.0 and c.continuity_at(0.1) == np.inf
    t = RNG.random(30)
    assert np.allclose(c.de_boor(t), c(t), atol=1e-14)
    assert np.allclose(np.linalg.norm(c.de_boor(t), axis=1), 2.0, atol=1e-14)


def test_conversions_live_on_the_target_class():
    q = sl.Bezier(RNG.normal(size=(6, 3)))
    power = sl.PowerCurve.from_bezier(q)
    assert np.allclose(power(S), q(S), atol=1e-12)
    (back,) = power.to_bezier()
    assert np.allclose(back.control_points, q.control_points, atol=1e-12)
    # a projective image of a B-spline is its rational family, without bspline importing it
    persp = np.array([[1.0, 0, 0], [0, 1.0, 0], [0.2, 0.1, 1.0]])
    image = _bspline().transform(persp)
    assert type(image) is sl.NURBS
    assert type(base.RationalCurve.of(sl.Bezier([[0, 0, 1], [1, 1, 2]]))) is sl.RationalBezier
    assert type(base.RationalCurve.of(sl.PowerCurve([[0, 0, 1], [1, 1, 2]]))) is \
        base.RationalCurve


def test_evaluate_exact_is_the_rational_reference():
    q = sl.Bezier([[0.0], [1.0], [3.0]])
    assert q.evaluate_exact(0.5).tolist() == [1.25]        # 0.25·0 + 0.5·1 + 0.25·3
    with pytest.raises(ValueError, match="t"):
        q.evaluate_exact(1.5)


def test_trim_of_a_bspline_validates_its_arguments_once(monkeypatch):
    curve = _bspline()
    calls = {"knots": 0, "points": 0}
    real_knots, real_points = bspline.as_knots, bspline.as_points

    def count(name, real):
        def wrapped(*args, **kwargs):
            calls[name] += 1
            return real(*args, **kwargs)
        return wrapped

    monkeypatch.setattr(bspline, "as_knots", count("knots", real_knots))
    monkeypatch.setattr(bspline, "as_points", count("points", real_points))
    piece = ops.trim(curve, 0.2, 0.7)
    left, right = curve.split(0.4)
    d = curve.derivative(2)
    moved = curve.transform(np.eye(2), [1.0, 0.0])
    assert calls == {"knots": 0, "points": 0}              # results are built trusted
    assert np.allclose(piece(S), curve(0.2 + 0.5 * S), atol=1e-12)
    assert np.allclose(moved(S), curve(S) + [1.0, 0.0], atol=1e-12)
    assert d.degree == 1 and not d.control_points.flags.writeable
    sl.BSpline(curve.knots, curve.control_points, 3)        # the public constructor checks
    assert calls == {"knots": 1, "points": 1}


def test_trusted_results_are_read_only_values():
    for c in (_bspline().insert_knot(0.5), sl.Bezier([[0, 0], [1, 1]]).split()[0],
              sl.PowerCurve([[1.0], [0.0]]).derivative()):
        data = getattr(c, "control_points", None)
        data = c.coefficients if data is None else data
        with pytest.raises(ValueError):
            data[0] = 1.0


LIBRARY = pathlib.Path(sl.__file__).parent


def test_the_library_imports_nothing_inside_functions():
    # no import circles closed by late imports; display code (plot, figures, widgets) and
    # lesson.py may import matplotlib, IPython and SymPy late, and palette matplotlib's cycler
    allowed = {("palette.py", "cycler")}
    late = []
    for path in LIBRARY.rglob("*.py"):
        rel = path.relative_to(LIBRARY).as_posix()
        if rel.startswith(("widgets/", "symbolic/")) or rel in ("plot.py", "figures.py",
                                                                "lesson.py"):
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                late += [f"{rel}:{n.lineno}" for n in ast.walk(node)
                         if isinstance(n, ast.Import | ast.ImportFrom)
                         and not any((rel, a.name) in allowed for a in n.names)]
    assert not late, late
