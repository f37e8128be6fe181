"""Parametric surfaces given by formulas: ellipsoid, sphere, torus, revolution, sweep.

Trigonometric surfaces use d^k/dx^k cos x = cos(x + kπ/2) and d^k/dx^k sin x =
sin(x + kπ/2), so every mixed partial is exact. A surface of revolution rotates any
`Curve` about an axis (Rodrigues' formula); a swept surface moves a planar profile
along a path curve in a Frenet or a rotation-minimizing frame (double reflection,
Wang, Jüttler, Zheng & Liu 2008).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_count, as_point, as_real
from ..geometry import cross, curvature_vector_from, frenet, torsion
from .base import Surface


def _cos(x: Any, k: Any) -> Any:
    return np.cos(x + k * np.pi / 2)


def _sin(x: Any, k: Any) -> Any:
    return np.sin(x + k * np.pi / 2)


class FormulaSurface(Surface):
    """Q(u, v) from a function ``partial(U, V, du, dv)`` giving the exact mixed partial on
    broadcast grids U (mu, 1), V (1, mv) as an array (mu, mv, dim).

    Parameters
    ----------
    partial : callable
        ``partial(U, V, du, dv)`` -> (mu, mv, dim).
    domain : ((float, float), (float, float))
    dim : int

    Examples
    --------
    >>> import numpy as np
    >>> from splinelab.surfaces import FormulaSurface
    >>> def plane(U, V, du, dv):
    ...     if (du, dv) == (0, 0):
    ...         return np.stack(np.broadcast_arrays(U, V, 0 * U), axis=-1)
    ...     return np.stack(np.broadcast_arrays(0 * U + (du == 1) * (dv == 0),
    ...                                         0 * V + (du == 0) * (dv == 1), 0 * U), axis=-1)
    >>> FormulaSurface(plane, ((0, 1), (0, 1)))(0.5, 0.25).tolist()
    [0.5, 0.25, 0.0]
    """

    def __init__(self, partial: Any, domain: Any, dim: Any = 3) -> None:
        self._partial = partial
        (u0, u1), (v0, v1) = domain
        self._domain = ((float(u0), float(u1)), (float(v0), float(v1)))
        self._dim = dim

    def _partial_grid(self, u: Any, v: Any, du: Any, dv: Any) -> Any:
        return self._partial(u[:, None], v[None, :], du, dv)

    def _partial_points(self, u: Any, v: Any, du: Any, dv: Any) -> Any:
        return self._partial(u[:, None], v[:, None], du, dv)[:, 0]


def ellipsoid(center: ArrayLike = (0.0, 0.0, 0.0), rx: float = 1.0, ry: float = 1.0,
              rz: float = 1.0) -> Any:
    """x = rx cos φ cos θ, y = ry cos φ sin θ, z = rz sin φ with u = θ ∈ [0, 2π],
    v = φ ∈ [-π/2, π/2] (the example of [COS426]).

    Parameters
    ----------
    center : array_like, shape (3,)
    rx, ry, rz : float
        Positive semi-axes.

    Returns
    -------
    FormulaSurface

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.surfaces.ellipsoid(rx=2.0)(0.0, 0.0).tolist()
    [2.0, 0.0, 0.0]
    """
    c = as_point(center, "center", dim=3)
    r = np.array([as_real(rx, "rx", positive=True), as_real(ry, "ry", positive=True),
                  as_real(rz, "rz", positive=True)])

    def partial(u: Any, v: Any, du: Any, dv: Any) -> Any:
        x = _cos(v, dv) * _cos(u, du)
        y = _cos(v, dv) * _sin(u, du)
        z = _sin(v, dv) * (du == 0) * np.ones_like(u)
        out = np.stack(np.broadcast_arrays(x, y, z), axis=-1) * r
        return out + (c if du == dv == 0 else 0.0)

    return FormulaSurface(partial, ((0, 2 * np.pi), (-np.pi / 2, np.pi / 2)))


def sphere(center: ArrayLike = (0.0, 0.0, 0.0), radius: float = 1.0) -> Any:
    """The sphere as the ellipsoid with equal radii (poles at v = ±π/2 are degenerate).

    Parameters
    ----------
    center : array_like, shape (3,)
    radius : float

    Returns
    -------
    FormulaSurface

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> round(float(np.linalg.norm(sl.surfaces.sphere(radius=2.0)(0.3, 0.4))), 12)
    2.0
    """
    r = as_real(radius, "radius", positive=True)
    return ellipsoid(center, r, r, r)


def torus(center: ArrayLike = (0.0, 0.0, 0.0), major: float = 2.0, minor: float = 0.5) -> Any:
    """((R + r cos v) cos u, (R + r cos v) sin u, r sin v), u, v ∈ [0, 2π].

    Parameters
    ----------
    center : array_like, shape (3,)
    major, minor : float
        R and r.

    Returns
    -------
    FormulaSurface

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.surfaces.torus()(0.0, 0.0).tolist()              # R + r on the x-axis
    [2.5, 0.0, 0.0]
    """
    c = as_point(center, "center", dim=3)
    big = as_real(major, "major", positive=True)
    small = as_real(minor, "minor", positive=True)

    def partial(u: Any, v: Any, du: Any, dv: Any) -> Any:
        ring = small * _cos(v, dv) + (big if dv == 0 else 0.0)
        x, y = ring * _cos(u, du), ring * _sin(u, du)
        z = small * _sin(v, dv) * (du == 0) * np.ones_like(u)
        out = np.stack(np.broadcast_arrays(x, y, z), axis=-1)
        return out + (c if du == dv == 0 else 0.0)

    return FormulaSurface(partial, ((0, 2 * np.pi), (0, 2 * np.pi)))


def revolution(curve: Any, axis_point: ArrayLike = (0.0, 0.0, 0.0), axis: ArrayLike = (0.0, 0.0,
               1.0), angle: float = 2 * np.pi) -> Any:
    """Rotate ``curve`` about an axis: Q(t, θ) = a + R_k(θ)(C(t) - a), θ ∈ [0, angle].

    A 2D curve is read as a profile (radius, height) in the plane through the axis
    (x -> radius along a direction perpendicular to the axis, y -> height along it).
    R_k(θ)w = w cos θ + (k × w) sin θ + k (k·w)(1 - cos θ) (Rodrigues).

    Parameters
    ----------
    curve : Curve
        A 2-D profile (radius, height) or a 3-D curve.
    axis_point, axis : array_like, shape (3,)
        A point on the axis and its (nonzero) direction.
    angle : float
        The swept angle.

    Returns
    -------
    FormulaSurface
        Domain (curve domain) x [0, angle].

    Raises
    ------
    ValueError
        For a zero axis, a non-positive angle or a curve not in 2-D or 3-D.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> cylinder = sl.surfaces.revolution(sl.analytic.Line([1, 0], [1, 2]))
    >>> cylinder(0.5, np.pi / 2).round(12).tolist()
    [0.0, 1.0, 1.0]
    """
    a = as_point(axis_point, "axis_point", dim=3)
    k = as_point(axis, "axis", dim=3)
    if not np.linalg.norm(k) > 0:
        raise ValueError("axis must be a nonzero vector")
    k = k / np.linalg.norm(k)
    sweep = as_real(angle, "angle")
    if sweep == 0 or abs(sweep) > 2 * np.pi + 1e-12:
        raise ValueError(f"angle must be nonzero and at most 2*pi, got {sweep}")
    if curve.dim == 2:
        e = cross(k, [1.0, 0, 0])
        e = cross(k, [0, 1.0, 0]) if np.linalg.norm(e) < 1e-8 else e
        e = cross(e, k)
        e /= np.linalg.norm(e)
        lift = np.stack([e, k])  # (2, 3): radius along e, height along k
    elif curve.dim == 3:
        lift = np.eye(3)
    else:
        raise ValueError(f"curve must be 2D (a profile) or 3D, got dim={curve.dim}")
    def partial(t: Any, th: Any, dt: Any, dth: Any) -> Any:
        # d^j/dθ^j R(θ)w = w⊥ cos(θ + jπ/2) + (k × w) sin(θ + jπ/2) + [j = 0] k (k·w)
        w = curve.derivative(dt)(t[:, 0]) @ lift - (a if dt == 0 else 0.0)
        along = w @ k
        perp = w - along[:, None] * k
        c, sn = _cos(th, dth)[..., None], _sin(th, dth)[..., None]
        out = perp[:, None] * c + cross(k, w)[:, None] * sn
        if dth == 0:
            out = out + along[:, None, None] * k
        return out + (a if dt == dth == 0 else 0.0)

    return FormulaSurface(partial, (curve.domain, (0.0, sweep)))


def _double_reflection(points: Any, tangents: Any, r0: Any) -> Any:
    """Rotation-minimizing frame vectors at samples by the double reflection method."""
    r = np.empty_like(points)
    r[0] = r0
    for i in range(len(points) - 1):
        v1 = points[i + 1] - points[i]
        c1 = v1 @ v1
        if c1 == 0:
            r[i + 1] = r[i]
            continue
        rl = r[i] - (2 / c1) * (v1 @ r[i]) * v1
        tl = tangents[i] - (2 / c1) * (v1 @ tangents[i]) * v1
        v2 = tangents[i + 1] - tl
        c2 = v2 @ v2
        r[i + 1] = rl - (2 / c2) * (v2 @ rl) * v2 if c2 > 0 else rl
    return r


class SweptSurface(Surface):
    """Q(s, t) = C(t) + x(s)·N(t) + y(s)·B(t): a planar profile (x(s), y(s)) carried
    along the path C in the frame (T, N, B), Frenet or rotation-minimizing.

    Partials: first order in t (with N' = -(N·T')T for the rotation-minimizing frame,
    the Frenet–Serret formulas otherwise), any order in s.

    Parameters
    ----------
    profile : Curve
        A 2-D curve (x(s), y(s)).
    path : Curve
        A 3-D curve C(t).
    frame : {"rmf", "frenet"}
        Rotation-minimizing (double reflection) or Frenet frame.
    samples : int
        Frame samples along the path.

    Raises
    ------
    ValueError
        For wrong dimensions or an unknown frame.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> tube = sl.surfaces.SweptSurface(sl.analytic.Circle((0, 0), 0.1),
    ...                                 sl.Bezier([[0, 0, 0], [0, 0, 1], [0, 0, 2.0]]))
    >>> round(float(np.linalg.norm(tube(0.0, 0.5) - [0, 0, 1])), 12)   # radius 0.1 at C(1/2)
    0.1
    """

    def __init__(self, profile: Any, path: Any, frame: Any = "rmf", samples: Any = 2048) -> None:
        if profile.dim != 2:
            raise ValueError(f"profile must be a 2D curve, got dim={profile.dim}")
        if path.dim != 3:
            raise ValueError(f"path must be a 3D curve, got dim={path.dim}")
        if frame not in ("rmf", "frenet"):
            raise ValueError(f"frame must be 'rmf' or 'frenet', got {frame!r}")
        samples = as_count(samples, "samples", minimum=8)
        self._profile, self._path, self._frame = profile, path, frame
        self._domain = (profile.domain, path.domain)
        self._dim = 3
        if frame == "rmf":
            lo, hi = path.domain
            ts = np.linspace(lo, hi, samples)
            pts, tan = path(ts), path.tangent(ts)
            d1 = path.derivative(1)(ts[:1])
            n0 = curvature_vector_from(d1, path.derivative(2)(ts[:1]))[0]
            if np.linalg.norm(n0) * float(d1[0] @ d1[0]) < 1e-12:  # straight start:
                n0 = cross(tan[0], [1.0, 0, 0])             # any perpendicular will do
                if np.linalg.norm(n0) < 1e-8:
                    n0 = cross(tan[0], [0, 1.0, 0])
            self._table_t = ts
            self._table_r = _double_reflection(pts, tan, n0 / np.linalg.norm(n0))

    def frame(self, t: ArrayLike) -> tuple[Any, ...]:
        """(T, N, B) along the path at parameters t: the rotation-minimizing frame (double
        reflection, Wang et al. 2008) or the Frenet frame.

        Parameters
        ----------
        t : float or array_like
            Path parameters.

        Returns
        -------
        (ndarray, ndarray, ndarray)
            Unit vectors, each (m, 3).

        Examples
        --------
        >>> import splinelab as sl
        >>> s = sl.surfaces.sweep(sl.Bezier([[0, 0], [0.1, 0]]), sl.Bezier([[0, 0, 0], [0, 0, 1]]))
        >>> s.frame(0.5)[0].tolist()                         # T along the straight path
        [[0.0, 0.0, 1.0]]
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        tan = self._path.tangent(t)
        if self._frame == "frenet":
            _, n, b = frenet(self._path, t)
            return tan, n, b
        # one more double-reflection step from the table sample just below t
        i = np.clip(np.searchsorted(self._table_t, t, side="right") - 1, 0, len(self._table_t) - 1)
        p0, p1 = self._path(self._table_t[i]), self._path(t)
        t0, r0 = self._path.tangent(self._table_t[i]), self._table_r[i]
        v1 = p1 - p0
        c1 = np.sum(v1 * v1, axis=1, keepdims=True)
        safe = np.where(c1 > 0, c1, 1.0)
        rl = r0 - np.where(c1 > 0, 2 / safe, 0) * np.sum(v1 * r0, axis=1, keepdims=True) * v1
        tl = t0 - np.where(c1 > 0, 2 / safe, 0) * np.sum(v1 * t0, axis=1, keepdims=True) * v1
        v2 = tan - tl
        c2 = np.sum(v2 * v2, axis=1, keepdims=True)
        n = rl - np.where(c2 > 0, 2 / np.where(c2 > 0, c2, 1.0), 0) * np.sum(
            v2 * rl, axis=1, keepdims=True) * v2
        n -= np.sum(n * tan, axis=1, keepdims=True) * tan
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        return tan, n, cross(tan, n)

    def _frame_derivative(self, t: Any, tan: Any, n: int, b: Any) -> Any:
        d1, d2 = self._path.derivative(1)(t), self._path.derivative(2)(t)
        speed = np.linalg.norm(d1, axis=1, keepdims=True)
        dtan = curvature_vector_from(d1, d2) * speed  # T' = κ|C'|N
        if self._frame == "rmf":
            return (-np.sum(n * dtan, axis=1, keepdims=True) * tan,
                    -np.sum(b * dtan, axis=1, keepdims=True) * tan)
        kappa_speed = np.linalg.norm(dtan, axis=1, keepdims=True)
        tau_speed = np.asarray(torsion(self._path, t))[:, None] * speed
        return -kappa_speed * tan + tau_speed * b, -tau_speed * n

    def _combine(self, s: Any, t: Any, grid: Any, ds: Any, dt: Any) -> Any:
        if dt > 1:
            raise ValueError(f"dv={dt}: a swept surface provides partials of order <= 1 "
                             "along the path")
        prof = self._profile.derivative(ds)(s)  # (ms, 2)
        tan, n, b = self.frame(t)
        if dt == 1:
            n, b = self._frame_derivative(t, tan, n, b)
        base: Any = 0.0
        if ds == 0:
            base = self._path.derivative(dt)(t)
        if grid:
            return (base if np.isscalar(base) else base[None, :, :]) \
                + prof[:, None, :1] * n[None] + prof[:, None, 1:] * b[None]
        return base + prof[:, :1] * n + prof[:, 1:] * b

    def _partial_grid(self, u: Any, v: Any, du: Any, dv: Any) -> Any:
        return self._combine(u, v, True, du, dv)

    def _partial_points(self, u: Any, v: Any, du: Any, dv: Any) -> Any:
        return self._combine(u, v, False, du, dv)



def sweep(profile: Any, path: Any, frame: str = "rmf") -> Any:
    """Sweep a 2D ``profile`` curve along a 3D ``path`` curve (see `SweptSurface`).

    Parameters
    ----------
    profile, path : Curve
    frame : {"rmf", "frenet"}

    Returns
    -------
    SweptSurface

    Examples
    --------
    >>> import splinelab as sl
    >>> path = sl.Bezier([[0, 0, 0], [0, 0, 2.0]])
    >>> tube = sl.surfaces.sweep(sl.analytic.Circle((0, 0), 0.1), path)
    >>> tube.domain
    ((0.0, 6.283185307179586), (0.0, 1.0))
    """
    return SweptSurface(profile, path, frame)
