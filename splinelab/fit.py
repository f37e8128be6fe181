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

from collections.abc import Callable
from typing import Any

import numpy as np

from ._banded import SingularMatrixError, solve_band, solve_staircase
from ._validate import as_flag, as_int, as_knots, as_points, as_real, as_vector
from ._workspace import borrow, give_back
from .basis import bspline_basis, find_span, nonzero_basis
from .curves.bspline import BSpline
from .curves.cardinal import ALPHAS, chord_gaps

__all__ = [
    "PARAMETRIZATIONS", "parameters", "averaging_knots", "approximation_knots",
    "collocation_matrix", "bandwidth", "solve_banded", "difference_matrix",
    "interpolate", "least_squares", "smoothing", "fit_error",
]

BAND_RTOL = 1e-13  # basis values below this (relative) count as zero in the band
PARAMETRIZATIONS = tuple(ALPHAS)  # ("uniform", "centripetal", "chordal"): gaps |ΔQ|^alpha


def _method(parametrization: Any) -> float:
    if not isinstance(parametrization, str) or parametrization not in ALPHAS:
        raise ValueError(f"parametrization must be one of {list(PARAMETRIZATIONS)}, "
                         f"got {parametrization!r}")
    return ALPHAS[parametrization]


def parameters(points: Any, parametrization: str = "chordal") -> np.ndarray:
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
    _method(parametrization)
    q = as_points(points, "points", min_points=2)
    gaps = chord_gaps(q, parametrization)
    u = np.concatenate([[0.0], np.cumsum(gaps)]) / gaps.sum()
    u[-1] = 1.0
    return u


def _params(params: Any, n_points: int) -> np.ndarray:
    u = as_vector(params, "params", length=n_points)
    if u[0] != 0.0 or u[-1] != 1.0 or np.any(np.diff(u) <= 0):
        raise ValueError("params must increase strictly from 0 to 1")
    return u


def _clamped(interior: np.ndarray, degree: int) -> np.ndarray:
    return np.concatenate([np.zeros(degree + 1), interior, np.ones(degree + 1)])


def averaging_knots(params: Any, degree: int = 3) -> np.ndarray:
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


def approximation_knots(params: Any, n_ctrl: int, degree: int = 3) -> np.ndarray:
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


def collocation_matrix(params: Any, knots: Any, degree: int = 3) -> np.ndarray:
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


def bandwidth(matrix: Any, rtol: float = 0.0) -> tuple[int, int]:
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


def solve_banded(matrix: Any, rhs: Any, lower: int, upper: int) -> np.ndarray:
    """Solve A X = B for a banded square A (entries outside the band are ignored): the band is
    copied into row-band storage and solved there (`splinelab._banded`) by block cyclic
    reduction, O(n·max(lower, upper)²) work instead of O(n³).

    Cyclic reduction does not pivot, which is safe for B-spline collocation matrices (totally
    positive: de Boor, "A Practical Guide to Splines", ch. XIII; The NURBS Book §9.2.1),
    normal equations and diagonally dominant matrices; a solve whose residual shows it needed
    pivoting is redone by band LU with partial pivoting. A singular matrix raises ValueError.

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
    return _solve(band, rhs, lo, up)


def _solve(band: np.ndarray, rhs: Any, lower: int, upper: int) -> np.ndarray:
    b = np.asarray(rhs, dtype=float)
    if b.shape[:1] != band.shape[:1]:
        raise ValueError(f"rhs must have {band.shape[0]} rows, got shape {b.shape}")
    try:
        return solve_band(band, b, lower, upper)
    except SingularMatrixError:
        raise ValueError("matrix is singular (a zero pivot): do the knots satisfy "
                         "Schoenberg-Whitney?") from None


def _collocation_rows(params: np.ndarray, knots: np.ndarray, degree: int,
                      out: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The collocation matrix as staircase rows (`splinelab._banded.solve_staircase`):
    row i holds the degree + 1 nonzero basis values values[l, i] = N_j(ū_i) of
    j = first_i + l, first_i = span_i - degree (The NURBS Book A2.2), never the dense
    matrix, written to ``out`` (degree + 1, n). A row whose values lie wholly left or right
    of the diagonal has a zero pivot."""
    n, p = params.size, degree
    span = find_span(knots, p, params)
    first = span - p
    offset = first - np.arange(n)                 # first column minus the row index
    bad = (offset < -p) | (offset > 0)
    if np.any(bad):
        k = int(np.argmax(bad))
        raise ValueError(f"knots: the parameter {params[k]:g} of point {k} lies outside the "
                         "support of its basis function (Schoenberg-Whitney fails)")
    return nonzero_basis(knots, p, params, span, out=out).T, first    # values (degree + 1, n)


def _setup(points: Any, degree: Any, parametrization: str, params: Any,
           min_points: Callable[[int], int]) -> tuple[np.ndarray, int, np.ndarray]:
    p = as_int(degree, "degree", minimum=1)
    q = as_points(points, "points", min_points=max(2, min_points(p)))
    u = parameters(q, parametrization) if params is None else _params(params, q.shape[0])
    return q, p, u


def interpolate(points: Any, degree: int = 3, *, parametrization: str = "chordal",
                params: Any = None, knots: Any = None) -> BSpline:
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
    work = borrow((p + 1) * q.shape[0])                   # the rows, kept between fits
    try:
        values, first = _collocation_rows(u, kv, p, work.reshape(p + 1, -1))
        ctrl = solve_staircase(values, first, q)
    except SingularMatrixError:
        raise ValueError("knots: the collocation matrix is singular (Schoenberg-Whitney "
                         "fails)") from None
    finally:
        give_back(work)
    return BSpline._trusted(kv, ctrl, p)


def least_squares(points: Any, n_ctrl: int, degree: int = 3, *,
                  parametrization: str = "chordal", params: Any = None, knots: Any = None,
                  interpolate_ends: bool = True) -> BSpline:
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
    >>> c.n_ctrl, c(0.0).tolist(), (c(1.0).round(12) + 0.0).tolist()  # ends interpolated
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
    ctrl = _penalized(u, kv, p, q, 0.0, 0, ends)
    return BSpline._trusted(np.array(kv), ctrl, p)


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


def _add_outer(band: np.ndarray, first: np.ndarray, values: np.ndarray, h: int) -> None:
    """Add the outer products values[k]^T values[k] (k rows of width w) into the symmetric
    matrix in row-band storage ``band`` (band[i, h + j - i] = A[i, j], lower = upper = h)
    at rows/columns first[k] + 0..w-1. Rows with the same ``first`` are summed first
    (``first`` is nondecreasing)."""
    starts = _group_starts(first)
    w = values.shape[1]
    prod = np.add.reduceat(values[:, :, None] * values[:, None, :], starts, axis=0)
    flat = band.ravel()
    for a in range(w):                 # the groups' first indices differ: no repeats
        for b in range(w):             # A[first + a, first + b] at band[first + a, h + b - a]
            flat[(first[starts] + a) * band.shape[1] + h + b - a] += prod[:, a, b]


def _group_starts(first: np.ndarray) -> np.ndarray:
    """Indices where a nondecreasing integer array changes (the start of every run)."""
    return np.flatnonzero(np.r_[True, first[1:] != first[:-1]])


def _penalized(u: np.ndarray, kv: np.ndarray, p: int, q: np.ndarray, lam: float, order: int,
               ends: bool) -> np.ndarray:
    """Minimize |Q - N P|² + lam |D_order P|², optionally with P_0 = Q_0, P_n = Q_m fixed.

    The normal equations (N^T N + lam D^T D) P = N^T Q are banded (half-width
    max(degree, order)): N^T N is summed from the degree + 1 nonzero basis values of every
    data point, never the dense N, and solved by the banded solver shared with the
    interpolation (`splinelab._banded`), then refined once with the residual computed from
    the basis values (iterative refinement; Golub–Van Loan §3.5.3), which restores the
    accuracy the squared condition number of the normal equations would cost.
    """
    n1 = kv.size - p - 1
    h = max(p, order) if lam > 0 else p
    span = find_span(kv, p, u)
    local = nonzero_basis(kv, p, u, span)                         # (m, p + 1)
    first = span - p
    normal = np.zeros((n1, 2 * h + 1))
    _add_outer(normal, first, local, h)
    if lam > 0:
        c = np.diff(np.eye(order + 1), n=order, axis=0)[0]       # (1, -2, 1) for order 2
        rows = np.arange(n1 - order)
        _add_outer(normal, rows, np.sqrt(lam) * np.broadcast_to(c, (rows.size, order + 1)),
                   h)
    starts = _group_starts(first)
    heads = first[starts]

    def gradient(ctrl: np.ndarray) -> np.ndarray:
        """N^T (Q - N P) - lam D^T D P, the negative gradient of the objective / 2."""
        r = q.copy()
        if np.any(ctrl):
            for a in range(p + 1):
                r -= local[:, a, None] * ctrl[first + a]
        g = np.zeros_like(ctrl)
        sums = np.add.reduceat(local[:, :, None] * r[:, None, :], starts, axis=0)
        for a in range(p + 1):         # heads are distinct: plain fancy-index addition
            g[heads + a] += sums[:, a]
        if lam > 0:
            dp = np.diff(ctrl, n=order, axis=0)
            pad = np.zeros((order,) + dp.shape[1:])
            g -= lam * (-1) ** order * np.diff(np.concatenate([pad, dp, pad]), n=order, axis=0)
        return g

    ctrl = np.zeros((n1, q.shape[1]))
    if ends:
        ctrl[0], ctrl[-1] = q[0], q[-1]
    lo, hi = (1, n1 - 1) if ends else (0, n1)
    if hi <= lo:
        return ctrl
    system = normal[lo:hi]
    for _ in range(2):                                            # solve, then refine once
        try:
            step = solve_band(system, gradient(ctrl)[lo:hi], h, h)
        except SingularMatrixError:
            raise ValueError("knots leave a knot span without data points: the fit is not "
                             "unique (use fewer control points or the default knots)") from None
        ctrl[lo:hi] += step
    return ctrl


def smoothing(points: Any, n_ctrl: int, lam: float, degree: int = 3, *, order: int = 2,
              parametrization: str = "chordal", params: Any = None,
              interpolate_ends: bool = True) -> BSpline:
    """P-spline: minimize sum_k |Q_k - C(ū_k)|² + lam · sum_i |Δ^order P_i|² (Eilers & Marx
    1996) with ``n_ctrl`` control points on `approximation_knots`.

    lam = 0 is `least_squares` (with the same ``interpolate_ends``); as lam grows the
    control polygon straightens (order 2: collinear, equally spaced control points), so the
    curve tends to a straight segment. As in `least_squares`, ``interpolate_ends`` (the
    default) fixes P_0 = Q_0 and P_n = Q_m; without it every control point is free.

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
        Fix the end control points at the end points.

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
    >>> bool(np.allclose(stiff([0.0, 1.0]), q[[0, -1]]))               # ends interpolated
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
    order = as_int(order, "order", minimum=0)
    difference_matrix(n1, order)                                  # checks the order
    ctrl = _penalized(u, kv, p, q, lam, order, ends)
    return BSpline._trusted(np.array(kv), ctrl, p)


def fit_error(curve: BSpline, points: Any, params: Any) -> np.ndarray:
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
