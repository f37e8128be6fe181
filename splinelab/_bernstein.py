"""Bernstein-form polynomial machinery shared by `Bezier`, `RationalBezier` and `splinelab.ops`.

Everything works on coefficient arrays ``c`` of shape (n + 1, dim) (or (n + 1,) for a
scalar polynomial) meaning p(t) = sum_j c_j B_{j,n}(t) on [0, 1]. Only numpy is used.
"""

from __future__ import annotations

from fractions import Fraction
from math import comb

import numpy as np

from .geometry import sign_changes

# parameters per block in `evaluate`: keeps the (n+1, block) basis table in cache
_BLOCK_ELEMENTS = 1 << 17  # larger blocks let OpenBLAS go multithreaded, slower here
_MAX_BERNSTEIN_DEGREE = 200  # above this the binomials get huge; use de Casteljau


def binomials(n: int) -> np.ndarray:
    """C(n, j) for j = 0..n as float64."""
    return np.array([comb(n, j) for j in range(n + 1)], dtype=float)


def evaluate(c: np.ndarray, t: np.ndarray) -> np.ndarray:
    """p(t) = sum_j C(n,j) c_j t^j (1-t)^(n-j), vectorized over t; returns (m, dim).

    The basis is built from products of t and s = 1 - t (never the power form, so no
    cancellation: every term is a product of nonnegative factors on [0, 1], and the
    relative error of each basis value is at most ~2n ulps). The binomials are folded
    into the coefficients and the sum is one matrix product per block of parameters.
    """
    n = c.shape[0] - 1
    m = t.size
    if n == 0:
        return np.broadcast_to(c[0], (m, c.shape[1])).copy()
    if n > _MAX_BERNSTEIN_DEGREE:
        return de_casteljau_many(c, t)
    cw = c * binomials(n)[:, None]
    out = np.empty((m, c.shape[1]))
    block = max(256, min(m, _BLOCK_ELEMENTS // (n + 1)))
    basis = np.empty((n + 1, block))
    tp = np.empty(block)
    for a in range(0, m, block):
        tt = t[a:a + block]
        k = tt.size
        b = basis[:, :k]
        p = tp[:k]
        np.subtract(1.0, tt, out=b[n - 1])          # b[n-j] = s^j
        for j in range(2, n + 1):
            np.multiply(b[n - j + 1], b[n - 1], out=b[n - j])
        p[:] = tt                                    # p = t^j, b[j] *= t^j
        for j in range(1, n):
            b[j] *= p
            p *= tt
        b[n] = p
        np.matmul(b.T, cw, out=out[a:a + k])
    return out


def de_casteljau_many(c: np.ndarray, t: np.ndarray) -> np.ndarray:
    """De Casteljau's algorithm vectorized over t: n(n+1)/2 convex combinations, (m, dim)."""
    t = t[:, None]
    s = 1.0 - t
    levels = [np.broadcast_to(c[j], (t.shape[0], c.shape[1])) for j in range(c.shape[0])]
    while len(levels) > 1:
        levels = [s * levels[j] + t * levels[j + 1] for j in range(len(levels) - 1)]
    return np.array(levels[0], dtype=float)


def de_casteljau_levels(c: np.ndarray, t: float) -> list[np.ndarray]:
    """Every level of de Casteljau's construction at one t: level r has n + 1 - r rows,
    P^r_j = (1-t) P^(r-1)_j + t P^(r-1)_(j+1) (repeated linear interpolation; Farin §3.1)."""
    levels = [np.array(c, dtype=float)]
    while levels[-1].shape[0] > 1:
        p = levels[-1]
        levels.append((1.0 - t) * p[:-1] + t * p[1:])
    return levels


def split(c: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray]:
    """Control points of the pieces on [0, t] and [t, 1]: the left and right edges of
    the de Casteljau triangle."""
    levels = de_casteljau_levels(c, t)
    left = np.array([lv[0] for lv in levels])
    right = np.array([lv[-1] for lv in levels[::-1]])
    return left, right


def split_half(c: np.ndarray, left: np.ndarray | None = None,
               right: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """de Casteljau at t = 1/2 along the first axis of c (n + 1, ...): the control points
    of the two halves, written into ``left`` and ``right`` when given (any trailing shape:
    one piece (n + 1, d) or a stack of columns (n + 1, d, k)). Each level is
    0.5·(a + b), the same rounding as `split` at 1/2."""
    n = c.shape[0] - 1
    left = np.empty_like(c) if left is None else left
    right = np.empty_like(c) if right is None else right
    left[0], right[n] = c[0], c[n]
    level = c
    for r in range(1, n + 1):
        level = level[:-1] + level[1:]
        level *= 0.5
        left[r], right[n - r] = level[0], level[-1]
    return left, right


def blossom(c: np.ndarray, params) -> np.ndarray:
    """The blossom b(u_1, ..., u_n): de Casteljau with a different parameter per level."""
    p = np.array(c, dtype=float)
    for u in params:
        p = (1.0 - u) * p[:-1] + u * p[1:]
    return p[0]


def trim(c: np.ndarray, t0: float, t1: float) -> np.ndarray:
    """Control points of Q(t0 + (t1 - t0) s), s in [0, 1]: Q_i = b(t0^(n-i), t1^i).

    This is what two de Casteljau splits compute; the blossom does it in one pass.
    """
    n = c.shape[0] - 1
    return np.array([blossom(c, [t0] * (n - i) + [t1] * i) for i in range(n + 1)])


def hodograph(c: np.ndarray) -> np.ndarray:
    """Bernstein coefficients of p': n (c_{j+1} - c_j), degree n - 1 (zero for n = 0)."""
    n = c.shape[0] - 1
    if n == 0:
        return np.zeros_like(c)
    return n * np.diff(c, axis=0)


def elevate(c: np.ndarray) -> np.ndarray:
    """Same polynomial at degree n + 1: d_i = i/(n+1) c_(i-1) + (1 - i/(n+1)) c_i."""
    n = c.shape[0] - 1
    a = (np.arange(1, n + 1) / (n + 1))[:, None]
    inner = a * c[:-1] + (1.0 - a) * c[1:]
    return np.concatenate([c[:1], inner, c[-1:]])


def product(f: np.ndarray, g: np.ndarray) -> np.ndarray:
    """Bernstein coefficients of f·g (scalar polynomials, degrees m and n):
    h_k = sum_(i+j=k) C(m,i) C(n,j) / C(m+n,k) f_i g_j."""
    m, n = f.size - 1, g.size - 1
    h = np.convolve(f * binomials(m), g * binomials(n))
    return h / binomials(m + n)


def power_matrix(n: int) -> list[list[int]]:
    """The degree-n Bézier matrix M_n as exact integers: B_j(t) = sum_p M[n - p][j] t^p with
    M[n - p][j] = C(n,j) C(n-j,p-j) (-1)^(p-j) (expand t^j (1 - t)^(n-j); Farin §4.2)."""
    m = [[0] * (n + 1) for _ in range(n + 1)]
    for j in range(n + 1):
        for p in range(j, n + 1):
            m[n - p][j] = comb(n, j) * comb(n - j, p - j) * (-1) ** (p - j)
    return m


def to_power(c: np.ndarray) -> np.ndarray:
    """Power coefficients a (highest power first) with p(t) = sum_k a_k t^(n-k): M_n·c
    (`power_matrix`)."""
    return np.array(power_matrix(c.shape[0] - 1), dtype=float) @ c


def from_power(a: np.ndarray) -> np.ndarray:
    """Inverse of `to_power`: c_j = sum_(i<=j) C(j,i)/C(n,i) a_i, a_i the t^i coefficient."""
    n = a.shape[0] - 1
    low = a[::-1]  # low[i] = coefficient of t^i
    m = np.zeros((n + 1, n + 1))
    for j in range(n + 1):
        for i in range(j + 1):
            m[j, i] = comb(j, i) / comb(n, i)
    return m @ low


def _value(c: np.ndarray, t: float) -> float:
    return float(blossom(c[:, None], [t] * (c.size - 1))[0])


def roots(c, *, tol: float = 1e-13, min_width: float = 2.0**-27) -> np.ndarray:
    """Sorted roots in [0, 1] of the scalar polynomial sum_j c_j B_{j,n}(t).

    Root isolation by subdivision: by the convex hull property no root lies where all
    coefficients exceed ``tol``·max|c| in size with one sign; by Descartes' rule for the
    Bernstein basis a single sign change with endpoint values of opposite sign means
    exactly one simple root, found by bisection to full precision. Intervals that never
    separate (multiple roots such as tangencies, or roots at the ends) are cut down to
    ``min_width``; each run of adjacent such leaves gives one root: a sign change inside
    it is bisected, otherwise the extremum of p (a root of p') is located. An identically
    zero polynomial has no isolated roots and returns an empty array.
    """
    c = np.asarray(c, dtype=float).ravel()
    scale = float(np.max(np.abs(c))) if c.size else 0.0
    if scale == 0.0:
        return np.empty(0)
    eps = tol * scale
    found: list[float] = []
    leaves: list[tuple[float, float]] = []
    stack = [(c, 0.0, 1.0)]
    while stack:
        cc, a, b = stack.pop()
        if np.all(cc > eps) or np.all(cc < -eps):
            continue
        if sign_changes(cc, eps) == 1 and abs(cc[0]) > eps and abs(cc[-1]) > eps:
            found.append(_bisect(c, a, b))
            continue
        if b - a <= min_width:
            leaves.append((a, b))
            continue
        left, right = split_half(cc)
        mid = 0.5 * (a + b)
        stack.append((left, a, mid))
        stack.append((right, mid, b))
    leaves.sort()
    while leaves:
        a, b = leaves.pop(0)
        while leaves and leaves[0][0] <= b:
            b = max(b, leaves.pop(0)[1])
        found.append(_cluster_root(c, a, b, eps))
    return _dedupe(np.array(sorted(r for r in found if r is not None)), 1e-9)


def _cluster_root(c: np.ndarray, a: float, b: float, eps: float):
    fa, fb = _value(c, a), _value(c, b)
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    if (fa < 0) != (fb < 0):
        return _bisect(c, a, b)
    d = hodograph(c[:, None])[:, 0]
    da, db = _value(d, a), _value(d, b)
    t = _bisect(d, a, b) if (da < 0) != (db < 0) else (a if abs(fa) < abs(fb) else b)
    return t if abs(_value(c, t)) <= eps else None


def _bisect(c: np.ndarray, a: float, b: float) -> float:
    fa = _value(c, a)
    for _ in range(80):
        mid = 0.5 * (a + b)
        if mid <= a or mid >= b:
            break
        fm = _value(c, mid)
        if fm == 0.0:
            return mid
        if (fm < 0) == (fa < 0):
            a, fa = mid, fm
        else:
            b = mid
    return 0.5 * (a + b)


def _dedupe(sorted_values: np.ndarray, gap: float) -> np.ndarray:
    """Merge runs of values closer than ``gap`` into their mean."""
    if sorted_values.size == 0:
        return sorted_values
    groups = np.split(sorted_values, np.nonzero(np.diff(sorted_values) > gap)[0] + 1)
    return np.array([g.mean() for g in groups])


def exact_evaluate(c, t) -> np.ndarray:
    """Reference: de Casteljau in exact arithmetic on the float inputs, rounded once.

    Floats are dyadic rationals, so with t = a / 2^k and every control coordinate an
    integer multiple of 2^-E the level-r values are integers over 2^(k r + E):
    N^r_j = (2^k - a) N^(r-1)_j + a N^(r-1)_(j+1) in Python integers (no gcds).
    Slow (pure Python); for tests, benchmarks and lessons. Returns (m, dim).
    """
    c = np.asarray(c, dtype=float)
    if c.ndim == 1:
        c = c[:, None]
    fr = [[Fraction(float(x)) for x in row] for row in c]
    e = max((x.denominator.bit_length() - 1 for row in fr for x in row), default=0)
    base = [[int(x * (1 << e)) for x in row] for row in fr]
    n = c.shape[0] - 1
    out = np.empty((np.size(t), c.shape[1]))
    for i, tv in enumerate(np.atleast_1d(np.asarray(t, dtype=float))):
        ft = Fraction(float(tv))
        k = ft.denominator.bit_length() - 1
        a = ft.numerator
        b = (1 << k) - a
        for d in range(c.shape[1]):
            level = [row[d] for row in base]
            for r in range(n):
                level = [b * level[j] + a * level[j + 1] for j in range(n - r)]
            out[i, d] = float(Fraction(level[0], 1 << (k * n + e)))
    return out
