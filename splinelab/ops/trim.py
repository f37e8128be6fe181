"""Segmentation and trimming by reparametrization: Q(t0 + (t1 - t0) s), s in [0, 1].

[CAD] Eqs. 2.66-2.68: substitute t = t0 + Δt·s and expand. For a power-form
polynomial the expansion is the binomial theorem, (c + Δ s)^k = sum_r C(k,r) c^(k-r) Δ^r s^r
([CAD] Eq. 2.68 states this identity for one power, with t0 misprinted in place of c); for a
Bézier curve it is subdivision (the blossom b(t0^(n-i), t1^i) = two de Casteljau splits);
for a B-spline (and a NURBS, on its homogeneous control points) it is knot insertion:
raise t0 and t1 to multiplicity p, keep the control points of the spans between them and
map the knots by u -> (u - t0)/Δt (N_i(t0 + Δt s) is the basis on the mapped knots).
"""

from __future__ import annotations

from math import comb

import numpy as np

from .. import _bernstein as bern
from .._validate import as_parameters, as_real, check_in_domain
from ..basis import find_span
from ..curves.base import Curve
from ..curves.bezier import Bezier
from ..curves.bspline import BSpline
from ..curves.homogeneous import project
from ..curves.nurbs import NURBS
from ..curves.power import PolynomialSpline, PowerCurve
from ..curves.rational import RationalBezier


class Reparametrized(Curve):
    """factor · Q(t0 + (t1 - t0) s) on s in [0, 1], for any curve Q (generic trimming)."""

    def __init__(self, curve: Curve, t0: float, t1: float, factor: float = 1.0):
        self._curve, self._t0, self._t1, self._factor = curve, t0, t1, factor
        super().__init__((0.0, 1.0), curve.dim, extrapolate=curve.extrapolate)

    def _evaluate(self, s):
        out = self._curve._evaluate(self._t0 + (self._t1 - self._t0) * s)
        return out if self._factor == 1.0 else self._factor * out

    def _derivative(self):
        # chain rule: d/ds Q(t0 + Δ s) = Δ Q'(t0 + Δ s)
        return Reparametrized(self._curve.derivative(), self._t0, self._t1,
                              self._factor * (self._t1 - self._t0))


def _check_interval(curve: Curve, t0, t1):
    if not isinstance(curve, Curve):
        raise TypeError(f"curve must be a splinelab Curve, got {type(curve).__name__}")
    t0, t1 = as_real(t0, "t0"), as_real(t1, "t1")
    check_in_domain(np.array([t0]), curve.domain, "t0", extrapolate=curve.extrapolate)
    check_in_domain(np.array([t1]), curve.domain, "t1", extrapolate=curve.extrapolate)
    if not t0 < t1:
        raise ValueError(f"t0 must be less than t1, got t0={t0}, t1={t1}")
    return t0, t1


def reexpand(coefficients: np.ndarray, c: float, delta: float) -> np.ndarray:
    """Power coefficients (highest first) of p(c + delta·v) from those of p(u):
    new a_r = delta^r sum_(k>=r) C(k,r) c^(k-r) a_k."""
    low = coefficients[::-1]
    n = low.shape[0] - 1
    m = np.zeros((n + 1, n + 1))
    for r in range(n + 1):
        for k in range(r, n + 1):
            m[r, k] = comb(k, r) * c ** (k - r) * delta**r
    return (m @ low)[::-1]


def _trim_spline(curve: PolynomialSpline, t0: float, t1: float) -> PolynomialSpline:
    brk = curve.breaks
    delta = t1 - t0
    first = int(curve.segment_index(np.array([t0]))[0])
    last = int(np.searchsorted(brk, t1, side="left")) - 1
    last = min(max(last, first), curve.n_segments - 1)
    coeffs, breaks = [], [0.0]
    for i in range(first, last + 1):
        start = max(brk[i], t0)
        coeffs.append(reexpand(curve.coefficients[i], start - brk[i], delta))
        breaks.append(1.0 if i == last else (brk[i + 1] - t0) / delta)
    return PolynomialSpline(np.array(coeffs), np.array(breaks), extrapolate=curve.extrapolate)


def _trim_bspline(curve: BSpline, t0: float, t1: float):
    """(knots, control points) of the B-spline over [t0, t1] mapped to [0, 1], clamped.

    After Boehm insertion t0 and t1 occur p times (The NURBS Book A5.1), the basis
    functions alive on [t0, t1] are N_(first-p) .. N_last, and on those spans none of them
    depends on its outermost knot, so the end knots can all be set to t0 and t1.
    """
    p = curve.degree
    c = curve
    for x in (t0, t1):
        need = p - c.multiplicity(x)
        if need > 0:
            c = c.insert_knot(x, need)
    kv, cp = c.knots, c.control_points
    first = int(find_span(kv, p, np.array([t0]))[0])
    last = int(np.searchsorted(kv, t1, side="left")) - 1
    knots = np.array(kv[first - p: last + p + 2])
    knots[: p + 1], knots[-(p + 1):] = t0, t1
    return (knots - t0) / (t1 - t0), cp[first - p: last + 1]


def trim(curve: Curve, t0, t1) -> Curve:
    """The part of ``curve`` over [t0, t1], reparametrized to s in [0, 1].

    Bézier and rational Bézier: a curve of the same class (blossom of the control points
    or of their homogeneous form); `PowerCurve`: a PowerCurve, any `PolynomialSpline`: a
    PolynomialSpline (binomial re-expansion per covered segment); `BSpline` and `NURBS`
    (inside their domain): a clamped curve of the same class on [0, 1] (knot insertion);
    anything else: a `Reparametrized` wrapper.
    """
    t0, t1 = _check_interval(curve, t0, t1)
    inside = curve.domain[0] <= t0 and t1 <= curve.domain[1]
    if type(curve) is BSpline and inside:
        knots, cp = _trim_bspline(curve, t0, t1)
        return BSpline(knots, cp, curve.degree, extrapolate=curve.extrapolate)
    if type(curve) is NURBS and inside:
        knots, hp = _trim_bspline(curve.homogeneous, t0, t1)
        return NURBS(knots, project(hp), hp[:, -1], curve.degree, extrapolate=curve.extrapolate)
    if type(curve) is Bezier:
        return Bezier(bern.trim(curve.control_points, t0, t1), extrapolate=curve.extrapolate)
    if type(curve) is RationalBezier:
        h = bern.trim(curve.homogeneous.control_points, t0, t1)
        return RationalBezier.from_homogeneous(h, extrapolate=curve.extrapolate)
    if type(curve) is PowerCurve:
        return PowerCurve(reexpand(curve.coefficients, t0, t1 - t0), extrapolate=curve.extrapolate)
    if isinstance(curve, PolynomialSpline):
        return _trim_spline(curve, t0, t1)
    return Reparametrized(curve, t0, t1)


def segment(curve: Curve, t) -> list[Curve]:
    """Split ``curve`` at the increasing interior parameters ``t`` into trimmed pieces."""
    if not isinstance(curve, Curve):
        raise TypeError(f"curve must be a splinelab Curve, got {type(curve).__name__}")
    arr, _ = as_parameters(t)
    lo, hi = curve.domain
    edges = np.concatenate([[lo], arr, [hi]])
    if np.any(np.diff(edges) <= 0):
        raise ValueError(f"t must be strictly increasing inside the domain ({lo}, {hi})")
    return [trim(curve, a, b) for a, b in zip(edges[:-1], edges[1:], strict=True)]
