"""Tensor-product patches: Q(u, v) = sum_i sum_j A_i(u) B_j(v) P_ij.

One class, `TensorPatch`, does the tensor-product arithmetic for any pair of curve
bases given as "basis value" functions; the families differ only in those functions:

* `BezierPatch`: Bernstein in both directions, any degrees (Q = U·M_u·P·M_vᵀ·Vᵀ).
* `BSplinePatch`: B-spline bases on two knot vectors, any degrees.
* `NURBSPatch`: a BSplinePatch in homogeneous coordinates, projected.
* `BicubicPatch`: the matrix form U·M·P·Mᵀ·Vᵀ (Foley–van Dam §11.3) with any cubic basis
  matrix of `splinelab.basis` (Hermite, Bézier, B-spline, cardinal) on [0, 1]².

Every patch has ``degree_u`` and ``degree_v``; ``derivative(du, dv)`` of a polynomial patch
is the patch of the differenced net (so its control points, degrees and iso-curves are
those of the partial), of a NURBS patch a private partial surface.

A grid evaluation is two small matrix products, the last of which writes the output
array once: C = B_v·P (contracted over j), then Q = A_u·C.
"""

from __future__ import annotations

from math import comb, factorial
from typing import Any

import numpy as np

from .. import basis as _basis
from .._validate import _float_array, as_flag, as_int, as_knots, as_parameters, check_in_domain
from ..curves.bezier import Bezier
from ..curves.bspline import BSpline
from .base import Surface


def as_net(net: Any, name: str = "control_points", *, min_shape: Any = (1, 1)) -> Any:
    """A read-only float64 control net of shape (n_u, n_v, dim): non-numeric input raises
    TypeError and ragged input ValueError, as for curves (`_validate`)."""
    arr = _float_array(net, name, "a rectangular (n_u, n_v, dim) array of numbers")
    if arr.ndim != 3:
        raise ValueError(f"{name} must have shape (n_u, n_v, dim), got shape {arr.shape}")
    if arr.shape[0] < min_shape[0] or arr.shape[1] < min_shape[1] or arr.shape[2] < 1:
        raise ValueError(f"{name} needs at least {min_shape[0]}x{min_shape[1]} points, "
                         f"got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains NaN or infinite values")
    arr.setflags(write=False)
    return arr


def _differenced(net: np.ndarray, axis: int, order: int) -> np.ndarray:
    """Bernstein coefficients of the order-th partial along ``axis`` of a Bézier net:
    n!/(n-k)! Δ^k P (Farin, "Curves and Surfaces for CAGD", §5.3); a single zero row past
    the degree."""
    n = net.shape[axis] - 1
    if order > n:
        shape = list(net.shape)
        shape[axis] = 1
        return np.zeros(shape)
    return np.diff(net, n=order, axis=axis) * (factorial(n) / factorial(n - order))


class TensorPatch(Surface):
    """Shared tensor-product evaluation; subclasses provide ``_basis_u(u)`` and
    ``_basis_v(v)``, the basis values of shape (m, n), and ``_derivative(du, dv)``, the
    patch of the partial (same family, differenced net).

    Parameters
    ----------
    net : ndarray, shape (n_u, n_v, dim)
        The control net.
    domain : ((float, float), (float, float))
        The parameter rectangle.
    extrapolate : bool, optional

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> g = np.array([[[i, j, (i - 1.5) * (j - 1.5) / 4] for j in range(4)] for i in range(4)])
    >>> isinstance(sl.surfaces.BicubicPatch(g), sl.surfaces.TensorPatch)
    True
    """

    def __init__(self, net: Any, domain: Any, *, extrapolate: bool = False) -> None:
        self._net = net
        self._domain = domain
        self._dim = net.shape[2]
        self._extrapolate = as_flag(extrapolate)

    @property
    def control_points(self) -> np.ndarray:
        """The control net P_ij, shape (n_u, n_v, dim), read-only."""
        return self._net

    @property
    def degree_u(self) -> int:
        """The degree along u."""
        return self._net.shape[0] - 1

    @property
    def degree_v(self) -> int:
        """The degree along v."""
        return self._net.shape[1] - 1

    def _partial_grid(self, u: Any, v: Any, du: Any, dv: Any) -> Any:
        if du or dv:
            return self._derivative(du, dv)._partial_grid(u, v, 0, 0)
        a = self._basis_u(u)  # (mu, nu)
        b = self._basis_v(v)  # (mv, nv)
        n_u, n_v, d = self._net.shape
        c = np.matmul(b, self._net).reshape(n_u, -1)  # (n_u, mv*d): contract j for each i
        out = np.empty((u.size, c.shape[1]))  # (mu, mv*d), written once
        # row blocks of ~192 KB: BLAS is slow on one big product with a tiny inner size
        step = max(1, 24576 // max(c.shape[1], 1))
        for s in range(0, u.size, step):
            np.matmul(a[s:s + step], c, out=out[s:s + step])
        return out.reshape(u.size, v.size, d)

    def _partial_points(self, u: Any, v: Any, du: Any, dv: Any) -> Any:
        if du or dv:
            return self._derivative(du, dv)._partial_points(u, v, 0, 0)
        return np.einsum("mi,ijd,mj->md", self._basis_u(u), self._net, self._basis_v(v),
                         optimize=True)

    def _basis_u(self, u: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def _basis_v(self, v: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def _row_weights(self, u0: Any, along_u: bool) -> Any:
        x, _ = as_parameters(u0, "u0" if along_u else "v0")
        rng = self._domain[0] if along_u else self._domain[1]
        check_in_domain(x, rng, "u0" if along_u else "v0", extrapolate=self.extrapolate)
        f = self._basis_u if along_u else self._basis_v
        return f(x[:1])[0]


class BezierPatch(TensorPatch):
    """Q(u, v) = sum_ij B_i,n(u) B_j,m(v) P_ij on [0, 1]² (degrees n = n_u - 1, m = n_v - 1;
    Farin ch. 16).

    Parameters
    ----------
    control_points : array_like, shape (n_u, n_v, dim)
    extrapolate : bool, optional

    Examples
    --------
    >>> import numpy as np
    >>> from splinelab.surfaces import BezierPatch
    >>> u, v = np.meshgrid(np.linspace(0, 1, 3), np.linspace(0, 1, 4), indexing="ij")
    >>> p = BezierPatch(np.stack([u, v, u * v], axis=-1))
    >>> p.degree_u, p.degree_v, p(0.5, 0.5).tolist()
    (2, 3, [0.5, 0.5, 0.25])
    >>> d = p.derivative(1, 0)             # the patch of the differenced net
    >>> d.degree_u, d(0.5, 0.5).tolist()
    (1, [1.0, 0.0, 0.5])
    """

    def __init__(self, control_points: Any, *, extrapolate: bool = False) -> None:
        net = as_net(control_points)
        super().__init__(net, ((0.0, 1.0), (0.0, 1.0)), extrapolate=extrapolate)

    def _basis_u(self, u: Any) -> Any:
        return _basis.bernstein(self._net.shape[0] - 1, u)

    def _basis_v(self, v: Any) -> Any:
        return _basis.bernstein(self._net.shape[1] - 1, v)

    def _derivative(self, du: Any, dv: Any) -> Any:
        """The Bézier patch of the partial: n!/(n-du)! m!/(m-dv)! Δ_u^du Δ_v^dv P."""
        net = _differenced(_differenced(self._net, 0, du), 1, dv)
        return BezierPatch(net, extrapolate=self.extrapolate)

    def iso_u(self, u0: Any) -> Any:
        """v -> Q(u0, v): a Bézier curve with control points sum_i B_i(u0) P_ij.

        Parameters
        ----------
        v0 : float
            A parameter in the domain.

        Returns
        -------
        Bezier

        Raises
        ------
        ValueError
            If the parameter is outside the domain.

        Examples
        --------
        >>> import numpy as np
        >>> from splinelab.surfaces import BezierPatch
        >>> u, v = np.meshgrid(np.linspace(0, 1, 3), np.linspace(0, 2, 3), indexing="ij")
        >>> patch = BezierPatch(np.stack([u, v, u * v], -1))
        >>> patch.iso_u(0.5)(0.5).tolist()
        [0.5, 1.0, 0.5]
        """
        w = self._row_weights(u0, True)
        return Bezier(np.tensordot(w, self._net, axes=(0, 0)))

    def iso_v(self, v0: float) -> Any:
        """u -> Q(u, v0): a Bézier curve with control points sum_j B_j(v0) P_ij.

        Parameters
        ----------
        v0 : float
            A parameter in the domain.

        Returns
        -------
        Bezier

        Raises
        ------
        ValueError
            If the parameter is outside the domain.

        Examples
        --------
        >>> import numpy as np
        >>> from splinelab.surfaces import BezierPatch
        >>> u, v = np.meshgrid(np.linspace(0, 1, 3), np.linspace(0, 2, 3), indexing="ij")
        >>> patch = BezierPatch(np.stack([u, v, u * v], -1))
        >>> patch.iso_v(1.0)(0.5).tolist()
        [0.5, 2.0, 1.0]
        """
        w = self._row_weights(v0, False)
        return Bezier(np.tensordot(self._net, w, axes=(1, 0)))

    def boundary(self) -> list[Any]:
        """The four boundary curves (u=0, u=1, v=0, v=1) as Bézier curves of the edge rows.

        Returns
        -------
        list of Bezier

        Examples
        --------
        >>> import numpy as np
        >>> from splinelab.surfaces import BezierPatch
        >>> u, v = np.meshgrid(np.linspace(0, 1, 3), np.linspace(0, 2, 3), indexing="ij")
        >>> patch = BezierPatch(np.stack([u, v, u * v], -1))
        >>> [c(1.0).tolist() for c in patch.boundary()]
        [[0.0, 2.0, 0.0], [1.0, 2.0, 2.0], [1.0, 0.0, 0.0], [1.0, 2.0, 2.0]]
        """
        p = self._net
        return [Bezier(p[0]), Bezier(p[-1]), Bezier(p[:, 0]), Bezier(p[:, -1])]


def _bspline_differenced(knots: Any, net: Any, degree: int, axis: Any, order: int) -> Any:
    """(knots, net, degree) of the order-th partial along ``axis`` of a B-spline net
    (The NURBS Book eq. 3.8 applied to every row)."""
    if order == 0:
        return knots, net, degree
    moved = np.moveaxis(net, axis, 0)
    flat = moved.reshape(moved.shape[0], -1)
    d: Any = BSpline(knots, flat, degree, extrapolate=True).derivative(order)
    cp = d.control_points.reshape((-1,) + moved.shape[1:])
    return d.knots, np.moveaxis(cp, 0, axis), d.degree


class BSplinePatch(TensorPatch):
    """Q(u, v) = sum_ij N_i,p(u) N_j,q(v) P_ij on full knot vectors in u and v.

    Parameters
    ----------
    knots_u, knots_v : array_like
        Full knot vectors (n_u + degree_u + 1 and n_v + degree_v + 1 knots).
    control_points : array_like, shape (n_u, n_v, dim)
    degree_u, degree_v : int
    extrapolate : bool, optional

    Raises
    ------
    TypeError
        If the net is not numeric.
    ValueError
        If the knots do not match the net and degrees, or the net is ragged or not finite.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> g = np.array([[[i, j, (i - 1.5) * (j - 1.5) / 4] for j in range(4)] for i in range(4)])
    >>> patch = sl.surfaces.BSplinePatch([0, 0, 0, 1, 1, 1], [0, 0, 1, 1], g[:3, :2], 2, 1)
    >>> patch(0.5, 0.5).tolist()
    [1.0, 0.5, 0.125]
    """

    def __init__(self, knots_u: Any, knots_v: Any, control_points: Any, degree_u: Any,
                 degree_v: Any, *,
                 extrapolate: bool = False) -> None:
        p = as_int(degree_u, "degree_u", minimum=0)
        q = as_int(degree_v, "degree_v", minimum=0)
        net = as_net(control_points, min_shape=(p + 1, q + 1))
        ku = as_knots(knots_u, p, "knots_u")
        kv = as_knots(knots_v, q, "knots_v")
        for k, n, deg, name in ((ku, net.shape[0], p, "knots_u"), (kv, net.shape[1], q, "knots_v")):
            if k.size != n + deg + 1:
                raise ValueError(f"{name} must have {n + deg + 1} entries "
                                 f"(n_ctrl + degree + 1), got {k.size}")
        self._knots = (ku, kv)
        self._degrees = (p, q)
        domain = ((float(ku[p]), float(ku[net.shape[0]])), (float(kv[q]), float(kv[net.shape[1]])))
        super().__init__(net, domain, extrapolate=extrapolate)

    @property
    def knots_u(self) -> Any:
        """The full knot vector along u, read-only."""
        return self._knots[0]

    @property
    def knots_v(self) -> Any:
        """The full knot vector along v, read-only."""
        return self._knots[1]

    @property
    def degree_u(self) -> Any:
        """The degree along u."""
        return self._degrees[0]

    @property
    def degree_v(self) -> Any:
        """The degree along v."""
        return self._degrees[1]

    def _basis_u(self, u: Any) -> Any:
        return _basis.bspline_basis(self._knots[0], self._degrees[0], u, extrapolate=True)

    def _basis_v(self, v: Any) -> Any:
        return _basis.bspline_basis(self._knots[1], self._degrees[1], v, extrapolate=True)

    def _derivative(self, du: Any, dv: Any) -> Any:
        """The B-spline patch of the partial: each row differenced as a B-spline curve."""
        ku, net, p = _bspline_differenced(self._knots[0], self._net, self._degrees[0], 0, du)
        kv, net, q = _bspline_differenced(self._knots[1], net, self._degrees[1], 1, dv)
        return BSplinePatch(ku, kv, net, p, q, extrapolate=self.extrapolate)

    def iso_u(self, u0: float) -> Any:
        """v -> Q(u0, v): a B-spline curve on knots_v.

        Parameters
        ----------
        u0 : float
            A parameter in the domain.

        Returns
        -------
        BSpline

        Raises
        ------
        ValueError
            If the parameter is outside the domain.

        Examples
        --------
        >>> import numpy as np
        >>> from splinelab.surfaces import BSplinePatch
        >>> u, v = np.meshgrid(np.linspace(0, 1, 3), np.linspace(0, 2, 3), indexing="ij")
        >>> kv = [0, 0, 0, 1, 1, 1]
        >>> patch = BSplinePatch(kv, kv, np.stack([u, v, u * v], -1), 2, 2)
        >>> patch.iso_u(0.5)(0.5).tolist()
        [0.5, 1.0, 0.5]
        """
        w = self._row_weights(u0, True)
        return BSpline(self._knots[1], np.tensordot(w, self._net, axes=(0, 0)), self._degrees[1])

    def iso_v(self, v0: float) -> Any:
        """u -> Q(u, v0): a B-spline curve on knots_u.

        Parameters
        ----------
        v0 : float
            A parameter in the domain.

        Returns
        -------
        BSpline

        Raises
        ------
        ValueError
            If the parameter is outside the domain.

        Examples
        --------
        >>> import numpy as np
        >>> from splinelab.surfaces import BSplinePatch
        >>> u, v = np.meshgrid(np.linspace(0, 1, 3), np.linspace(0, 2, 3), indexing="ij")
        >>> kv = [0, 0, 0, 1, 1, 1]
        >>> patch = BSplinePatch(kv, kv, np.stack([u, v, u * v], -1), 2, 2)
        >>> patch.iso_v(1.0)(0.5).tolist()
        [0.5, 2.0, 1.0]
        """
        w = self._row_weights(v0, False)
        return BSpline(self._knots[0], np.tensordot(self._net, w, axes=(1, 0)), self._degrees[0])


class BicubicPatch(TensorPatch):
    """Q(u, v) = U·M·G·Mᵀ·Vᵀ, U = [u³, u², u, 1], for a 4x4 geometry net G (Foley–van Dam
    §11.3).

    ``basis`` is a 4x4 cubic basis matrix (e.g. `splinelab.basis.HERMITE`, BEZIER,
    BSPLINE, `cardinal_matrix(τ)`) or its name. For Hermite, G holds corner points,
    u/v tangents and twist vectors in Foley–van Dam's arrangement.

    Parameters
    ----------
    geometry : array_like, shape (4, 4, dim)
        The geometry net G.
    basis : str or array_like, shape (4, 4)
        A basis name ("bezier", "hermite", "bspline", "catmull_rom") or matrix.
    extrapolate : bool, optional

    Raises
    ------
    ValueError
        For an unknown basis name or a net that is not 4 x 4.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> g = np.array([[[i, j, (i - 1.5) * (j - 1.5) / 4] for j in range(4)] for i in range(4)])
    >>> sl.surfaces.BicubicPatch(g)(0.5, 0.5).tolist()
    [1.5, 1.5, 0.0]
    """

    def __init__(self, geometry: Any, basis: Any = "bezier", *, extrapolate: bool = False) -> None:
        net = as_net(geometry, "geometry")
        if net.shape[:2] != (4, 4):
            raise ValueError(f"geometry must have shape (4, 4, dim), got {net.shape}")
        if isinstance(basis, str):
            names = {"hermite": _basis.HERMITE, "bezier": _basis.BEZIER,
                     "bspline": _basis.BSPLINE, "catmull_rom": _basis.CATMULL_ROM}
            if basis not in names:
                raise ValueError(f"basis must be one of {sorted(names)} or a 4x4 matrix, "
                                 f"got {basis!r}")
            m = names[basis]
        else:
            m = np.array(basis, dtype=float)
            if m.shape != (4, 4) or not np.all(np.isfinite(m)):
                raise ValueError(f"basis must be a finite 4x4 matrix, got shape {m.shape}")
        self._matrix = m
        super().__init__(net, ((0.0, 1.0), (0.0, 1.0)), extrapolate=extrapolate)

    @property
    def basis_matrix(self) -> Any:
        """The 4x4 cubic basis matrix M of Q(u, v) = U·M·G·Mᵀ·Vᵀ."""
        return self._matrix

    @property
    def geometry(self) -> Any:
        """The 4x4 geometry G (one row and column per constraint), shape (4, 4, dim)."""
        return self._net

    @property
    def degree_u(self) -> int:
        """The degree along u (3)."""
        return 3

    @property
    def degree_v(self) -> int:
        """The degree along v (3)."""
        return 3

    def _blend(self, t: Any) -> Any:
        return _basis.power_basis(3, t) @ self._matrix

    def _basis_u(self, u: Any) -> Any:
        return self._blend(u)

    def _basis_v(self, v: Any) -> Any:
        return self._blend(v)

    def _derivative(self, du: Any, dv: Any) -> Any:
        """The partial as a Bézier patch (of the Bézier form's differenced net)."""
        return self.to_bezier()._derivative(du, dv)

    def to_bezier(self) -> BezierPatch:
        """The same patch as a bicubic Bézier patch: G_B = C·G·Cᵀ with C = M_B⁻¹·M.

        Returns
        -------
        BezierPatch

        Examples
        --------
        >>> import numpy as np
        >>> import splinelab as sl
        >>> g = np.random.default_rng(0).normal(size=(4, 4, 3))
        >>> patch = sl.surfaces.BicubicPatch(g, "hermite")
        >>> bool(np.allclose(patch.to_bezier()(0.3, 0.6), patch(0.3, 0.6)))
        True
        """
        c = np.linalg.solve(_basis.BEZIER, self._matrix)
        return BezierPatch(np.einsum("ai,ijd,bj->abd", c, self._net, c),
                           extrapolate=self.extrapolate)


class NURBSPatch(Surface):
    """Rational tensor-product B-spline patch: a BSplinePatch of (w P, w), projected.

    Parameters
    ----------
    knots_u, knots_v, control_points, degree_u, degree_v
        As for `BSplinePatch`.
    weights : array_like, shape (n_u, n_v)
        Positive weights.
    extrapolate : bool, optional

    Raises
    ------
    ValueError
        If a weight is not positive and finite, or as for `BSplinePatch`.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> g = np.array([[[i, j, (i - 1.5) * (j - 1.5) / 4] for j in range(4)] for i in range(4)])
    >>> kw = ([0, 0, 0, 1, 1, 1], [0, 0, 1, 1])
    >>> unit = sl.surfaces.NURBSPatch(*kw, g[:3, :2], np.ones((3, 2)), 2, 1)
    >>> bool(np.allclose(unit(0.3, 0.7), sl.surfaces.BSplinePatch(*kw, g[:3, :2], 2, 1)(0.3, 0.7)))
    True
    """

    def __init__(self, knots_u: Any, knots_v: Any, control_points: Any, weights: Any,
                 degree_u: Any, degree_v: Any, *,
                 extrapolate: bool = False) -> None:
        net = as_net(control_points)
        w = np.array(weights, dtype=float)
        if w.shape != net.shape[:2]:
            raise ValueError(f"weights must have shape {net.shape[:2]}, got {w.shape}")
        if not np.all(np.isfinite(w)) or np.any(w <= 0):
            raise ValueError("weights must be finite and positive")
        w.setflags(write=False)
        h = np.concatenate([net * w[..., None], w[..., None]], axis=2)
        self._h = BSplinePatch(knots_u, knots_v, h, degree_u, degree_v, extrapolate=extrapolate)
        self._net, self._weights = net, w
        self._domain = self._h.domain
        self._dim = net.shape[2]
        self._extrapolate = as_flag(extrapolate)

    @property
    def control_points(self) -> Any:
        """The control net P_ij (not weighted), shape (n_u, n_v, dim), read-only."""
        return self._net

    @property
    def weights(self) -> Any:
        """The positive weights w_ij, shape (n_u, n_v), read-only."""
        return self._weights

    @property
    def homogeneous(self) -> BSplinePatch:
        """The B-spline patch of (w P, w) one dimension up."""
        return self._h

    @property
    def degree_u(self) -> int:
        """The degree along u."""
        return self._h.degree_u

    @property
    def degree_v(self) -> int:
        """The degree along v."""
        return self._h.degree_v

    @property
    def knots_u(self) -> Any:
        """The full knot vector along u, read-only."""
        return self._h.knots_u

    @property
    def knots_v(self) -> Any:
        """The full knot vector along v, read-only."""
        return self._h.knots_v

    def _all_partials(self, u: Any, v: Any, grid: Any, ku: Any, kv: Any) -> Any:
        """Partials S^(a,b) for a <= ku, b <= kv by Leibniz (The NURBS Book eq. 4.20)."""


        def ev(s: Any) -> Any:
            return s._evaluate_grid(u, v) if grid else s._evaluate_points(u, v)

        h = {(a, b): ev(self._h.derivative(a, b)) for a in range(ku + 1) for b in range(kv + 1)}
        w = {k: x[..., -1:] for k, x in h.items()}
        s: dict[tuple[int, int], Any] = {}
        for a in range(ku + 1):
            for b in range(kv + 1):
                acc = h[(a, b)][..., :-1].copy()
                for i in range(a + 1):
                    for j in range(b + 1):
                        if i == j == 0:
                            continue
                        acc -= comb(a, i) * comb(b, j) * w[(i, j)] * s[(a - i, b - j)]
                s[(a, b)] = acc / w[(0, 0)]
        return s[(ku, kv)]

    def _partial_grid(self, u: Any, v: Any, du: Any, dv: Any) -> Any:
        return self._all_partials(u, v, True, du, dv)

    def _partial_points(self, u: Any, v: Any, du: Any, dv: Any) -> Any:
        return self._all_partials(u, v, False, du, dv)

