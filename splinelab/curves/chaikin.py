"""Chaikin's corner cutting: replace each edge P_i P_{i+1} by the points at 1/4 and 3/4.

Each step is one knot-insertion round of the uniform quadratic B-spline with the polygon
as control points, so the polygons converge to that B-spline (Riesenfeld 1975).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_int, as_points, check_output_size


def chaikin(points: ArrayLike, iterations: int = 1, *, closed: bool = False) -> np.ndarray:
    """Corner-cut a polyline ``iterations`` times: Q_2i = 3/4 P_i + 1/4 P_{i+1},
    Q_2i+1 = 1/4 P_i + 3/4 P_{i+1}. Open polylines keep no end points (the quadratic
    B-spline's domain ends at the first and last edge midpoints).

    Parameters
    ----------
    points : array_like, shape (n, dim)
        The polygon (n >= 2 open, n >= 3 closed).
    iterations : int
        Number of corner-cutting rounds.
    closed : bool
        Treat the polygon as closed (the edge P_(n-1) P_0 is cut too).

    Returns
    -------
    ndarray
        The refined polygon: 2(n - 1) points per round when open, 2n when closed.

    Raises
    ------
    ValueError
        If there are too few points or the output would not fit in memory.

    Examples
    --------
    >>> from splinelab.curves import chaikin
    >>> chaikin([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0]]).tolist()
    [[1.0, 0.0], [3.0, 0.0], [4.0, 1.0], [4.0, 3.0]]
    """
    pts = np.array(as_points(points, "points", min_points=2 if not closed else 3))
    n = as_int(iterations, "iterations", minimum=0)
    check_output_size((pts.shape[0], 2, n), "iterations", "points")
    for _ in range(n):
        a = pts
        b = np.roll(pts, -1, axis=0) if closed else pts[1:]
        a = a if closed else pts[:-1]
        out = np.empty((2 * a.shape[0], pts.shape[1]))
        out[0::2] = 0.75 * a + 0.25 * b
        out[1::2] = 0.25 * a + 0.75 * b
        pts = out
    return pts
