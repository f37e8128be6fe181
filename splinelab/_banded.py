"""Banded linear systems: the one solver behind the Hermite splines' tridiagonal systems
and the B-spline fits' collocation and normal equations. numpy only.

A band matrix is given in row-band storage: ``band[i, d] = A[i, i - lower + d]`` (entries
whose column falls outside the matrix are ignored), or, for the fits, row by row as the
values of a *staircase*: row i holds ``values[l, i]`` at column ``first[i] + l``.

Rows and unknowns grouped in blocks of s = max(lower, upper) make A block tridiagonal,
A_I x_I + C_I x_(I-1) + B_I x_(I+1) = f_I, which is solved by block cyclic reduction
(Golub–Van Loan, *Matrix Computations*, 4th ed., §4.5.4; Heller, SIAM J. Numer. Anal. 13,
1976): each level eliminates the odd block rows from their even neighbours, halving the
system, and the values are substituted back. Every step is one array operation over all
the blocks of a level (the blocks are stored entry by entry, the block index last), so the
work is O(n s²) in O(s log n) numpy calls; the last 64 or fewer unknowns, and systems of
at most 128, are solved densely (``numpy.linalg.solve``, which pivots). The bandwidth is
that of the nonzero entries (cubic interpolation with averaging knots: 2, so 2 x 2 blocks,
though the clamped end rows' zeros reach 3 off the diagonal). Every level is written to a
new contiguous array in one workspace, which is kept for the next solve
(`splinelab._workspace`: fresh memory's page faults cost more than the arithmetic).

Cyclic reduction does not pivot. It is Gaussian elimination on a symmetric permutation of
A, so it needs nonsingular principal submatrices: true for the matrices solved here —
B-spline collocation matrices are totally positive (de Boor, *A Practical Guide to
Splines*, ch. XIII), normal equations are positive definite, the Hermite systems are
diagonally dominant. Every solve is checked by its residual, computed from the block rows
(which the reduction leaves intact): a solve whose backward error exceeds `BACKWARD_TOL`
(a matrix that needs pivoting) is redone by a band LU with partial pivoting
(`_solve_pivoting`, slower: one step per row); one whose residual exceeds `REFINE_TOL`
|b| (ill-conditioned: high degree, very uneven parameters) is refined once, x += A^-1 (b -
A x) by the same reduction (Golub–Van Loan §3.5.3).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ._workspace import borrow, give_back

__all__ = ["solve_band", "solve_staircase", "solve_tridiagonal", "solve_cyclic",
           "SingularMatrixError", "BACKWARD_TOL"]

DENSE = 64             # at most this many unknowns left in the reduction: solve densely
DENSE_SYSTEM = 128     # a whole system this small is solved densely (measured faster)
BACKWARD_TOL = 1e-12   # max |b - A x| <= BACKWARD_TOL (|A| |x| + |b|) (inf-norms), or pivot
REFINE_TOL = 1e-14     # max |b - A x| > REFINE_TOL |b|_inf: refine x once (A dx = b - A x)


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
    lower, upper = _bandwidth(values, shift)
    s = max(lower, upper, 1)
    m = -(-n // s)
    width = 3 * s + k
    size = s * width * m                           # the block rows w, left intact
    work = borrow(size + _reduce_size(m, s, k))
    w = _block_rows(values, shift, rhs, s, work[:size], work[size:size + 3 * n])
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        xb, rest = _reduce(w, s, work[size:])      # x[I·s + r] = xb[r, :, I]
        ok, residual = _backward_ok(w, xb, values, rest)
        if ok and np.abs(residual).max() > REFINE_TOL * np.abs(rhs).max():
            xb = xb.copy()                         # one step of iterative refinement
            f = w[:, 3 * s:].copy()
            np.negative(residual, out=w[:, 3 * s:])
            xb += _reduce(w, s, work[size:])[0]
            w[:, 3 * s:] = f
            ok = _backward_ok(w, xb, values, work[size:])[0]
        x = xb.transpose(2, 0, 1).reshape(-1, k)[:n].copy()
    del w, xb, rest, residual
    give_back(work)
    if not ok:
        return _solve_pivoting(values, first, rhs, lower, upper)
    return x


def _bandwidth(values: np.ndarray, shift: np.ndarray) -> tuple[int, int]:
    """(lower, upper) of the nonzero entries, row i's entry l sitting shift[i] + l right of
    the diagonal. Only nonzeros count (the clamped ends' collocation rows (1, 0, 0, 0) and
    (0, 0, 0, 1) would widen the band by one each side): searched from the outermost
    staircase entry inwards until no entry further out is left."""
    w = values.shape[0]
    lower = upper = 0
    most, least = int(shift.max()), int(shift.min())
    for l in range(w):                             # leftmost entries: values[l] at shift + l
        if -(least + l) <= lower:
            break
        lower = max(lower, -int(np.where(values[l] != 0, shift, most + w).min()) - l)
    for l in range(w - 1, -1, -1):                 # rightmost entries
        if most + l <= upper:
            break
        upper = max(upper, int(np.where(values[l] != 0, shift, least - w).max()) + l)
    return lower, upper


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


def _backward_ok(w: np.ndarray, xb: np.ndarray, values: np.ndarray,
                 scratch: np.ndarray) -> tuple[bool, np.ndarray]:
    """max |b - A x| <= BACKWARD_TOL (|A|_inf |x|_inf + |b|_inf): a normwise backward error
    (Higham, *Accuracy and Stability of Numerical Algorithms*, §7.1) of the block solution
    ``xb`` (s, k, m) of `_reduce`. The residual is computed from the block rows ``w``, which
    the reduction leaves intact, as f_I - [A_I | C_I | B_I] [x_I; x_(I-1); x_(I+1)] (one
    blockwise product); ``scratch`` holds at least 4 s k m floats. Returns the verdict and
    the residual A x - b, (s, k, m), in ``scratch``."""
    s, k, m = xb.shape
    x_max = float(np.abs(xb).max())
    if not np.isfinite(x_max):
        return False, xb
    stacked = scratch[:3 * s * k * m].reshape(3 * s, k, m)     # [x_I; x_(I-1); x_(I+1)]
    stacked[:s] = xb
    stacked[s:2 * s, :, 0] = 0.0
    stacked[s:2 * s, :, 1:] = xb[..., :-1]
    stacked[2 * s:, :, -1] = 0.0
    stacked[2 * s:, :, :-1] = xb[..., 1:]
    residual = _bmm(w[:, :3 * s], stacked,
                    out=scratch[3 * s * k * m:4 * s * k * m].reshape(s, k, m))
    residual -= w[:, 3 * s:]
    norm_a = float(np.abs(values).sum(axis=0).max())
    bound = norm_a * x_max + float(np.abs(w[:, 3 * s:]).max())
    return bool(np.abs(residual).max() <= BACKWARD_TOL * bound), residual


def _block_rows(values: np.ndarray, shift: np.ndarray, rhs: np.ndarray, s: int,
                out: np.ndarray, scratch: np.ndarray) -> np.ndarray:
    """The block tridiagonal system as one array w (s, 3s + k, m) in ``out`` (flat, s (3s +
    k) m floats), entry by entry, block index last: w[r, :, I] is row I·s + r, columns
    [A_I | C_I | B_I | f_I] (block columns I, I - 1, I + 1 and the right-hand side).
    Padding rows are identity rows. ``scratch`` (3n floats) holds the index arrays.

    Row i = I·s + r's value l sits at column i + shift_i + l, rel = shift_i + r + l columns
    right of block column I's first: rel in [-s, 2s) for every nonzero (s is at least the
    bandwidth); entries elsewhere are zeros and are left out."""
    n, k = rhs.shape
    wd = values.shape[0]
    m = -(-n // s)
    width = 3 * s + k
    out[:] = 0.0
    w = out.reshape(s, width, m)
    ints = scratch.view(np.intp).reshape(3, n)
    start, base, index = ints
    np.divmod(np.arange(n), s, out=(index, base))  # index = I, base = r
    np.add(shift, base, out=start)                 # rel of value 0
    base *= width * m
    base += index                                  # flat index of w[r, 0, I]
    low, high = int(start.min()), int(start.max())
    rel = np.arange(low, high + wd)
    table = (np.where(rel < 0, rel + 2 * s, np.where(rel < s, rel, rel + s))) * m
    start -= low
    for l in range(wd):
        np.take(table, start, out=index)
        index += base
        if low + l >= -s and high + l < 2 * s:
            out[index] = values[l]
        else:                                      # zeros off the band: leave them out
            keep = (start >= -s - low) & (start < 2 * s - low)
            out[index[keep]] = values[l][keep]
        start += 1
    whole = n // s
    w[:, 3 * s:, :whole] = rhs[:whole * s].reshape(whole, s, k).transpose(1, 2, 0)
    if whole < m:
        w[:n - whole * s, 3 * s:, whole] = rhs[whole * s:]
        pad = np.arange(n - whole * s, s)          # identity rows pad the last block
        w[pad, pad, m - 1] = 1.0
    return w


def _bmm(a: np.ndarray, b: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """Blockwise products a_I b_I for (s, t, m) and (t, u, m) stacks."""
    return np.einsum("ijn,jkn->ikn", a, b, out=out)


def _block_inverse(a: np.ndarray, spare: np.ndarray | None = None) -> np.ndarray:
    """Inverses of the (s, s) blocks of a (s, s, m) stack, by Gauss–Jordan without
    pivoting (closed forms for s = 1, 2; for s = 2 in ``spare``, (s² + 1) m floats, if
    given)."""
    s, m = a.shape[0], a.shape[2]
    if s == 1:
        return 1.0 / a
    if s == 2:
        if spare is None:
            spare = np.empty(5 * m)
        inv, det = spare[:4 * m].reshape(2, 2, m), spare[4 * m:5 * m]
        np.multiply(a[0, 0], a[1, 1], out=det)
        np.multiply(a[0, 1], a[1, 0], out=inv[0, 0])
        det -= inv[0, 0]
        np.divide(1.0, det, out=det)
        np.multiply(a[::-1, ::-1].transpose(1, 0, 2), det, out=inv)   # [[a11, a01], [a10, a00]]
        inv[0, 1] *= -1.0
        inv[1, 0] *= -1.0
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


def _reduce_size(m: int, s: int, k: int) -> int:
    """Floats of workspace `_reduce` (then `_backward_ok`) needs for m blocks of size s and
    k right-hand sides."""
    half = m // 2 + 1
    size = (s * (2 * s + k) + s * s + 1) * half            # products; block inverses
    top = m
    while m * s > DENSE:                                   # [G | H | y], next level, x
        size += s * (2 * s + k) * (m // 2) + s * (3 * s + k) * ((m + 1) // 2) + s * k * m
        m = (m + 1) // 2
    return size + s * k * m + 4 * s * k * top              # x at the bottom; residual


def _reduce(w: np.ndarray, s: int, work: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Solve A_I x_I + C_I x_(I-1) + B_I x_(I+1) = f_I for the block rows w of
    `_block_rows` (C_0 and B_(m-1) are zero); returns x as (s, k, m), x_I = x[..., I], and
    the unused rest of ``work``. ``w`` is left intact: every level, every x is a new
    contiguous array in ``work`` (`_reduce_size` floats).

    Each level computes [G | H | y] = A_o^-1 [C_o | B_o | f_o] for the odd block rows (so
    x_o = y - G x_(o-1) - H x_(o+1)) and the reduced system on the even ones,
    A' = A_e - C_e H - B_e G, C' = -C_e G, B' = -B_e H, f' = f_e - C_e y - B_e y (H, y of
    the odd row before, G, y of the one after): three blockwise products a level, two on
    the way back."""
    m = w.shape[2]
    width = w.shape[1]
    k = width - 3 * s
    s2, s3 = 2 * s, 3 * s
    half = m // 2 + 1
    scratch = work[:s * (s2 + k) * half]
    spare = work[s * (s2 + k) * half:(s * (s2 + k) + s * s + 1) * half]
    pos = (s * (s2 + k) + s * s + 1) * half

    def take(*shape: int) -> np.ndarray:
        nonlocal pos
        size = math.prod(shape)
        out = work[pos:pos + size].reshape(shape)
        pos += size
        return out

    levels = []
    while w.shape[2] * s > DENSE:
        m = w.shape[2]
        ne, no = (m + 1) // 2, m // 2
        odd, even = w[..., 1::2], w[..., 0::2]
        ghy = _bmm(_block_inverse(odd[:, :s], spare), odd[:, s:], out=take(s, s2 + k, no))
        reduced = take(s, width, ne)
        reduced[...] = even
        t = _bmm(even[:, s2:s3, :no], ghy, out=scratch[:s * (s2 + k) * no].reshape(
            s, s2 + k, no))                                       # B_e [G | H | y]_next
        reduced[:, :s, :no] -= t[:, :s]
        np.negative(t[:, s:s2], out=reduced[:, s2:s3, :no])
        reduced[:, s3:, :no] -= t[:, s2:]
        t = _bmm(even[:, s:s2, 1:], ghy[..., :ne - 1], out=t[..., :ne - 1])   # C_e [...]_prev
        reduced[:, :s, 1:] -= t[:, s:s2]
        np.negative(t[:, :s], out=reduced[:, s:s2, 1:])
        reduced[:, s3:, 1:] -= t[:, s2:]
        levels.append(ghy)
        w = reduced
    x = _reduce_dense(w, s, take(s, k, w.shape[2]))
    for ghy in reversed(levels):                                  # x_o = y - G x_e - H x_e
        no, ne = ghy.shape[2], x.shape[2]
        full = take(s, k, ne + no)
        full[..., 0::2] = x
        xo = full[..., 1::2]
        t = scratch[:s * k * no].reshape(s, k, no)
        np.subtract(ghy[:, s2:], _bmm(ghy[:, :s], x[..., :no], out=t), out=xo)
        nn = min(no, ne - 1)
        xo[..., :nn] -= _bmm(ghy[:, s:s2, :nn], x[..., 1:nn + 1], out=t[..., :nn])
        x = full
    return x, work[pos:]


def _reduce_dense(w: np.ndarray, s: int, out: np.ndarray) -> np.ndarray:
    m = w.shape[2]
    k = w.shape[1] - 3 * s
    blocks = np.zeros((m, s, m, s))
    i = np.arange(m)
    blocks[i, :, i, :] = w[:, :s].transpose(2, 0, 1)
    blocks[i[1:], :, i[:-1], :] = w[:, s:2 * s, 1:].transpose(2, 0, 1)
    blocks[i[:-1], :, i[1:], :] = w[:, 2 * s:3 * s, :-1].transpose(2, 0, 1)
    f = w[:, 3 * s:].transpose(2, 0, 1).reshape(m * s, k)
    try:
        x = np.linalg.solve(blocks.reshape(m * s, m * s), f)
    except np.linalg.LinAlgError:
        x = np.full((m * s, k), np.nan)                 # caught by the residual check
    out[...] = x.reshape(m, s, k).transpose(1, 2, 0)
    return out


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
    inside = (cols >= 0) & (cols < n) & (c >= 0) & (c < width)   # zeros off a trimmed band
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
