"""Rational Bézier curves: the central projection of a polynomial Bézier curve one
dimension up, H(t) = sum_j (w_j P_j, w_j) B_j(t) = (A(t), w(t)), Q(t) = A(t) / w(t)
(Piegl–Tiller eq. 4.1; [CAD] Eqs. 2.57-2.58 with h_i the weights, Bernstein in place of
the B-spline basis).
The homogeneous machinery (lift, project, quotient-rule derivatives) is shared with
NURBS in `splinelab.curves.homogeneous`.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _bernstein as bern
from .._validate import as_points
from .base import RationalCurve
from .bezier import Bezier
from .homogeneous import as_homogeneous_points, lift, map_homogeneous, project


class RationalBezier(RationalCurve, polynomial=Bezier):
    """Q(t) = sum_j w_j P_j B_{j,n}(t) / sum_j w_j B_{j,n}(t) on [0, 1], all w_j > 0.

    Evaluated as the projection of the (dim + 1)-dimensional polynomial Bézier curve
    with control points (w_j P_j, w_j). With weights (1, cos(θ/2), 1) a quadratic is an
    exact circular arc of angle θ.

    Parameters
    ----------
    control_points : array_like, shape (n + 1, dim)
    weights : array_like, shape (n + 1,)
        Positive, finite weights.
    extrapolate : bool, optional

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> quarter = sl.RationalBezier([[1, 0], [1, 1], [0, 1]], [1, np.sqrt(0.5), 1])
    >>> round(float(np.linalg.norm(quarter(0.3))), 12)             # on the unit circle
    1.0
    """

    _h: Bezier

    def __init__(self, control_points: Any, weights: Any, *, extrapolate: bool = False) -> None:
        self._points, self._weights, hp = as_homogeneous_points(control_points, weights)
        super().__init__(Bezier(hp, extrapolate=extrapolate))

    @classmethod
    def from_homogeneous(cls, homogeneous: ArrayLike, *,
                         extrapolate: bool = False) -> RationalBezier:
        """Build from homogeneous control points (w P, w).

        Parameters
        ----------
        homogeneous : array_like, shape (n + 1, dim + 1)
            Rows (w_j P_j, w_j) with w_j > 0.
        extrapolate : bool, optional

        Returns
        -------
        RationalBezier

        Raises
        ------
        ValueError
            If there are fewer than 2 columns or a weight is not positive.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.RationalBezier.from_homogeneous([[1, 0, 1], [1, 1, 1], [0, 2, 2]]).weights.tolist()
        [1.0, 1.0, 2.0]
        """
        h = as_points(homogeneous, "homogeneous", min_points=1)
        if h.shape[1] < 2:
            raise ValueError("homogeneous needs at least 2 columns (coordinates and weight)")
        _, w = lift(h[:, :-1], h[:, -1], "homogeneous weights")
        return cls(project(h), w, extrapolate=extrapolate)

    @property
    def control_points(self) -> np.ndarray:
        """The control points P_j (not weighted), shape (n + 1, dim), read-only."""
        return self._points

    @property
    def weights(self) -> np.ndarray:
        """The positive weights w_j, shape (n + 1,), read-only."""
        return self._weights

    @property
    def degree(self) -> int:
        """The degree n of numerator and denominator."""
        return self._points.shape[0] - 1

    @classmethod
    def _from_homogeneous_curve(cls, homogeneous: Bezier) -> RationalBezier:
        """The rational Bézier curve projecting a valid homogeneous Bézier curve (trusted)."""
        curve, points, weights = cls._projection(homogeneous)
        curve._points, curve._weights = points, weights
        return curve

    def split(self, t: float = 0.5) -> tuple[Any, ...]:
        """Pieces on [0, t] and [t, 1] (split the homogeneous curve, then project).

        Parameters
        ----------
        t : float
            The split parameter (default 1/2).

        Returns
        -------
        (RationalBezier, RationalBezier)

        Raises
        ------
        ValueError
            If t is outside the domain of a non-extrapolating curve.

        Examples
        --------
        >>> import numpy as np
        >>> import splinelab as sl
        >>> quarter = sl.RationalBezier([[1, 0], [1, 1], [0, 1]], [1, np.sqrt(0.5), 1])
        >>> left, right = quarter.split()
        >>> left(1.0).round(12).tolist() == quarter(0.5).round(12).tolist()
        True
        """
        return self._split_homogeneous(t)

    def elevate(self, times: int = 1) -> RationalBezier:
        """The same curve at degree n + times: `Bezier.elevate` of the homogeneous curve.

        Parameters
        ----------
        times : int
            How many degrees to add, >= 0.

        Returns
        -------
        RationalBezier

        Raises
        ------
        ValueError
            If ``times`` is negative.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.RationalBezier([[0, 0], [1, 1]], [1, 3]).elevate().weights.tolist()
        [1.0, 2.0, 3.0]
        """
        return self._like(self._h.elevate(times))

    def _trim(self, t0: Any, t1: Any) -> RationalBezier:
        return self._like(Bezier._trusted(bern.trim(self._h.control_points, t0, t1),
                                            extrapolate=self.extrapolate))

    def _transform(self, matrix: Any, affine: bool) -> RationalBezier:
        """Exact for projective maps too: M acts on the homogeneous control points."""
        return self._like(Bezier._trusted(map_homogeneous(self._h.control_points, matrix),
                                            extrapolate=self.extrapolate))

    def reverse(self) -> RationalBezier:
        """Q(1 - t): control points and weights in reverse order.

        Returns
        -------
        RationalBezier

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.RationalBezier([[0, 0], [1, 1], [2, 0]], [1, 2, 3]).reverse().weights.tolist()
        [3.0, 2.0, 1.0]
        """
        return self._like(self._h.reverse())

    def to_bezier(self) -> list[RationalBezier]:
        """The curve's rational Bézier pieces, as for every family with a Bézier form:
        here one, a copy of this curve.

        Returns
        -------
        list of RationalBezier

        Examples
        --------
        >>> import splinelab as sl
        >>> q = sl.RationalBezier([[1, 0], [1, 1], [0, 1]], [1, 0.5, 1])
        >>> [b.weights.tolist() for b in q.to_bezier()]
        [[1.0, 0.5, 1.0]]
        """
        return self._projected_bezier()

    def de_casteljau(self, t: float) -> list[Any]:
        """Homogeneous de Casteljau levels at t, each projected to dim coordinates.

        Parameters
        ----------
        t : float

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
        >>> q = sl.RationalBezier([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 2.0, 1.0])
        >>> q.de_casteljau(0.5)[-1].tolist()
        [[1.0, 0.6666666666666666]]
        """
        return [project(level) for level in self._h.de_casteljau(t)]

    def __repr__(self) -> str:
        return f"<RationalBezier degree={self.degree} dim={self._dim}>"

