"""Circles from cubic Bézier arcs: the handle length k and the radial error it leaves.

An arc of angle θ from e0 = (cos a, sin a) to e1 has control points e0, e0 + k·t0, e1 - k·t1,
e1 (t0, t1 the unit tangents), all times the radius. Two choices of k (in radii):

* midpoint: Q(1/2) on the circle, k = 4/3·tan(θ/4) (0.55228... for a quarter circle;
  Farin, "Curves and Surfaces for CAGD", the circle section);
* minimax: the k that makes the largest |radial error| smallest, found where the error
  equioscillates, max e = -min e (0.55191... for a quarter circle).

The lesson on Bézier circles derives k symbolically and checks it against these.
"""

from __future__ import annotations

import numpy as np

from .curves.bezier import Bezier

__all__ = ["midpoint_k", "arc_control_points", "arc_radial_error", "circle_error", "minimax_k"]


def _theta(theta) -> float:
    th = float(theta)
    if not (np.isfinite(th) and 0.0 < th <= 2.0 * np.pi):
        raise ValueError(f"theta must be an angle in (0, 2π] radians, got {theta}")
    return th


def midpoint_k(theta) -> float:
    """k = 4/3·tan(θ/4): handle length (in radii) that puts the arc's midpoint on the circle.

    Parameters
    ----------
    theta : float
        The arc's angle in (0, 2π] radians.

    Returns
    -------
    float

    Examples
    --------
    >>> import numpy as np
    >>> round(midpoint_k(np.pi / 2), 6)                # the quarter circle's 0.552285
    0.552285
    """
    return float(4.0 / 3.0 * np.tan(_theta(theta) / 4.0))


def arc_control_points(theta, k, radius=1.0, start=0.0) -> np.ndarray:
    """Cubic arc from angle ``start`` to ``start + θ``: ends on the circle, handles of
    length k·radius along the end tangents. Shape (4, 2).

    Parameters
    ----------
    theta : float
        The arc's angle in (0, 2π].
    k : float
        Handle length in radii.
    radius : float
        Positive radius.
    start : float
        Start angle in radians.

    Returns
    -------
    ndarray, shape (4, 2)

    Raises
    ------
    ValueError
        If theta is not in (0, 2π] or k, radius, start are not finite (radius > 0).

    Examples
    --------
    >>> import numpy as np
    >>> arc_control_points(np.pi / 2, 0.5).round(12).tolist()
    [[1.0, 0.0], [1.0, 0.5], [0.5, 1.0], [0.0, 1.0]]
    """
    th = _theta(theta)
    k, radius, start = float(k), float(radius), float(start)
    if not (np.isfinite(k) and np.isfinite(radius) and radius > 0 and np.isfinite(start)):
        raise ValueError(f"k, radius (> 0) and start must be finite, got {k}, {radius}, {start}")
    a0, a1 = start, start + th
    e0, e1 = np.array([np.cos(a0), np.sin(a0)]), np.array([np.cos(a1), np.sin(a1)])
    t0, t1 = np.array([-e0[1], e0[0]]), np.array([-e1[1], e1[0]])
    return radius * np.array([e0, e0 + k * t0, e1 - k * t1, e1])


def arc_radial_error(theta, k, t) -> np.ndarray:
    """|Q(t)| - 1 of the unit-circle arc at parameters ``t``.

    Parameters
    ----------
    theta, k : float
        As for `arc_control_points` (unit radius, start 0).
    t : array_like
        Bézier parameters in [0, 1].

    Returns
    -------
    ndarray

    Examples
    --------
    >>> import numpy as np
    >>> th = np.pi / 2
    >>> abs(float(arc_radial_error(th, midpoint_k(th), [0.5])[0])) < 1e-15   # midpoint exact
    True
    """
    return np.linalg.norm(Bezier(arc_control_points(theta, k))(np.asarray(t, float)), axis=1) - 1.0


def circle_error(n_arcs: int, k, samples_per_arc: int = 400):
    """(angles in radians, radial errors |Q| - 1) of the n-arc unit circle, sampled.

    Parameters
    ----------
    n_arcs : int
        Number of equal arcs (θ = 2π / n_arcs).
    k : float
        Handle length in radii.
    samples_per_arc : int
        At least 2.

    Returns
    -------
    (ndarray, ndarray)
        Angles and radial errors, n_arcs · samples_per_arc of each.

    Raises
    ------
    ValueError
        If n_arcs or samples_per_arc are out of range.

    Examples
    --------
    >>> import numpy as np
    >>> angles, err = circle_error(4, midpoint_k(np.pi / 2))
    >>> len(err), round(float(err.max()), 6)            # 2.7e-4 radii at most
    (1600, 0.000273)
    """
    n = int(n_arcs)
    if n != n_arcs or n < 1:
        raise ValueError(f"n_arcs must be a positive integer, got {n_arcs}")
    m = int(samples_per_arc)
    if m < 2:
        raise ValueError(f"samples_per_arc must be at least 2, got {samples_per_arc}")
    theta = 2 * np.pi / n
    t = np.linspace(0.0, 1.0, m)
    arc = Bezier(arc_control_points(theta, k))(t)
    rot = np.arange(n) * theta  # the arcs are rotated copies: same error curve
    angles = (np.arctan2(arc[:, 1], arc[:, 0])[None, :] + rot[:, None]).ravel()
    err = np.tile(np.linalg.norm(arc, axis=1) - 1.0, n)
    return angles, err


def minimax_k(theta, tol: float = 1e-13) -> float:
    """The k minimizing max |radial error| of one arc: the error equioscillates,
    max e = -min e (bisection on k; the error grows with k).

    Parameters
    ----------
    theta : float
        The arc's angle in (0, 2π].
    tol : float
        Bisection tolerance on k.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If theta is out of range or tol is not positive.

    Examples
    --------
    >>> import numpy as np
    >>> round(minimax_k(np.pi / 2), 4)                  # below the midpoint value 0.5523
    0.5519
    """
    th = _theta(theta)
    if not tol > 0:
        raise ValueError(f"tol must be positive, got {tol}")
    t = np.linspace(0.0, 1.0, 4001)
    lo, hi = 0.9 * midpoint_k(th), midpoint_k(th)
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        e = arc_radial_error(th, mid, t)
        if e.max() + e.min() > 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)
