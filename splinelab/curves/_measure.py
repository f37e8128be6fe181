"""Arc length and nearest point of any `Curve` (the generic `Curve.arc_length` and
`Curve.nearest`; `splinelab.ops` exposes them as functions).

L(t0, t1) = ∫ |Q'(t)| dt, integrated by adaptive Gauss–Legendre: on each interval the
n-point rule is compared with the same rule on its two halves, and intervals whose
estimates differ by more than their share of the tolerance are halved again.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import numpy as np

from .._validate import as_count, as_point, as_real, check_in_domain

_GL_N = 10


@lru_cache(maxsize=None)
def _rule(n: int) -> tuple[np.ndarray, np.ndarray]:
    return np.polynomial.legendre.leggauss(n)


def gauss(f: Any, a: np.ndarray, b: np.ndarray, n: int = _GL_N) -> np.ndarray:
    """n-point Gauss–Legendre ∫_a^b f for arrays of intervals (one vectorized call of f):
    the one quadrature of arc length (Abramowitz–Stegun 25.4.29)."""
    nodes, weights = _rule(n)
    half = 0.5 * (b - a)
    x = (0.5 * (a + b))[:, None] + half[:, None] * nodes
    return half * (f(x.ravel()).reshape(x.shape) @ weights)


_MAX_ACTIVE = 1 << 16  # intervals refined at once: bounds the work for unreachable tolerances


def integrate_intervals(f: Any, edges: np.ndarray, tol: float = 1e-12, max_rounds: int = 50) -> Any:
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
        whole = gauss(f, a, b)
        halves = gauss(f, np.concatenate([a, mid]), np.concatenate([mid, b]))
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
    np.add.at(total, owner, gauss(f, a, b))
    return total


def speed_function(curve: Any) -> Any:
    d = curve.derivative()
    lo, hi = curve.domain
    return lambda t: np.linalg.norm(d._evaluate(np.clip(t, lo, hi)), axis=1)


def arc_length(curve: Any, t0: Any = None, t1: Any = None, *, tol: float = 1e-12) -> float:
    """Length ∫_t0^t1 |Q'(t)| dt of ``curve`` (default: its whole domain), t0 <= t1."""
    lo, hi = curve.domain
    t0 = lo if t0 is None else as_real(t0, "t0")
    t1 = hi if t1 is None else as_real(t1, "t1")
    tol = as_real(tol, "tol", positive=True)
    check_in_domain(np.array([t0, t1]), curve.domain, "t0/t1", extrapolate=curve.extrapolate)
    if t1 < t0:
        raise ValueError(f"t0 must not exceed t1, got t0={t0}, t1={t1}")
    if t1 == t0:
        return 0.0
    return float(integrate_intervals(speed_function(curve), np.array([t0, t1]), tol).sum())


def nearest(curve: Any, point: Any, *, n_samples: int | None = None) -> Any:
    """(t, Q(t), distance) minimizing |Q(t) - point| over the domain.

    Coarse sampling finds every local minimum of the distance (ends included); Newton on
    g(t) = (Q - p)·Q' = 0, g' = |Q'|² + (Q - p)·Q'', clamped to the domain, polishes each;
    the best candidate wins, so minima at the ends are found too.
    """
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
