"""Arc length, arc-length reparametrization and nearest points, for any `Curve`.

L(t0, t1) = ∫ |Q'(t)| dt, integrated by adaptive Gauss–Legendre: on each interval the
n-point rule is compared with the same rule on its two halves, and intervals whose
estimates differ by more than their share of the tolerance are halved again.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validate import as_count, as_parameters, as_real, check_in_domain
from ..curves._measure import gauss, integrate_intervals, speed_function
from ..curves.base import Curve, check_curve
from ..geometry import curvature_vector_from


class ArcLengthCurve(Curve):
    """Q(t(s)) for s in [0, L], where L(t(s)) = s: the curve parametrized by arc length.

    A table of cumulative lengths at ``n_table`` + 1 parameters (each piece integrated
    adaptively) brackets t; safeguarded Newton on L(t) - s = 0 with L'(t) = |Q'(t)|
    (bisection whenever a step leaves the bracket) refines it. L is monotone, so the
    inverse is unique wherever |Q'| > 0. ``derivative()`` is the unit tangent
    Q'/|Q'|; ``derivative(2)`` the curvature vector.

    Parameters
    ----------
    curve : Curve
        The curve to reparametrize.
    n_table : int
        Number of table intervals over the domain.
    tol : float
        Absolute tolerance of the integrated lengths.

    Raises
    ------
    TypeError
        If ``curve`` is not a `Curve`.
    ValueError
        If the curve has zero length or ``n_table`` / ``tol`` are invalid.

    Examples
    --------
    >>> import splinelab as sl
    >>> arc = sl.ops.ArcLengthCurve(sl.analytic.Circle((0.0, 0.0), 2.0, 0.0, 3.0))
    >>> round(arc.length, 12), round(float(arc.parameter(2.0)), 12)    # s = 2 t
    (6.0, 1.0)
    """

    def __init__(self, curve: Curve, *, n_table: int = 32, tol: float = 1e-12):
        check_curve(curve)
        n_table = as_count(n_table, "n_table", minimum=1)
        tol = as_real(tol, "tol", positive=True)
        self._curve = curve
        self._d1 = curve.derivative()
        self._speed = speed_function(curve)
        lo, hi = curve.domain
        self._edges = np.linspace(lo, hi, n_table + 1)
        pieces = integrate_intervals(self._speed, self._edges, tol)
        self._cum = np.concatenate([[0.0], np.cumsum(pieces)])
        self.length = float(self._cum[-1])
        if self.length == 0:
            raise ValueError("curve has zero length, so it has no arc-length parametrization")
        super().__init__((0.0, self.length), curve.dim)

    def _length_from(self, lo: np.ndarray, t: np.ndarray) -> np.ndarray:
        """∫_lo^t |Q'| with a 20-point Gauss rule (lo, t within one table interval)."""
        return gauss(self._speed, np.broadcast_to(lo, t.shape), t, 20)

    def parameter(self, s: Any) -> np.ndarray:
        """The original parameter t(s) with L(t) = s (Newton on the tabulated arc length,
        safeguarded by bisection).

        Parameters
        ----------
        s : float or array_like
            Arc lengths in [0, length].

        Returns
        -------
        float or ndarray, shape (m,)

        Raises
        ------
        ValueError
            If s is outside [0, length].

        Examples
        --------
        >>> import splinelab as sl
        >>> arc = sl.ops.arc_length_parametrize(sl.Bezier([[0.0, 0.0], [3.0, 4.0]]))
        >>> round(float(arc.parameter(2.5)), 12)
        0.5
        """
        arr, scalar = as_parameters(s, "s")
        check_in_domain(arr, self._domain, "s")
        t = self._invert(arr)
        return t[0] if scalar else t

    def _invert(self, s: np.ndarray) -> np.ndarray:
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

    def _evaluate(self, s: np.ndarray) -> np.ndarray:
        return self._curve._evaluate(self._invert(s))

    def _derivative(self) -> Curve:
        return _ArcLengthDerivative(self, 1)


class _ArcLengthDerivative(Curve):
    """dQ/ds = T = Q'/|Q'|, and d²Q/ds² = (Q'' - (Q''·T) T) / |Q'|² (curvature vector)."""

    def __init__(self, arc: ArcLengthCurve, order: int):
        self._arc, self._order = arc, order
        super().__init__(arc.domain, arc.dim)

    def _evaluate(self, s: np.ndarray) -> np.ndarray:
        t = self._arc._invert(s)
        d1 = self._arc._d1._evaluate(t)
        speed = np.linalg.norm(d1, axis=1, keepdims=True)
        tangent = d1 / speed
        if self._order == 1:
            return tangent
        d2 = self._arc._d1.derivative()._evaluate(t)
        return curvature_vector_from(d1, d2)

    def _derivative(self) -> Curve:
        if self._order >= 2:
            raise NotImplementedError("arc-length curves provide derivatives up to order 2")
        return _ArcLengthDerivative(self._arc, 2)


def arc_length_parametrize(curve: Curve, *, n_table: int = 32,
                           tol: float = 1e-12) -> ArcLengthCurve:
    """``curve`` reparametrized by arc length s in [0, L] (an `ArcLengthCurve`).

    Parameters
    ----------
    curve : Curve
    n_table, tol
        As for `ArcLengthCurve`.

    Returns
    -------
    ArcLengthCurve
        Unit speed: |dQ/ds| = 1 wherever |Q'| > 0.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> q = sl.ops.arc_length_parametrize(sl.Bezier([[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]]))
    >>> bool(np.allclose(np.linalg.norm(q.derivative()(np.linspace(0, q.length, 5)), axis=1), 1))
    True
    """
    return ArcLengthCurve(curve, n_table=n_table, tol=tol)


def _check(curve: Any) -> Curve:
    check_curve(curve)
    return curve


def arc_length(curve: Curve, t0: float | None = None, t1: float | None = None, *,
               tol: float = 1e-12) -> float:
    """Length ∫_t0^t1 |Q'(t)| dt of ``curve`` (default: its whole domain); `Curve.arc_length`.

    Parameters
    ----------
    curve : Curve
    t0, t1 : float, optional
        Integration bounds (default: the ends of the domain).
    tol : float
        Absolute tolerance of the adaptive Gauss–Legendre quadrature.

    Returns
    -------
    float

    Raises
    ------
    TypeError
        If ``curve`` is not a `Curve`.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.ops.arc_length(sl.Bezier([[0.0, 0.0], [3.0, 4.0]]))
    5.0
    """
    return _check(curve).arc_length(t0, t1, tol=tol)


def nearest(curve: Curve, point: Any, *,
            n_samples: int | None = None) -> tuple[float, np.ndarray, float]:
    """(t, Q(t), distance) minimizing |Q(t) - point| over the domain; `Curve.nearest`.

    Parameters
    ----------
    curve : Curve
    point : array_like, shape (dim,)
    n_samples : int, optional
        Starting samples for the Newton refinement (default: chosen by the curve).

    Returns
    -------
    (float, ndarray, float)
        The parameter, the closest curve point and its distance.

    Raises
    ------
    TypeError
        If ``curve`` is not a `Curve`.

    Examples
    --------
    >>> import splinelab as sl
    >>> t, q, d = sl.ops.nearest(sl.Bezier([[0.0, 0.0], [2.0, 0.0]]), [0.5, 1.0])
    >>> round(t, 12), q.round(12).tolist(), round(d, 12)
    (0.25, [0.5, 0.0], 1.0)
    """
    return _check(curve).nearest(point, n_samples=n_samples)
