"""Fuzz the public API with bad arguments: every call must answer within its time limit
with a result or a ValueError/TypeError, never another exception (OverflowError,
IndexError, ZeroDivisionError, MemoryError, ...) and never unbounded work.

Each entry is a public callable with valid arguments; every argument in turn is replaced
by each value of BAD (None, strings, ragged lists, NaN/inf/empty arrays, huge and negative
numbers). Deterministic: the same calls every run.
"""

from __future__ import annotations

import signal
import warnings

import numpy as np
import pytest

import splinelab as sl
from splinelab import continuity, ops
from splinelab import mesh as M
from splinelab import surfaces as S

LIMIT = 3.0  # seconds per call

BAD = [None, "abc", b"x", [[0.0, 0.0], [1.0]], np.array([np.nan, 1.0]),
       np.full((3, 2), np.inf), np.empty((0, 2)), np.empty(0), 10**30, -(10**30), 1e308,
       -1e308, 2**40, -1, 0, 0.5, True, np.nan, np.inf, 1j, [1, 2, 3], object()]

P = np.random.default_rng(16).random((5, 2))
P3 = np.random.default_rng(17).random((4, 3))
NET = np.random.default_rng(18).random((3, 4, 3))
KN = [0.0, 0, 0, 0, 0.5, 1, 1, 1, 1]


def _curves():
    return [sl.Bezier(P), sl.BSpline(KN, P, 3), sl.NURBS.circle((0.0, 0.0), 1.0),
            sl.CatmullRom(P), sl.CubicSpline(P), sl.PowerCurve(P[:3]),
            sl.analytic.Circle((0.0, 0.0), 1.0)]


# (label, function, positional args, keyword args)
CALLS = [
    ("basis.bezier_matrix", sl.basis.bezier_matrix, (3,), {}),
    ("basis.bspline_matrix", sl.basis.bspline_matrix, (3,), {}),
    ("basis.cardinal_matrix", sl.basis.cardinal_matrix, (0.5,), {}),
    ("basis.bernstein", sl.basis.bernstein, (3, np.linspace(0, 1, 5)), {}),
    ("basis.bspline_basis", sl.basis.bspline_basis, (KN, 3, np.linspace(0, 1, 5)), {}),
    ("basis.power_basis", sl.basis.power_basis, (3, np.linspace(0, 1, 5)), {}),
    ("Bezier", sl.Bezier, (P,), {}),
    ("BSpline", sl.BSpline, (KN, P, 3), {}),
    ("BSpline.uniform", sl.BSpline.uniform, (P, 3), {}),
    ("BSpline.clamped", sl.BSpline.clamped, (P, 3), {}),
    ("NURBS", sl.NURBS, (KN, P, np.ones(5), 3), {}),
    ("NURBS.circle", sl.NURBS.circle, ((0.0, 0.0), 1.0), {}),
    ("CatmullRom", sl.CatmullRom, (P, 0.5), {}),
    ("CubicSpline", sl.CubicSpline, (P,), {}),
    ("HermiteSpline", sl.HermiteSpline, (P, P), {}),
    ("Hermite", sl.Hermite, (P[0], P[1], P[2], P[3]), {}),
    ("PowerCurve", sl.PowerCurve, (P[:3],), {}),
    ("chaikin", sl.chaikin, (P, 2), {}),
    ("analytic.Circle", sl.analytic.Circle, ((0.0, 0.0), 1.0), {}),
    ("ops.trim", ops.trim, (sl.Bezier(P), 0.2, 0.7), {}),
    ("ops.flatten", ops.flatten, (sl.BSpline(KN, P, 3), 1e-3), {}),
    ("ops.intersect", ops.intersect, (sl.Bezier(P), sl.Bezier(P[::-1] + 0.01)), {}),
    ("ops.arc_length", ops.arc_length, (sl.Bezier(P),), {}),
    ("ops.nearest", ops.nearest, (sl.Bezier(P), (0.5, 0.5)), {}),
    ("ops.transform", ops.transform, (sl.Bezier(P), np.eye(2)), {}),
    ("continuity.junction", continuity.junction, (sl.Bezier(P), sl.Bezier(P)), {}),
    ("BezierPatch", S.BezierPatch, (NET,), {}),
    ("BSplinePatch", S.BSplinePatch, ([0, 0, 0, 1, 1, 1], [0, 0, 1, 2, 2], NET, 2, 1), {}),
    ("Mesh", M.Mesh, (P3, [(0, 1, 2), (0, 2, 3)]), {}),
    ("mesh.icosphere", M.icosphere, (1,), {}),
    ("mesh.uv_sphere", M.uv_sphere, (8, 4), {}),
    ("mesh.disk", M.disk, (8,), {}),
    ("mesh.cylinder", M.cylinder, (8,), {}),
    ("mesh.catmull_clark", M.catmull_clark, (M.cube(), 1), {}),
    ("mesh.doo_sabin", M.doo_sabin, (M.cube(), 1), {}),
    ("mesh.split_edge", M.split_edge, (M.cube(), 0, 1), {}),
    ("mesh.torus_grid", M.torus_grid, (8, 6), {}),
    ("mesh.loads_obj", M.loads_obj, ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",), {}),
    ("mesh.HalfEdge", M.HalfEdge.from_mesh, (M.cube(),), {}),
]
for _c in _curves():
    name = type(_c).__name__
    CALLS += [(f"{name}.__call__", _c, (0.5 * sum(_c.domain),), {}),
              (f"{name}.derivative", _c.derivative, (1,), {}),
              (f"{name}.sample", _c.sample, (20,), {})]
CALLS += [("Bezier.split", sl.Bezier(P).split, (0.3,), {}),
          ("Bezier.elevate", sl.Bezier(P).elevate, (1,), {}),
          ("Bezier.flatten", sl.Bezier(P).flatten, (1e-3,), {}),
          ("BSpline.insert_knot", sl.BSpline(KN, P, 3).insert_knot, (0.3,), {}),
          ("BezierPatch.__call__", S.BezierPatch(NET), (0.3, 0.4), {}),
          ("BezierPatch.derivative", S.BezierPatch(NET).derivative, (1, 1), {}),
          ("BezierPatch.sample", S.BezierPatch(NET).sample, (5, 5), {})]


class _Timeout(Exception):
    pass


def _alarm(signum, frame):
    raise _Timeout


def _cases():
    for label, f, args, kwargs in CALLS:
        for i in range(len(args)):
            yield pytest.param(label, f, args, kwargs, i, id=f"{label}[{i}]")


@pytest.mark.parametrize(("label", "f", "args", "kwargs", "slot"), list(_cases()))
def test_bad_arguments_raise_value_or_type_error_in_time(label, f, args, kwargs, slot):
    failures = []
    old = signal.signal(signal.SIGALRM, _alarm)
    try:
        for bad in BAD:
            call = list(args)
            call[slot] = bad
            signal.setitimer(signal.ITIMER_REAL, LIMIT)
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("error", RuntimeWarning)  # no silent NaN/inf
                    f(*call, **kwargs)
            except (ValueError, TypeError):
                pass
            except _Timeout:
                failures.append(f"{label} arg {slot} = {bad!r:.40}: over {LIMIT} s")
            except Exception as exc:  # noqa: BLE001 - the point of the test
                failures.append(f"{label} arg {slot} = {bad!r:.40}: "
                                f"{type(exc).__name__}: {exc}"[:200])
            finally:
                signal.setitimer(signal.ITIMER_REAL, 0)
    finally:
        signal.signal(signal.SIGALRM, old)
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("curve", _curves()[:6], ids=lambda c: type(c).__name__)
def test_a_polynomial_derivative_past_the_degree_is_zero_at_once(curve):
    if isinstance(curve, sl.NURBS):
        with pytest.raises(ValueError, match="nu must be at most"):
            curve.derivative(10**30)
        return
    d = curve.derivative(10**30)
    t = np.linspace(*curve.domain, 7)
    assert d(t).shape == (7, curve.dim) and not np.any(d(t))
    assert d.derivative(5) is d


@pytest.mark.parametrize(("call", "match"), [
    (lambda: sl.basis.bezier_matrix(10**30), "degree must be at most"),
    (lambda: sl.basis.cardinal_matrix(1e308), "tension"),
    (lambda: M.catmull_clark(M.cube(), 10**30), "levels: the result would have ~10"),
    (lambda: M.catmull_clark(M.cube(), 13), "levels: the result would have 402,653,184 faces"),
    (lambda: M.icosphere(10**30), "level: the result would have"),
    (lambda: M.icosphere(12), "level: the result would have 335,544,320 faces"),
])
def test_absurd_sizes_are_refused_before_the_work(call, match):
    with pytest.raises(ValueError, match=match):
        call()
