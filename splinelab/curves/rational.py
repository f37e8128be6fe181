"""Rational curves through homogeneous coordinates, and rational Bézier curves.

A rational curve is the central projection of a polynomial curve one dimension up:
with H(t) = sum_j (w_j P_j, w_j) B_j(t) = (A(t), w(t)), Q(t) = A(t) / w(t) (the notes'
Eq. 2.57-2.58 with h_i the weights). `homogenize`, `project` and `RationalDerivative`
work for any homogeneous polynomial curve (Bézier here, B-spline for NURBS).
"""

from __future__ import annotations

from math import comb

import numpy as np

from .._validate import as_int, as_points
from . import _bernstein as bern
from .base import Curve
from .bezier import Bezier, flatten_by_subdivision


def check_weights(weights, n_points: int, name: str = "weights") -> np.ndarray:
    """Return weights as a read-only float array of length n_points; all must be > 0."""
    try:
        w = np.array(weights, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be a 1-D array of numbers") from exc
    if w.shape != (n_points,):
        raise ValueError(f"{name} must have shape ({n_points},), one per control point, "
                         f"got shape {w.shape}")
    if not np.all(np.isfinite(w)):
        raise ValueError(f"{name} contains NaN or infinite values")
    if np.any(w <= 0):
        raise ValueError(f"{name} must all be positive, got {w[w <= 0][0]!r}")
    w.setflags(write=False)
    return w


def homogenize(points: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """(w_j P_j, w_j): the homogeneous control points, shape (n + 1, dim + 1)."""
    return np.hstack([points * weights[:, None], weights[:, None]])


def project(homogeneous: np.ndarray) -> np.ndarray:
    """Central projection (x, w) -> x / w of rows of shape (..., dim + 1)."""
    return homogeneous[..., :-1] / homogeneous[..., -1:]


class RationalDerivative(Curve):
    """The ``order``-th derivative of Q = A / w for a homogeneous curve H = (A, w).

    From A = w Q and Leibniz's rule: Q^(k) = (A^(k) - sum_(i=1..k) C(k,i) w^(i) Q^(k-i)) / w
    (The NURBS Book, Eq. 4.8). ``homogeneous`` is any Curve whose derivative() works.
    """

    def __init__(self, homogeneous: Curve, order: int = 1):
        self._h = homogeneous
        self._order = as_int(order, "order", minimum=1)
        self._domain = homogeneous.domain
        self._dim = homogeneous.dim - 1
        self.extrapolate = homogeneous.extrapolate

    def _evaluate(self, t):
        k = self._order
        hs = [self._h._evaluate(t)]
        d = self._h
        for _ in range(k):
            d = d.derivative()
            hs.append(d._evaluate(t))
        w = [h[:, -1:] for h in hs]
        q = [hs[0][:, :-1] / w[0]]
        for j in range(1, k + 1):
            acc = hs[j][:, :-1].copy()
            for i in range(1, j + 1):
                acc -= comb(j, i) * w[i] * q[j - i]
            q.append(acc / w[0])
        return q[k]

    def _derivative(self):
        return RationalDerivative(self._h, self._order + 1)


class RationalBezier(Curve):
    """Q(t) = sum_j w_j P_j B_{j,n}(t) / sum_j w_j B_{j,n}(t) on [0, 1], all w_j > 0.

    Evaluated as the projection of the (dim + 1)-dimensional polynomial Bézier curve
    with control points (w_j P_j, w_j). With weights (1, cos(θ/2), 1) a quadratic is an
    exact circular arc of angle θ.
    """

    def __init__(self, control_points, weights, *, extrapolate: bool = False):
        self._points = as_points(control_points, "control_points")
        self._weights = check_weights(weights, self._points.shape[0])
        self._h = Bezier(homogenize(self._points, self._weights), extrapolate=extrapolate)
        self._domain = (0.0, 1.0)
        self._dim = self._points.shape[1]
        self.extrapolate = bool(extrapolate)

    @classmethod
    def from_homogeneous(cls, homogeneous, *, extrapolate: bool = False) -> RationalBezier:
        """Build from homogeneous control points (w P, w), shape (n + 1, dim + 1)."""
        h = as_points(homogeneous, "homogeneous", min_points=1)
        if h.shape[1] < 2:
            raise ValueError("homogeneous needs at least 2 columns (coordinates and weight)")
        w = check_weights(h[:, -1], h.shape[0], "homogeneous weights")
        return cls(h[:, :-1] / w[:, None], w, extrapolate=extrapolate)

    @property
    def control_points(self) -> np.ndarray:
        return self._points

    @property
    def weights(self) -> np.ndarray:
        return self._weights

    @property
    def degree(self) -> int:
        return self._points.shape[0] - 1

    @property
    def homogeneous(self) -> Bezier:
        """The polynomial Bézier curve (w P, w) one dimension up."""
        return self._h

    def _evaluate(self, t):
        return project(self._h._evaluate(t))

    def _derivative(self):
        return RationalDerivative(self._h, 1)

    def _from_h(self, h: Bezier) -> RationalBezier:
        return RationalBezier.from_homogeneous(h.control_points, extrapolate=self.extrapolate)

    def split(self, t=0.5):
        """Pieces on [0, t] and [t, 1] (split the homogeneous curve, then project)."""
        a, b = self._h.split(t)
        return self._from_h(a), self._from_h(b)

    def elevate(self, times: int = 1) -> RationalBezier:
        return self._from_h(self._h.elevate(times))

    def reverse(self) -> RationalBezier:
        return self._from_h(self._h.reverse())

    def flatten(self, tol=1e-3, *, max_depth: int = 24) -> np.ndarray:
        """Polyline within ``tol`` of the curve: with positive weights the curve lies in the
        convex hull of its control points, so `Bezier.flatten`'s chord test carries over."""
        return flatten_by_subdivision(self._h.control_points, bern.split, project, tol,
                                      max_depth)

    def de_casteljau(self, t):
        """Homogeneous de Casteljau levels at t, each projected to dim coordinates."""
        return [project(level) for level in self._h.de_casteljau(t)]

    def __repr__(self) -> str:
        return f"<RationalBezier degree={self.degree} dim={self._dim}>"

