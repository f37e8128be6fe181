"""Banded linear systems: the one solver behind the Hermite splines' tridiagonal systems
and the B-spline fits' collocation and normal equations. numpy only.

A band matrix is given in row-band storage: ``band[i, d] = A[i, i - lower + d]`` (entries
whose column falls outside the matrix are ignored). `solve_band` factors it by Gaussian
elimination with partial pivoting in band form (LAPACK's ``dgbsv``, Golub–Van Loan,
*Matrix Computations*, §4.3), called through the LAPACK library numpy itself ships, in
O(n·lower·(lower + upper)) work. Where numpy's LAPACK does not export ``dgbsv`` the system
is solved by block cyclic reduction in numpy (Golub–Van Loan §4.5.4): the same solution,
about five times slower.
"""

from __future__ import annotations

import os
from functools import lru_cache
from typing import Any

import numpy as np

__all__ = ["solve_band", "solve_column_band", "solve_tridiagonal", "solve_cyclic",
           "SingularMatrixError"]


class SingularMatrixError(ValueError):
    """The band matrix is singular (an exactly zero pivot)."""


@lru_cache(maxsize=None)
def _load_gbsv() -> tuple[Any, type] | None:
    """numpy's bundled LAPACK ``dgbsv`` through LAPACKE (column major), or None; looked up
    on the first solve, so that ``import splinelab`` does not search for the library."""
    import ctypes  # late: start-up cost (benchmarks/bench_import.py)
    import glob

    root = os.path.dirname(np.__file__)
    libs = sorted(glob.glob(os.path.join(root, os.pardir, "numpy.libs", "*openblas*"))
                  + glob.glob(os.path.join(root, ".dylibs", "*openblas*")))
    for path in libs:
        try:
            lib = ctypes.CDLL(path)
        except OSError:
            continue
        # the _work entry points skip LAPACKE's NaN scan (the fits' data are finite)
        for name, int_t in (("scipy_LAPACKE_dgbsv_work64_", ctypes.c_int64),
                            ("LAPACKE_dgbsv_work64_", ctypes.c_int64),
                            ("scipy_LAPACKE_dgbsv_work", ctypes.c_int32),
                            ("LAPACKE_dgbsv_work", ctypes.c_int32)):
            fn = getattr(lib, name, None)
            if fn is None:
                continue
            ptr = ctypes.c_void_p
            fn.argtypes = [ctypes.c_int, int_t, int_t, int_t, int_t, ptr, int_t, ptr, ptr,
                           int_t]
            fn.restype = int_t
            return fn, np.int64 if int_t is ctypes.c_int64 else np.int32
    return None


_COL_MAJOR = 102


def _lapack_storage(band: np.ndarray, lower: int, upper: int) -> np.ndarray:
    """LAPACK's band storage as a C array ab[j, 2·lower + upper - d] = band[i, d] with
    j = i - lower + d (column-major AB with ldab = 2·lower + upper + 1; the first
    ``lower`` rows are room for the fill-in of pivoting)."""
    n, width = band.shape
    ab = np.zeros((n, 2 * lower + upper + 1))
    for d in range(width):                       # one diagonal at a time (width <= 2p+1)
        j0 = lower - d                           # column of row 0 on this diagonal: -j0
        lo, hi = max(0, j0), min(n, n + j0)      # rows whose column is inside the matrix
        ab[lo - j0:hi - j0, 2 * lower + upper - d] = band[lo:hi, d]
    return ab


def _row_storage(ab: np.ndarray, lower: int, upper: int) -> np.ndarray:
    """Row-band storage of a matrix in LAPACK's storage (the inverse of `_lapack_storage`)."""
    n = ab.shape[0]
    band = np.zeros((n, lower + upper + 1))
    for d in range(lower + upper + 1):
        j0 = lower - d
        lo, hi = max(0, j0), min(n, n + j0)
        band[lo:hi, d] = ab[lo - j0:hi - j0, 2 * lower + upper - d]
    return band


def solve_column_band(ab: np.ndarray, rhs: np.ndarray, lower: int, upper: int) -> np.ndarray:
    """Solve A X = B for A in LAPACK's band storage, given as the C array ``ab`` of shape
    (n, 2·lower + upper + 1) with ab[j, lower + upper + i - j] = A[i, j] (the first
    ``lower`` entries of each row are workspace; ``ab`` is overwritten). ``rhs`` is
    (n, k). For callers that build the band column by column (the B-spline fits).

    Examples
    --------
    >>> ab = np.zeros((2, 4))
    >>> ab[:, 2] = [1.0, 2.0]                      # the diagonal (lower = upper = 1)
    >>> solve_column_band(ab, np.array([[1.0], [1.0]]), 1, 1).ravel().tolist()
    [1.0, 0.5]
    """
    if _load_gbsv() is None:
        return _solve_cyclic_reduction(_row_storage(ab, lower, upper), rhs, lower, upper)
    return _solve_lapack(ab, rhs, lower, upper)


def _solve_lapack(ab: np.ndarray, rhs: np.ndarray, lower: int, upper: int) -> np.ndarray:
    gbsv = _load_gbsv()
    assert gbsv is not None
    fn, int_t = gbsv
    n = ab.shape[0]
    b = np.array(rhs.T, order="C")               # column-major (n, k) = C (k, n)
    ipiv: np.ndarray = np.empty(n, dtype=int_t)
    info = fn(_COL_MAJOR, n, lower, upper, b.shape[0], ab.ctypes.data, ab.shape[1],
              ipiv.ctypes.data, b.ctypes.data, n)
    if info > 0:
        raise SingularMatrixError("matrix is singular (a zero pivot)")
    if info < 0:  # pragma: no cover - an argument LAPACK refuses is a bug here
        raise RuntimeError(f"dgbsv refused argument {-info}")
    return b.T


def solve_band(band: Any, rhs: Any, lower: int, upper: int, *,
               lapack: bool = True) -> np.ndarray:
    """Solve A X = B for A in row-band storage ``band`` (n, lower + upper + 1).

    ``rhs`` has shape (n,) or (n, k); the result is shaped like it. ``lapack=False``
    forces the numpy block cyclic reduction (the fallback, kept testable).
    Raises `SingularMatrixError` (a ValueError) for a zero pivot and ValueError for a
    ``rhs`` of the wrong length.

    Examples
    --------
    >>> band = np.array([[0.0, 2.0, 1.0], [1.0, 2.0, 1.0], [1.0, 2.0, 0.0]])
    >>> solve_band(band, [3.0, 4.0, 3.0], 1, 1).tolist()
    [1.0, 1.0, 1.0]
    """
    r = np.asarray(band, dtype=float)
    b = np.asarray(rhs, dtype=float)
    n = r.shape[0]
    if r.shape != (n, lower + upper + 1) or b.shape[0] != n:
        raise ValueError(f"rhs must have {n} rows, got shape {b.shape}")
    vec = b.ndim == 1
    b2 = b.reshape(n, -1)
    if lapack and _load_gbsv() is not None:
        x = _solve_lapack(_lapack_storage(r, lower, upper), b2, lower, upper)
    else:
        x = _solve_cyclic_reduction(r, b2, lower, upper)
    return x[:, 0] if vec else x


def _solve_cyclic_reduction(r: np.ndarray, b: np.ndarray, lower: int,
                            upper: int) -> np.ndarray:
    """Rows and unknowns grouped in blocks of s = max(lower, upper) (padded with identity
    rows) make A block tridiagonal, C_I x_(I-1) + A_I x_I + B_I x_(I+1) = f_I; each level
    eliminates the odd block rows from their even neighbours, halving the system, and the
    values are substituted back (Golub–Van Loan §4.5.4). Every step is a batched s x s
    solve or product over all blocks of a level: O(n s^2) work in O(log n) numpy calls."""
    n, lo, up = r.shape[0], lower, upper
    s = max(lo, up, 1)
    blocks = -(-n // s)
    # W[I, row, col]: block row I against the block columns I - 1, I, I + 1 (3s columns)
    w = np.zeros((blocks * s, 3 * s))
    rows = np.arange(n)
    cols = s + (rows % s)[:, None] - lo + np.arange(lo + up + 1)
    inside = (rows[:, None] - lo + np.arange(lo + up + 1) >= 0) & (
        rows[:, None] - lo + np.arange(lo + up + 1) < n)
    w[np.broadcast_to(rows[:, None], cols.shape)[inside], cols[inside]] = r[inside]
    pad = np.arange(n, blocks * s)
    w[pad, s + pad % s] = 1.0                         # identity rows for the padding
    w = w.reshape(blocks, s, 3 * s)
    f = np.zeros((blocks * s, b.shape[1]))
    f[:n] = b
    x = _cyclic_reduction(w[:, :, :s], w[:, :, s:2 * s], w[:, :, 2 * s:],
                          f.reshape(blocks, s, -1))
    return x.reshape(blocks * s, -1)[:n]


def _block_solve(a: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    try:
        return np.linalg.solve(a, rhs)
    except np.linalg.LinAlgError:
        raise SingularMatrixError("matrix is singular (a zero pivot)") from None


def _cyclic_reduction(c: np.ndarray, a: np.ndarray, b: np.ndarray,
                      f: np.ndarray) -> np.ndarray:
    """x with c[I] x[I-1] + a[I] x[I] + b[I] x[I+1] = f[I] (c[0], b[-1] unused), all (N, s, s)."""
    m = a.shape[0]
    if m == 1:
        return _block_solve(a, f)
    if m % 2:                                          # an identity block row makes m even
        eye = np.eye(a.shape[1])[None]
        zero = np.zeros_like(eye)
        c, a, b = (np.concatenate([c, zero]), np.concatenate([a, eye]),
                   np.concatenate([b, zero]))
        f = np.concatenate([f, np.zeros_like(f[:1])])
    s, k = a.shape[1], f.shape[2]
    odd = _block_solve(a[1::2], np.concatenate([c[1::2], b[1::2], f[1::2]], axis=2))
    g, h, y = odd[:, :, :s], odd[:, :, s:2 * s], odd[:, :, 2 * s:]   # A^-1 C, A^-1 B, A^-1 f
    ce, be = c[0::2], b[0::2]
    # the odd neighbour before even row e is odd row e - 1 (none for e = 0: c[0] = 0)
    g_prev = np.concatenate([np.zeros_like(g[:1]), g[:-1]])
    h_prev = np.concatenate([np.zeros_like(h[:1]), h[:-1]])
    y_prev = np.concatenate([np.zeros((1, s, k)), y[:-1]])
    a2 = a[0::2] - ce @ h_prev - be @ g
    c2 = -(ce @ g_prev)
    b2 = -(be @ h)
    f2 = f[0::2] - ce @ y_prev - be @ y
    x_even = _cyclic_reduction(c2, a2, b2, f2)
    x_next = np.concatenate([x_even[1:], np.zeros((1, s, k))])
    x_odd = y - g @ x_even - h @ x_next
    x = np.empty((a.shape[0], s, k))
    x[0::2], x[1::2] = x_even, x_odd
    return x[:m]


def solve_tridiagonal(lower: Any, diag: Any, upper: Any, rhs: Any) -> np.ndarray:
    """Solve a tridiagonal system in O(n), vectorized over rhs columns: `solve_band` with
    lower = upper = 1.

    Row i reads lower[i]·x[i-1] + diag[i]·x[i] + upper[i]·x[i+1] = rhs[i] (lower[0] and
    upper[-1] are ignored). ``rhs`` has shape (n,) or (n, k).

    Examples
    --------
    >>> solve_tridiagonal([0, 1, 1], [2, 2, 2], [1, 1, 0], [3, 4, 3]).tolist()
    [1.0, 1.0, 1.0]
    """
    band = np.column_stack([np.asarray(lower, dtype=float), np.asarray(diag, dtype=float),
                            np.asarray(upper, dtype=float)])
    return solve_band(band, rhs, 1, 1)


def solve_cyclic(lower: Any, diag: Any, upper: Any, rhs: Any) -> np.ndarray:
    """Solve a cyclic tridiagonal system (corners A[0, n-1] = lower[0], A[n-1, 0] = upper[-1]).

    Sherman–Morrison: A = A' + u·vᵀ with A' tridiagonal, u = (γ, 0, ..., 0, α),
    v = (1, 0, ..., 0, β/γ); solve A'x = rhs and A'z = u in one `solve_tridiagonal`, then
    x - z·(vᵀx)/(1 + vᵀz). (Numerical Recipes, 3rd ed., §2.7.2.) Needs n >= 3.

    Examples
    --------
    >>> solve_cyclic([1, 1, 1], [4, 4, 4], [1, 1, 1], [6, 6, 6]).round(12).tolist()
    [1.0, 1.0, 1.0]
    """
    b = np.array(diag, dtype=float)
    lo = np.asarray(lower, dtype=float)
    up = np.asarray(upper, dtype=float)
    r = np.asarray(rhs, dtype=float)
    n = b.shape[0]
    beta, alpha = lo[0], up[-1]  # A[0, n-1], A[n-1, 0]
    gamma = -b[0]
    b[0] -= gamma
    b[-1] -= alpha * beta / gamma
    u = np.zeros(n)
    u[0], u[-1] = gamma, alpha
    r2 = r.reshape(n, -1)
    sol = solve_tridiagonal(lo, b, up, np.column_stack([r2, u]))
    x, z = sol[:, :-1], sol[:, -1]
    factor = (x[0] + beta * x[-1] / gamma) / (1.0 + z[0] + beta * z[-1] / gamma)
    x = x - np.outer(z, factor)
    return x.reshape(r.shape)
