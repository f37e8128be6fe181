"""Bézier curves of any degree and dimension on [0, 1].

Q(t) = sum_j P_j B_{j,n}(t), B_{j,n}(t) = C(n,j) t^j (1-t)^(n-j) (Farin §4.1; [CAD] Eqs. 2.46-2.48,
whose sum is misprinted from i = 1: it runs over j = 0..n, n + 1 points).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _bernstein as bern
from .._validate import (
    as_int,
    as_point,
    as_points,
    as_real,
    check_in_domain,
    check_output_size,
)
from ..basis import conversion
from ._pieces import Pieces
from .base import Curve
from .homogeneous import projective_map


class Bezier(Curve):
    """Q(t) = sum_j P_j B_{j,n}(t) on [0, 1] (Farin §4.1).

    Evaluation builds the Bernstein basis from products of t and 1 - t and sums it
    against the control points (stable at high degree, unlike the power form).

    Parameters
    ----------
    control_points : array_like, shape (n + 1, dim)
        The control polygon P_0 .. P_n; the degree is n.
    extrapolate : bool, optional
        Accept parameters outside [0, 1] (default False: they raise ValueError).

    Raises
    ------
    TypeError
        If the control points are not real numbers or ``extrapolate`` is not a bool.
    ValueError
        If the control points are empty, ragged, not 2-D or not finite.

    Examples
    --------
    >>> import splinelab as sl
    >>> q = sl.Bezier([[0, 0], [1, 2], [3, 2], [4, 0]])
    >>> q.degree, q(0.5).tolist()
    (3, [2.0, 1.5])
    >>> q.derivative()(0.0).tolist()   # 3 (P1 - P0)
    [3.0, 6.0]
    >>> left, right = q.split(0.5)
    >>> left(1.0).tolist() == q(0.5).tolist()
    True
    """

    def __init__(self, control_points: Any, *, extrapolate: bool = False) -> None:
        self._setup(as_points(control_points, "control_points"), extrapolate=extrapolate)

    def _setup(self, points: np.ndarray, *, extrapolate: bool = False) -> None:
        """Store valid control points (n + 1, dim), read-only."""
        points.setflags(write=False)
        self._points = points
        Curve.__init__(self, (0.0, 1.0), points.shape[1], extrapolate=extrapolate)

    @property
    def control_points(self) -> np.ndarray:
        """The control polygon P_0 .. P_n, shape (n + 1, dim), read-only."""
        return self._points

    @property
    def degree(self) -> int:
        """The polynomial degree n (one less than the number of control points)."""
        return self._points.shape[0] - 1

    def _like(self, points: Any) -> Bezier:
        return type(self)._trusted(points, extrapolate=self.extrapolate)

    # -- evaluation ------------------------------------------------------------------
    def _evaluate(self, t: Any) -> Any:
        return bern.evaluate(self._points, t)

    def _derivative(self) -> Any:
        """The hodograph: n (P_{j+1} - P_j), a Bézier curve of degree n - 1 (the zero
        curve is its own derivative)."""
        if self.degree == 0 and not np.any(self._points):
            return self
        return self._like(bern.hodograph(self._points))

    def evaluate_exact(self, t: ArrayLike) -> np.ndarray:
        """Q(t) by de Casteljau in exact rational arithmetic on the float inputs, rounded
        once: the reference that shows the float evaluation's error (slow, pure Python).

        Parameters
        ----------
        t : float or array_like
            Parameters in the domain.

        Returns
        -------
        ndarray, shape (dim,) or (m, dim)

        Raises
        ------
        ValueError
            If a parameter lies outside the domain (unless extrapolating).

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.Bezier([[0.0], [1.0], [3.0]]).evaluate_exact(0.5).tolist()
        [1.25]
        """
        arr, scalar = self._parameters(t)
        out = bern.exact_evaluate(self._points, arr)
        return out[0] if scalar else out

    def _scalar_t(self, t: Any, name: str = "t") -> float:
        t = as_real(t, name)
        check_in_domain(np.array([t]), self._domain, name, extrapolate=self.extrapolate)
        return t

    def de_casteljau(self, t: float) -> list[np.ndarray]:
        """Every level of de Casteljau's construction at t (repeated linear interpolation,
        P^r_j = (1-t) P^(r-1)_j + t P^(r-1)_(j+1); Farin §3.1).

        Parameters
        ----------
        t : float
            A parameter in [0, 1] (or beyond when extrapolating).

        Returns
        -------
        list of ndarray
            Level r has shape (n + 1 - r, dim); the last level is the point Q(t).

        Raises
        ------
        ValueError
            If t is outside the domain of a non-extrapolating curve.

        Examples
        --------
        >>> import splinelab as sl
        >>> levels = sl.Bezier([[0.0, 0.0], [2.0, 2.0], [4.0, 0.0]]).de_casteljau(0.5)
        >>> [lv.tolist() for lv in levels[1:]]
        [[[1.0, 1.0], [3.0, 1.0]], [[2.0, 1.0]]]
        """
        return bern.de_casteljau_levels(self._points, self._scalar_t(t))

    # -- shape operations ----------------------------------------------------------
    def split(self, t: float = 0.5) -> tuple[Bezier, Bezier]:
        """The pieces on [0, t] and [t, 1], each reparametrized to [0, 1]: the two edges of the
        de Casteljau triangle at t (Farin §3.1).

        Parameters
        ----------
        t : float
            The split parameter (default 1/2).

        Returns
        -------
        (Bezier, Bezier)

        Raises
        ------
        ValueError
            If t is outside the domain of a non-extrapolating curve.

        Examples
        --------
        >>> import splinelab as sl
        >>> left, right = sl.Bezier([[0.0, 0.0], [2.0, 2.0], [4.0, 0.0]]).split()
        >>> left.control_points.tolist(), right.control_points.tolist()
        ([[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]], [[2.0, 1.0], [3.0, 1.0], [4.0, 0.0]])
        """
        left, right = bern.split(self._points, self._scalar_t(t))
        return self._like(left), self._like(right)

    def elevate(self, times: int = 1) -> Bezier:
        """The same curve at degree n + times (Q_i = i/(n+1) P_{i-1} + (1 - i/(n+1)) P_i, repeated;
        Farin §5.1).

        Parameters
        ----------
        times : int
            How many degrees to add, >= 0.

        Returns
        -------
        Bezier

        Raises
        ------
        TypeError
            If ``times`` is not an integer.
        ValueError
            If ``times`` is negative or the result would not fit in memory.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.Bezier([[0.0, 0.0], [3.0, 3.0]]).elevate().control_points.tolist()
        [[0.0, 0.0], [1.5, 1.5], [3.0, 3.0]]
        """
        times = as_int(times, "times", minimum=0)
        check_output_size(self.degree + 1 + times, "times", "control points")
        p = self._points
        for _ in range(times):
            p = bern.elevate(p)
        return self._like(p)

    def _trim(self, t0: Any, t1: Any) -> Bezier:
        """The blossom b(t0^(n-i), t1^i): two de Casteljau splits."""
        return self._like(bern.trim(self._points, t0, t1))

    def _transform(self, matrix: Any, affine: bool) -> Bezier:
        """The Bézier curve of the mapped control points (exact for affine maps only: a
        projective map of the control points is not the map of the curve)."""
        return self._like(projective_map(self._points, matrix))

    def reverse(self) -> Bezier:
        """Q(1 - t): the same points in reverse order (B_{j,n}(1-t) = B_{n-j,n}(t)).

        Returns
        -------
        Bezier

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.Bezier([[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]]).reverse().control_points.tolist()
        [[3.0, 0.0], [1.0, 2.0], [0.0, 0.0]]
        """
        return self._like(self._points[::-1])


    def _bezier_pieces(self) -> Pieces:
        return Pieces(self._points[None], np.array(self._domain), False)

    def bounding_box(self) -> np.ndarray:
        """Exact axis-aligned box of the curve: the endpoints and the roots of every Q'_k(t).

        Returns
        -------
        ndarray, shape (2, dim)
            [[min ...], [max ...]].

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.Bezier([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]).bounding_box().tolist()
        [[0.0, 0.0], [2.0, 1.0]]
        """
        d = bern.hodograph(self._points)
        ts = [np.array([0.0, 1.0])] + [bern.roots(d[:, k]) for k in range(self._dim)]
        pts = self._evaluate(np.concatenate(ts))
        return np.array([pts.min(axis=0), pts.max(axis=0)])

    # -- planar queries --------------------------------------------------------------
    def _require_2d(self, what: Any) -> None:
        if self._dim != 2:
            raise ValueError(f"{what} needs a planar curve (dim 2), this one has dim {self._dim}")

    def inflections(self) -> np.ndarray:
        """Parameters in (0, 1) where x'y'' - y'x'' changes sign (a Bernstein polynomial of
        degree 2n - 3; double roots are no inflections).

        Returns
        -------
        ndarray, shape (k,)
            Sorted parameters.

        Raises
        ------
        ValueError
            If the curve is not planar.

        Examples
        --------
        >>> import splinelab as sl
        >>> wave = sl.Bezier([[0.0, 0.0], [1.0, 1.0], [2.0, -1.0], [3.0, 0.0]])
        >>> wave.inflections().round(12).tolist()
        [0.5]
        """
        self._require_2d("inflections")
        if self.degree < 3:
            return np.empty(0)
        d1 = bern.hodograph(self._points)
        d2 = bern.hodograph(d1)
        cross = bern.product(d1[:, 0], d2[:, 1]) - bern.product(d1[:, 1], d2[:, 0])
        r = bern.roots(cross)
        r = r[(r > 1e-12) & (r < 1 - 1e-12)]
        # keep sign changes only (a double root of the cross product is no inflection)
        keep = [_changes_sign(cross, x) for x in r]
        return r[np.array(keep, dtype=bool)] if r.size else r

    def intersect_line(self, p: ArrayLike, d: ArrayLike) -> np.ndarray:
        """Sorted parameters t in [0, 1] where Q(t) lies on the line p + u·d.

        d × (Q(t) - p) = 0 is a scalar Bernstein polynomial whose coefficients are
        d × (P_j - p); its roots are isolated by subdivision (tangencies included).

        Parameters
        ----------
        p : array_like, shape (2,)
            A point on the line.
        d : array_like, shape (2,)
            Its direction, nonzero.

        Returns
        -------
        ndarray, shape (k,)

        Raises
        ------
        ValueError
            If the curve is not planar or d = 0.

        Examples
        --------
        >>> import splinelab as sl
        >>> arch = sl.Bezier([[0.0, 3.0], [1.0, -5.0], [2.0, 3.0]])   # y = 16 (t - 1/4)(t - 3/4)
        >>> arch.intersect_line([0, 0], [1, 0]).round(12).tolist()
        [0.25, 0.75]
        """
        self._require_2d("intersect_line")
        p = as_point(p, "p", dim=2)
        d = as_point(d, "d", dim=2)
        if not np.any(d):
            raise ValueError("d must be a nonzero direction vector")
        q = self._points - p
        return bern.roots(d[0] * q[:, 1] - d[1] * q[:, 0])

    # -- conversions ----------------------------------------------------------------
    def to_bezier(self) -> list[Bezier]:
        """The curve's Bézier pieces, as for every family with a Bézier form: here one,
        a copy of this curve.

        Returns
        -------
        list of Bezier
            [a Bézier curve with the same control points].

        Examples
        --------
        >>> import splinelab as sl
        >>> q = sl.Bezier([[0, 0], [1, 2], [2, 0]])
        >>> [b.control_points.tolist() for b in q.to_bezier()]
        [[[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]]
        """
        return [self._like(self._points)]

    @classmethod
    def from_hermite(cls, p0: ArrayLike, p1: ArrayLike, v0: ArrayLike, v1: ArrayLike, *,
                     extrapolate: bool = False) -> Bezier:
        """The cubic with Q(0) = p0, Q(1) = p1, Q'(0) = v0, Q'(1) = v1: P = C·[p0, p1, v0, v1],
        C = M_B^-1 M_H (`splinelab.basis.conversion`), i.e. P1 = p0 + v0/3, P2 = p1 - v1/3.

        Parameters
        ----------
        p0, p1 : array_like, shape (dim,)
            The end points.
        v0, v1 : array_like, shape (dim,)
            The end tangents.
        extrapolate : bool, optional

        Returns
        -------
        Bezier

        Raises
        ------
        ValueError
            If the points are not finite.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.Bezier.from_hermite([0, 0], [3, 0], [3, 3], [3, -3]).control_points.tolist()
        [[0.0, 0.0], [1.0, 1.0], [2.0, 1.0], [3.0, 0.0]]
        """
        g = np.array([as_point(p0, "p0"), as_point(p1, "p1"), as_point(v0, "v0"),
                      as_point(v1, "v1")])
        return cls(conversion("hermite", "bezier") @ g, extrapolate=extrapolate)

    def __repr__(self) -> str:
        return f"<Bezier degree={self.degree} dim={self._dim}>"


def _changes_sign(c: np.ndarray, t: float, h: float = 1e-7) -> bool:
    lo, hi = max(t - h, 0.0), min(t + h, 1.0)
    v = bern.evaluate(c[:, None], np.array([lo, hi]))[:, 0]
    return bool(v[0] * v[1] < 0)
