"""Fitting B-spline curves to data points: interpolation, least squares and smoothing.

Data points Q_0 ... Q_m get parameters ū_k (`parameters`: uniform, centripetal or chordal
spacing), a knot vector is placed from them (`averaging_knots`, `approximation_knots`) and the
control points solve a linear system in the collocation matrix N[k, i] = N_{i,p}(ū_k):

* `interpolate`: N P = Q, square and banded (The NURBS Book §9.2.1, eqs. 9.3-9.8);
* `least_squares`: n_ctrl < m + 1 control points minimizing sum_k |Q_k - C(ū_k)|², ends
  interpolated (The NURBS Book §9.4.1, eqs. 9.63-9.69) or free (as scipy's make_lsq_spline);
* `smoothing`: a P-spline, least squares plus lam·|D_r P|² with D_r the r-th difference of
  the control points (Eilers & Marx, Statistical Science 11, 1996).

Every function returns a `splinelab.BSpline` (clamped knots on [0, 1]). numpy only.
"""

from __future__ import annotations

import numpy as np

from ._validate import as_flag, as_int, as_knots, as_points, as_real, as_vector
from .basis import _nonzero_basis as nonzero_basis
from .basis import bspline_basis, find_span
from .curves.bspline import BSpline
from .curves.cardinal import ALPHAS

__all__ = [
    "PARAMETRIZATIONS", "parameters", "averaging_knots", "approximation_knots",
    "collocation_matrix", "bandwidth", "solve_banded", "difference_matrix",
    "interpolate", "least_squares", "smoothing", "fit_error",
]

BAND_RTOL = 1e-13  # basis values below this (relative) count as zero in the band
PARAMETRIZATIONS = tuple(ALPHAS)  # ("uniform", "centripetal", "chordal"): gaps |ΔQ|^alpha


def _method(parametrization) -> float:
    if not isinstance(parametrization, str) or parametrization not in ALPHAS:
        raise ValueError(f"parametrization must be one of {list(PARAMETRIZATIONS)}, "
                         f"got {parametrization!r}")
    return ALPHAS[parametrization]


def parameters(points, parametrization: str = "chordal") -> np.ndarray:
    """ū_0 = 0, ū_k - ū_{k-1} proportional to |Q_k - Q_{k-1}|^alpha, ū_m = 1.

    alpha = 0 (uniform), 1/2 (centripetal, Lee 1989), 1 (chordal) (The NURBS Book eqs. 9.4-9.6).
    Repeated consecutive points have no chord and raise ValueError (except uniform).

    Parameters
    ----------
    points : array_like, shape (m + 1, dim)
    parametrization : {"uniform", "centripetal", "chordal"}

    Returns
    -------
    ndarray, shape (m + 1,)

    Raises
    ------
    ValueError
        For an unknown parametrization, or coincident consecutive points (non-uniform).

    Examples
    --------
    >>> from splinelab import fit
    >>> fit.parameters([[0, 0], [3, 4], [3, 5]]).tolist()          # chords 5 and 1
    [0.0, 0.8333333333333334, 1.0]
    """
    alpha = _method(parametrization)
    q = as_points(points, "points", min_points=2)
    chords = np.linalg.norm(np.diff(q, axis=0), axis=1)
    if alpha and np.any(chords == 0):
        k = int(np.argmax(chords == 0))
        raise ValueError(f"points {k} and {k + 1} coincide: a {parametrization} "
                         "parametrization needs distinct consecutive points")
    gaps = chords**alpha if alpha else np.ones_like(chords)
    u = np.concatenate([[0.0], np.cumsum(gaps)]) / gaps.sum()
    u[-1] = 1.0
    return u


def _params(params, n_points: int) -> np.ndarray:
    u = as_vector(params, "params", length=n_points)
    if u[0] != 0.0 or u[-1] != 1.0 or np.any(np.diff(u) <= 0):
        raise ValueError("params must increase strictly from 0 to 1")
    return u


def _clamped(interior, degree: int) -> np.ndarray:
    return np.concatenate([np.zeros(degree + 1), interior, np.ones(degree + 1)])


def averaging_knots(params, degree: int = 3) -> np.ndarray:
    """Knots for interpolation: u_{j+p} = (1/p) sum_{i=j}^{j+p-1} ū_i, j = 1 .. n - p
    (The NURBS Book eq. 9.8), degree + 1 equal knots at 0 and at 1; n + 1 = len(params).

    Every knot span then holds a parameter, so the collocation matrix is nonsingular
    (Schoenberg-Whitney) and banded.

    Parameters
    ----------
    params : array_like, shape (n + 1,)
    degree : int

    Returns
    -------
    ndarray, shape (n + degree + 2,)

    Raises
    ------
    ValueError
        If params do not increase from 0 to 1 or there are too few of them.

    Examples
    --------
    >>> from splinelab import fit
    >>> fit.averaging_knots([0, 0.25, 0.5, 1], 2).tolist()        # (0.25 + 0.5) / 2
    [0.0, 0.0, 0.0, 0.375, 1.0, 1.0, 1.0]
    """
    p = as_int(degree, "degree", minimum=1)
    u = as_vector(params, "params")
    if u.size < p + 1:
        raise ValueError(f"degree {p} needs at least {p + 1} params, got {u.size}")
    n = u.size - 1
    windows = np.lib.stride_tricks.sliding_window_view(u[1:n], p) if n > p else np.empty((0, p))
    interior = windows.mean(axis=1)  # row j - 1: ū_j .. ū_{j+p-1}
    return _clamped(interior, p)


def approximation_knots(params, n_ctrl: int, degree: int = 3) -> np.ndarray:
    """Knots for a least-squares fit with n_ctrl = n + 1 control points to m + 1 parameters:
    d = (m + 1)/(n - p + 1), u_{p+j} = (1 - a) ū_{i-1} + a ū_i with i = int(j d), a = j d - i,
    j = 1 .. n - p (The NURBS Book eqs. 9.68-9.69): every knot span holds a parameter.

    Parameters
    ----------
    params : array_like, shape (m + 1,)
    n_ctrl : int
        Number of control points, degree + 1 <= n_ctrl <= m + 1.
    degree : int

    Returns
    -------
    ndarray, shape (n_ctrl + degree + 1,)

    Raises
    ------
    ValueError
        If n_ctrl is out of range or params do not increase from 0 to 1.

    Examples
    --------
    >>> import numpy as np
    >>> from splinelab import fit
    >>> fit.approximation_knots(np.linspace(0, 1, 7), 4, 2).round(12).tolist()
    [0.0, 0.0, 0.0, 0.416666666667, 1.0, 1.0, 1.0]
    """
    p = as_int(degree, "degree", minimum=1)
    u = as_vector(params, "params")
    n1 = as_int(n_ctrl, "n_ctrl", minimum=p + 1)
    if n1 > u.size:
        raise ValueError(f"n_ctrl must be at most the number of params ({u.size}), got {n1}")
    n, m = n1 - 1, u.size - 1
    d = (m + 1) / (n - p + 1)
    j = np.arange(1, n - p + 1)
    i = np.floor(j * d).astype(int)
    a = j * d - i
    interior = (1 - a) * u[i - 1] + a * u[i]
    return _clamped(interior, p)


def collocation_matrix(params, knots, degree: int = 3) -> np.ndarray:
    """N[k, i] = N_{i,degree}(ū_k), shape (len(params), n_ctrl).

    Parameters
    ----------
    params : array_like, shape (m + 1,)
    knots : array_like
    degree : int

    Returns
    -------
    ndarray, shape (m + 1, n_ctrl)

    Examples
    --------
    >>> from splinelab import fit
    >>> fit.collocation_matrix([0, 0.5, 1], [0, 0, 0, 1, 1, 1], 2).tolist()
    [[1.0, 0.0, 0.0], [0.25, 0.5, 0.25], [0.0, 0.0, 1.0]]
    """
    return bspline_basis(knots, degree, as_vector(params, "params"))


def bandwidth(matrix, rtol: float = 0.0) -> tuple[int, int]:
    """(lower, upper): how many diagonals below and above the main one hold entries larger
    than rtol·max|a| (rtol = 1e-13 ignores basis values that are zero up to rounding, e.g.
    N_i(ū) for a parameter one ulp beside the end of N_i's support).

    Parameters
    ----------
    matrix : array_like, shape (n, k)
    rtol : float
        Nonnegative threshold relative to the largest entry.

    Returns
    -------
    (int, int)

    Examples
    --------
    >>> from splinelab import fit
    >>> fit.bandwidth([[2, 1, 0], [1, 2, 1], [0, 1, 2]])
    (1, 1)
    """
    a = np.abs(np.asarray(matrix, dtype=float))
    rows, cols = np.nonzero(a > as_real(rtol, "rtol", nonnegative=True) * a.max(initial=0.0))
    if rows.size == 0:
        return 0, 0
    return int(max(0, (rows - cols).max())), int(max(0, (cols - rows).max()))


def solve_banded(matrix, rhs, lower: int, upper: int) -> np.ndarray:
    """Solve A X = B for a banded square A (entries outside the band are ignored): the band is
    copied into row-band storage and solved there by block cyclic reduction
    (`_solve_row_band`), O(n·max(lower, upper)²) work instead of O(n³).

    No pivoting is needed for B-spline collocation matrices: they are totally positive
    (de Boor, "A Practical Guide to Splines", ch. XIII; The NURBS Book §9.2.1). A zero pivot
    raises ValueError.

    Parameters
    ----------
    matrix : array_like, shape (n, n)
    rhs : array_like, shape (n,) or (n, k)
    lower, upper : int
        Numbers of diagonals below and above the main one.

    Returns
    -------
    ndarray, shaped like ``rhs``

    Raises
    ------
    ValueError
        If the matrix is not square, rhs has the wrong length or a pivot is zero.

    Examples
    --------
    >>> from splinelab import fit
    >>> fit.solve_banded([[2, 1, 0], [1, 2, 1], [0, 1, 2]], [3, 4, 3], 1, 1).tolist()
    [1.0, 1.0, 1.0]
    """
    a = np.asarray(matrix, dtype=float)
    lo = as_int(lower, "lower", minimum=0)
    up = as_int(upper, "upper", minimum=0)
    n = a.shape[0]
    if a.ndim != 2 or a.shape != (n, n):
        raise ValueError(f"matrix must be square, got shape {a.shape}")
    i, d = np.indices((n, lo + up + 1))
    j = i - lo + d  # column of band entry (i, d)
    inside = (j >= 0) & (j < n)
    band = np.zeros((n, lo + up + 1))
    band[inside] = a[i[inside], j[inside]]
    return _solve_row_band(band, rhs, lo, up)


def _solve_row_band(band: np.ndarray, rhs, lower: int, upper: int) -> np.ndarray:
    """Solve the system in row-band storage band[i, d] = A[i, i - lower + d] (zero where the
    column falls outside the matrix) by block cyclic reduction.

    Rows and unknowns are grouped in blocks of s = max(lower, upper) (padded with identity
    rows), which makes A block tridiagonal: C_I x_(I-1) + A_I x_I + B_I x_(I+1) = f_I.
    Each level eliminates the odd block rows, x_I = A_I^-1 (f_I - C_I x_(I-1) - B_I x_(I+1)),
    from their even neighbours, halving the system (Golub–Van Loan, "Matrix Computations",
    §4.5.4 on block cyclic reduction); after log2(n/s) levels the values are substituted
    back. Every step is a batched s x s solve or product over all blocks of a level, so the
    work is O(n s^2) in O(log n) numpy calls. The diagonal blocks are solved with partial
    pivoting; a singular one raises ValueError.
    """
    r = np.asarray(band, dtype=float)
    b = np.array(rhs, dtype=float)
    n, lo, up = r.shape[0], lower, upper
    if r.shape != (n, lo + up + 1) or b.shape[0] != n:
        raise ValueError(f"rhs must have {n} rows, got shape {b.shape}")
    vec = b.ndim == 1
    b = b.reshape(n, -1)
    s = max(lo, up, 1)
    blocks = -(-n // s)
    # W[I, row, col]: block row I against the block columns I - 1, I, I + 1 (3s columns)
    w = np.zeros((blocks * s, 3 * s))
    rows = np.arange(n)
    cols = s + (rows % s)[:, None] - lo + np.arange(lo + up + 1)
    w[rows[:, None], cols] = r
    pad = np.arange(n, blocks * s)
    w[pad, s + pad % s] = 1.0                         # identity rows for the padding
    w = w.reshape(blocks, s, 3 * s)
    f = np.zeros((blocks * s, b.shape[1]))
    f[:n] = b
    x = _cyclic_reduction(w[:, :, :s], w[:, :, s:2 * s], w[:, :, 2 * s:],
                          f.reshape(blocks, s, -1))
    x = x.reshape(blocks * s, -1)[:n]
    return x[:, 0] if vec else x


def _block_solve(a, rhs):
    try:
        return np.linalg.solve(a, rhs)
    except np.linalg.LinAlgError:
        raise ValueError("matrix is singular (a zero pivot): do the knots satisfy "
                         "Schoenberg-Whitney?") from None


def _cyclic_reduction(c, a, b, f):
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


def _interpolation_band(params, knots, degree):
    """Row-band storage (lower = upper = degree) of the collocation matrix, built from the
    degree + 1 nonzero basis values per row (The NURBS Book A2.2), never the dense matrix."""
    n = params.size
    span = find_span(knots, degree, params)
    local = nonzero_basis(knots, degree, params, span)  # columns span - degree .. span
    offset = span - degree - np.arange(n)  # first column minus the row index
    if np.any(offset < -degree) or np.any(offset > 0):
        k = int(np.argmax((offset < -degree) | (offset > 0)))
        raise ValueError(f"knots: the parameter {params[k]:g} of point {k} lies outside the "
                         "support of its basis function (Schoenberg-Whitney fails)")
    band = np.zeros((n, 2 * degree + 1))
    cols = offset[:, None] + degree + np.arange(degree + 1)  # d = column - row + lower
    np.put_along_axis(band, cols, local, axis=1)
    return band


def _setup(points, degree, parametrization, params, min_points):
    p = as_int(degree, "degree", minimum=1)
    q = as_points(points, "points", min_points=max(2, min_points(p)))
    u = parameters(q, parametrization) if params is None else _params(params, q.shape[0])
    return q, p, u


def interpolate(points, degree: int = 3, *, parametrization: str = "chordal", params=None,
                knots=None) -> BSpline:
    """The B-spline of ``degree`` through every point: C(ū_k) = Q_k (The NURBS Book A9.1).

    ``params`` (default: from ``parametrization``) and ``knots`` (default: `averaging_knots`)
    may be given, e.g. to match another library. The square system N P = Q is built and
    solved in row-band storage (degree diagonals each side), O(n) memory and work.

    Parameters
    ----------
    points : array_like, shape (n + 1, dim)
        At least degree + 1 points.
    degree : int
    parametrization : {"uniform", "centripetal", "chordal"}
        How `parameters` spaces ū (when ``params`` is not given).
    params : array_like, optional
        ū, strictly increasing from 0 to 1, one per point.
    knots : array_like, optional
        len(points) + degree + 1 knots with domain [0, 1].

    Returns
    -------
    BSpline

    Raises
    ------
    ValueError
        For too few points, knots of the wrong length or domain, or knots that violate the
        Schoenberg–Whitney condition.

    Examples
    --------
    >>> import numpy as np
    >>> from splinelab import fit
    >>> q = np.array([[0, 0], [1, 2], [2, 1], [3, 3], [4, 0.0]])
    >>> c = fit.interpolate(q, 3)
    >>> bool(fit.fit_error(c, q, fit.parameters(q)).max() < 1e-12), c.n_ctrl
    (True, 5)
    """
    if params is None:
        _method(parametrization)
    q, p, u = _setup(points, degree, parametrization, params, lambda p: p + 1)
    kv = averaging_knots(u, p) if knots is None else as_knots(knots, p)
    if kv.size != q.shape[0] + p + 1:
        raise ValueError(f"knots must have len(points) + degree + 1 = {q.shape[0] + p + 1} "
                         f"entries, got {kv.size}")
    if kv[p] != 0.0 or kv[q.shape[0]] != 1.0:
        raise ValueError("knots must give the domain [0, 1] of the params")
    ctrl = _solve_row_band(_interpolation_band(u, kv, p), q, p, p)
    return BSpline(kv, ctrl, p)


def least_squares(points, n_ctrl: int, degree: int = 3, *, parametrization: str = "chordal",
                  params=None, knots=None, interpolate_ends: bool = True) -> BSpline:
    """The B-spline with ``n_ctrl`` control points closest to the points in the least-squares
    sense, sum_k |Q_k - C(ū_k)|² minimal (The NURBS Book §9.4.1).

    With ``interpolate_ends`` (the default) P_0 = Q_0 and P_n = Q_m are fixed and the inner
    control points solve the normal equations (N^T N) P = N^T R, R_k = Q_k - N_0(ū_k) Q_0 -
    N_n(ū_k) Q_m (eqs. 9.63-9.67); without it every control point is free (scipy's
    make_lsq_spline). ``knots`` default to `approximation_knots`. The solution is computed by
    an orthogonal factorization of N (numpy's lstsq), which solves the same normal equations
    without squaring N's condition number.

    Parameters
    ----------
    points : array_like, shape (m + 1, dim)
    n_ctrl : int
        degree + 1 <= n_ctrl <= m + 1.
    degree : int
    parametrization : {"uniform", "centripetal", "chordal"}
        How `parameters` spaces ū (when ``params`` is not given).
    params : array_like, optional
        ū, strictly increasing from 0 to 1, one per point.
    knots : array_like, optional
        n_ctrl + degree + 1 knots.
    interpolate_ends : bool
        Fix the end control points at the end points.

    Returns
    -------
    BSpline

    Raises
    ------
    ValueError
        If n_ctrl is out of range, the knots have the wrong length, or a knot span holds no
        parameter (the fit is not unique).

    Examples
    --------
    >>> import numpy as np
    >>> from splinelab import fit
    >>> q = np.array([[0, 0], [1, 2], [2, 1], [3, 3], [4, 0.0]])
    >>> c = fit.least_squares(q, 4, 2)
    >>> c.n_ctrl, c(0.0).tolist(), c(1.0).tolist()          # the ends are interpolated
    (4, [0.0, 0.0], [4.0, 0.0])
    """
    if params is None:
        _method(parametrization)
    q, p, u = _setup(points, degree, parametrization, params, lambda p: p + 1)
    n1 = as_int(n_ctrl, "n_ctrl", minimum=p + 1)
    ends = as_flag(interpolate_ends, "interpolate_ends")
    if n1 > q.shape[0]:
        raise ValueError(f"n_ctrl must be at most len(points) = {q.shape[0]}, got {n1}")
    kv = approximation_knots(u, n1, p) if knots is None else as_knots(knots, p)
    if kv.size != n1 + p + 1:
        raise ValueError(f"knots must have n_ctrl + degree + 1 = {n1 + p + 1} entries, "
                         f"got {kv.size}")
    n_mat = collocation_matrix(u, kv, p)
    ctrl = _penalized(n_mat, q, None, 0.0, ends)
    return BSpline(kv, ctrl, p)


def difference_matrix(n_ctrl: int, order: int = 2) -> np.ndarray:
    """D_r of shape (n_ctrl - r, n_ctrl): (D_r P)_i = r-th forward difference of P at i;
    D_2 rows are (1, -2, 1).

    Parameters
    ----------
    n_ctrl : int
    order : int
        0 <= order < n_ctrl.

    Returns
    -------
    ndarray, shape (n_ctrl - order, n_ctrl)

    Raises
    ------
    ValueError
        If order >= n_ctrl.

    Examples
    --------
    >>> from splinelab import fit
    >>> fit.difference_matrix(4).tolist()
    [[1.0, -2.0, 1.0, 0.0], [0.0, 1.0, -2.0, 1.0]]
    """
    n = as_int(n_ctrl, "n_ctrl", minimum=1)
    r = as_int(order, "order", minimum=0)
    if r >= n:
        raise ValueError(f"order must be less than n_ctrl = {n}, got {r}")
    return np.diff(np.eye(n), n=r, axis=0)


def _penalized(n_mat, q, d_mat, lam, ends):
    """Minimize |Q - N P|² + lam |D P|², optionally with P_0 = Q_0, P_n = Q_m fixed.

    Solved as the stacked least-squares problem [N; sqrt(lam) D] P = [Q; 0] (orthogonal
    factorization, not the squared normal matrix); its normal equations are
    (N^T N + lam D^T D) P = N^T Q.
    """
    n1 = n_mat.shape[1]
    ctrl = np.empty((n1, q.shape[1]))
    rows_a, rows_b = [n_mat], [q]
    if d_mat is not None and lam > 0:
        rows_a.append(np.sqrt(lam) * d_mat)
        rows_b.append(np.zeros((d_mat.shape[0], q.shape[1])))
    a, b = np.vstack(rows_a), np.vstack(rows_b)
    if ends:
        ctrl[0], ctrl[-1] = q[0], q[-1]
        b = b - np.outer(a[:, 0], q[0]) - np.outer(a[:, -1], q[-1])
        a = a[:, 1:-1]
    sol, _, rank, _ = np.linalg.lstsq(a, b, rcond=None)
    if rank < a.shape[1]:
        raise ValueError("knots leave a knot span without data points: the fit is not unique "
                         "(use fewer control points or the default knots)")
    if ends:
        ctrl[1:-1] = sol
    else:
        ctrl = sol
    return ctrl


def smoothing(points, n_ctrl: int, lam: float, degree: int = 3, *, order: int = 2,
              parametrization: str = "chordal", params=None, interpolate_ends: bool = False
              ) -> BSpline:
    """P-spline: minimize sum_k |Q_k - C(ū_k)|² + lam · sum_i |Δ^order P_i|² (Eilers & Marx
    1996) with ``n_ctrl`` control points on `approximation_knots`.

    lam = 0 is `least_squares`; as lam grows the control polygon straightens (order 2:
    collinear, equally spaced control points), so the curve tends to a straight segment.

    Parameters
    ----------
    points : array_like, shape (m + 1, dim)
    n_ctrl : int
    lam : float
        Nonnegative penalty weight λ.
    degree : int
    order : int
        Order of the penalized differences.
    parametrization : {"uniform", "centripetal", "chordal"}
        How `parameters` spaces ū (when ``params`` is not given).
    params : array_like, optional
        ū, strictly increasing from 0 to 1, one per point.
    interpolate_ends : bool

    Returns
    -------
    BSpline

    Raises
    ------
    ValueError
        If n_ctrl is out of range or lam is negative.

    Examples
    --------
    >>> import numpy as np
    >>> from splinelab import fit
    >>> t = np.linspace(0, 1, 50)
    >>> q = np.column_stack([t, np.sin(6 * t)])
    >>> u = fit.parameters(q)
    >>> loose, stiff = fit.smoothing(q, 10, 0.0), fit.smoothing(q, 10, 1e6)
    >>> bool(fit.fit_error(loose, q, u).max() < fit.fit_error(stiff, q, u).max())
    True
    """
    if params is None:
        _method(parametrization)
    q, p, u = _setup(points, degree, parametrization, params, lambda p: p + 1)
    n1 = as_int(n_ctrl, "n_ctrl", minimum=p + 1)
    lam = as_real(lam, "lam", nonnegative=True)
    ends = as_flag(interpolate_ends, "interpolate_ends")
    if n1 > q.shape[0]:
        raise ValueError(f"n_ctrl must be at most len(points) = {q.shape[0]}, got {n1}")
    kv = approximation_knots(u, n1, p)
    ctrl = _penalized(collocation_matrix(u, kv, p), q, difference_matrix(n1, order), lam, ends)
    return BSpline(kv, ctrl, p)


def fit_error(curve: BSpline, points, params) -> np.ndarray:
    """|Q_k - C(ū_k)| for every data point, shape (len(points),).

    Parameters
    ----------
    curve : BSpline
    points : array_like, shape (m + 1, dim)
    params : array_like, shape (m + 1,)

    Returns
    -------
    ndarray, shape (m + 1,)

    Raises
    ------
    TypeError
        If curve is not a `BSpline`.

    Examples
    --------
    >>> import splinelab as sl
    >>> from splinelab import fit
    >>> line = sl.BSpline.clamped([[0, 0], [2, 0]], 1)
    >>> fit.fit_error(line, [[1, 1], [2, 0]], [0.5, 1.0]).tolist()
    [1.0, 0.0]
    """
    if not isinstance(curve, BSpline):
        raise TypeError(f"curve must be a BSpline, got {type(curve).__name__}")
    q = as_points(points, "points", dim=curve.dim)
    u = as_vector(params, "params", length=q.shape[0])
    return np.linalg.norm(q - curve(u), axis=1)
