"""Trimming by reparametrization, Q(t0 + (t1 - t0) s) on s in [0, 1], for any curve.

The generic `Curve._trim` wraps the curve (`Reparametrized`); polynomial families re-express
the piece exactly instead: power form by the binomial theorem (`reexpand`), Bézier by the
blossom, B-splines by knot insertion ([CAD] Eqs. 2.66-2.68; Piegl–Tiller A5.1).
"""

from __future__ import annotations

from math import comb

import numpy as np

from .base import Curve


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

    def __init__(self, curve: Curve, t0: float, t1: float, factor: float = 1.0):
        self._curve, self._t0, self._t1, self._factor = curve, t0, t1, factor
        super().__init__((0.0, 1.0), curve.dim, extrapolate=curve.extrapolate)

    def _evaluate(self, s):
        out = self._curve._evaluate(self._t0 + (self._t1 - self._t0) * s)
        return out if self._factor == 1.0 else self._factor * out

    def _derivative(self):
        # chain rule: d/ds Q(t0 + Δ s) = Δ Q'(t0 + Δ s)
        return Reparametrized(self._curve.derivative(), self._t0, self._t1,
                              self._factor * (self._t1 - self._t0))


def reexpand(coefficients: np.ndarray, c: float, delta: float) -> np.ndarray:
    """Power coefficients (highest first) of p(c + delta·v) from those of p(u):
    new a_r = delta^r sum_(k>=r) C(k,r) c^(k-r) a_k ([CAD] Eq. 2.68, with c for t0)."""
    low = coefficients[::-1]
    n = low.shape[0] - 1
    m = np.zeros((n + 1, n + 1))
    for r in range(n + 1):
        for k in range(r, n + 1):
            m[r, k] = comb(k, r) * c ** (k - r) * delta**r
    return (m @ low)[::-1]
