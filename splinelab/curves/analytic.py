"""Analytic curves ([CAD] §2.3): line, circle and arc, ellipse, parabola, hyperbola,
and the conic through five points.

One machinery carries them all. Each curve is a linear image Q(t) = A·φ(t) of a small basis
vector φ that satisfies a linear ODE φ' = D·φ:

    trig        φ = (cos t, sin t, 1)      circle, ellipse          D = [[0,-1,0],[1,0,0],[0,0,0]]
    hyperbolic  φ = (cosh t, sinh t, 1)    hyperbola                D = [[0,1,0],[1,0,0],[0,0,0]]
    power       φ = (t^n, ..., t, 1)       line (n=1), parabola (n=2)

so the derivative is again such a curve, Q' = (A·D)·φ, exactly. The same ODE gives the
incremental point generator of [CAD] (Eqs. 2.17-2.23): φ(t + δ) = E(δ)·φ(t) with
E = exp(δD), a rotation [[cos δ, -sin δ], [sin δ, cos δ]] for trig (one sine and one cosine
for the whole curve), a hyperbolic rotation for cosh/sinh, and the binomial matrix for powers.

Corrections to [CAD]: Eqs. 2.18 and 2.21 print the x- and y-updates with
the same sign before the sin δ term (and, for the ellipse, the same ratio a/b). A rotation
needs opposite signs; in the ellipse's axes, with X = x - x_c and Y = y - y_c,
X' = X cos δ - (a/b) Y sin δ and Y' = Y cos δ + (b/a) X sin δ, which is A·R(δ)·A⁻¹ for
A = diag(a, b). Eqs. 2.22 and 2.24 restrict t to [0, ∞), which traces only half of the
parabola and half of one hyperbola branch. Eq. 2.23 (parabola) is right.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._power import derivative_operator, shift_matrix
from .._validate import as_count, as_int, as_point, as_points, as_real
from ..geometry import cross
from .base import Curve

__all__ = [
    "AnalyticCurve", "Line", "Circle", "Ellipse", "Parabola", "Hyperbola", "Conic",
    "conic_through_points",
]


# -- bases: φ(t), its derivative operator D and its step matrix E(δ) = exp(δD) -----

class _Basis:
    """φ(t) with φ' = D·φ; ``transcendentals``: sin/cos-type calls per direct evaluation."""

    size: int
    transcendentals: int
    D: np.ndarray

    def phi(self, t: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def step(self, delta: float) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError


class _Circular(_Basis):
    """(cos t, sin t, 1); cos' = -sin, sin' = cos."""

    size, transcendentals = 3, 2
    D = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])

    def phi(self, t: Any) -> Any:
        return np.column_stack([np.cos(t), np.sin(t), np.ones_like(t)])

    def step(self, delta: Any) -> Any:
        # cos(t+δ) = cos t cos δ - sin t sin δ,  sin(t+δ) = sin t cos δ + cos t sin δ
        c, s = np.cos(delta), np.sin(delta)
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


class _Hyperbolic(_Basis):
    """(cosh t, sinh t, 1); cosh' = sinh, sinh' = cosh."""

    size, transcendentals = 3, 2
    D = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])

    def phi(self, t: Any) -> Any:
        return np.column_stack([np.cosh(t), np.sinh(t), np.ones_like(t)])

    def step(self, delta: Any) -> Any:
        # cosh(t+δ) = cosh t cosh δ + sinh t sinh δ,  sinh(t+δ) = sinh t cosh δ + cosh t sinh δ
        c, s = np.cosh(delta), np.sinh(delta)
        return np.array([[c, s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


class _Power(_Basis):
    """(t^n, ..., t, 1); (t^p)' = p t^(p-1)."""

    transcendentals = 0

    def __init__(self, degree: int) -> None:
        self.degree = degree
        self.size = degree + 1
        self.D = derivative_operator(degree).T.astype(float)   # φ' = D φ

    def phi(self, t: Any) -> Any:
        return t[:, None] ** np.arange(self.degree, -1, -1, dtype=float)

    def step(self, delta: Any) -> Any:
        # (t + δ)^p = sum_j C(p, j) δ^(p-j) t^j  (forward differencing, no transcendentals)
        return shift_matrix(self.degree, delta, 1.0).T[::-1, ::-1]


_CIRCULAR, _HYPERBOLIC = _Circular(), _Hyperbolic()
_LINEAR, _QUADRATIC = _Power(1), _Power(2)


class AnalyticCurve(Curve):
    """Q(t) = A·φ(t) on [start, end] for one of the bases above; ``matrix`` A is (dim, size).

    Parameters
    ----------
    matrix : array_like, shape (dim, size)
        The matrix A.
    basis : _Basis
        The basis φ with its derivative operator.
    start, end : float
        The parameter interval, start < end.
    extrapolate : bool, optional

    Raises
    ------
    ValueError
        If A does not fit the basis or start >= end.

    Examples
    --------
    >>> import splinelab as sl
    >>> isinstance(sl.analytic.Circle((0, 0), 1.0), sl.analytic.AnalyticCurve)
    True
    """

    def __init__(self, matrix: Any, basis: _Basis, start: float, end: float, *,
                 extrapolate: bool = False) -> None:
        a = np.array(as_points(matrix, "matrix"))
        if a.shape[1] != basis.size:
            raise ValueError(f"matrix must have shape (dim, {basis.size}) for this basis, "
                             f"got {a.shape}")
        a.setflags(write=False)
        start = as_real(start, "start")
        end = as_real(end, "end")
        if not start < end:
            raise ValueError(f"start must be less than end, got start={start}, end={end}")
        self._matrix = a
        self._basis = basis
        super().__init__((start, end), a.shape[0], extrapolate=extrapolate)

    @property
    def matrix(self) -> np.ndarray:
        """A in Q(t) = A·φ(t), shape (dim, len(φ))."""
        return self._matrix

    @property
    def start(self) -> float:
        """The first parameter of the domain."""
        return self._domain[0]

    @property
    def end(self) -> float:
        """The last parameter of the domain."""
        return self._domain[1]

    def _evaluate(self, t: Any) -> Any:
        return self._basis.phi(t) @ self._matrix.T

    def _derivative(self) -> Any:
        lo, hi = self._domain
        return AnalyticCurve(self._matrix @ self._basis.D, self._basis, lo, hi,
                             extrapolate=self.extrapolate)

    def step_matrix(self, n: int) -> np.ndarray:
        """E with φ(t_{i+1}) = E·φ(t_i) for n points evenly spaced over the domain (a rotation
        for the trigonometric basis, the binomial shift for powers).

        Parameters
        ----------
        n : int
            Number of points, >= 2.

        Returns
        -------
        ndarray, shape (size, size)

        Raises
        ------
        ValueError
            If n < 2.

        Examples
        --------
        >>> import numpy as np
        >>> import splinelab as sl
        >>> sl.analytic.Circle((0, 0), 1.0).step_matrix(5).round(12).tolist()     # a quarter turn
        [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
        """
        n = as_count(n, "n", minimum=2)
        lo, hi = self._domain
        return self._basis.step((hi - lo) / (n - 1))

    def incremental(self, n: int = 200, *,
                    return_saved: bool = False) -> np.ndarray | tuple[np.ndarray, int]:
        """The n points of `sample(n)`, generated by the recurrence of [CAD] (Eqs. 2.17-2.23).

        φ_0 = φ(start) and E = E(δ) are the only transcendental evaluations (2 each for the
        trig and hyperbolic bases, none for lines and parabolas); then φ_{i+1} = E·φ_i and
        P_i = A·φ_i. For a circle this is the rotation of [CAD] x_{i+1} = x_i cos δ - y_i sin δ,
        y_{i+1} = y_i cos δ + x_i sin δ about the centre. Rounding grows like i·eps.

        With ``return_saved=True`` also returns how many sin/cos (cosh/sinh) evaluations
        this saved against direct evaluation: 2n - 4 for trig and hyperbolic curves, 0 for
        polynomial ones (there the recurrence replaces multiplications by additions).

        Parameters
        ----------
        n : int
            Number of points, >= 2.
        return_saved : bool
            Also return the number of transcendental evaluations saved.

        Returns
        -------
        ndarray, shape (n, dim), or (ndarray, int)

        Raises
        ------
        ValueError
            If n < 2.

        Examples
        --------
        >>> import numpy as np
        >>> import splinelab as sl
        >>> c = sl.analytic.Circle((0, 0), 1.0)
        >>> pts, saved = c.incremental(9, return_saved=True)
        >>> bool(np.allclose(pts, c.sample(9), atol=1e-14)), saved
        (True, 14)
        """
        step = self.step_matrix(n)
        state = self._basis.phi(np.array([self._domain[0]]))[0]
        states = np.empty((n, state.size))
        for i in range(n):
            states[i] = state
            state = step @ state
        points = states @ self._matrix.T
        if not return_saved:
            return points
        k = self._basis.transcendentals
        return points, k * n - 2 * k

    def __repr__(self) -> str:
        lo, hi = self._domain
        return f"<{type(self).__name__} dim={self._dim} domain=[{lo:g}, {hi:g}]>"


def _plane_frame(center: Any, rotation: float, normal: Any) -> Any:
    """Orthonormal (u, v) spanning the curve's plane, u at angle ``rotation`` from the x axis.

    2-D: u = (cos r, sin r), v = u turned by +90°. 3-D: the plane through the centre with
    the given ``normal`` (default +z, the xy plane); the reference axis is the
    projection of x (or y, if the normal is nearly parallel to x) and v = n × u.
    """
    dim = center.shape[0]
    c, s = np.cos(rotation), np.sin(rotation)
    if dim == 2:
        if normal is not None:
            raise ValueError("normal is only used for 3-D curves; the centre given is 2-D")
        return np.array([c, s]), np.array([-s, c])
    if dim != 3:
        raise ValueError(f"center must be a 2-D or 3-D point, got dimension {dim}")
    n = np.array([0.0, 0.0, 1.0]) if normal is None else as_point(normal, "normal", dim=3)
    length = np.linalg.norm(n)
    if length == 0:
        raise ValueError("normal must be a nonzero vector")
    n = n / length
    ref = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u0 = ref - (ref @ n) * n
    u0 /= np.linalg.norm(u0)
    v0 = cross(n, u0)
    return c * u0 + s * v0, -s * u0 + c * v0


def _ro(x: Any) -> Any:
    x = np.array(x, dtype=float)
    x.setflags(write=False)
    return x


class Line(AnalyticCurve):
    """Line through two points, Q(t) = P0 + t(P1 - P0), t in [0, 1] ([CAD] Eq. 2.9), or
    through ``p0`` along ``direction``, Q(t) = P0 + t·n with n the unit direction, so t is
    the signed distance from P0 ([CAD] Eq. 2.15; its infinite range needs
    ``extrapolate=True``). Any dimension.

    Parameters
    ----------
    p0 : array_like, shape (dim,)
    p1 : array_like, shape (dim,), optional
        The second point (exclusive with ``direction``).
    direction : array_like, shape (dim,), optional
        A nonzero direction (exclusive with ``p1``).
    start, end : float
        The parameter interval.
    extrapolate : bool, optional

    Raises
    ------
    ValueError
        Unless exactly one of p1 and direction is given, or if p1 = p0 or direction = 0.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.analytic.Line([0, 0], [2, 2])(0.5).tolist()
    [1.0, 1.0]
    >>> ray = sl.analytic.Line([0, 0], direction=[3, 4], end=10.0)
    >>> ray(5.0).tolist()                                  # t is the distance from p0
    [3.0, 4.0]
    """

    def __init__(self, p0: Any, p1: Any = None, *, direction: Any = None, start: float = 0.0,
                 end: float = 1.0,
                 extrapolate: bool = False) -> None:
        a = as_point(p0, "p0")
        if (p1 is None) == (direction is None):
            raise ValueError("give exactly one of p1 (a second point) or direction")
        if p1 is not None:
            b = as_point(p1, "p1", dim=a.shape[0])
            tangent = b - a
            if not np.any(tangent):
                raise ValueError("p1 must differ from p0 to define a line")
        else:
            b = None
            d = as_point(direction, "direction", dim=a.shape[0])
            length = np.linalg.norm(d)
            if length == 0:
                raise ValueError("direction must be a nonzero vector")
            tangent = d / length
        self._p0, self._p1, self._direction = a, b, _ro(tangent)
        super().__init__(np.column_stack([tangent, a]), _LINEAR, start, end,
                         extrapolate=extrapolate)

    p0 = property(lambda self: self._p0, doc="The point at t = 0.")
    p1 = property(lambda self: self._p1, doc="The second point (None for point + direction).")
    direction = property(lambda self: self._direction, doc="Q'(t): P1 - P0, or the unit direction.")


class Ellipse(AnalyticCurve):
    """Q(t) = C + a cos t·u + b sin t·v, t in [start, end] ([CAD] Eq. 2.20, rotated).

    u is the axis at angle ``rotation`` (semi-axis ``a``), v ⟂ u (semi-axis ``b``); in 3-D
    the plane has the given ``normal``. Elliptic arcs come from start/end angles.

    Parameters
    ----------
    center : array_like, shape (2,) or (3,)
    a, b : float
        Positive semi-axes.
    rotation : float
        Angle of the a-axis in radians.
    start, end : float
        The parameter interval, start < end.
    normal : array_like, shape (3,), optional
        The plane's normal for a 3-D curve (default: the xy plane).
    extrapolate : bool, optional

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> e = sl.analytic.Ellipse((0, 0), 3.0, 1.0)
    >>> e(np.pi / 2).round(12).tolist(), round(float(e.curvature(0.0)), 12)   # κ = a / b²
    ([0.0, 1.0], 3.0)
    """

    def __init__(self, center: Any, a: Any, b: Any, rotation: float = 0.0, start: float = 0.0,
                 end: float = 2 * np.pi, *, normal: Any = None, extrapolate: bool = False) -> None:
        c = as_point(center, "center")
        a = as_real(a, "a", positive=True)
        b = as_real(b, "b", positive=True)
        rotation = as_real(rotation, "rotation")
        u, v = _plane_frame(c, rotation, normal)
        self._center, self._a, self._b, self._rotation = c, a, b, rotation
        self._normal = None if c.shape[0] == 2 else _ro(cross(u, v))
        super().__init__(np.column_stack([a * u, b * v, c]), _CIRCULAR, start, end,
                         extrapolate=extrapolate)

    center = property(lambda self: self._center, doc="The centre point.")
    a = property(lambda self: self._a, doc="Semi-axis along u.")
    b = property(lambda self: self._b, doc="Semi-axis along v.")
    rotation = property(lambda self: self._rotation, doc="Angle of u within the plane.")
    normal = property(lambda self: self._normal, doc="Unit plane normal (3-D only, else None).")


class Circle(Ellipse):
    """Q(t) = C + r(cos t·u + sin t·v), t the angle from u ([CAD] Eq. 2.16); arcs via
    start/end. 2-D, or 3-D in the plane with the given ``normal`` (default: the xy plane).

    Parameters
    ----------
    center : array_like, shape (2,) or (3,)
    radius : float
        Positive radius.
    start, end : float
        The parameter interval, start < end.
    normal : array_like, shape (3,), optional
        The plane's normal for a 3-D curve (default: the xy plane).
    extrapolate : bool, optional

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> c = sl.analytic.Circle((1, 1), 2.0)
    >>> c(np.pi).round(12).tolist(), round(float(c.curvature(0.3)), 12)
    ([-1.0, 1.0], 0.5)
    """

    def __init__(self, center: Any, radius: Any, start: float = 0.0, end: float = 2 * np.pi, *,
                 normal: Any = None, extrapolate: bool = False) -> None:
        r = as_real(radius, "radius", positive=True)
        super().__init__(center, r, r, 0.0, start, end, normal=normal, extrapolate=extrapolate)

    radius = property(lambda self: self._a, doc="The radius r.")


class Parabola(AnalyticCurve):
    """Q(t) = V + a t²·u + 2a t·v ([CAD] Eq. 2.22), so (y')² = 4a x' in the frame (u, v):
    ``a`` is the focal length, u (at angle ``rotation``) the axis, the focus is V + a·u.

    [CAD] restricts t to [0, ∞), which traces only one half; t < 0 gives the other.

    Parameters
    ----------
    vertex : array_like, shape (2,) or (3,)
    a : float
        Positive focal length.
    rotation : float
        Angle of the axis in radians.
    start, end : float
        The parameter interval, start < end.
    normal : array_like, shape (3,), optional
        The plane's normal for a 3-D curve (default: the xy plane).
    extrapolate : bool, optional

    Examples
    --------
    >>> import splinelab as sl
    >>> p = sl.analytic.Parabola((0, 0), 0.25)           # x = y², focus (1/4, 0)
    >>> p(1.0).tolist(), p.focus.tolist()
    ([0.25, 0.5], [0.25, 0.0])
    """

    def __init__(self, vertex: Any, a: float = 1.0, rotation: float = 0.0, start: float = -1.0,
                 end: float = 1.0, *, normal: Any = None, extrapolate: bool = False) -> None:
        vtx = as_point(vertex, "vertex")
        a = as_real(a, "a", positive=True)
        rotation = as_real(rotation, "rotation")
        u, v = _plane_frame(vtx, rotation, normal)
        self._vertex, self._a, self._rotation, self._axis = vtx, a, rotation, _ro(u)
        super().__init__(np.column_stack([a * u, 2 * a * v, vtx]), _QUADRATIC, start, end,
                         extrapolate=extrapolate)

    vertex = property(lambda self: self._vertex, doc="The vertex (apex) point.")
    a = property(lambda self: self._a, doc="Focal length (vertex to focus).")
    rotation = property(lambda self: self._rotation, doc="Angle of the axis in the plane.")
    axis = property(lambda self: self._axis, doc="Unit vector from the vertex towards the focus.")

    @property
    def focus(self) -> np.ndarray:
        """The focus, vertex + a·axis."""
        return self._vertex + self._a * self._axis


class Hyperbola(AnalyticCurve):
    """Q(t) = C + branch·a cosh t·u + b sinh t·v ([CAD] Eq. 2.24), one branch of
    (x'/a)² - (y'/b)² = 1; ``branch`` = +1 or -1 picks it.

    [CAD]'s range t >= 0 traces only half a branch; t < 0 gives the rest.

    Parameters
    ----------
    center : array_like, shape (2,) or (3,)
    a, b : float
        Positive semi-axes.
    rotation : float
        Angle of the a-axis in radians.
    start, end : float
        The parameter interval, start < end.
    branch : {1, -1}
    normal : array_like, shape (3,), optional
    extrapolate : bool, optional

    Raises
    ------
    ValueError
        If branch is not ±1.

    Examples
    --------
    >>> import splinelab as sl
    >>> h = sl.analytic.Hyperbola((0, 0), 2.0, 1.0)
    >>> h(0.0).tolist(), sl.analytic.Hyperbola((0, 0), 2.0, 1.0, branch=-1)(0.0).tolist()
    ([2.0, 0.0], [-2.0, 0.0])
    """

    def __init__(self, center: Any, a: Any, b: Any, rotation: float = 0.0, start: float = -1.0,
                 end: float = 1.0, *, branch: int = 1, normal: Any = None,
                 extrapolate: bool = False) -> None:
        c = as_point(center, "center")
        a = as_real(a, "a", positive=True)
        b = as_real(b, "b", positive=True)
        rotation = as_real(rotation, "rotation")
        if isinstance(branch, (str, bytes)) or as_int(branch, "branch") not in (1, -1):
            raise ValueError(f"branch must be +1 or -1, got {branch!r}")
        u, v = _plane_frame(c, rotation, normal)
        self._center, self._a, self._b, self._rotation = c, a, b, rotation
        self._branch = int(branch)
        super().__init__(np.column_stack([branch * a * u, b * v, c]), _HYPERBOLIC, start, end,
                         extrapolate=extrapolate)

    center = property(lambda self: self._center, doc="The centre (where the asymptotes meet).")
    a = property(lambda self: self._a, doc="Semi-axis a along the transverse axis.")
    b = property(lambda self: self._b, doc="Semi-axis b along the conjugate axis.")
    rotation = property(lambda self: self._rotation, doc="Angle of the transverse axis.")
    branch = property(lambda self: self._branch, doc="Which branch: +1 or -1.")




# -- the conic through five points ---------------------------------------------------

@dataclass(frozen=True)
class Conic:
    """A x² + B xy + C y² + D x + E y + F = 0 (unit coefficient vector), its ``kind`` and
    parametric ``curves`` through the points (one ellipse or parabola; one hyperbola branch
    per branch that holds given points).

    Parameters
    ----------
    coefficients : ndarray, shape (6,)
    kind : {"ellipse", "parabola", "hyperbola"}
    curves : tuple of AnalyticCurve

    Examples
    --------
    >>> import splinelab as sl
    >>> con = sl.analytic.conic_through_points([(1, 0), (0, 1), (-1, 0), (0, -1), (0.6, 0.8)])
    >>> con.kind, abs(float(con([(0.8, -0.6)])[0])) < 1e-12
    ('ellipse', True)
    """

    coefficients: np.ndarray
    kind: str
    curves: tuple[Any, ...]

    @property
    def curve(self) -> AnalyticCurve:
        """The first (for a hyperbola: the only fitted) branch."""
        return self.curves[0]

    def __call__(self, points: Any) -> np.ndarray:
        """The implicit polynomial's value at each point (zero on the conic)."""
        p = as_points(points, "points", dim=2)
        return _conic_rows(p) @ self.coefficients


def _conic_rows(p: Any) -> Any:
    x, y = p[:, 0], p[:, 1]
    return np.column_stack([x * x, x * y, y * y, x, y, np.ones_like(x)])


def conic_through_points(points: ArrayLike, *, tol: float = 1e-9) -> Conic:
    """The conic through five 2-D points, from the null space of the 5x6 system
    [x², xy, y², x, y, 1]·(A..F) = 0 (last right singular vector of np.linalg.svd).

    Unlike [CAD] (Eq. 2.25 with a = 1, which fails for conics without an x² term, such
    as x = y²) no coefficient is fixed. Classified by B² - 4AC: < 0 ellipse, 0 parabola,
    > 0 hyperbola. Raises ValueError when the points are repeated or when three are
    collinear (the conic is then a degenerate line pair) or four are (no unique conic).
    Work is done in centred, scaled coordinates for conditioning.

    Parameters
    ----------
    points : array_like, shape (5, 2)
    tol : float
        Threshold on the determinant and the discriminant (relative, in scaled coordinates).

    Returns
    -------
    Conic

    Raises
    ------
    ValueError
        For repeated points, three or four collinear points, or a conic without real points.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.analytic.conic_through_points([(0, 0), (1, 1), (1, -1), (4, 2), (4, -2)]).kind
    'parabola'
    """
    p = as_points(points, "points", dim=2)
    if p.shape[0] != 5:
        raise ValueError(f"points must be exactly 5 points in 2-D, got {p.shape[0]}")
    mean = p.mean(axis=0)
    scale = np.sqrt(np.mean(np.sum((p - mean) ** 2, axis=1)))
    q = (p - mean) / scale if scale > 0 else p - mean
    gaps = np.linalg.norm(q[:, None] - q[None], axis=-1) + np.eye(5)
    if gaps.min() < 1e-9:
        i, j = np.unravel_index(np.argmin(gaps), gaps.shape)
        raise ValueError(f"points[{i}] and points[{j}] coincide; a conic needs 5 distinct points")
    _, sing, vt = np.linalg.svd(_conic_rows(q))  # full_matrices: vt is 6x6
    if sing[-1] < 1e-10 * sing[0]:
        raise ValueError("points do not determine a unique conic (four of them are collinear)")
    h = vt[-1]
    m3 = np.array([[h[0], h[1] / 2, h[3] / 2], [h[1] / 2, h[2], h[4] / 2],
                   [h[3] / 2, h[4] / 2, h[5]]])
    if abs(np.linalg.det(m3)) < tol:
        raise ValueError(
            "points: three of them are collinear, so the conic through them is a degenerate "
            "pair of lines"
        )
    disc = h[1] ** 2 - 4 * h[0] * h[2]
    kind = "parabola" if abs(disc) < tol else ("ellipse" if disc < 0 else "hyperbola")
    curves = {"ellipse": _ellipse_of, "parabola": _parabola_of, "hyperbola": _hyperbolas_of}[
        kind](h, q, mean, scale)
    # back to the original coordinates: q = (p - mean)/scale, so M_p = Tᵀ M_q T
    t = np.array([[1 / scale, 0, -mean[0] / scale], [0, 1 / scale, -mean[1] / scale], [0, 0, 1]])
    mp = t.T @ m3 @ t
    coeffs = np.array([mp[0, 0], 2 * mp[0, 1], mp[1, 1], 2 * mp[0, 2], 2 * mp[1, 2], mp[2, 2]])
    coeffs /= np.linalg.norm(coeffs)
    coeffs.setflags(write=False)
    return Conic(coeffs, kind, tuple(curves))



def _centre_and_axes(h: Any) -> Any:
    """Centre, value there, eigenvalues/vectors of the quadratic part (central conics)."""
    quad = np.array([[h[0], h[1] / 2], [h[1] / 2, h[2]]])
    centre = np.linalg.solve(2 * quad, -h[3:5])
    f0 = h[5] + 0.5 * h[3:5] @ centre
    w, vec = np.linalg.eigh(quad)
    return centre, f0, w, vec


def _ellipse_of(h: Any, q: Any, mean: Any, scale: Any) -> Any:
    centre, f0, w, vec = _centre_and_axes(h)
    if np.any(-f0 / w <= 0):
        raise ValueError("points: the conic has no real points")  # pragma: no cover
    a, b = np.sqrt(-f0 / w)
    rotation = float(np.arctan2(vec[1, 0], vec[0, 0]))
    return [Ellipse(mean + scale * centre, scale * a, scale * b, rotation)]


def _hyperbolas_of(h: Any, q: Any, mean: Any, scale: Any) -> Any:
    centre, f0, w, vec = _centre_and_axes(h)
    i = int(np.argmax(-f0 / w))  # the transverse axis: -f0/w_i > 0
    a, b = np.sqrt(-f0 / w[i]), np.sqrt(f0 / w[1 - i])
    u = vec[:, i]
    rotation = float(np.arctan2(u[1], u[0]))
    v = np.array([-u[1], u[0]])
    rel = q - centre
    xs, ys = rel @ u, rel @ v
    curves = []
    for branch in (1, -1):
        on = np.sign(xs) == branch
        if on.any():
            ts = np.arcsinh(ys[on] / b)
            lo, hi = _pad(ts.min(), ts.max())
            curves.append(Hyperbola(mean + scale * centre, scale * a, scale * b, rotation,
                                    lo, hi, branch=branch))
    return curves


def _parabola_of(h: Any, q: Any, mean: Any, scale: Any) -> Any:
    quad = np.array([[h[0], h[1] / 2], [h[1] / 2, h[2]]])
    w, vec = np.linalg.eigh(quad)
    i = int(np.argmin(np.abs(w)))
    u, v, wj = vec[:, i], vec[:, 1 - i], w[1 - i]
    d1, e1 = h[3:5] @ u, h[3:5] @ v  # linear terms in the (u, v) frame
    # wj y² + d1 x + e1 y + F = 0  ->  x - x0 = -(wj/d1)(y - y0)² = (y - y0)²/(4a)
    y0 = -e1 / (2 * wj)
    x0 = -(h[5] - e1 ** 2 / (4 * wj)) / d1
    a = -d1 / (4 * wj)
    vertex = x0 * u + y0 * v
    if a < 0:
        u, a = -u, -a
    rotation = float(np.arctan2(u[1], u[0]))
    v = np.array([-u[1], u[0]])
    ts = (q - vertex) @ v / (2 * a)
    lo, hi = _pad(ts.min(), ts.max())
    return [Parabola(mean + scale * vertex, scale * a, rotation, lo, hi)]


def _pad(lo: Any, hi: Any, minimum: Any = 1.0) -> Any:
    """Widen [lo, hi] symmetrically to at least ``minimum`` (a branch may hold one point)."""
    if hi - lo >= minimum:
        return float(lo), float(hi)
    mid = 0.5 * (lo + hi)
    return mid - minimum / 2, mid + minimum / 2
