"""Polyline approximation of any curve within a tolerance."""

from __future__ import annotations

import numpy as np

from .._validate import as_int, as_real
from ..curves._pieces import bezier_pieces, flatten_form
from ..curves.base import Curve
from ..geometry import segment_distances


def flatten(curve: Curve, tol=1e-3, *, min_depth: int = 3, max_depth: int = 24) -> np.ndarray:
    """Polyline vertices (k, dim) following ``curve`` within ``tol``.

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
    if not isinstance(curve, Curve):
        raise TypeError(f"curve must be a splinelab Curve, got {type(curve).__name__}")
    tol = as_real(tol, "tol", positive=True)
    min_depth = as_int(min_depth, "min_depth", minimum=0)
    max_depth = as_int(max_depth, "max_depth", minimum=min_depth)
    form = bezier_pieces(curve)
    if form is not None:
        # every piece of every span subdivided together, level by level (exact hulls)
        return flatten_form(form, tol, max_depth)
    lo, hi = curve.domain
    probe = np.linspace(0, 1, 7)[1:-1]
    out = [curve._evaluate(np.array([lo]))[0]]
    stack = [(lo, hi, 0)]
    while stack:
        a, b, depth = stack.pop()
        pts = curve._evaluate(np.concatenate([[a, b], a + (b - a) * probe]))
        flat = segment_distances(pts[2:], pts[0], pts[1]).max() <= 0.75 * tol
        if depth >= max_depth or (depth >= min_depth and flat):
            out.append(pts[1])
            continue
        m = 0.5 * (a + b)
        stack.append((m, b, depth + 1))
        stack.append((a, m, depth + 1))
    return np.array(out)
