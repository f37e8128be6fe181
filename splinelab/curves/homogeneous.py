"""Rational curves as projections of polynomial curves in homogeneous coordinates.

A rational curve C(t) = A(t) / w(t) is stored as the polynomial curve H(t) = (A(t), w(t))
in one dimension more (any `Curve`: Bézier, B-spline, ...). Its derivatives follow from
differentiating A = w·C with Leibniz's rule (The NURBS Book eq. 4.8):
C^(k) = (A^(k) - sum_{i=1..k} binom(k, i) w^(i) C^(k-i)) / w.
"""

from __future__ import annotations

from math import comb

import numpy as np

from .._validate import as_points, as_vector
from .base import Curve


def lift(points, weights, name: str = "weights"):
    """Homogeneous control points (w_i P_i, w_i); weights must be finite and positive."""
    w = as_vector(weights, name)
    if w.shape[0] != points.shape[0]:
        raise ValueError(f"{name} must have one weight per control point "
                         f"({points.shape[0]}), got {w.shape[0]}")
    if np.any(w <= 0):
        raise ValueError(f"{name} must all be positive, got {float(w[w <= 0][0])!r}")
    return np.column_stack([points * w[:, None], w]), w


def project(homogeneous: np.ndarray) -> np.ndarray:
    """Divide by the last coordinate: (x_1, ..., x_d, w) -> (x_1/w, ..., x_d/w)."""
    return homogeneous[..., :-1] / homogeneous[..., -1:]


def projective_map(points: np.ndarray, matrix) -> np.ndarray:
    """Apply a (dim+1)x(dim+1) projective matrix to points: homogenize (P, 1), multiply,
    divide by w (Foley–van Dam §5.6). ValueError if a point is sent to infinity (w = 0)."""
    m = np.asarray(matrix, dtype=float)
    dim = points.shape[-1]
    if m.shape != (dim + 1, dim + 1):
        raise ValueError(f"matrix must have shape {(dim + 1, dim + 1)}, got {m.shape}")
    h = np.concatenate([points, np.ones(points.shape[:-1] + (1,))], axis=-1) @ m.T
    if np.any(h[..., -1] == 0):
        raise ValueError("matrix sends a point to infinity (homogeneous w = 0)")
    return project(h)


def map_homogeneous(homogeneous: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """M·(w P, w) for homogeneous control points; the weights must stay positive (else a
    control point is sent to or beyond infinity and the curve through the plane w = 0)."""
    out = homogeneous @ matrix.T
    if np.any(out[:, -1] <= 0):
        raise ValueError("matrix makes a homogeneous weight zero or negative "
                         "(a control point is sent to or beyond infinity)")
    return out


class HomogeneousImage(Curve):
    """H(t) = M [Q(t); c] (dim + 1 coordinates) of any curve Q; H' = M [Q'(t); 0]. Its
    projection (a `RationalCurve`) is the exact image of Q under the projective map M."""

    def __init__(self, curve: Curve, matrix: np.ndarray, constant: float = 1.0):
        self._curve, self._m, self._c = curve, matrix, constant
        super().__init__(curve.domain, matrix.shape[0], extrapolate=curve.extrapolate)

    def _evaluate(self, t):
        return self._curve._evaluate(t) @ self._m[:, :-1].T + self._c * self._m[:, -1]

    def _derivative(self):
        return HomogeneousImage(self._curve.derivative(), self._m, 0.0)


class RationalCurve(Curve):
    """C(t) = A(t) / w(t) for a polynomial curve H = (A, w) of dimension dim + 1.

    ``order`` > 0 makes this the ``order``-th derivative of that rational curve.
    """

    def __init__(self, homogeneous: Curve, order: int = 0):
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
        out = []
        for j in range(k + 1):
            acc = hs[j][:, :-1].copy()
            for i in range(1, j + 1):
                acc -= comb(j, i) * w[i] * out[j - i]
            out.append(acc / w[0])
        return out

    def _evaluate(self, t):
        if self._order == 0:
            return project(self._weights_at(t))
        return self._derivatives(t, self._order)[-1]

    def _derivative(self):
        return RationalCurve(self._h, self._order + 1)

    def _bezier_pieces(self):
        """The homogeneous curve's Bézier pieces, flagged rational (projected hulls)."""
        form = self._h._bezier_pieces() if self._order == 0 else None
        return None if form is None else form._replace(rational=True)

    def weight(self, t) -> np.ndarray:
        """The weight function w(t)."""
        return self._h(t)[..., -1]


def as_homogeneous_points(control_points, weights):
    """Validated (points, weights, homogeneous points) for a rational curve constructor."""
    cp = as_points(control_points, "control_points")
    hp, w = lift(cp, weights)
    return cp, w, hp
