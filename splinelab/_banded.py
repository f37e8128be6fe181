"""Banded linear systems: the one solver behind the Hermite splines' tridiagonal systems
and the B-spline fits' collocation and normal equations. numpy only.

A band matrix is given in row-band storage: ``band[i, d] = A[i, i - lower + d]`` (entries
whose column falls outside the matrix are ignored), or, for the fits, row by row as the
values of a *staircase*: row i holds ``values[l, i]`` at column ``first[i] + l``.

Rows and unknowns grouped in blocks of s = max(lower, upper) make A block tridiagonal,
C_I x_(I-1) + A_I x_I + B_I x_(I+1) = f_I, which is solved by block cyclic reduction
(Golub–Van Loan, *Matrix Computations*, 4th ed., §4.5.4; Heller, SIAM J. Numer. Anal. 13,
1976): each level eliminates the odd block rows from their even neighbours, halving the
system, and the values are substituted back. Every step is one array operation over all
the blocks of a level (the blocks are stored entry by entry, the block index last), so the
work is O(n s²) in O(s log n) numpy calls; the last 64 or fewer unknowns, and systems of
at most 128, are solved densely (``numpy.linalg.solve``, which pivots).

Cyclic reduction does not pivot. It is Gaussian elimination on a symmetric permutation of
A, so it needs nonsingular principal submatrices: true for the matrices solved here —
B-spline collocation matrices are totally positive (de Boor, *A Practical Guide to
Splines*, ch. XIII), normal equations are positive definite, the Hermite systems are
diagonally dominant. Every solve is checked by its residual; a solve whose backward error
exceeds `BACKWARD_TOL` (a matrix that needs pivoting) is redone by a band LU with partial
pivoting (`_solve_pivoting`, slower: one step per row).
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["solve_band", "solve_staircase", "solve_tridiagonal", "solve_cyclic",
           "SingularMatrixError", "BACKWARD_TOL"]

DENSE = 64             # at most this many unknowns left in the reduction: solve densely
DENSE_SYSTEM = 128     # a whole system this small is solved densely (measured faster)
BACKWARD_TOL = 1e-12   # max |b - A x| <= BACKWARD_TOL (|A| |x| + |b|) (inf-norms), or pivot


class SingularMatrixError(ValueError):
    """The band matrix is singular (an exactly zero pivot)."""


def solve_band(band: Any, rhs: Any, lower: int, upper: int) -> np.ndarray:
    """Solve A X = B for A in row-band storage ``band`` (n, lower + upper + 1).

    ``rhs`` has shape (n,) or (n, k); the result is shaped like it. Raises
    `SingularMatrixError` (a ValueError) for a singular matrix and ValueError for a
    ``rhs`` of the wrong length.

    Examples
    --------
    >>> band = np.array([[0.0, 2.0, 1.0], [1.0, 2.0, 1.0], [1.0, 2.0, 0.0]])
    >>> solve_band(band, [3.0, 4.0, 3.0], 1, 1).tolist()
    [1.0, 1.0, 1.0]
    """
    r = np.array(band, dtype=float).T              # r[d, i] = A[i, i - lower + d]
    b = np.asarray(rhs, dtype=float)
    n = r.shape[1]
    if r.shape != (lower + upper + 1, n) or b.shape[:1] != (n,):
        raise ValueError(f"rhs must have {n} rows, got shape {b.shape}")
    for d in range(lower):                         # entries left of column 0 ...
        r[d, :lower - d] = 0.0
    for d in range(lower + 1, lower + upper + 1):  # ... and right of column n - 1
        r[d, max(0, n - d + lower):] = 0.0
    x = solve_staircase(np.ascontiguousarray(r), np.arange(n) - lower, b.reshape(n, -1))
    return x.reshape(b.shape)


def solve_staircase(values: np.ndarray, first: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Solve A X = B where row i of A holds ``values[l, i]`` at column ``first[i] + l``
    and is zero elsewhere (the B-spline collocation rows: degree + 1 basis values a row,
    ``first`` nondecreasing). Entries whose column falls outside the matrix must be zero.
    ``values`` is (w, n), ``rhs`` (n, k); the result is (n, k).

    Examples
    --------
    >>> values = np.array([[2.0, 1.0], [1.0, 2.0]])               # rows (2, 1), (1, 2)
    >>> solve_staircase(values, np.array([0, 0]), np.array([[3.0], [3.0]])).ravel().tolist()
    [1.0, 1.0]
    """
    n, k = rhs.shape
    first = np.asarray(first)
    if n <= DENSE_SYSTEM:
        return _solve_dense(values, first, rhs)
    shift = first - np.arange(n)                   # column of values[0, i] minus i
    lower = int(max(0, -shift.min()))
    upper = int(max(0, shift.max() + values.shape[0] - 1))
    s = max(lower, upper, 1)
    w = _block_rows(values, first, rhs, s)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        _reduce(w, s, k)                           # x[I·s + r] is left in w[r, 3s:, I]
    x = np.empty((n, k))
    # x[I·s + r] = w[r, 3s:, I]
    full = n // s
    x[:full * s].reshape(full, s, k)[...] = w[:, 3 * s:, :full].transpose(2, 0, 1)
    if full * s < n:
        x[full * s:] = w[:n - full * s, 3 * s:, full]
    if not _backward_ok(values, first, rhs, x.T):
        return _solve_pivoting(values, first, rhs, lower, upper)
    return x


def _dense_matrix(values: np.ndarray, first: np.ndarray) -> np.ndarray:
    n = values.shape[1]
    cols = first + np.arange(values.shape[0])[:, None]
    inside = (cols >= 0) & (cols < n)
    a = np.zeros((n, n))
    a[np.nonzero(inside)[1], cols[inside]] = values[inside]
    return a


def _solve_dense(values: np.ndarray, first: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    try:
        x: np.ndarray = np.linalg.solve(_dense_matrix(values, first), rhs)
    except np.linalg.LinAlgError:
        raise SingularMatrixError("matrix is singular (a zero pivot)") from None
    return x


def _backward_ok(values: np.ndarray, first: np.ndarray, rhs: np.ndarray,
                 xt: np.ndarray) -> bool:
    """max |b - A x| <= BACKWARD_TOL (|A|_inf |x|_inf + |b|_inf): a normwise backward error
    (Higham, *Accuracy and Stability of Numerical Algorithms*, §7.1) of ``xt`` = Xᵀ."""
    if not np.all(np.isfinite(xt)):
        return False
    k, n = xt.shape
    pad = values.shape[0]
    padded = np.zeros((k, n + 2 * pad))                # columns outside read as zero
    padded[:, pad:pad + n] = xt
    residual = rhs.T.copy()
    term = np.empty((k, n))
    for j in range(values.shape[0]):
        np.take(padded, first + (j + pad), axis=1, out=term)
        term *= values[j]
        residual -= term
    norm_a = np.abs(values).sum(axis=0).max()
    bound = norm_a * np.abs(xt).max() + np.abs(rhs).max()
    return bool(np.abs(residual).max() <= BACKWARD_TOL * bound)


def _block_rows(values: np.ndarray, first: np.ndarray, rhs: np.ndarray, s: int) -> np.ndarray:
    """The block tridiagonal system as one array w (s, 3s + k, m), entry by entry, block
    index last: w[r, :, I] is row I·s + r, columns [C_I | A_I | B_I | f_I] (block columns
    I - 1, I, I + 1 and the right-hand side). Padding rows are identity rows."""
    n, k = rhs.shape
    m = -(-n // s)
    width = 3 * s + k
    w = np.zeros((s, width, m))
    rows = np.arange(n)
    big = rows // s
    # value l of row i = I·s + r sits at column first_i + l = (I - 1)·s + rel: w[r, rel, I]
    base = ((rows - big * s) * width + first - big * s + s) * m + big
    flat = w.reshape(-1)
    for l in range(values.shape[0]):                   # zeros outside land in C_0, B_(m-1)
        flat[base + l * m] = values[l]
    padded = np.zeros((m * s, k))
    padded[:n] = rhs
    w[:, 3 * s:] = padded.reshape(m, s, k).transpose(1, 2, 0)
    for i in range(n, m * s):                          # identity rows pad the last block
        w[i % s, s + i % s, m - 1] = 1.0
    return w


def _bmm(a: np.ndarray, b: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """Blockwise products a_I b_I for (s, t, m) and (t, u, m) stacks."""
    return np.einsum("ijn,jkn->ikn", a, b, out=out)


def _block_inverse(a: np.ndarray) -> np.ndarray:
    """Inverses of the (s, s) blocks of a (s, s, m) stack, by Gauss–Jordan without
    pivoting (closed forms for s = 1, 2)."""
    s = a.shape[0]
    if s == 1:
        return 1.0 / a
    if s == 2:
        inv = np.empty_like(a)
        inv[0, 0], inv[1, 1] = a[1, 1], a[0, 0]
        np.negative(a[0, 1], out=inv[0, 1])
        np.negative(a[1, 0], out=inv[1, 0])
        inv /= a[0, 0] * a[1, 1] - a[0, 1] * a[1, 0]
        return inv
    work = a.copy()
    inv = np.zeros_like(a)
    for i in range(s):
        inv[i, i] = 1.0
    for j in range(s):
        pivot = 1.0 / work[j, j]
        work[j] *= pivot
        inv[j] *= pivot
        factor = work[:, j].copy()
        factor[j] = 0.0
        work -= factor[:, None] * work[j][None]
        inv -= factor[:, None] * inv[j][None]
    return inv


def _reduce(w: np.ndarray, s: int, k: int) -> None:
    """Solve C_I x_(I-1) + A_I x_I + B_I x_(I+1) = f_I for the block rows w of
    `_block_rows` (C_0 and B_(m-1) are zero) in place: x_I is left in the f columns.

    Each level overwrites the odd block rows with [G | · | H | y] = A_o^-1 [C_o | · | B_o |
    f_o] (so x_o = y - G x_(o-1) - H x_(o+1)) and the even ones with the reduced system
    C' = -C_e G, A' = A_e - C_e H - B_e G, B' = -B_e H, f' = f_e - C_e y - B_e y on the
    view w[..., 0::2]; one scratch array sized for the first level holds the products."""
    m = w.shape[2]
    scratch = np.empty(s * (2 * s + k) * (m // 2 + 1))
    levels = []
    while w.shape[2] * s > DENSE:
        m = w.shape[2]
        ne, no = (m + 1) // 2, m // 2
        even, odd = w[..., 0::2], w[..., 1::2]
        inv = _block_inverse(odd[:, s:2 * s])
        t = scratch[:s * (2 * s + k) * no].reshape(s, 2 * s + k, no)
        _bmm(inv, odd[:, :s], out=t[:, :s])
        _bmm(inv, odd[:, 2 * s:], out=t[:, s:])
        odd[:, :s] = t[:, :s]                           # G
        odd[:, 2 * s:] = t[:, s:]                       # H | y
        g, hy = odd[:, :s], odd[:, 2 * s:]
        t = scratch[:s * (2 * s + k) * no].reshape(s, 2 * s + k, no)
        _bmm(even[:, 2 * s:3 * s, :no], g, out=t[:, :s])
        _bmm(even[:, 2 * s:3 * s, :no], hy, out=t[:, s:])   # B_e [G | H | y], next odd
        even[:, 2 * s:3 * s] = 0.0
        even[:, s:, :no] -= t                           # [A | B | f] -= B_e [G | H | y]
        t = scratch[:s * (2 * s + k) * (ne - 1)].reshape(s, 2 * s + k, ne - 1)
        _bmm(even[:, :s, 1:], g[..., :ne - 1], out=t[:, :s])
        _bmm(even[:, :s, 1:], hy[..., :ne - 1], out=t[:, s:])   # C_e [G | H | y], odd before
        even[:, :s, 0] = 0.0
        np.negative(t[:, :s], out=even[:, :s, 1:])
        even[:, s:2 * s, 1:] -= t[:, s:2 * s]
        even[:, 3 * s:, 1:] -= t[:, 2 * s:]
        levels.append(w)
        w = even
    _reduce_dense(w, s, k)
    for w in reversed(levels):                          # x_o = y - G x_(o-1) - H x_(o+1)
        m = w.shape[2]
        ne, no = (m + 1) // 2, m // 2
        even, odd = w[..., 0::2], w[..., 1::2]
        xe, xo = even[:, 3 * s:], odd[:, 3 * s:]
        t = scratch[:s * k * no].reshape(s, k, no)
        xo -= _bmm(odd[:, :s], xe[..., :no], out=t)
        nn = min(no, ne - 1)
        xo[..., :nn] -= _bmm(odd[:, 2 * s:3 * s, :nn], xe[..., 1:nn + 1], out=t[..., :nn])


def _reduce_dense(w: np.ndarray, s: int, k: int) -> None:
    m = w.shape[2]
    blocks = np.zeros((m, s, m, s))
    i = np.arange(m)
    blocks[i, :, i, :] = w[:, s:2 * s].transpose(2, 0, 1)
    blocks[i[1:], :, i[:-1], :] = w[:, :s, 1:].transpose(2, 0, 1)
    blocks[i[:-1], :, i[1:], :] = w[:, 2 * s:3 * s, :-1].transpose(2, 0, 1)
    f = w[:, 3 * s:].transpose(2, 0, 1).reshape(m * s, k)
    try:
        x = np.linalg.solve(blocks.reshape(m * s, m * s), f)
    except np.linalg.LinAlgError:
        x = np.full((m * s, k), np.nan)                 # caught by the residual check
    w[:, 3 * s:] = x.reshape(m, s, k).transpose(1, 2, 0)


def _solve_pivoting(values: np.ndarray, first: np.ndarray, rhs: np.ndarray,
                    lower: int, upper: int) -> np.ndarray:
    """Band LU with partial pivoting, one elimination step per column (LAPACK's dgbtf2
    scheme, Golub–Van Loan §4.3.5); row i is stored from column i - lower,
    a[i, c] = A[i, i - lower + c], wide enough for the fill-in of the row swaps (U gets
    lower + upper superdiagonals)."""
    n, k = rhs.shape
    width = 2 * lower + upper + 1
    a = np.zeros((n, width))
    b = np.array(rhs, dtype=float)
    cols = first + np.arange(values.shape[0])[:, None]
    c = cols - np.arange(n) + lower
    inside = (cols >= 0) & (cols < n)
    a[np.nonzero(inside)[1], c[inside]] = values[inside]
    for i in range(n):
        depth = min(lower, n - 1 - i)
        t = np.arange(depth + 1)
        column = a[i + t, lower - t]                   # column i in rows i .. i + depth
        piv = int(np.argmax(np.abs(column)))
        if column[piv] == 0.0:
            raise SingularMatrixError("matrix is singular (a zero pivot)")
        if piv:                                        # columns i .. i + lower + upper
            row = a[i, lower:].copy()
            a[i, lower:] = a[i + piv, lower - piv:width - piv]
            a[i + piv, lower - piv:width - piv] = row
            b[[i, i + piv]] = b[[i + piv, i]]
        for d in range(1, depth + 1):
            factor = a[i + d, lower - d] / a[i, lower]
            a[i + d, lower - d:width - d] -= factor * a[i, lower:]
            b[i + d] -= factor * b[i]
    x = np.zeros((n, k))
    for i in range(n - 1, -1, -1):
        span = min(width - lower, n - i)
        x[i] = (b[i] - a[i, lower + 1:lower + span] @ x[i + 1:i + span]) / a[i, lower]
    return x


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
