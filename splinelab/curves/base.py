"""The `Curve` base class: evaluation contract, domain checks and differential geometry.

A subclass implements ``_evaluate(t)`` for a validated 1-D float array ``t`` (returning
shape (m, dim)) and ``_derivative()`` returning the first-derivative curve, and calls
``Curve.__init__(self, domain, dim, extrapolate=...)``. Everything else (scalar/array
handling, domain checks, tangents, curvature, sampling) is shared here.
"""

from __future__ import annotations

import numpy as np

from .. import geometry
from .._validate import (
    as_flag,
    as_homogeneous_matrix,
    as_int,
    as_parameters,
    check_in_domain,
    check_output_size,
)
from . import _measure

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

    def __init__(self, domain=(0.0, 1.0), dim: int = 1, *, extrapolate: bool = False):
        """Base setup shared by every family: the parameter ``domain`` (a, b), the number
        of coordinates ``dim`` and the ``extrapolate`` flag (all fixed for the curve's life)."""
        self._domain = (float(domain[0]), float(domain[1]))
        self._dim = int(dim)
        self._extrapolate = as_flag(extrapolate)

    @property
    def extrapolate(self) -> bool:
        """Whether parameters outside the domain are accepted (fixed at construction)."""
        return self._extrapolate

    # -- contract for subclasses -------------------------------------------------
    def _evaluate(self, t: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def _derivative(self) -> Curve:  # pragma: no cover - abstract
        raise NotImplementedError(f"{type(self).__name__} does not provide derivatives")

    def _bezier_pieces(self):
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

    def __call__(self, t):
        arr, scalar = as_parameters(t)
        check_in_domain(arr, self._domain, extrapolate=self.extrapolate)
        out = self._evaluate(arr)
        return out[0] if scalar else out

    def derivative(self, nu: int = 1) -> Curve:
        """The curve of the ``nu``-th derivative d^nu Q / dt^nu (nu = 0 returns self).

        A polynomial curve differentiated past its degree is the zero curve, which is its
        own derivative, so any larger ``nu`` returns at once. Other curves allow orders up
        to `MAX_DERIVATIVE_ORDER`.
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

    def speed(self, t):
        """|Q'(t)|, the length of the tangent vector."""
        return np.linalg.norm(self.derivative(1)(t), axis=-1)

    def tangent(self, t):
        """Unit tangent Q'(t) / |Q'(t)|; raises ValueError where Q'(t) = 0."""
        d = np.asarray(self.derivative(1)(t))
        norm = np.linalg.norm(d, axis=-1, keepdims=True)
        if np.any(norm == 0):
            raise ValueError(
                "t: the tangent vector vanishes there, so the unit tangent is undefined"
            )
        return d / norm

    def curvature(self, t):
        """Curvature kappa = |Q'' - (Q''·T)T| / |Q'|^2, the length of the curvature vector
        dT/ds, in any dimension (equal to |Q' x Q''| / |Q'|^3 in 2D and 3D and as accurate:
        absolute error ~ eps·|Q''|/|Q'|^2, where the Lagrange form
        sqrt(|Q'|^2 |Q''|^2 - (Q'·Q'')^2) / |Q'|^3 loses half the digits).

        Raises ValueError where Q' = 0.
        """
        d1 = np.asarray(self.derivative(1)(t))
        d2 = np.asarray(self.derivative(2)(t))
        if np.any(np.sum(d1 * d1, axis=-1) == 0):
            raise ValueError("t: the tangent vector vanishes there, so curvature is undefined")
        return np.linalg.norm(geometry.curvature_vector_from(d1, d2), axis=-1)

    def signed_curvature(self, t):
        """2D signed curvature (x'y'' - y'x'') / |Q'|^3; see `splinelab.geometry`."""
        return geometry.signed_curvature(self, t)

    def frenet(self, t):
        """Frenet frame (T, N) in 2D or (T, N, B) in 3D; see `splinelab.geometry.frenet`."""
        return geometry.frenet(self, t)

    def torsion(self, t):
        """3D torsion (Q' x Q'')·Q''' / |Q' x Q''|^2; see `splinelab.geometry`."""
        return geometry.torsion(self, t)

    def arc_length(self, t0=None, t1=None, *, tol: float = 1e-12) -> float:
        """Length ∫_t0^t1 |Q'(t)| dt (default: the whole domain) by adaptive Gauss–Legendre."""
        return _measure.arc_length(self, t0, t1, tol=tol)

    def nearest(self, point, *, n_samples: int | None = None):
        """(t, Q(t), distance) of the point of the curve nearest to ``point`` (sampling, then
        Newton on (Q - p)·Q' = 0 from every local minimum; the ends included)."""
        return _measure.nearest(self, point, n_samples=n_samples)

    # -- operations with a generic default (families override with exact forms) ----------
    def _trim(self, t0: float, t1: float) -> Curve:
        """The piece over [t0, t1] on [0, 1] (validated parameters): a wrapper by default."""
        from .reparametrized import Reparametrized  # subclasses of Curve: imported on use

        return Reparametrized(self, t0, t1)

    def transform(self, matrix, translation=None) -> Curve:
        """The curve mapped by x -> A x + b (``matrix`` A of shape (dim, dim), optional
        ``translation`` b) or by a homogeneous (dim+1)x(dim+1) ``matrix``, applied to the
        defining data. Bézier, B-spline and power forms map exactly under affine maps;
        rational forms (and a B-spline, which becomes a NURBS) under projective maps too;
        a polynomial spline refuses a projective map; any other curve is wrapped exactly.
        """
        h, affine = as_homogeneous_matrix(matrix, translation, self._dim)
        return self._transform(h, affine)

    def _transform(self, matrix: np.ndarray, affine: bool) -> Curve:
        """The image under the homogeneous (dim+1)x(dim+1) ``matrix``: by default the
        projection of the homogeneous image M [Q; 1], exact for any map."""
        from .homogeneous import HomogeneousImage, RationalCurve  # subclasses of Curve

        return RationalCurve(HomogeneousImage(self, matrix))

    def parameters(self, n: int = 200) -> np.ndarray:
        """``n`` evenly spaced parameters covering the domain, ends included."""
        n = as_int(n, "n", minimum=2)
        check_output_size(n, "n", "parameters")
        lo, hi = self._domain
        return np.linspace(lo, hi, n)

    def sample(self, n: int = 200) -> np.ndarray:
        """Points at ``n`` evenly spaced parameters over the domain, shape (n, dim)."""
        return self(self.parameters(n))

    def __repr__(self) -> str:
        lo, hi = self._domain
        return f"<{type(self).__name__} dim={self._dim} domain=[{lo:g}, {hi:g}]>"
