"""Differential geometry of parametric curves: Frenet frame, curvature vector, torsion.

For a regular curve r(t) (r' != 0), with unit tangent T = r'/|r'| and arc length s:

* curvature vector  κN = dT/ds = (r'' - (r''·T)T) / |r'|^2      (any dimension)
* curvature         κ  = |κN| = |r' x r''| / |r'|^3              (2D and 3D)
* signed curvature  κ_s = (x'y'' - y'x'') / |r'|^3               (2D; > 0 turning left)
* binormal          B = r' x r'' / |r' x r''|, N = B x T        (3D)
* torsion           τ = (r' x r'')·r''' / |r' x r''|^2           (3D)

These are the standard formulas of the Frenet–Serret apparatus (e.g. do Carmo, *Differential
Geometry of Curves and Surfaces*, §1-5; Farin, *Curves and Surfaces for CAGD*, ch. 11),
with B = T x N and κB = r' x r'' / |r'|^3 (lesson 07). Every function takes a `Curve` and a
scalar or 1-D parameter array, like ``curve(t)``, and raises ValueError where the quantity
is undefined (vanishing tangent, or zero curvature for N, B and τ) instead of returning NaN.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

__all__ = [
    "cross",
    "signed_curvature_from",
    "segment_distances",
    "derivatives",
    "curvature_vector",
    "signed_curvature",
    "curvature_binormal",
    "curvature_binormal_from",
    "frenet",
    "torsion",
    "polyline_error",
    "sign_changes",
    "line_crossings",
]

_TINY = 1e-14  # relative size below which |r' x r''| counts as zero (straight point)


def segment_distances(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance of each point to the segment a-b: |p - (a + u(b - a))| with
    u = clip((p - a)·(b - a) / |b - a|^2, 0, 1) (distance to a if a = b); the arrays
    broadcast, so many points against one segment or against many segments at once.

    Parameters
    ----------
    points : ndarray, shape (..., dim)
    a, b : ndarray, shape (..., dim)
        The segments' ends.

    Returns
    -------
    ndarray, shape (...)

    Examples
    --------
    >>> import numpy as np
    >>> segment_distances(np.array([[0.5, 1.0], [3.0, 0.0]]), np.zeros(2), np.array([2.0, 0.0]))
    array([1., 1.])
    """
    ab = b - a
    den = np.sum(ab * ab, axis=-1)
    u = np.sum((points - a) * ab, axis=-1) / np.where(den == 0, 1.0, den)
    u = np.clip(u, 0.0, 1.0)
    return np.linalg.norm(points - (a + u[..., None] * ab), axis=-1)


def derivatives(curve: Any, t: ArrayLike, order: int) -> list[Any]:
    """[r(t), r'(t), ..., r^(order)(t)], each shaped like ``curve(t)``.

    Parameters
    ----------
    curve : Curve
    t : float or array_like
    order : int
        The highest derivative.

    Returns
    -------
    list of ndarray
        order + 1 arrays, the k-th the k-th derivative at ``t``.

    Examples
    --------
    >>> import splinelab as sl
    >>> q = sl.PowerCurve([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]])       # (t^2, t)
    >>> [d.tolist() for d in derivatives(q, 0.5, 2)]
    [[0.25, 0.5], [1.0, 1.0], [2.0, 0.0]]
    """
    return [np.asarray(curve.derivative(j)(t), dtype=float) for j in range(order + 1)]


def _dot(u: Any, v: Any) -> Any:
    return np.sum(u * v, axis=-1)


def cross(u: ArrayLike, v: ArrayLike) -> np.ndarray:
    """u x v row by row: a vector for 3-vectors, the scalar z-component u_x v_y - u_y v_x
    for 2-vectors (written out: NumPy 2 deprecates ``np.cross`` on 2-vectors).

    Examples
    --------
    >>> from splinelab.geometry import cross
    >>> float(cross([1.0, 0.0], [0.0, 1.0]))
    1.0
    >>> cross([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]).tolist()
    [0.0, 0.0, 1.0]

    Parameters
    ----------
    u, v : array_like, shape (..., 2) or (..., 3)

    Returns
    -------
    ndarray
        Shape (...) for 2-vectors, (..., 3) for 3-vectors.

    Raises
    ------
    ValueError
        For other shapes.
    """
    u = np.asarray(u, dtype=float)
    v = np.asarray(v, dtype=float)
    if u.shape[-1] == 2 and v.shape[-1] == 2:
        return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]
    if u.shape[-1] == 3 and v.shape[-1] == 3:
        return np.cross(u, v)
    raise ValueError(f"cross needs two 2-D or two 3-D vectors, got {u.shape} and {v.shape}")


def signed_curvature_from(d1: ArrayLike, d2: ArrayLike) -> np.ndarray:
    """Signed curvature κ_s = (x'y'' - y'x'') / |r'|^3 from 2-D derivative values r', r''
    (rows); ValueError where r' = 0. The one implementation every caller shares.

    Parameters
    ----------
    d1, d2 : array_like, shape (..., 2)
        First and second derivative values.

    Returns
    -------
    ndarray, shape (...)

    Raises
    ------
    ValueError
        Where r' = 0.

    Examples
    --------
    >>> float(signed_curvature_from([2.0, 0.0], [0.0, 2.0]))     # circle of radius 2
    0.5
    """
    s2 = _speed2(np.asarray(d1, dtype=float))
    return cross(d1, d2) / s2**1.5


def _require_dim(curve: Any, dims: Any, what: Any) -> None:
    if curve.dim not in dims:
        allowed = " or ".join(f"{d}D" for d in dims)
        raise ValueError(f"curve: {what} is defined for {allowed} curves, got dim={curve.dim}")


def _speed2(d1: Any) -> Any:
    s2 = _dot(d1, d1)
    if np.any(s2 == 0):
        raise ValueError("t: the tangent vector vanishes there, so the quantity is undefined")
    return s2


def curvature_vector_from(d1: ArrayLike, d2: ArrayLike) -> np.ndarray:
    """κN = (r'' - (r''·r')/(r'·r') r') / (r'·r') from derivative values (rows), any dim.

    Parameters
    ----------
    d1, d2 : array_like, shape (..., dim)
        First and second derivative values.

    Returns
    -------
    ndarray, shape (..., dim)

    Raises
    ------
    ValueError
        Where r' = 0.

    Examples
    --------
    >>> curvature_vector_from([[2.0, 0.0]], [[0.0, 2.0]]).tolist()
    [[0.0, 0.5]]
    """
    d1, d2 = np.asarray(d1, dtype=float), np.asarray(d2, dtype=float)
    s2 = _speed2(d1)
    normal = d2 - (_dot(d2, d1) / s2)[..., None] * d1
    return normal / s2[..., None]


def curvature_vector(curve: Any, t: ArrayLike) -> np.ndarray:
    """The curvature vector κN = dT/ds: points to the centre of curvature, length κ.

    Parameters
    ----------
    curve : Curve
    t : float or array_like

    Returns
    -------
    ndarray, shape like ``curve(t)``

    Raises
    ------
    ValueError
        Where the tangent vanishes.

    Examples
    --------
    >>> import splinelab as sl
    >>> c = sl.analytic.Circle((0.0, 0.0), 2.0)
    >>> curvature_vector(c, 0.0).round(12).tolist()       # towards the centre, length 1/2
    [-0.5, 0.0]
    """
    _, d1, d2 = derivatives(curve, t, 2)
    return curvature_vector_from(d1, d2)


def signed_curvature(curve: Any, t: ArrayLike) -> np.ndarray | float:
    """2D signed curvature κ_s = (x'y'' - y'x'') / |r'|^3 (positive where the curve turns left).

    Parameters
    ----------
    curve : Curve
        A 2-D curve.
    t : float or array_like

    Returns
    -------
    float or ndarray

    Raises
    ------
    ValueError
        For curves not in 2-D, or where the tangent vanishes.

    Examples
    --------
    >>> import splinelab as sl
    >>> round(float(signed_curvature(sl.analytic.Circle((0.0, 0.0), 2.0), 1.0)), 12)
    0.5
    """
    _require_dim(curve, (2,), "signed curvature")
    _, d1, d2 = derivatives(curve, t, 2)
    return signed_curvature_from(d1, d2)


def curvature_binormal(curve: Any, t: ArrayLike) -> np.ndarray:
    """κB = r' x r'' / |r'|^3; in 2D the scalar κ_s (the z-component).

    Parameters
    ----------
    curve : Curve
        A 2-D or 3-D curve.
    t : float or array_like

    Returns
    -------
    ndarray
        κ_s (shape like t) in 2-D, the vector κB (shape like ``curve(t)``) in 3-D.

    Raises
    ------
    ValueError
        For other dimensions, or where the tangent vanishes.

    Examples
    --------
    >>> import splinelab as sl
    >>> helix = sl.analytic.Circle((0.0, 0.0, 0.0), 1.0)      # a unit circle in the xy-plane
    >>> curvature_binormal(helix, 0.3).round(12).tolist()
    [0.0, 0.0, 1.0]
    """
    _require_dim(curve, (2, 3), "the curvature binormal")
    _, d1, d2 = derivatives(curve, t, 2)
    return curvature_binormal_from(d1, d2)


def curvature_binormal_from(d1: ArrayLike, d2: ArrayLike) -> np.ndarray:
    """κB = r' x r'' / |r'|^3 from 2-D or 3-D derivative values; in 2-D the scalar κ_s.

    Parameters
    ----------
    d1, d2 : array_like, shape (..., 2) or (..., 3)
        First and second derivative values.

    Returns
    -------
    ndarray
        Shape (...) in 2-D, (..., 3) in 3-D.

    Raises
    ------
    ValueError
        Where r' = 0, or for other dimensions.

    Examples
    --------
    >>> curvature_binormal_from([2.0, 0.0, 0.0], [0.0, 2.0, 0.0]).tolist()
    [0.0, 0.0, 0.5]
    """
    d1, d2 = np.asarray(d1, dtype=float), np.asarray(d2, dtype=float)
    if d1.shape[-1] == 2:
        return signed_curvature_from(d1, d2)
    return cross(d1, d2) / (_speed2(d1) ** 1.5)[..., None]


def _unit(v: Any, what: Any) -> Any:
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(n == 0):
        raise ValueError(f"t: {what}")
    return v / n


def frenet(curve: Any, t: ArrayLike) -> tuple[Any, ...]:
    """Frenet frame: (T, N) in 2D, (T, N, B) in 3D, each shaped like ``curve(t)``.

    2D: N is T turned +90°, so dT/ds = κ_s·N with the signed curvature (defined at
    inflections too). 3D: B = r' x r'' / |r' x r''| and N = B x T, so dT/ds = κN with κ >= 0;
    raises ValueError where the curvature vanishes (N is undefined there).

    Parameters
    ----------
    curve : Curve
        A 2-D or 3-D curve.
    t : float or array_like

    Returns
    -------
    tuple of ndarray
        (T, N) in 2-D, (T, N, B) in 3-D.

    Raises
    ------
    ValueError
        For other dimensions, where the tangent vanishes, or (3-D) where κ = 0.

    Examples
    --------
    >>> import splinelab as sl
    >>> T, N = frenet(sl.analytic.Circle((0.0, 0.0), 1.0), 0.0)
    >>> T.round(12).tolist(), N.round(12).tolist()
    ([0.0, 1.0], [-1.0, 0.0])
    """
    _require_dim(curve, (2, 3), "the Frenet frame")
    _, d1, d2 = derivatives(curve, t, 2)
    _speed2(d1)
    tan = _unit(d1, "the tangent vector vanishes there")
    if curve.dim == 2:
        nor = np.stack([-tan[..., 1], tan[..., 0]], axis=-1)
        return tan, nor
    c = cross(d1, d2)
    scale = np.linalg.norm(d1, axis=-1) * np.linalg.norm(d2, axis=-1)
    if np.any(np.linalg.norm(c, axis=-1) <= _TINY * scale):
        raise ValueError("t: the curvature vanishes there, so N and B are undefined")
    bin_ = _unit(c, "the curvature vanishes there")
    nor = cross(bin_, tan)
    return tan, nor, bin_


def torsion(curve: Any, t: ArrayLike) -> float:
    """3D torsion τ = (r' x r'')·r''' / |r' x r''|^2; ValueError where the curvature is 0.

    Parameters
    ----------
    curve : Curve
        A 3-D curve.
    t : float or array_like

    Returns
    -------
    float or ndarray

    Raises
    ------
    ValueError
        For other dimensions, or where the curvature vanishes.

    Examples
    --------
    >>> import splinelab as sl
    >>> twisted = sl.PowerCurve([[0, 0, 1], [0, 1, 0], [1, 0, 0], [0, 0, 0]])
    >>> float(torsion(twisted, 0.0))                 # (t, t^2, t^3): τ(0) = 3
    3.0
    """
    _require_dim(curve, (3,), "torsion")
    _, d1, d2, d3 = derivatives(curve, t, 3)
    c = cross(d1, d2)
    c2 = _dot(c, c)
    scale = np.linalg.norm(d1, axis=-1) * np.linalg.norm(d2, axis=-1)
    if np.any(np.sqrt(c2) <= _TINY * scale):
        raise ValueError("t: the curvature vanishes there (r' x r'' = 0), so torsion is undefined")
    return _dot(c, d3) / c2


# -- measurements on polylines and lines (the lessons' checks of flattening and of the
#    variation-diminishing property) ---------------------------------------------------

def polyline_error(curve: Any, vertices: ArrayLike, n: int = 2000) -> float:
    """Largest distance from ``n`` samples of ``curve`` to the polyline through ``vertices``.

    Each sample's distance is its `segment_distances` minimum over the polyline's edges;
    the result is a sampled estimate of the one-sided Hausdorff distance curve -> polyline.

    Parameters
    ----------
    curve : Curve
        The curve, sampled at ``n`` equally spaced parameters over its domain.
    vertices : array_like, shape (k, dim)
        Polyline vertices, k >= 2.
    n : int
        Number of curve samples.

    Returns
    -------
    float
        The largest sample-to-polyline distance.

    Examples
    --------
    >>> import splinelab as sl
    >>> arc = sl.Bezier([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])      # apex (1, 1)
    >>> round(polyline_error(arc, [[0.0, 0.0], [2.0, 0.0]], 2001), 12)
    1.0
    """
    lo, hi = curve.domain
    q = curve(np.linspace(lo, hi, n))
    v = np.asarray(vertices, dtype=float)
    d = segment_distances(q[:, None, :], v[None, :-1], v[None, 1:])   # (n, k - 1)
    return float(d.min(axis=1).max())


def sign_changes(values: ArrayLike, eps: float = 0.0) -> int:
    """Strict sign changes of a sequence, zeros (entries of size at most ``eps``) skipped.

    Parameters
    ----------
    values : array_like, shape (m,)
    eps : float
        Entries with |v| <= eps count as zero.

    Returns
    -------
    int
        The number of i with s_i · s_(i+1) < 0 in the sequence with zeros removed.

    Examples
    --------
    >>> sign_changes([1.0, 0.0, -2.0, -1.0, 3.0])
    2
    """
    v = np.asarray(values, dtype=float)
    s = np.sign(v)
    s = s[np.abs(v) > eps]
    return int(np.count_nonzero(s[1:] != s[:-1]))


def line_crossings(curve: Any, p: ArrayLike, d: ArrayLike) -> tuple[int, int]:
    """Crossings of the line p + u·d by a 2-D Bézier curve and by its control polygon.

    Sign changes of d x (X - p) along the curve (sampled between its roots, so tangencies
    do not count) and along the control points. The variation-diminishing property
    (Farin §4.5) says the first never exceeds the second.

    Parameters
    ----------
    curve : Bezier
        A 2-D Bézier curve (uses ``curve.intersect_line``).
    p, d : array_like, shape (2,)
        A point on the line and its direction.

    Returns
    -------
    (int, int)
        Crossings by the curve, crossings by the control polygon.

    Examples
    --------
    >>> import splinelab as sl
    >>> wave = sl.Bezier([[0.0, 1.0], [1.0, -2.0], [2.0, 2.0], [3.0, -1.0]])
    >>> line_crossings(wave, [0.0, 0.0], [1.0, 0.0])
    (3, 3)
    """
    p, d = np.asarray(p, float), np.asarray(d, float)

    def side(x: Any) -> Any:
        return d[0] * (x[..., 1] - p[1]) - d[1] * (x[..., 0] - p[0])

    roots = curve.intersect_line(p, d)
    knots = np.concatenate([[0.0], roots, [1.0]])
    mids = 0.5 * (knots[1:] + knots[:-1])
    return sign_changes(side(curve(mids))), sign_changes(side(curve.control_points))
