"""Power-form (monomial) polynomial arithmetic on coefficient arrays, shared by the power
curves, the basis matrices and the analytic curves. numpy only.

Coefficients are stored highest power first, as in the matrix form Q(t) = T·C with
T = [t^n, ..., t, 1] (Foley–van Dam §11.2): ``c`` has shape (n + 1, dim) (or a stack
(..., n + 1, dim)).
"""

from __future__ import annotations

from math import comb

import numpy as np


def derivative_operator(degree: int) -> np.ndarray:
    """The integer matrix D with d/dt T = T·D for T = [t^n, ..., t, 1]: d/dt t^p = p t^(p-1),
    so D[n - p + 1, n - p] = p (the first column is zero).

    Examples
    --------
    >>> derivative_operator(2).tolist()
    [[0, 0, 0], [2, 0, 0], [0, 1, 0]]
    """
    n = degree
    d = np.zeros((n + 1, n + 1), dtype=np.int64)
    p = np.arange(1, n + 1)
    d[n - p + 1, n - p] = p
    return d


def differentiate(c: np.ndarray) -> np.ndarray:
    """Coefficients of d/dt of a power-form polynomial: the rows of D^T·c below the
    vanishing top one, i.e. row j (power n - j) times n - j; degree 0 gives zeros.

    Examples
    --------
    >>> differentiate(np.array([[1.0], [2.0], [3.0]])).ravel().tolist()   # t^2 + 2t + 3
    [2.0, 2.0]
    """
    n = c.shape[-2] - 1
    if n == 0:
        return np.zeros_like(c)
    powers = np.arange(n, 0, -1, dtype=float)
    return c[..., :-1, :] * powers[:, None]


def shift_matrix(degree: int, c: float, delta: float) -> np.ndarray:
    """S with low-first coefficients of p(c + delta·v) = S @ (those of p(u)):
    S[r, k] = C(k, r) c^(k - r) delta^r (the binomial theorem; [CAD] Eq. 2.68, with c for
    t0). Its transpose, in high-first order, steps the basis: T(t + c) = S(c, 1)^T T(t).

    Examples
    --------
    >>> shift_matrix(2, 1.0, 1.0).tolist()          # (1 + v)^2 = 1 + 2v + v^2
    [[1.0, 1.0, 1.0], [0.0, 1.0, 2.0], [0.0, 0.0, 1.0]]
    """
    n = degree
    m = np.zeros((n + 1, n + 1))
    for r in range(n + 1):
        for k in range(r, n + 1):
            m[r, k] = comb(k, r) * c ** (k - r) * delta**r
    return m


def reexpand(coefficients: np.ndarray, c: float, delta: float) -> np.ndarray:
    """Power coefficients (highest first) of p(c + delta·v) from those of p(u)
    (`shift_matrix`): how a power-form piece is trimmed or rescaled.

    Examples
    --------
    >>> reexpand(np.array([[1.0], [0.0], [0.0]]), 1.0, 2.0).ravel().tolist()  # (1 + 2v)^2
    [4.0, 4.0, 1.0]
    """
    low = coefficients[::-1]
    return (shift_matrix(low.shape[0] - 1, c, delta) @ low)[::-1]
