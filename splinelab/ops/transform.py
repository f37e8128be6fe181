"""Affine and projective maps of curves: applied to the defining data vs to samples.

An affine map x -> A x + b commutes with any combination whose weights sum to one, so a
Bézier curve maps to the Bézier curve of the mapped control points (partition of unity).
The power form's basis does not sum to one: there A acts on every coefficient and b only
on the constant term. A projective map (a (dim+1)x(dim+1) matrix with last row other than
(0, ..., 0, 1)) does not commute with polynomial blending; it does with rational blending
applied to homogeneous control points (w P, w) -> M (w P, w), so only rational curves map
exactly.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validate import as_homogeneous_matrix, as_parameters, as_points
from ..curves.base import Curve, check_curve
from ..curves.homogeneous import projective_map


def transform_points(points: Any, matrix: Any, translation: Any = None) -> np.ndarray:
    """Map points (n, dim) by x -> A x + b or by a homogeneous matrix (then divide by w).

    Parameters
    ----------
    points : array_like, shape (n, dim)
    matrix : array_like, shape (dim, dim) or (dim + 1, dim + 1)
        The linear part A, or a homogeneous matrix (Foley–van Dam §5.6).
    translation : array_like, shape (dim,), optional
        b, only with a (dim, dim) matrix.

    Returns
    -------
    ndarray, shape (n, dim)

    Raises
    ------
    ValueError
        If the shapes do not match or a point is sent to infinity (w = 0).

    Examples
    --------
    >>> from splinelab.ops import transform_points
    >>> transform_points([[1.0, 0.0]], [[0.0, -1.0], [1.0, 0.0]], [1.0, 1.0]).tolist()
    [[1.0, 2.0]]
    """
    pts = as_points(points, "points")
    h, _ = as_homogeneous_matrix(matrix, translation, pts.shape[1])
    return projective_map(pts, h)


def transform_samples(curve: Curve, matrix: Any, t: Any,
                      translation: Any = None) -> np.ndarray:
    """The curve's points at parameters ``t``, then mapped: the reference for `transform`.

    Parameters
    ----------
    curve : Curve
    matrix, translation
        As for `transform_points`.
    t : float or array_like
        Parameters in the curve's domain.

    Returns
    -------
    ndarray, shape (m, dim)

    Raises
    ------
    ValueError
        As `transform_points`, or for parameters outside the domain.

    Examples
    --------
    >>> import splinelab as sl
    >>> line = sl.Bezier([[0.0, 0.0], [1.0, 0.0]])
    >>> sl.ops.transform_samples(line, [[2.0, 0.0], [0.0, 2.0]], [0.5]).tolist()
    [[1.0, 0.0]]
    """
    arr, _ = as_parameters(t)
    return transform_points(curve(arr), matrix, translation)


def transform(curve: Curve, matrix: Any, translation: Any = None) -> Curve:
    """Apply x -> A x + b (``matrix`` A of shape (dim, dim), optional ``translation`` b) or a
    homogeneous (dim+1)x(dim+1) ``matrix`` to the curve's defining data (`Curve.transform`).

    Bézier: maps the control points (for a projective map the result does NOT match the
    mapped samples; that mismatch is the point of `transform_samples`). RationalBezier:
    maps homogeneous control points (exact for projective maps too). PowerCurve /
    PolynomialSpline (affine only): A on all coefficients, b on the constant term.
    BSpline: affine maps move the control points (a BSpline); a projective map gives the
    NURBS with homogeneous control points M·(P, 1), exact. NURBS: homogeneous control
    points, exact. Any other curve: a rational wrapper of its homogeneous image (maps
    samples exactly).

    Parameters
    ----------
    curve : Curve
    matrix : array_like, shape (dim, dim) or (dim + 1, dim + 1)
    translation : array_like, shape (dim,), optional

    Returns
    -------
    Curve
        The mapped curve (same family where the family is closed under the map).

    Raises
    ------
    TypeError
        If ``curve`` is not a `Curve`.
    ValueError
        If the shapes do not match, or a projective map is applied to a polynomial
        spline (no polynomial image exists).

    Examples
    --------
    >>> import splinelab as sl
    >>> moved = sl.ops.transform(sl.Bezier([[0.0, 0.0], [1.0, 1.0]]), [[1, 0], [0, 1]], [2, 0])
    >>> moved.control_points.tolist()
    [[2.0, 0.0], [3.0, 1.0]]
    """
    return check_curve(curve).transform(matrix, translation)
