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

from typing import Any

import numpy as np

from .._validate import as_parameters, as_real, check_in_domain
from ..curves.base import Curve, Reparametrized, check_curve

__all__ = ["trim", "segment", "Reparametrized"]


def _check_interval(curve: Curve, t0: Any, t1: Any) -> tuple[float, float]:
    check_curve(curve)
    t0, t1 = as_real(t0, "t0"), as_real(t1, "t1")
    check_in_domain(np.array([t0]), curve.domain, "t0", extrapolate=curve.extrapolate)
    check_in_domain(np.array([t1]), curve.domain, "t1", extrapolate=curve.extrapolate)
    if not t0 < t1:
        raise ValueError(f"t0 must be less than t1, got t0={t0}, t1={t1}")
    return t0, t1


def trim(curve: Curve, t0: float, t1: float) -> Curve:
    """The part of ``curve`` over [t0, t1], reparametrized to s in [0, 1] (``curve._trim``).

    Bézier and rational Bézier: a curve of the same class (blossom of the control points
    or of their homogeneous form); `PowerCurve`: a PowerCurve, any `PolynomialSpline`: a
    PolynomialSpline (binomial re-expansion per covered segment); `BSpline` and `NURBS`
    (inside their domain): a clamped curve of the same class on [0, 1] (knot insertion);
    anything else: a `Reparametrized` wrapper.

    Parameters
    ----------
    curve : Curve
    t0, t1 : float
        The parameter interval to keep, t0 < t1, inside the domain unless the curve
        extrapolates.

    Returns
    -------
    Curve
        The piece, with domain [0, 1].

    Raises
    ------
    TypeError
        If ``curve`` is not a `Curve` or t0, t1 are not real numbers.
    ValueError
        If t0 >= t1 or either lies outside the domain of a non-extrapolating curve.

    Examples
    --------
    >>> import splinelab as sl
    >>> piece = sl.ops.trim(sl.Bezier([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]), 0.0, 0.5)
    >>> piece.control_points.tolist()                  # de Casteljau's left half
    [[0.0, 0.0], [0.5, 1.0], [1.0, 1.0]]
    """
    t0, t1 = _check_interval(curve, t0, t1)
    return curve._trim(t0, t1)


def segment(curve: Curve, t: Any) -> list[Curve]:
    """Split ``curve`` at the increasing interior parameters ``t`` into trimmed pieces.

    Parameters
    ----------
    curve : Curve
    t : float or array_like
        Strictly increasing parameters strictly inside the domain.

    Returns
    -------
    list of Curve
        len(t) + 1 pieces (`trim` of each interval), each on [0, 1].

    Raises
    ------
    TypeError
        If ``curve`` is not a `Curve`.
    ValueError
        If the parameters are not increasing inside the domain.

    Examples
    --------
    >>> import splinelab as sl
    >>> parts = sl.ops.segment(sl.Bezier([[0.0, 0.0], [3.0, 3.0]]), [1 / 3, 2 / 3])
    >>> [p(1.0).round(12).tolist() for p in parts]
    [[1.0, 1.0], [2.0, 2.0], [3.0, 3.0]]
    """
    check_curve(curve)
    arr, _ = as_parameters(t)
    lo, hi = curve.domain
    edges = np.concatenate([[lo], arr, [hi]])
    if np.any(np.diff(edges) <= 0):
        raise ValueError(f"t must be strictly increasing inside the domain ({lo}, {hi})")
    return [trim(curve, a, b) for a, b in zip(edges[:-1], edges[1:], strict=True)]
