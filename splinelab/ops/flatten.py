"""Polyline approximation of any curve within a tolerance."""

from __future__ import annotations

import numpy as np

from .._validate import as_int, as_real
from ..curves._pieces import MAX_LEVEL_DEPTH, flatten_pieces
from ..curves.base import Curve
from ..curves.bezier import Bezier
from ..curves.homogeneous import project
from ..curves.rational import RationalBezier
from ..geometry import segment_distances


def flatten(curve: Curve, tol=1e-3, *, min_depth: int = 3, max_depth: int = 24) -> np.ndarray:
    """Polyline vertices (k, dim) following ``curve`` within ``tol``.

    Bézier and rational Bézier curves use exact subdivision with the convex-hull flatness
    test; curves with ``to_bezier()`` flatten each Bézier piece. Any other curve is cut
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
    if isinstance(curve, (Bezier, RationalBezier)):
        return curve.flatten(tol, max_depth=max_depth)
    if hasattr(curve, "to_bezier"):
        # every piece of every span subdivided together, level by level (exact hulls)
        parts = curve.to_bezier()
        if max_depth > MAX_LEVEL_DEPTH:
            raise ValueError(f"max_depth must be at most {MAX_LEVEL_DEPTH}, got {max_depth}")
        if all(type(b) is RationalBezier for b in parts):
            stack = np.stack([b.homogeneous.control_points for b in parts])
            return flatten_pieces(stack, tol, max_depth, project)
        if len({b.degree for b in parts}) == 1 and all(type(b) is Bezier for b in parts):
            return flatten_pieces(np.stack([b.control_points for b in parts]), tol, max_depth)
        polylines = [b.flatten(tol, max_depth=max_depth) for b in parts]
        return np.vstack([polylines[0]] + [p[1:] for p in polylines[1:]])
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
