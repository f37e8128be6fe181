"""Cardinal and Catmull–Rom splines through points, uniform or chord-length parametrized.

Segment i (on [i, i+1]) runs from P[i+1] to P[i+2] as a Hermite cubic with tangents
R = 2·tension·m, where m is the Barry–Goldman/Catmull–Rom tangent for knots
t_{j+1} = t_j + |P_{j+1} - P_j|^alpha (alpha = 0 uniform, 1/2 centripetal, 1 chordal),
rescaled to the unit segment. For alpha = 0 this is R_i = tension·(P[i+1] - P[i-1]),
i.e. the geometry-matrix form T·M_card·[P[i-1], P[i], P[i+1], P[i+2]] (Foley–van Dam
§11.2; [COS426]).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validate import as_points, as_real
from ..basis import conversion
from .hermite import hermite_coefficients
from .power import PolynomialSpline

ALPHAS = {"uniform": 0.0, "centripetal": 0.5, "chordal": 1.0}


def chord_gaps(points: np.ndarray, parametrization: str) -> np.ndarray:
    """Parameter gaps |P_(j+1) - P_j|^alpha between consecutive points (alpha = 0 uniform,
    1/2 centripetal, 1 chordal; Lee 1989, The NURBS Book eqs. 9.4-9.6): the one home of the
    spacing that Catmull–Rom splines and the fits share.

    Parameters
    ----------
    points : ndarray, shape (n, dim)
    parametrization : {"uniform", "centripetal", "chordal"}

    Returns
    -------
    ndarray, shape (n - 1,)

    Raises
    ------
    ValueError
        For an unknown parametrization, or coincident consecutive points (non-uniform).

    Examples
    --------
    >>> import numpy as np
    >>> chord_gaps(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0]]), "centripetal").tolist()
    [2.23606797749979, 1.0]
    """
    if not isinstance(parametrization, str) or parametrization not in ALPHAS:
        raise ValueError(f"parametrization must be one of {list(ALPHAS)}, "
                         f"got {parametrization!r}")
    alpha = ALPHAS[parametrization]
    if not alpha:
        return np.ones(points.shape[0] - 1)
    chords = np.linalg.norm(np.diff(points, axis=0), axis=1)
    if np.any(chords == 0):
        k = int(np.argmax(chords == 0))
        raise ValueError(f"points {k} and {k + 1} coincide: a {parametrization} "
                         "parametrization needs distinct consecutive points")
    return chords**alpha


def catmull_rom_tangents(points: np.ndarray, parametrization: str) -> Any:
    """Per-segment end tangents (start, end) on a unit local parameter, shape (n-3, dim) each.

    With knot gaps d_j = |P_{j+1} - P_j|^alpha the tangent at P1 of the segment P1 -> P2 is
    d_1·((P1 - P0)/d_0 - (P2 - P0)/(d_0 + d_1) + (P2 - P1)/d_1), and symmetrically at P2.
    """
    gaps = chord_gaps(points, parametrization)
    d0, d1, d2 = gaps[:-2], gaps[1:-1], gaps[2:]
    p0, p1, p2, p3 = points[:-3], points[1:-2], points[2:-1], points[3:]

    def c(x: np.ndarray) -> np.ndarray:
        return x[:, None]

    m1 = c(d1) * ((p1 - p0) / c(d0) - (p2 - p0) / c(d0 + d1)) + (p2 - p1)
    m2 = (p2 - p1) + c(d1) * ((p3 - p2) / c(d2) - (p3 - p1) / c(d1 + d2))
    return m1, m2


class CatmullRom(PolynomialSpline):
    """Cardinal spline through points[1:-1]; points[0] and points[-1] only shape the ends.

    ``tension`` 1/2 is Catmull–Rom; ``parametrization`` 'uniform' (the matrix
    form), 'centripetal' (no cusps or self-intersections within a segment) or 'chordal'.
    n points give n - 3 segments of unit parameter length, domain [0, n - 3].

    Parameters
    ----------
    points : array_like, shape (n, dim)
        n >= 4 points.
    tension : float
        1/2 for Catmull–Rom.
    parametrization : {"uniform", "centripetal", "chordal"}
    extrapolate : bool, optional

    Raises
    ------
    ValueError
        For fewer than 4 points, an unknown parametrization, consecutive duplicates with a
        non-uniform one, or tangents that overflow.

    Examples
    --------
    >>> import splinelab as sl
    >>> c = sl.CatmullRom([[0, 0], [1, 1], [2, 0], [3, 1]])
    >>> c.domain, c(0.0).tolist(), c(1.0).tolist()      # runs from P1 to P2
    ((0.0, 1.0), [1.0, 1.0], [2.0, 0.0])
    """

    def __init__(self, points: Any, tension: Any = 0.5, *, parametrization: Any = "uniform",
                 extrapolate: bool = False) -> None:
        pts = as_points(points, "points", min_points=4)
        s = as_real(tension, "tension")
        m1, m2 = catmull_rom_tangents(pts, parametrization)
        with np.errstate(over="ignore", invalid="ignore"):
            r1, r2 = 2 * s * m1, 2 * s * m2
            geometry = np.stack([pts[1:-2], pts[2:-1], r1, r2], axis=1)  # (n-3, 4, dim)
            coefficients = hermite_coefficients(geometry)
        if not np.all(np.isfinite(coefficients)):
            raise ValueError(f"tension={s}: the tangents overflow the float range")
        super().__init__(coefficients, extrapolate=extrapolate)
        self._points, self._tension = pts, s
        self._parametrization = parametrization
        self._hermite_geometry = geometry

    @property
    def points(self) -> np.ndarray:
        """The given points, shape (n, dim), read-only (the curve runs through points[1:-1])."""
        return self._points

    @property
    def tension(self) -> float:
        """The tension s (tangents 2s·m; 1/2 is Catmull–Rom)."""
        return self._tension

    @property
    def parametrization(self) -> str:
        """The knot spacing: "uniform", "centripetal" or "chordal"."""
        return self._parametrization

    def bezier_control_points(self) -> np.ndarray:
        """Cubic Bézier control points of every segment: P1, P1 + R1/3, P2 - R2/3, P2 (the
        Hermite-to-Bézier change of basis).

        Returns
        -------
        ndarray, shape (n - 3, 4, dim)

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.CatmullRom([[0.0], [1.0], [2.0], [3.0]]).bezier_control_points()[0].ravel().tolist()
        [1.0, 1.3333333333333333, 1.6666666666666667, 2.0]
        """
        return conversion("hermite", "bezier") @ self._hermite_geometry
