"""Polyline approximation of any curve within a tolerance."""

from __future__ import annotations

import numpy as np

from ..curves.base import Curve, check_curve


def flatten(curve: Curve, tol: float = 1e-3, *, min_depth: int = 3,
            max_depth: int = 24) -> np.ndarray:
    """Polyline vertices (k, dim) following ``curve`` within ``tol`` (`Curve.flatten`).

    Curves with a Bézier form (Bézier, rational Bézier, B-spline, NURBS, polynomial
    splines) use exact subdivision of their Bézier pieces with the convex-hull flatness
    test, all pieces at once. Any other curve is cut
    adaptively by parameter: an interval is accepted (after ``min_depth`` halvings) when
    five interior samples lie within 3/4·tol of its chord (a margin for what
    the samples miss); this is a sampled test, not a bound.

    Parameters
    ----------
    curve : Curve
    tol : float
        Positive distance tolerance.
    min_depth, max_depth : int
        Bounds on the number of halvings of a parameter interval.

    Returns
    -------
    ndarray, shape (k, dim)
        Polyline vertices from the start to the end of the curve.

    Raises
    ------
    TypeError
        If ``curve`` is not a `Curve` or a bound is not an integer.
    ValueError
        If ``tol`` is not positive or the depth bounds are out of range.

    Examples
    --------
    >>> import splinelab as sl
    >>> line = sl.ops.flatten(sl.Bezier([[0, 0], [1, 1], [2, 2]]), 1e-6)
    >>> line.tolist()                      # a straight Bézier curve is flat at once
    [[0.0, 0.0], [2.0, 2.0]]
    """
    return check_curve(curve).flatten(tol, min_depth=min_depth, max_depth=max_depth)
