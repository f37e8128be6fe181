"""Tensor-product patches: Q(u, v) = sum_i sum_j A_i(u) B_j(v) P_ij.

One class, `TensorPatch`, does the tensor-product arithmetic for any pair of curve
bases given as "basis value" functions; the families differ only in those functions:

* `BezierPatch`: Bernstein in both directions, any degrees (Q = U·M_u·P·M_vᵀ·Vᵀ).
* `BSplinePatch`: B-spline bases on two knot vectors, any degrees.
* `NURBSPatch`: a BSplinePatch in homogeneous coordinates, projected.
* `BicubicPatch`: the notes' matrix form U·M·P·Mᵀ·Vᵀ with any cubic basis matrix of
  `splinelab.basis` (Hermite, Bézier, B-spline, cardinal) on [0, 1]².

A grid evaluation is two small matrix products, the last of which writes the output
array once: C = B_v·P (contracted over j), then Q = A_u·C.
"""

from __future__ import annotations

from math import comb, factorial

import numpy as np

from .. import basis as _basis
from .._validate import as_flag, as_int, as_knots, as_parameters, check_in_domain
from .base import Surface


def as_net(net, name: str = "control_points", *, min_shape=(1, 1)):
    """A read-only float64 control net of shape (n_u, n_v, dim)."""
    try:
        arr = np.array(net, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a rectangular (n_u, n_v, dim) array of numbers") from exc
    if arr.ndim != 3:
        raise ValueError(f"{name} must have shape (n_u, n_v, dim), got shape {arr.shape}")
    if arr.shape[0] < min_shape[0] or arr.shape[1] < min_shape[1] or arr.shape[2] < 1:
        raise ValueError(f"{name} needs at least {min_shape[0]}x{min_shape[1]} points, "
                         f"got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains NaN or infinite values")
    arr.setflags(write=False)
    return arr


def _power_derivative_rows(matrix: np.ndarray, order: int) -> np.ndarray:
    m = matrix
    for _ in range(order):
        m = _basis.derivative_matrix(m)
    return m


class TensorPatch(Surface):
    """Shared tensor-product evaluation; subclasses provide ``_basis_u(u, nu)`` and
    ``_basis_v(v, nv)``: the nu-th derivative of every basis function, shape (m, n)."""

    def __init__(self, net, domain, *, extrapolate: bool = False):
        self._net = net
        self._domain = domain
        self._dim = net.shape[2]
        self.extrapolate = as_flag(extrapolate)

    @property
    def control_points(self) -> np.ndarray:
        return self._net

    def _evaluate_grid(self, u, v):
        a = self._basis_u(u, self._order[0])  # (mu, nu)
        b = self._basis_v(v, self._order[1])  # (mv, nv)
        n_u, n_v, d = self._net.shape
        c = np.matmul(b, self._net).reshape(n_u, -1)  # (n_u, mv*d): contract j for each i
        out = np.empty((u.size, c.shape[1]))  # (mu, mv*d), written once
        # row blocks of ~192 KB: BLAS is slow on one big product with a tiny inner size
        step = max(1, 24576 // max(c.shape[1], 1))
        for s in range(0, u.size, step):
            np.matmul(a[s:s + step], c, out=out[s:s + step])
        return out.reshape(u.size, v.size, d)

    def _evaluate_points(self, u, v):
        a = self._basis_u(u, self._order[0])
        b = self._basis_v(v, self._order[1])
        return np.einsum("mi,ijd,mj->md", a, self._net, b, optimize=True)

    def _row_weights(self, u0, along_u: bool):
        x, _ = as_parameters(u0, "u0" if along_u else "v0")
        rng = self._domain[0] if along_u else self._domain[1]
        check_in_domain(x, rng, "u0" if along_u else "v0", extrapolate=self.extrapolate)
        f = self._basis_u if along_u else self._basis_v
        return f(x[:1], 0)[0]


class BezierPatch(TensorPatch):
    """Q(u, v) = sum_ij B_i,n(u) B_j,m(v) P_ij on [0, 1]² (degrees n = n_u - 1, m = n_v - 1)."""

    def __init__(self, control_points, *, extrapolate: bool = False):
        net = as_net(control_points)
        super().__init__(net, ((0.0, 1.0), (0.0, 1.0)), extrapolate=extrapolate)

    @property
    def degree(self):
        return (self._net.shape[0] - 1, self._net.shape[1] - 1)

    @staticmethod
    def _bernstein_derivative(n, t, order):
        """d^k/dt^k B_{i,n}(t) = n!/(n-k)! sum_j (-1)^(k-j) C(k,j) B_{i-j,n-k}(t)."""
        if order > n:
            return np.zeros((t.size, n + 1))
        low = _basis.bernstein(n - order, t)
        out = np.zeros((t.size, n + 1))
        scale = factorial(n) / factorial(n - order)
        for j in range(order + 1):
            out[:, j:j + n - order + 1] += (-1) ** (order - j) * comb(order, j) * low
        return scale * out

    def _basis_u(self, u, order):
        return self._bernstein_derivative(self._net.shape[0] - 1, u, order)

    def _basis_v(self, v, order):
        return self._bernstein_derivative(self._net.shape[1] - 1, v, order)

    def iso_u(self, u0):
        """v -> Q(u0, v): a Bézier curve with control points sum_i B_i(u0) P_ij."""
        from ..curves.bezier import Bezier

        w = self._row_weights(u0, True)
        return Bezier(np.tensordot(w, self._net, axes=(0, 0)))

    def iso_v(self, v0):
        """u -> Q(u, v0): a Bézier curve with control points sum_j B_j(v0) P_ij."""
        from ..curves.bezier import Bezier

        w = self._row_weights(v0, False)
        return Bezier(np.tensordot(self._net, w, axes=(1, 0)))

    def boundary(self):
        """The four boundary curves (u=0, u=1, v=0, v=1) as Bézier curves of the edge rows."""
        from ..curves.bezier import Bezier

        p = self._net
        return [Bezier(p[0]), Bezier(p[-1]), Bezier(p[:, 0]), Bezier(p[:, -1])]


class BSplinePatch(TensorPatch):
    """Q(u, v) = sum_ij N_i,p(u) N_j,q(v) P_ij on full knot vectors in u and v."""

    def __init__(self, knots_u, knots_v, control_points, degree_u, degree_v, *,
                 extrapolate: bool = False):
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
    def knots_u(self):
        return self._knots[0]

    @property
    def knots_v(self):
        return self._knots[1]

    @property
    def degree_u(self):
        return self._degrees[0]

    @property
    def degree_v(self):
        return self._degrees[1]

    def _curve_basis(self, axis, t, order):
        from ..curves.bspline import BSpline

        n = self._net.shape[axis]
        knots, deg = self._knots[axis], self._degrees[axis]
        # basis-function derivatives: differentiate the identity-coefficient spline
        if order == 0:
            return _basis.bspline_basis(knots, deg, t, extrapolate=True)
        curve = BSpline(knots, np.eye(n), deg, extrapolate=True).derivative(order)
        return curve._evaluate(t)

    def _basis_u(self, u, order):
        return self._curve_basis(0, u, order)

    def _basis_v(self, v, order):
        return self._curve_basis(1, v, order)

    def iso_u(self, u0):
        """v -> Q(u0, v): a BSpline on knots_v."""
        from ..curves.bspline import BSpline

        w = self._row_weights(u0, True)
        return BSpline(self._knots[1], np.tensordot(w, self._net, axes=(0, 0)), self._degrees[1])

    def iso_v(self, v0):
        """u -> Q(u, v0): a BSpline on knots_u."""
        from ..curves.bspline import BSpline

        w = self._row_weights(v0, False)
        return BSpline(self._knots[0], np.tensordot(self._net, w, axes=(1, 0)), self._degrees[0])


class BicubicPatch(TensorPatch):
    """The notes' Q(u, v) = U·M·G·Mᵀ·Vᵀ, U = [u³, u², u, 1], for a 4x4 geometry net G.

    ``basis`` is a 4x4 cubic basis matrix (e.g. `splinelab.basis.HERMITE`, BEZIER,
    BSPLINE, `cardinal_matrix(τ)`) or its name. For Hermite, G holds corner points,
    u/v tangents and twist vectors in the notes' arrangement.
    """

    def __init__(self, geometry, basis="bezier", *, extrapolate: bool = False):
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
    def basis_matrix(self):
        return self._matrix

    @property
    def geometry(self):
        return self._net

    def _blend(self, t, order):
        return _basis.power_basis(3, t) @ _power_derivative_rows(self._matrix, order)

    def _basis_u(self, u, order):
        return self._blend(u, order)

    def _basis_v(self, v, order):
        return self._blend(v, order)

    def to_bezier(self) -> BezierPatch:
        """The same patch as a bicubic Bézier patch: G_B = C·G·Cᵀ with C = M_B⁻¹·M."""
        c = np.linalg.solve(_basis.BEZIER, self._matrix)
        return BezierPatch(np.einsum("ai,ijd,bj->abd", c, self._net, c))


class NURBSPatch(Surface):
    """Rational tensor-product B-spline patch: a BSplinePatch of (w P, w), projected."""

    def __init__(self, knots_u, knots_v, control_points, weights, degree_u, degree_v, *,
                 extrapolate: bool = False):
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
        self.extrapolate = as_flag(extrapolate)

    @property
    def control_points(self):
        return self._net

    @property
    def weights(self):
        return self._weights

    @property
    def homogeneous(self) -> BSplinePatch:
        return self._h

    def _all_partials(self, u, v, grid, ku, kv):
        """Partials S^(a,b) for a <= ku, b <= kv by Leibniz (The NURBS Book eq. 4.20)."""

        ev = (lambda s: s._evaluate_grid(u, v)) if grid else (lambda s: s._evaluate_points(u, v))
        h = {(a, b): ev(self._h.derivative(a, b)) for a in range(ku + 1) for b in range(kv + 1)}
        w = {k: x[..., -1:] for k, x in h.items()}
        s = {}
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

    def _evaluate_grid(self, u, v):
        return self._all_partials(u, v, True, *self._order)

    def _evaluate_points(self, u, v):
        return self._all_partials(u, v, False, *self._order)

