"""Hermite cubics: one segment, a spline with given tangents, and the C2 interpolating spline.

Every segment is the matrix form Q(t) = T·M_H·G (Foley–van Dam §11.2.1; [CAD] Eqs. 2.39-2.41) with
G = [P_i, P_{i+1}, R_i, R_{i+1}] and M_H = `splinelab.basis.HERMITE`. The power-form
coefficients C_i = M_H·G_i of all segments are computed at once and handed to
`PolynomialSpline`, which does all evaluation and differentiation.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import basis
from .._banded import solve_cyclic, solve_tridiagonal
from .._validate import as_flag, as_point, as_points
from .power import PolynomialSpline

__all__ = ["Hermite", "HermiteSpline", "CubicSpline"]


def hermite_coefficients(geometry: np.ndarray) -> np.ndarray:
    """Power-form coefficients C_i = M_H·G_i of every segment from the Hermite geometry
    G_i = [P_start, P_end, R_start, R_end] of shape (n_seg, 4, dim) (Foley–van Dam eq.
    11.19): the one home of the Hermite segments (Hermite, cubic and Catmull–Rom splines).

    Examples
    --------
    >>> g = np.array([[[0.0], [1.0], [1.0], [1.0]]])        # the line t on [0, 1]
    >>> hermite_coefficients(g)[0].ravel().tolist()
    [0.0, 0.0, 1.0, 0.0]
    """
    return basis.HERMITE @ geometry  # (4, 4) @ (n_seg, 4, dim) broadcasts over segments


def _hermite_coefficients(points: np.ndarray, tangents: np.ndarray) -> np.ndarray:
    """Coefficients of the segments P_i -> P_i+1 with tangents R_i, R_i+1, (n-1, 4, dim)."""
    return hermite_coefficients(
        np.stack([points[:-1], points[1:], tangents[:-1], tangents[1:]], axis=1))


class HermiteSpline(PolynomialSpline):
    """Piecewise cubic Hermite curve: segment i runs from ``points[i]`` to ``points[i+1]``
    on the parameter interval [i, i+1] with end tangents ``tangents[i]``, ``tangents[i+1]``.

    Q_i(t) = T·M_H·[P_i, P_{i+1}, R_i, R_{i+1}] with T = [s^3, s^2, s, 1], s = t - i
    ([CAD] Eqs. 2.37-2.41). The curve is C1 by construction; tangents are dQ/dt.
    With ``closed=True`` one more segment, on [n - 1, n], runs from the last point back
    to the first.

    Parameters
    ----------
    points : array_like, shape (n, dim)
        n >= 2 points.
    tangents : array_like, shape (n, dim)
        dQ/dt at each point.
    closed : bool, optional
        Add the closing segment.
    extrapolate : bool, optional

    Raises
    ------
    ValueError
        If the shapes differ or a value is not finite.

    Examples
    --------
    >>> import splinelab as sl
    >>> s = sl.HermiteSpline([[0, 0], [1, 1], [2, 0]], [[1, 1], [1, 0], [1, -1]])
    >>> s(1.0).tolist(), s.derivative()(1.0).tolist()
    ([1.0, 1.0], [1.0, 0.0])
    """

    def __init__(self, points: Any, tangents: Any, *, closed: bool = False,
                 extrapolate: bool = False) -> None:
        pts = as_points(points, "points", min_points=2)
        tan = as_points(tangents, "tangents", dim=pts.shape[1])
        if tan.shape != pts.shape:
            raise ValueError(
                f"tangents must have the same shape as points {pts.shape}, got {tan.shape}"
            )
        self._points = pts
        self._tangents = tan
        nodes, slopes = pts, tan
        if as_flag(closed, "closed"):  # one more segment back to the start
            nodes = np.vstack([pts, pts[:1]])
            slopes = np.vstack([tan, tan[:1]])
        super().__init__(_hermite_coefficients(nodes, slopes), extrapolate=extrapolate)

    @property
    def points(self) -> np.ndarray:
        """The interpolated points, read-only, shape (n, dim)."""
        return self._points

    @property
    def tangents(self) -> np.ndarray:
        """The tangent vectors dQ/dt at the points, read-only, shape (n, dim)."""
        return self._tangents


class Hermite(HermiteSpline):
    """One cubic Hermite segment on [0, 1]: Q(0) = p0, Q(1) = p1, Q'(0) = v0, Q'(1) = v1.

    Q(t) = T·M_H·G with G = [p0, p1, v0, v1] ([CAD] Eq. 2.39).

    Parameters
    ----------
    p0, p1 : array_like, shape (dim,)
        The end points.
    v0, v1 : array_like, shape (dim,)
        The end tangents.
    extrapolate : bool, optional

    Examples
    --------
    >>> import splinelab as sl
    >>> h = sl.Hermite([0, 0], [1, 0], [1, 1], [1, -1])
    >>> h(0.5).tolist(), h.derivative()(1.0).tolist()
    ([0.5, 0.25], [1.0, -1.0])
    """

    def __init__(self, p0: Any, p1: Any, v0: Any, v1: Any, *, extrapolate: bool = False) -> None:
        a = as_point(p0, "p0")
        dim = a.shape[0]
        named = ((p1, "p1"), (v0, "v0"), (v1, "v1"))
        rows = [a] + [as_point(v, name, dim=dim) for v, name in named]
        super().__init__(np.stack(rows[:2]), np.stack(rows[2:]), extrapolate=extrapolate)
        self._points.setflags(write=False)
        self._tangents.setflags(write=False)
        geometry = np.stack(rows)
        geometry.setflags(write=False)
        self._geometry = geometry

    p0 = property(lambda self: self._geometry[0], doc="Start point Q(0).")
    p1 = property(lambda self: self._geometry[1], doc="End point Q(1).")
    v0 = property(lambda self: self._geometry[2], doc="Start tangent Q'(0).")
    v1 = property(lambda self: self._geometry[3], doc="End tangent Q'(1).")

    @property
    def geometry(self) -> np.ndarray:
        """The Hermite geometry matrix G = [P0, P1, R0, R1], shape (4, dim)."""
        return self._geometry


_BC = ("natural", "clamped", "closed")


class CubicSpline(HermiteSpline):
    """The C2 cubic spline through ``points``, segment i on [i, i+1] (unit parameter spacing).

    The tangents R_i solve, at every interior point, the C2 condition Q_{i-1}''(1) = Q_i''(0):

        R_{i-1} + 4 R_i + R_{i+1} = 3 (P_{i+1} - P_{i-1}),

    which is [CAD] Eq. 2.45, R_1 = (3(P_2 - P_0) - R_0 - R_2)/4, written for every i
    (their statement is correct for unit spacing; see `_c2_rows` for the derivation).
    End conditions:

    - ``"natural"``: Q'' = 0 at both ends, giving 2R_0 + R_1 = 3(P_1 - P_0) and
      R_{n-2} + 2R_{n-1} = 3(P_{n-1} - P_{n-2}); needs >= 2 points.
    - ``"clamped"``: R_0, R_{n-1} = ``end_tangents`` (shape (2, dim)); needs >= 2 points.
    - ``"closed"``: a periodic curve with one extra segment P_{n-1} -> P_0 on [n-1, n];
      the system is cyclic (solved by Sherman–Morrison); needs >= 3 points. Do not
      repeat the first point at the end.

    The system is solved in O(n) by the banded solver the B-spline fits share
    (`splinelab._banded`), all coordinates at once.

    Parameters
    ----------
    points : array_like, shape (n, dim)
    bc : {"natural", "clamped", "closed"}
    end_tangents : array_like, shape (2, dim), optional
        Required with bc="clamped", refused otherwise.
    extrapolate : bool, optional

    Raises
    ------
    ValueError
        For an unknown ``bc``, missing or misplaced ``end_tangents``, too few points, or a
        closed curve whose last point repeats the first.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> s = sl.CubicSpline([[0, 0], [1, 1], [2, 0], [3, 1]])
    >>> d2 = s.derivative(2)
    >>> bool(np.allclose(d2(0.0), 0) and np.allclose(d2(3.0), 0))   # natural ends
    True
    """

    def __init__(self, points: Any, bc: str = "natural", end_tangents: Any = None, *,
                 extrapolate: bool = False) -> None:
        if not isinstance(bc, str) or bc not in _BC:
            raise ValueError(f"bc must be one of {_BC}, got {bc!r}")
        pts = as_points(points, "points", min_points=3 if bc == "closed" else 2)
        dim = pts.shape[1]
        ends = None
        if bc == "clamped":
            if end_tangents is None:
                raise ValueError(
                    "end_tangents is required with bc='clamped': give [R_start, R_end]"
                )
            ends = as_points(end_tangents, "end_tangents", dim=dim)
            if ends.shape[0] != 2:
                raise ValueError(
                    f"end_tangents must have shape (2, {dim}) (start and end tangent), "
                    f"got {ends.shape}"
                )
        elif end_tangents is not None:
            raise ValueError(f"end_tangents is only used with bc='clamped', not bc={bc!r}")
        if bc == "closed" and np.array_equal(pts[0], pts[-1]):
            raise ValueError(
                "points: with bc='closed' the closing segment is added automatically; "
                "do not repeat the first point at the end"
            )
        self._bc = bc
        self._end_tangents = ends
        tangents = _solve_tangents(pts, bc, ends)
        tangents.setflags(write=False)
        super().__init__(pts, tangents, closed=bc == "closed", extrapolate=extrapolate)

    @property
    def bc(self) -> str:
        """The end condition: "natural", "clamped" or "closed"."""
        return self._bc

    @property
    def end_tangents(self) -> Any:
        """The given end tangents (2, dim) for bc="clamped", else None."""
        return self._end_tangents

    @property
    def closed(self) -> bool:
        """Whether the spline is closed (bc="closed")."""
        return self._bc == "closed"


def _c2_rows(n: int) -> Any:
    """Interior rows of the C2 system.

    Derivation: with Q_i(s) = T·M_H·[P_i, P_i+1, R_i, R_i+1], differentiating twice gives
    Q_i''(0) = -6P_i + 6P_{i+1} - 4R_i - 2R_{i+1} and
    Q_i''(1) =  6P_i - 6P_{i+1} + 2R_i + 4R_{i+1}.
    Setting Q_{i-1}''(1) = Q_i''(0) and collecting terms:
    R_{i-1} + 4R_i + R_{i+1} = 3(P_{i+1} - P_{i-1})  ([CAD] Eq. 2.45 for i = 1).
    """
    return np.ones(n), np.full(n, 4.0), np.ones(n)


def _solve_tangents(pts: np.ndarray, bc: str, ends: Any) -> np.ndarray:
    n = pts.shape[0]
    lower, diag, upper = _c2_rows(n)
    if bc == "closed":
        rhs = 3.0 * (np.roll(pts, -1, axis=0) - np.roll(pts, 1, axis=0))
        return solve_cyclic(lower, diag, upper, rhs)
    rhs = np.empty_like(pts)
    rhs[1:-1] = 3.0 * (pts[2:] - pts[:-2])
    if bc == "natural":
        # Q_0''(0) = 0 -> 2R_0 + R_1 = 3(P_1 - P_0); Q_last''(1) = 0 -> R_{n-2} + 2R_{n-1} = ...
        diag[0] = diag[-1] = 2.0
        rhs[0] = 3.0 * (pts[1] - pts[0])
        rhs[-1] = 3.0 * (pts[-1] - pts[-2])
    else:  # clamped: the end rows are the identity
        diag[0] = diag[-1] = 1.0
        upper[0] = lower[-1] = 0.0
        rhs[0], rhs[-1] = ends[0], ends[1]
    return solve_tridiagonal(lower, diag, upper, rhs)
