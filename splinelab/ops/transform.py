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

import numpy as np

from .._validate import as_parameters, as_points
from ..curves.base import Curve
from ..curves.bezier import Bezier
from ..curves.bspline import BSpline
from ..curves.homogeneous import RationalCurve, project
from ..curves.nurbs import NURBS
from ..curves.power import PolynomialSpline, PowerCurve
from ..curves.rational import RationalBezier


def _parse(matrix, translation, dim: int):
    """Return (homogeneous (dim+1)x(dim+1) matrix, is_affine)."""
    try:
        m = np.array(matrix, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError("matrix must be a 2-D array of numbers") from exc
    if m.shape == (dim, dim):
        h = np.eye(dim + 1)
        h[:dim, :dim] = m
        if translation is not None:
            tr = np.array(translation, dtype=float)
            if tr.shape != (dim,):
                raise ValueError(f"translation must have shape ({dim},), got {tr.shape}")
            h[:dim, dim] = tr
    elif m.shape == (dim + 1, dim + 1):
        if translation is not None:
            raise ValueError("translation must be None for a homogeneous (dim+1)x(dim+1) matrix")
        h = m
    else:
        raise ValueError(f"matrix must have shape ({dim}, {dim}) or ({dim + 1}, {dim + 1}), "
                         f"got {m.shape}")
    if not np.all(np.isfinite(h)):
        raise ValueError("matrix contains NaN or infinite values")
    affine = bool(np.all(h[dim, :dim] == 0) and h[dim, dim] == 1)
    return h, affine


def transform_points(points, matrix, translation=None) -> np.ndarray:
    """Map points (n, dim) by x -> A x + b or by a homogeneous matrix (then divide by w)."""
    pts = as_points(points, "points")
    h, _ = _parse(matrix, translation, pts.shape[1])
    out = np.hstack([pts, np.ones((pts.shape[0], 1))]) @ h.T
    if np.any(out[:, -1] == 0):
        raise ValueError("matrix sends a point to infinity (homogeneous w = 0)")
    return project(out)


def transform_samples(curve: Curve, matrix, t, translation=None) -> np.ndarray:
    """The curve's points at parameters ``t``, then mapped: the reference for `transform`."""
    arr, _ = as_parameters(t)
    return transform_points(curve(arr), matrix, translation)


class _Homogeneous(Curve):
    """H(t) = M [Q(t); 1] (dim + 1 coordinates); H' = M [Q'(t); 0], linear in Q."""

    def __init__(self, curve: Curve, h: np.ndarray, constant: float = 1.0):
        self._curve, self._h, self._c = curve, h, constant
        super().__init__(curve.domain, h.shape[0], extrapolate=curve.extrapolate)

    def _evaluate(self, t):
        q = self._curve._evaluate(t)
        return q @ self._h[:, :-1].T + self._c * self._h[:, -1]

    def _derivative(self):
        return _Homogeneous(self._curve.derivative(), self._h, 0.0)


def transformed(curve: Curve, h: np.ndarray) -> Curve:
    """Generic image of any curve under an affine or projective map: the projection of
    its homogeneous image M [Q; 1] (derivatives by the quotient rule)."""
    return RationalCurve(_Homogeneous(curve, h))


def transform(curve: Curve, matrix, translation=None) -> Curve:
    """Apply x -> A x + b (``matrix`` A of shape (dim, dim), optional ``translation`` b) or a
    homogeneous (dim+1)x(dim+1) ``matrix`` to the curve's defining data.

    Bézier: maps the control points (for a projective map the result does NOT match the
    mapped samples; that mismatch is the point of `transform_samples`). RationalBezier:
    maps homogeneous control points (exact for projective maps too). PowerCurve /
    PolynomialSpline (affine only): A on all coefficients, b on the constant term.
    BSpline: affine maps move the control points (a BSpline); a projective map gives the
    NURBS with homogeneous control points M·(P, 1), exact. NURBS: `NURBS.transform`
    (homogeneous control points, exact). Any other curve: a rational wrapper of its
    homogeneous image (maps samples exactly).
    """
    if not isinstance(curve, Curve):
        raise TypeError(f"curve must be a splinelab Curve, got {type(curve).__name__}")
    h, affine = _parse(matrix, translation, curve.dim)
    a, b = h[:-1, :-1], h[:-1, -1]
    ex = curve.extrapolate
    if type(curve) is Bezier:
        return Bezier(transform_points(curve.control_points, h), extrapolate=ex)
    if type(curve) is RationalBezier:
        hom = curve.homogeneous.control_points @ h.T
        if np.any(hom[:, -1] <= 0):
            raise ValueError("matrix makes a homogeneous weight zero or negative "
                             "(a control point is sent to or beyond infinity)")
        return RationalBezier.from_homogeneous(hom, extrapolate=ex)
    if type(curve) is BSpline:
        if affine:
            return BSpline(curve.knots, transform_points(curve.control_points, h),
                           curve.degree, extrapolate=ex)
        hom = np.hstack([curve.control_points, np.ones((curve.n_ctrl, 1))]) @ h.T
        if np.any(hom[:, -1] <= 0):
            raise ValueError("matrix makes a homogeneous weight zero or negative "
                             "(a control point is sent to or beyond infinity)")
        return NURBS(curve.knots, project(hom), hom[:, -1], curve.degree, extrapolate=ex)
    if type(curve) is NURBS:
        return curve.transform(h)
    if isinstance(curve, PolynomialSpline):
        if not affine:
            raise ValueError("a projective matrix does not map a polynomial curve to a "
                             "polynomial curve; use transform_samples or a rational curve")
        c = curve.coefficients @ a.T
        if type(curve) is PowerCurve:
            c[-1] += b
            return PowerCurve(c, extrapolate=ex)
        c = np.array(curve._coefficients @ a.T)
        c[:, -1] += b
        return PolynomialSpline(c, curve.breaks, extrapolate=ex)
    return transformed(curve, h)
