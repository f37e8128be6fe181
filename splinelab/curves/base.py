"""The `Curve` base class: evaluation contract, domain checks and differential geometry,
and the generic curves any curve can become (`Reparametrized`, `HomogeneousImage`,
`RationalCurve`), which the base's default `_trim` and `_transform` return.

A subclass implements ``_evaluate(t)`` for a validated 1-D float array ``t`` (returning
shape (m, dim)) and ``_derivative()`` returning the first-derivative curve, and calls
``Curve.__init__(self, domain, dim, extrapolate=...)``. Everything else (scalar/array
handling, domain checks, tangents, curvature, sampling) is shared here. Operations build
their results with ``Family._trusted(...)`` (no re-validation of data already valid).
"""

from __future__ import annotations

from math import comb
from typing import Any, TypeVar

import numpy as np
from numpy.typing import ArrayLike

from .. import geometry
from .._validate import (
    as_flag,
    as_homogeneous_matrix,
    as_instance,
    as_int,
    as_parameters,
    check_in_domain,
    check_output_size,
)
from . import _measure
from ._pieces import flatten_curve
from .homogeneous import project

_C = TypeVar("_C", bound="Curve")

MAX_DERIVATIVE_ORDER = 64  # beyond the degree of any polynomial curve worth differentiating


class Curve:
    """A parametric curve Q(t) in R^dim over a closed parameter domain [a, b].

    ``curve(t)`` takes a scalar (returns shape (dim,)) or a 1-D array of m values
    (returns (m, dim)). Parameters outside the domain raise ValueError unless the
    curve was built with ``extrapolate=True``; NaN parameters always raise.

    Parameters
    ----------
    domain : (float, float)
        The parameter interval (a, b).
    dim : int
        Number of coordinates.
    extrapolate : bool, optional

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> class Parabola(sl.Curve):
    ...     def __init__(self):
    ...         super().__init__((-1.0, 1.0), 2)
    ...     def _evaluate(self, t):
    ...         return np.column_stack([t, t * t])
    >>> q = Parabola()
    >>> q(0.5).tolist(), q.domain
    ([0.5, 0.25], (-1.0, 1.0))
    """

    _domain: tuple[float, float] = (0.0, 1.0)
    _dim: int = 1
    _extrapolate: bool = False

    def __init__(self, domain: Any = (0.0, 1.0), dim: int = 1, *,
                 extrapolate: bool = False) -> None:
        """Base setup shared by every family: the parameter ``domain`` (a, b), the number
        of coordinates ``dim`` and the ``extrapolate`` flag (all fixed for the curve's life)."""
        self._domain = (float(domain[0]), float(domain[1]))
        self._dim = int(dim)
        self._extrapolate = as_flag(extrapolate)

    @classmethod
    def _trusted(cls: type[_C], *data: Any, extrapolate: bool = False) -> _C:
        """A curve of this family from defining data that is already valid (the result of
        an operation on a valid curve): ``cls._setup(*data)`` without the constructor's
        checks. Families that support it implement ``_setup``."""
        curve: Any = cls.__new__(cls)
        curve._setup(*data, extrapolate=extrapolate)
        return curve

    @property
    def extrapolate(self) -> bool:
        """Whether parameters outside the domain are accepted (fixed at construction)."""
        return self._extrapolate

    # -- contract for subclasses -------------------------------------------------
    def _evaluate(self, t: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def _derivative(self) -> Curve:  # pragma: no cover - abstract
        raise NotImplementedError(f"{type(self).__name__} does not provide derivatives")

    def _bezier_pieces(self) -> Any:
        """The curve as consecutive Bézier-form pieces (`_pieces.Pieces`: coefficients,
        breaks, rational), or None for families without an exact Bézier form. Flattening
        and intersection use it for exact convex hulls."""
        return None

    # -- public API ---------------------------------------------------------------
    @property
    def domain(self) -> tuple[float, float]:
        """The parameter interval (a, b) on which the curve is defined."""
        return self._domain

    @property
    def dim(self) -> int:
        """Number of coordinates of each point."""
        return self._dim

    def __call__(self, t: Any) -> Any:
        arr, scalar = self._parameters(t)
        out = self._evaluate(arr)
        return out[0] if scalar else out

    def _parameters(self, t: Any) -> tuple[np.ndarray, bool]:
        """(parameters as a 1-D array, whether t was a scalar), checked against the domain
        (unless extrapolating): the argument check of every evaluation."""
        arr, scalar = as_parameters(t)
        check_in_domain(arr, self._domain, extrapolate=self.extrapolate)
        return arr, scalar

    def derivative(self, nu: int = 1) -> Curve:
        """The curve of the ``nu``-th derivative d^nu Q / dt^nu (nu = 0 returns self).

        A polynomial curve differentiated past its degree is the zero curve, which is its
        own derivative, so any larger ``nu`` returns at once. Other curves allow orders up
        to `MAX_DERIVATIVE_ORDER`.

        Parameters
        ----------
        nu : int
            The order, nu >= 0.

        Returns
        -------
        Curve
            A curve of the same family where one exists (Bézier, B-spline, power form).

        Raises
        ------
        TypeError
            If ``nu`` is not an integer.
        ValueError
            If ``nu`` is negative or larger than `MAX_DERIVATIVE_ORDER` for a curve that never
            becomes zero.

        Examples
        --------
        >>> import splinelab as sl
        >>> q = sl.Bezier([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
        >>> q.derivative()(0.0).tolist(), q.derivative(2).control_points.tolist()
        ([2.0, 4.0], [[0.0, -8.0]])
        """
        nu = as_int(nu, "nu", minimum=0)
        curve = self
        for k in range(nu):
            nxt = curve._derivative()
            if nxt is curve:  # the zero curve: every further derivative is itself
                return curve
            if k == MAX_DERIVATIVE_ORDER:
                raise ValueError(f"nu must be at most {MAX_DERIVATIVE_ORDER} for a "
                                 f"{type(self).__name__}, got {nu}")
            curve = nxt
        return curve

    def speed(self, t: ArrayLike) -> float:
        """|Q'(t)|, the length of the tangent vector.

        Parameters
        ----------
        t : float or array_like
            Parameters in the domain.

        Returns
        -------
        float or ndarray, shape (m,)

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.Bezier([[0.0, 0.0], [3.0, 4.0]]).speed(0.5).item()
        5.0
        """
        return np.linalg.norm(self.derivative(1)(t), axis=-1)

    def tangent(self, t: ArrayLike) -> np.ndarray:
        """Unit tangent T = Q'(t) / |Q'(t)|.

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
            Where Q'(t) = 0 (the unit tangent is undefined there).

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.Bezier([[0.0, 0.0], [3.0, 4.0]]).tangent(0.5).tolist()
        [0.6, 0.8]
        """
        d = np.asarray(self.derivative(1)(t))
        norm = np.linalg.norm(d, axis=-1, keepdims=True)
        if np.any(norm == 0):
            raise ValueError(
                "t: the tangent vector vanishes there, so the unit tangent is undefined"
            )
        return d / norm

    def curvature(self, t: ArrayLike) -> float:
        """Curvature kappa = |Q'' - (Q''·T)T| / |Q'|^2, the length of the curvature vector dT/ds.

        Valid in any dimension (equal to |Q' x Q''| / |Q'|^3 in 2D and 3D and as accurate:
        absolute error ~ eps·|Q''|/|Q'|^2, where the Lagrange form
        sqrt(|Q'|^2 |Q''|^2 - (Q'·Q'')^2) / |Q'|^3 loses half the digits).

        Parameters
        ----------
        t : float or array_like
            Parameters in the domain.

        Returns
        -------
        float or ndarray, shape (m,)

        Raises
        ------
        ValueError
            Where Q' = 0.

        Examples
        --------
        >>> import splinelab as sl
        >>> round(sl.NURBS.circle((0, 0), 2.0).curvature(0.3).item(), 12)    # 1 / radius
        0.5
        """
        d1 = np.asarray(self.derivative(1)(t))
        d2 = np.asarray(self.derivative(2)(t))
        if np.any(np.sum(d1 * d1, axis=-1) == 0):
            raise ValueError("t: the tangent vector vanishes there, so curvature is undefined")
        return np.linalg.norm(geometry.curvature_vector_from(d1, d2), axis=-1)

    def signed_curvature(self, t: ArrayLike) -> np.ndarray | float:
        """2D signed curvature (x'y'' - y'x'') / |Q'|^3, positive where the curve turns left
        (`splinelab.geometry.signed_curvature`).

        Parameters
        ----------
        t : float or array_like
            Parameters in the domain.

        Returns
        -------
        float or ndarray, shape (m,)

        Examples
        --------
        >>> import splinelab as sl
        >>> round(sl.NURBS.circle((0, 0), 4.0).signed_curvature(0.1).item(), 12)  # counterclockwise
        0.25
        """
        return geometry.signed_curvature(self, t)

    def frenet(self, t: ArrayLike) -> tuple[Any, ...]:
        """Frenet frame (T, N) in 2D or (T, N, B) in 3D (`splinelab.geometry.frenet`).

        Parameters
        ----------
        t : float or array_like
            Parameters in the domain.

        Returns
        -------
        tuple of ndarray
            Unit vectors, each shaped like ``curve(t)``.

        Examples
        --------
        >>> import splinelab as sl
        >>> tan, nor = sl.NURBS.circle((0, 0), 1.0).frenet(0.0)
        >>> tan.round(12).tolist(), nor.round(12).tolist()          # at (1, 0), turning left
        ([0.0, 1.0], [-1.0, 0.0])
        """
        return geometry.frenet(self, t)

    def torsion(self, t: ArrayLike) -> float:
        """3D torsion (Q' x Q'')·Q''' / |Q' x Q''|^2 (`splinelab.geometry.torsion`).

        Parameters
        ----------
        t : float or array_like
            Parameters in the domain.

        Returns
        -------
        float or ndarray, shape (m,)

        Examples
        --------
        >>> import splinelab as sl
        >>> planar = sl.Bezier([[0, 0, 0], [1, 2, 0], [3, 2, 0], [4, 0, 0]])
        >>> abs(planar.torsion(0.3).item())                          # a plane curve does not twist
        0.0
        """
        return geometry.torsion(self, t)

    def arc_length(self, t0: float | None = None, t1: float | None = None, *,
                   tol: float = 1e-12) -> float:
        """Length ∫_t0^t1 |Q'(t)| dt (default: the whole domain) by adaptive Gauss–Legendre.

        Parameters
        ----------
        t0, t1 : float, optional
            The parameter interval (default: the domain's ends).
        tol : float
            Relative tolerance of the quadrature.

        Returns
        -------
        float

        Examples
        --------
        >>> import numpy as np
        >>> import splinelab as sl
        >>> bool(np.isclose(sl.NURBS.circle((0, 0), 1.0).arc_length(), 2 * np.pi, atol=1e-12))
        True
        """
        return _measure.arc_length(self, t0, t1, tol=tol)

    def nearest(self, point: ArrayLike, *, n_samples: int | None = None) -> tuple[Any, ...]:
        """(t, Q(t), distance) of the point of the curve nearest to ``point`` (sampling, then
        Newton on (Q - p)·Q' = 0 from every local minimum; the ends included).

        Parameters
        ----------
        point : array_like, shape (dim,)
        n_samples : int, optional
            Samples of the first pass (default: enough for the curve's pieces).

        Returns
        -------
        (float, ndarray, float)
            The parameter, the point on the curve and the distance.

        Examples
        --------
        >>> import splinelab as sl
        >>> t, q, d = sl.Bezier([[0.0, 0.0], [2.0, 0.0]]).nearest([1.5, 1.0])
        >>> round(t, 12), q.round(12).tolist(), round(d, 12)
        (0.75, [1.5, 0.0], 1.0)
        """
        return _measure.nearest(self, point, n_samples=n_samples)

    def flatten(self, tol: float = 1e-3, *, min_depth: int = 3,
                max_depth: int = 24) -> np.ndarray:
        """Polyline vertices (k, dim) following the curve within ``tol``.

        Families with a Bézier form subdivide their Bézier pieces until each control
        polygon lies within ``tol`` of its chord (by the convex hull property the piece
        then does too; [COS426], Farin §4.2), all pieces at once. Any other curve is cut
        adaptively by parameter, accepting an interval (after ``min_depth`` halvings) when
        five interior samples lie within 3/4·tol of its chord: a sampled test, not a bound.

        Parameters
        ----------
        tol : float
            Positive distance tolerance.
        min_depth, max_depth : int
            Bounds on the number of halvings (``min_depth`` only for sampled curves).

        Returns
        -------
        ndarray, shape (k, dim)
            Polyline vertices from the start to the end of the curve.

        Raises
        ------
        TypeError
            If a bound is not an integer.
        ValueError
            If ``tol`` is not positive or a depth is out of range.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.Bezier([[0, 0], [1, 1], [2, 2]]).flatten(1e-6).tolist()   # straight: flat
        [[0.0, 0.0], [2.0, 2.0]]
        """
        return flatten_curve(self, tol, min_depth, max_depth)

    # -- operations with a generic default (families override with exact forms) ----------
    def _trim(self, t0: float, t1: float) -> Curve:
        """The piece over [t0, t1] on [0, 1] (validated parameters): a wrapper by default."""
        return Reparametrized(self, t0, t1)

    def transform(self, matrix: ArrayLike, translation: ArrayLike | None = None) -> Curve:
        """The curve mapped by x -> A x + b or by a homogeneous (dim+1)x(dim+1) matrix, applied
        to the defining data.

        Bézier, B-spline and power forms map exactly under affine maps; rational forms (and a
        B-spline, which becomes a NURBS) under projective maps too; a polynomial spline
        refuses a projective map; any other curve is wrapped exactly.

        Parameters
        ----------
        matrix : array_like, shape (dim, dim) or (dim + 1, dim + 1)
            A, or a homogeneous matrix (Foley–van Dam §5.6).
        translation : array_like, shape (dim,), optional
            b, only with a (dim, dim) matrix.

        Returns
        -------
        Curve

        Raises
        ------
        ValueError
            If the shapes do not match or the family has no image under the map.

        Examples
        --------
        >>> import splinelab as sl
        >>> moved = sl.Bezier([[0.0, 0.0], [1.0, 1.0]]).transform([[2, 0], [0, 2]], [1, 0])
        >>> moved.control_points.tolist()
        [[1.0, 0.0], [3.0, 2.0]]
        """
        h, affine = as_homogeneous_matrix(matrix, translation, self._dim)
        return self._transform(h, affine)

    def _transform(self, matrix: np.ndarray, affine: bool) -> Curve:
        """The image under the homogeneous (dim+1)x(dim+1) ``matrix``: by default the
        projection of the homogeneous image M [Q; 1], exact for any map."""
        return RationalCurve(HomogeneousImage(self, matrix))

    def parameters(self, n: int = 200) -> np.ndarray:
        """``n`` evenly spaced parameters covering the domain, ends included.

        Parameters
        ----------
        n : int
            At least 2.

        Returns
        -------
        ndarray, shape (n,)

        Raises
        ------
        ValueError
            If n < 2 or the result would not fit in memory.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.BSpline.uniform([[0], [1], [2], [3]], 2).parameters(3).tolist()
        [2.0, 3.0, 4.0]
        """
        n = as_int(n, "n", minimum=2)
        check_output_size(n, "n", "parameters")
        lo, hi = self._domain
        return np.linspace(lo, hi, n)

    def sample(self, n: int = 200) -> np.ndarray:
        """Points at ``n`` evenly spaced parameters over the domain.

        Parameters
        ----------
        n : int
            At least 2.

        Returns
        -------
        ndarray, shape (n, dim)

        Raises
        ------
        ValueError
            If n < 2 or the result would not fit in memory.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.Bezier([[0.0, 0.0], [2.0, 2.0]]).sample(3).tolist()
        [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]
        """
        return self(self.parameters(n))

    def __repr__(self) -> str:
        lo, hi = self._domain
        return f"<{type(self).__name__} dim={self._dim} domain=[{lo:g}, {hi:g}]>"


def check_curve(value: Any, name: str = "curve") -> Curve:
    """``value`` if it is a `Curve`, else TypeError naming ``name`` (every function that
    takes a curve argument checks it here)."""
    return as_instance(value, Curve, name, "splinelab Curve")


class Reparametrized(Curve):
    """factor · Q(t0 + (t1 - t0) s) on s in [0, 1], for any curve Q (generic trimming).

    Parameters
    ----------
    curve : Curve
        The curve Q.
    t0, t1 : float
        The parameters that s = 0 and s = 1 map to.
    factor : float
        A constant factor (the chain rule's (t1 - t0)^k for the k-th derivative).

    Examples
    --------
    >>> import splinelab as sl
    >>> from splinelab.ops import Reparametrized
    >>> half = Reparametrized(sl.Bezier([[0.0, 0.0], [2.0, 2.0]]), 0.5, 1.0)
    >>> half(0.0).tolist(), half.derivative()(0.0).tolist()
    ([1.0, 1.0], [1.0, 1.0])
    """

    def __init__(self, curve: Curve, t0: float, t1: float, factor: float = 1.0) -> None:
        self._curve, self._t0, self._t1, self._factor = curve, t0, t1, factor
        super().__init__((0.0, 1.0), curve.dim, extrapolate=curve.extrapolate)

    def _evaluate(self, s: Any) -> Any:
        out = self._curve._evaluate(self._t0 + (self._t1 - self._t0) * s)
        return out if self._factor == 1.0 else self._factor * out

    def _derivative(self) -> Any:
        # chain rule: d/ds Q(t0 + Δ s) = Δ Q'(t0 + Δ s)
        return Reparametrized(self._curve.derivative(), self._t0, self._t1,
                              self._factor * (self._t1 - self._t0))


class HomogeneousImage(Curve):
    """H(t) = M [Q(t); c] (dim + 1 coordinates) of any curve Q; H' = M [Q'(t); 0]. Its
    projection (a `RationalCurve`) is the exact image of Q under the projective map M."""

    def __init__(self, curve: Curve, matrix: np.ndarray, constant: float = 1.0) -> None:
        self._curve, self._m, self._c = curve, matrix, constant
        super().__init__(curve.domain, matrix.shape[0], extrapolate=curve.extrapolate)

    def _evaluate(self, t: Any) -> Any:
        return self._curve._evaluate(t) @ self._m[:, :-1].T + self._c * self._m[:, -1]

    def _derivative(self) -> Any:
        return HomogeneousImage(self._curve.derivative(), self._m, 0.0)


class RationalCurve(Curve):
    """C(t) = A(t) / w(t) for a polynomial curve H = (A, w) of dimension dim + 1.

    Its derivatives follow from differentiating A = w·C with Leibniz's rule (The NURBS
    Book eq. 4.8): C^(k) = (A^(k) - sum_{i=1..k} binom(k, i) w^(i) C^(k-i)) / w.
    ``order`` > 0 makes this the ``order``-th derivative of that rational curve.

    Parameters
    ----------
    homogeneous : Curve
        The polynomial curve H = (w·C, w), at least 2 coordinates.
    order : int
        Which derivative of C this curve is (0: C itself).

    Raises
    ------
    ValueError
        If ``homogeneous`` has fewer than 2 coordinates.

    Examples
    --------
    >>> import splinelab as sl
    >>> h = sl.Bezier([[1.0, 0.0, 1.0], [1.0, 1.0, 1.0], [0.0, 2.0, 2.0]])
    >>> c = RationalCurve(h)
    >>> c(1.0).tolist(), c.weight(1.0).item()
    ([0.0, 1.0], 2.0)
    """

    # polynomial family -> its rational family (NURBS for BSpline, RationalBezier for
    # Bezier), filled by ``class Family(RationalCurve, polynomial=...)``
    _families: dict[type, type[RationalCurve]] = {}

    def __init_subclass__(cls, polynomial: type | None = None, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if polynomial is not None:
            RationalCurve._families[polynomial] = cls

    @classmethod
    def _from_homogeneous_curve(cls, homogeneous: Any) -> RationalCurve:
        """The family's curve projecting a valid homogeneous curve (trusted)."""
        return cls(homogeneous)

    @classmethod
    def _projection(cls, homogeneous: Curve) -> tuple[Any, np.ndarray, np.ndarray]:
        """A bare curve of ``cls`` over a valid homogeneous curve (w P, w), with its
        projected control points P (read-only) and weights w: the common part of the
        families' trusted constructors."""
        curve = cls.__new__(cls)
        RationalCurve.__init__(curve, homogeneous)
        hp = homogeneous.control_points  # type: ignore[attr-defined]
        points = project(hp)
        points.setflags(write=False)
        return curve, points, hp[:, -1]

    def _like(self, homogeneous: Curve) -> Any:
        """The curve of this family projecting ``homogeneous`` (trusted)."""
        return type(self)._from_homogeneous_curve(homogeneous)

    def _split_homogeneous(self, t: Any) -> tuple[Any, Any]:
        """`split` of a family with a Bézier form: split (w P, w), project both pieces."""
        h: Any = self._h
        left, right = h.split() if t is None else h.split(t)
        return self._like(left), self._like(right)

    def _projected_bezier(self) -> list[Any]:
        """`to_bezier` of a family with a Bézier form: the Bézier pieces of (w P, w),
        each projected (a `RationalBezier`)."""
        h: Any = self._h
        return [RationalCurve.of(piece) for piece in h.to_bezier()]

    @staticmethod
    def of(homogeneous: Curve) -> RationalCurve:
        """The projection of ``homogeneous`` (positive weights), as a curve of the
        rational family of its polynomial family (a `NURBS` for a `BSpline`, a
        `RationalBezier` for a `Bezier`) or a generic `RationalCurve`.

        Parameters
        ----------
        homogeneous : Curve
            The polynomial curve (w·C, w).

        Returns
        -------
        RationalCurve

        Examples
        --------
        >>> import splinelab as sl
        >>> h = sl.Bezier([[1.0, 0.0, 1.0], [1.0, 1.0, 1.0], [0.0, 2.0, 2.0]])
        >>> type(RationalCurve.of(h)).__name__
        'RationalBezier'
        """
        family = RationalCurve._families.get(type(homogeneous))
        if family is None:
            return RationalCurve(homogeneous)
        return family._from_homogeneous_curve(homogeneous)

    def __init__(self, homogeneous: Curve, order: int = 0) -> None:
        if homogeneous.dim < 2:
            raise ValueError("homogeneous curve must have at least 2 coordinates "
                             "(point and weight)")
        self._h = homogeneous
        self._order = order
        Curve.__init__(self, homogeneous.domain, homogeneous.dim - 1,
                       extrapolate=homogeneous.extrapolate)

    @property
    def homogeneous(self) -> Curve:
        """The polynomial curve (w·C, w) one dimension up."""
        return self._h

    def _weights_at(self, t: np.ndarray) -> np.ndarray:
        h = self._h._evaluate(t)
        if np.any(h[:, -1] == 0):  # only possible when extrapolating: w > 0 on the domain
            bad = float(t[np.argmax(h[:, -1] == 0)])
            raise ValueError(f"t={bad!r}: the weight function vanishes there (a pole of the "
                             "rational curve outside its domain)")
        return h

    def _derivatives(self, t: np.ndarray, k: int) -> list[np.ndarray]:
        hs = [self._weights_at(t)]
        d = self._h
        for _ in range(k):
            d = d._derivative()
            hs.append(d._evaluate(t))
        w = [h[:, -1:] for h in hs]
        out: list[np.ndarray] = []
        for j in range(k + 1):
            acc = hs[j][:, :-1].copy()
            for i in range(1, j + 1):
                acc -= comb(j, i) * w[i] * out[j - i]
            out.append(acc / w[0])
        return out

    def _evaluate(self, t: Any) -> Any:
        if self._order == 0:
            return project(self._weights_at(t))
        return self._derivatives(t, self._order)[-1]

    def _derivative(self) -> Any:
        return RationalCurve(self._h, self._order + 1)

    def _bezier_pieces(self) -> Any:
        """The homogeneous curve's Bézier pieces, flagged rational (projected hulls)."""
        form = self._h._bezier_pieces() if self._order == 0 else None
        return None if form is None else form._replace(rational=True)

    def weight(self, t: ArrayLike) -> np.ndarray:
        """The weight function w(t).

        Parameters
        ----------
        t : float or array_like
            Parameters in the domain.

        Returns
        -------
        ndarray
            w(t), shape () for a scalar t, else (m,).

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.NURBS.circle((0, 0), 1.0).weight(0.125).round(12).item()   # mid quarter
        0.853553390593
        """
        return self._h(t)[..., -1]
