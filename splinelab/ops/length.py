"""Arc length, arc-length reparametrization and nearest points, for any `Curve`.

L(t0, t1) = ∫ |Q'(t)| dt, integrated by adaptive Gauss–Legendre: on each interval the
n-point rule is compared with the same rule on its two halves, and intervals whose
estimates differ by more than their share of the tolerance are halved again.
"""

from __future__ import annotations

import numpy as np

from .._validate import as_count, as_parameters, as_point, as_real, check_in_domain
from ..curves.base import Curve

_GL_N = 10
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(_GL_N)


def _gauss(f, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """n-point Gauss–Legendre ∫_a^b f for arrays of intervals (one vectorized call of f)."""
    half = 0.5 * (b - a)
    x = (0.5 * (a + b))[:, None] + half[:, None] * _NODES
    return half * (f(x.ravel()).reshape(x.shape) @ _WEIGHTS)


_MAX_ACTIVE = 1 << 16  # intervals refined at once: bounds the work for unreachable tolerances


def integrate_intervals(f, edges: np.ndarray, tol: float = 1e-12, max_rounds: int = 50):
    """∫ f over each [edges[i], edges[i+1]] by adaptive Gauss–Legendre (relative tol).

    Refinement stops after ``max_rounds`` halvings or once 2^16 intervals are still
    unresolved (a tolerance below rounding, or a singular integrand); the current
    composite estimate is returned then.
    """
    k = edges.size - 1
    owner = np.arange(k)
    a, b = edges[:-1].astype(float), edges[1:].astype(float)
    total = np.zeros(k)
    scale = None
    for _ in range(max_rounds):
        mid = 0.5 * (a + b)
        whole = _gauss(f, a, b)
        halves = _gauss(f, np.concatenate([a, mid]), np.concatenate([mid, b]))
        halves = halves[: a.size] + halves[a.size:]
        if scale is None:
            scale = max(float(np.sum(np.abs(halves))), np.finfo(float).tiny)
            span = float(edges[-1] - edges[0])
        ok = np.abs(whole - halves) <= tol * scale * np.maximum((b - a) / span, 1e-3)
        ok |= (b - a) <= 1e-14 * span
        np.add.at(total, owner[ok], halves[ok])
        if ok.all():
            return total
        if np.count_nonzero(~ok) > _MAX_ACTIVE:
            np.add.at(total, owner[~ok], halves[~ok])
            return total
        a, b, owner, mid = a[~ok], b[~ok], owner[~ok], mid[~ok]
        a, b, owner = np.concatenate([a, mid]), np.concatenate([mid, b]), np.tile(owner, 2)
    np.add.at(total, owner, _gauss(f, a, b))
    return total


def _speed_fn(curve: Curve):
    d = curve.derivative()
    lo, hi = curve.domain
    return lambda t: np.linalg.norm(d._evaluate(np.clip(t, lo, hi)), axis=1)


def arc_length(curve: Curve, t0=None, t1=None, *, tol: float = 1e-12) -> float:
    """Length ∫_t0^t1 |Q'(t)| dt of ``curve`` (default: its whole domain), t0 <= t1."""
    if not isinstance(curve, Curve):
        raise TypeError(f"curve must be a splinelab Curve, got {type(curve).__name__}")
    lo, hi = curve.domain
    t0 = lo if t0 is None else as_real(t0, "t0")
    t1 = hi if t1 is None else as_real(t1, "t1")
    tol = as_real(tol, "tol", positive=True)
    check_in_domain(np.array([t0, t1]), curve.domain, "t0/t1", extrapolate=curve.extrapolate)
    if t1 < t0:
        raise ValueError(f"t0 must not exceed t1, got t0={t0}, t1={t1}")
    if t1 == t0:
        return 0.0
    return float(integrate_intervals(_speed_fn(curve), np.array([t0, t1]), tol).sum())


class ArcLengthCurve(Curve):
    """Q(t(s)) for s in [0, L], where L(t(s)) = s: the curve parametrized by arc length.

    A table of cumulative lengths at ``n_table`` + 1 parameters (each piece integrated
    adaptively) brackets t; safeguarded Newton on L(t) - s = 0 with L'(t) = |Q'(t)|
    (bisection whenever a step leaves the bracket) refines it. L is monotone, so the
    inverse is unique wherever |Q'| > 0. ``derivative()`` is the unit tangent
    Q'/|Q'|; ``derivative(2)`` the curvature vector.
    """

    def __init__(self, curve: Curve, *, n_table: int = 32, tol: float = 1e-12):
        if not isinstance(curve, Curve):
            raise TypeError(f"curve must be a splinelab Curve, got {type(curve).__name__}")
        n_table = as_count(n_table, "n_table", minimum=1)
        tol = as_real(tol, "tol", positive=True)
        self._curve = curve
        self._d1 = curve.derivative()
        self._speed = _speed_fn(curve)
        lo, hi = curve.domain
        self._edges = np.linspace(lo, hi, n_table + 1)
        pieces = integrate_intervals(self._speed, self._edges, tol)
        self._cum = np.concatenate([[0.0], np.cumsum(pieces)])
        self.length = float(self._cum[-1])
        if self.length == 0:
            raise ValueError("curve has zero length, so it has no arc-length parametrization")
        self._domain = (0.0, self.length)
        self._dim = curve.dim
        self.extrapolate = False
        self._nodes, self._weights = np.polynomial.legendre.leggauss(20)

    def _length_from(self, lo, t):
        """∫_lo^t |Q'| with a 20-point Gauss rule (lo, t within one table interval)."""
        half = 0.5 * (t - lo)
        x = (0.5 * (t + lo))[:, None] + half[:, None] * self._nodes
        return half * (self._speed(x.ravel()).reshape(x.shape) @ self._weights)

    def parameter(self, s) -> np.ndarray:
        """The original parameter t(s) with L(t) = s."""
        arr, scalar = as_parameters(s, "s")
        check_in_domain(arr, self._domain, "s")
        t = self._invert(arr)
        return t[0] if scalar else t

    def _invert(self, s):
        s = np.clip(s, 0.0, self.length)
        i = np.clip(np.searchsorted(self._cum, s, side="right") - 1, 0, self._edges.size - 2)
        lo, hi = self._edges[i].copy(), self._edges[i + 1].copy()
        base, piece = self._cum[i], self._cum[i + 1] - self._cum[i]
        start = self._edges[i]
        frac = np.divide(s - base, piece, out=np.zeros_like(s), where=piece > 0)
        t = lo + frac * (hi - lo)
        for _ in range(60):
            f = base + self._length_from(start, t) - s
            lo = np.where(f < 0, t, lo)
            hi = np.where(f > 0, t, hi)
            sp = self._speed(t)
            step = np.divide(f, sp, out=np.full_like(f, np.inf), where=sp > 0)
            new = t - step
            bad = ~((new > lo) & (new < hi))
            new = np.where(bad, 0.5 * (lo + hi), new)
            if np.all(np.abs(f) <= 1e-14 * self.length) or np.all(new == t):
                break
            t = new
        return t

    def _evaluate(self, s):
        return self._curve._evaluate(self._invert(s))

    def _derivative(self):
        return _ArcLengthDerivative(self, 1)


class _ArcLengthDerivative(Curve):
    """dQ/ds = T = Q'/|Q'|, and d²Q/ds² = (Q'' - (Q''·T) T) / |Q'|² (curvature vector)."""

    def __init__(self, arc: ArcLengthCurve, order: int):
        self._arc, self._order = arc, order
        self._domain, self._dim, self.extrapolate = arc.domain, arc.dim, False

    def _evaluate(self, s):
        t = self._arc._invert(s)
        d1 = self._arc._d1._evaluate(t)
        speed = np.linalg.norm(d1, axis=1, keepdims=True)
        tangent = d1 / speed
        if self._order == 1:
            return tangent
        d2 = self._arc._d1.derivative()._evaluate(t)
        return (d2 - np.sum(d2 * tangent, axis=1, keepdims=True) * tangent) / speed**2

    def _derivative(self):
        if self._order >= 2:
            raise NotImplementedError("arc-length curves provide derivatives up to order 2")
        return _ArcLengthDerivative(self._arc, 2)


def arc_length_parametrize(curve: Curve, *, n_table: int = 32, tol: float = 1e-12):
    """``curve`` reparametrized by arc length s in [0, L] (an `ArcLengthCurve`)."""
    return ArcLengthCurve(curve, n_table=n_table, tol=tol)


def nearest(curve: Curve, point, *, n_samples: int | None = None):
    """(t, Q(t), distance) minimizing |Q(t) - point| over the domain.

    Coarse sampling finds every local minimum of the distance (ends included); Newton on
    g(t) = (Q - p)·Q' = 0, g' = |Q'|² + (Q - p)·Q'', clamped to the domain, polishes each;
    the best candidate wins, so minima at the ends are found too.
    """
    if not isinstance(curve, Curve):
        raise TypeError(f"curve must be a splinelab Curve, got {type(curve).__name__}")
    p = as_point(point, "point", dim=curve.dim)
    deg = getattr(curve, "degree", 3)
    if n_samples is None:
        n = max(64, 16 * (int(deg) + 1))
    else:
        n = as_count(n_samples, "n_samples", minimum=3)
    lo, hi = curve.domain
    ts = np.linspace(lo, hi, n)
    dist = np.linalg.norm(curve._evaluate(ts) - p, axis=1)
    interior = np.nonzero((dist[1:-1] <= dist[:-2]) & (dist[1:-1] <= dist[2:]))[0] + 1
    cand = np.unique(np.concatenate([[0, n - 1], interior]))
    t = ts[cand]
    d1, d2 = curve.derivative(), curve.derivative(2)
    for _ in range(30):
        r = curve._evaluate(t) - p
        a, b = d1._evaluate(t), d2._evaluate(t)
        g = np.sum(r * a, axis=1)
        gp = np.sum(a * a, axis=1) + np.sum(r * b, axis=1)
        step = np.divide(g, gp, out=np.zeros_like(g), where=gp > 0)
        new = np.clip(t - step, lo, hi)
        if np.all(np.abs(new - t) <= 1e-15 * (hi - lo)):
            t = new
            break
        t = new
    t = np.concatenate([t, ts[cand]])
    pts = curve._evaluate(t)
    dd = np.linalg.norm(pts - p, axis=1)
    k = int(np.argmin(dd))
    return float(t[k]), pts[k], float(dd[k])
