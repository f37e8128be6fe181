"""NURBS curves: B-splines in homogeneous coordinates, projected.

C(t) = sum_i N_{i,p}(t) w_i P_i / sum_i N_{i,p}(t) w_i. Conic arcs are exact: an arc of
angle theta <= 90 degrees is a rational quadratic with middle weight cos(theta / 2) and
middle control point where the end tangents meet (The NURBS Book, section 7.5).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_int, as_point, as_real
from .base import RationalCurve
from .bspline import BSpline, de_boor
from .homogeneous import as_homogeneous_points, map_homogeneous, project
from .rational import RationalBezier


class NURBS(RationalCurve, polynomial=BSpline):
    """Non-uniform rational B-spline: Q(t) = sum_i N_i(t) w_i P_i / sum_i N_i(t) w_i
    (Piegl–Tiller eq. 4.2), with positive ``weights`` (one per control point).

    Parameters
    ----------
    knots, control_points, degree
        As for `BSpline`.
    weights : array_like, shape (n_ctrl,)
        Positive, finite weights.

    Raises
    ------
    ValueError
        If a weight is zero, negative or not finite, or the B-spline data are invalid.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> circle = sl.NURBS.circle((0.0, 0.0), 2.0)
    >>> bool(np.allclose(np.linalg.norm(circle.sample(50), axis=1), 2.0))
    True
    """

    _h: BSpline

    def __init__(self, knots: Any, control_points: Any, weights: Any, degree: int, *,
                 extrapolate: bool = False) -> None:
        p = as_int(degree, "degree", minimum=0)
        cp, w, hp = as_homogeneous_points(control_points, weights)
        super().__init__(BSpline(knots, hp, p, extrapolate=extrapolate))
        self._control_points = cp
        self._weights = w

    @classmethod
    def _from_homogeneous_curve(cls, homogeneous: BSpline) -> NURBS:
        """The NURBS projecting a valid homogeneous B-spline (w P, w), w > 0 (trusted)."""
        curve, points, weights = cls._projection(homogeneous)
        curve._control_points, curve._weights = points, weights
        return curve

    @property
    def knots(self) -> np.ndarray:
        """The full knot vector, length n_ctrl + degree + 1, read-only."""
        return self._h.knots

    @property
    def control_points(self) -> np.ndarray:
        """The control points P_i (not weighted), shape (n_ctrl, dim), read-only."""
        return self._control_points

    @property
    def weights(self) -> np.ndarray:
        """The positive weights w_i, shape (n_ctrl,), read-only."""
        return self._weights

    @property
    def degree(self) -> int:
        """The polynomial degree p of the numerator and denominator."""
        return self._h.degree

    @property
    def n_ctrl(self) -> int:
        """The number of control points."""
        return self._control_points.shape[0]

    def multiplicity(self, t: float) -> int:
        """How many times the value t occurs in the knot vector (`BSpline.multiplicity`).

        Parameters
        ----------
        t : float

        Returns
        -------
        int

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.NURBS.circle((0, 0), 1.0).multiplicity(0.25)     # double interior knots
        2
        """
        return self._h.multiplicity(t)

    def continuity_at(self, t: float) -> float:
        """Parametric continuity at t: C^(degree - m) at a knot of multiplicity m, infinite
        between knots (positive weights keep the B-spline's; The NURBS Book §4.2).

        Parameters
        ----------
        t : float

        Returns
        -------
        float

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.NURBS.circle((0, 0), 1.0).continuity_at(0.25)
        0.0
        """
        return self._h.continuity_at(t)

    def de_boor(self, t: ArrayLike) -> np.ndarray:
        """Evaluate by de Boor's algorithm on the homogeneous control points (w P, w), then
        project (The NURBS Book A4.1), independent of the power-form fast path.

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
        >>> sl.NURBS.circle((0, 0), 2.0).de_boor(0.25).round(12).tolist()
        [0.0, 2.0]
        """
        arr, scalar = self._parameters(t)
        h = self._h
        out = project(de_boor(h.knots, h.control_points, h.degree, arr))
        return out[0] if scalar else out

    def split(self, t: float | None = None) -> tuple[NURBS, NURBS]:
        """The pieces over [a, t] and [t, b], each a clamped NURBS on [0, 1] (knot
        insertion on the homogeneous control points), like `BSpline.split`.

        Parameters
        ----------
        t : float, optional
            Strictly inside the domain (default: its midpoint).

        Returns
        -------
        (NURBS, NURBS)

        Raises
        ------
        ValueError
            If t is not strictly inside the domain.

        Examples
        --------
        >>> import splinelab as sl
        >>> c = sl.NURBS.circle((0, 0), 1.0)
        >>> left, right = c.split(0.25)
        >>> left(1.0).round(12).tolist(), right.n_ctrl
        ([0.0, 1.0], 7)
        """
        return self._split_homogeneous(t)

    def basis(self, t: ArrayLike) -> np.ndarray:
        """Rational basis R_i(t) = N_i(t) w_i / sum_j N_j(t) w_j (The NURBS Book eq. 4.3).

        Parameters
        ----------
        t : float or array_like
            Parameters in the domain.

        Returns
        -------
        ndarray, shape (m, n_ctrl)
            Rows sum to one.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.NURBS([0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], [1, 2, 1], 2).basis(0.5).tolist()
        [[0.16666666666666666, 0.6666666666666666, 0.16666666666666666]]
        """
        n = self._h.basis(t) * self._weights
        return n / n.sum(axis=1, keepdims=True)

    def insert_knot(self, t: float, times: int = 1) -> NURBS:
        """Knot insertion on the homogeneous control points (the curve is unchanged).

        Parameters
        ----------
        t : float
            The knot, inside the domain.
        times : int
            How many times (as `BSpline.insert_knot`).

        Returns
        -------
        NURBS

        Raises
        ------
        ValueError
            If t is outside the domain or the multiplicity would exceed its limit.

        Examples
        --------
        >>> import numpy as np
        >>> import splinelab as sl
        >>> c = sl.NURBS.circle((0, 0), 1.0)
        >>> d = c.insert_knot(0.1)
        >>> d.n_ctrl, bool(np.allclose(d.sample(9), c.sample(9)))
        (10, True)
        """
        return self._like(self._h.insert_knot(t, times))

    def to_bezier(self) -> list[RationalBezier]:
        """One `RationalBezier` on [0, 1] per nonempty span: `BSpline.to_bezier` on the
        homogeneous control points (w P, w), each piece projected back.

        Returns
        -------
        list of RationalBezier

        Examples
        --------
        >>> import splinelab as sl
        >>> [b.weights.round(6).tolist() for b in sl.NURBS.circle((0, 0), 1.0).to_bezier()][0]
        [1.0, 0.707107, 1.0]
        """
        return self._projected_bezier()

    def _transform(self, matrix: Any, affine: bool) -> NURBS:
        """Exact for projective maps: M acts on the homogeneous control points; the new
        weights are their last coordinates (rational curves are projectively invariant)."""
        hp = map_homogeneous(self._h.control_points, matrix)
        return self._like(BSpline._trusted(self.knots, hp, self.degree,
                                           extrapolate=self.extrapolate))

    def _trim(self, t0: Any, t1: Any) -> Any:
        if not (self._domain[0] <= t0 and t1 <= self._domain[1]):
            return super()._trim(t0, t1)
        return self._like(self._h._clamped_piece(t0, t1))

    # -- exact conics ---------------------------------------------------------------
    @classmethod
    def arc(cls, center: ArrayLike, radius: float, start: float = 0.0, end: float = 2 * np.pi, *,
            extrapolate: bool = False) -> Any:
        """Exact circular arc from angle ``start`` to ``end`` (radians), in 2D.

        Split into n <= 90-degree pieces, each a rational quadratic with middle weight
        cos(delta / 2); the parameter runs over [0, 1] with double interior knots (The NURBS
        Book A7.1).

        Parameters
        ----------
        center : array_like, shape (2,)
        radius : float
            Positive.
        start, end : float
            Angles in radians, 0 < |end - start| <= 2π.
        extrapolate : bool, optional

        Returns
        -------
        NURBS

        Raises
        ------
        ValueError
            If the radius is not positive or the sweep is zero or larger than 2π.

        Examples
        --------
        >>> import numpy as np
        >>> import splinelab as sl
        >>> half = sl.NURBS.arc((0, 0), 2.0, 0.0, np.pi)
        >>> half.n_ctrl, half(0.5).round(12).tolist()
        (5, [0.0, 2.0])
        """
        c = as_point(center, "center", dim=2)
        r = as_real(radius, "radius", positive=True)
        a0, a1 = as_real(start, "start"), as_real(end, "end")
        sweep = a1 - a0
        if sweep == 0 or abs(sweep) > 2 * np.pi + 1e-12:
            raise ValueError(f"end - start must be nonzero and at most 2*pi, got {sweep}")
        n = int(np.ceil(abs(sweep) / (np.pi / 2) - 1e-12))
        delta = sweep / n
        angles = a0 + delta * np.arange(n + 1)
        ends = c + r * np.column_stack([np.cos(angles), np.sin(angles)])
        mids_angle = angles[:-1] + delta / 2
        wm = np.cos(delta / 2)
        mids = c + (r / wm) * np.column_stack([np.cos(mids_angle), np.sin(mids_angle)])
        pts = np.empty((2 * n + 1, 2))
        pts[0::2], pts[1::2] = ends, mids
        weights = np.ones(2 * n + 1)
        weights[1::2] = wm
        inner = np.repeat(np.arange(1, n) / n, 2)
        knots = np.concatenate([[0, 0, 0], inner, [1, 1, 1]])
        return cls(knots, pts, weights, 2, extrapolate=extrapolate)

    @classmethod
    def circle(cls, center: ArrayLike, radius: float, *, extrapolate: bool = False) -> Any:
        """The exact full circle: four quarter arcs, nine control points, weights 1 and √2/2.

        Parameters
        ----------
        center : array_like, shape (2,)
        radius : float
            Positive.
        extrapolate : bool, optional

        Returns
        -------
        NURBS

        Raises
        ------
        ValueError
            If the radius is not positive.

        Examples
        --------
        >>> import splinelab as sl
        >>> c = sl.NURBS.circle((1.0, 0.0), 1.0)
        >>> c.n_ctrl, c(0.5).round(12).tolist()
        (9, [0.0, 0.0])
        """
        return cls.arc(center, radius, 0.0, 2 * np.pi, extrapolate=extrapolate)

    @classmethod
    def conic_arc(cls, p0: ArrayLike, p1: ArrayLike, p2: ArrayLike, weight: float, *,
                  extrapolate: bool = False) -> Any:
        """One rational quadratic: an ellipse arc (w < 1), parabola (w = 1) or hyperbola (w > 1).

        p0 and p2 are the ends, p1 the intersection of the end tangents (The NURBS Book §7.3).

        Parameters
        ----------
        p0, p1, p2 : array_like, shape (dim,)
        weight : float
            The middle weight, positive.
        extrapolate : bool, optional

        Returns
        -------
        NURBS

        Raises
        ------
        ValueError
            If the weight is not positive or the points differ in dimension.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.NURBS.conic_arc([0, 0], [1, 2], [2, 0], 1.0)(0.5).tolist()     # a parabola
        [1.0, 1.0]
        """
        w = as_real(weight, "weight", positive=True)
        a, b, c = (as_point(p, name) for p, name in ((p0, "p0"), (p1, "p1"), (p2, "p2")))
        if not a.shape == b.shape == c.shape:
            raise ValueError("p0, p1 and p2 must have the same dimension")
        return cls([0, 0, 0, 1, 1, 1], np.stack([a, b, c]), [1.0, w, 1.0], 2,
                   extrapolate=extrapolate)

    @classmethod
    def ellipse(cls, center: ArrayLike, a: float, b: float, rotation: float = 0.0, *,
                extrapolate: bool = False) -> Any:
        """Exact ellipse with semi-axes a, b: the circle's control net scaled and rotated (affine
        maps keep the weights).

        Parameters
        ----------
        center : array_like, shape (2,)
        a, b : float
            Positive semi-axes.
        rotation : float
            Angle of the a axis, radians.
        extrapolate : bool, optional

        Returns
        -------
        NURBS

        Raises
        ------
        ValueError
            If a semi-axis is not positive.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.NURBS.ellipse((0, 0), 3.0, 1.0)(0.25).round(12).tolist()
        [0.0, 1.0]
        """
        ra, rb = as_real(a, "a", positive=True), as_real(b, "b", positive=True)
        c = as_point(center, "center", dim=2)
        th = as_real(rotation, "rotation")
        unit = cls.circle([0.0, 0.0], 1.0)
        rot = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
        pts = unit.control_points @ np.diag([ra, rb]) @ rot.T + c
        return cls(unit.knots, pts, unit.weights, 2, extrapolate=extrapolate)

    def __repr__(self) -> str:
        lo, hi = self._domain
        return (f"<NURBS degree={self.degree} n_ctrl={self._control_points.shape[0]} "
                f"dim={self._dim} domain=[{lo:g}, {hi:g}]>")
