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
from .basis import bspline_basis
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
    """N[k, i] = N_{i,degree}(ū_k), shape (len(params), n_ctrl)."""
    return bspline_basis(knots, degree, as_vector(params, "params"))


def bandwidth(matrix, rtol: float = 0.0) -> tuple[int, int]:
    """(lower, upper): how many diagonals below and above the main one hold entries larger
    than rtol·max|a| (rtol = 1e-13 ignores basis values that are zero up to rounding, e.g.
    N_i(ū) for a parameter one ulp beside the end of N_i's support)."""
    a = np.abs(np.asarray(matrix, dtype=float))
    rows, cols = np.nonzero(a > as_real(rtol, "rtol", nonnegative=True) * a.max(initial=0.0))
    if rows.size == 0:
        return 0, 0
    return int(max(0, (rows - cols).max())), int(max(0, (cols - rows).max()))


def solve_banded(matrix, rhs, lower: int, upper: int) -> np.ndarray:
    """Solve A X = B for a banded square A by Gaussian elimination without pivoting, touching
    only the band (entries outside it are ignored): O(n·lower·upper) work instead of O(n³).

    No pivoting is needed for B-spline collocation matrices: they are totally positive
    (de Boor, "A Practical Guide to Splines", ch. XIII; The NURBS Book §9.2.1). A zero pivot
    raises ValueError.
    """
    a = np.array(matrix, dtype=float)
    b = np.array(rhs, dtype=float)
    n = a.shape[0]
    if a.shape != (n, n) or b.shape[0] != n:
        raise ValueError(f"matrix must be square and match rhs, got {a.shape} and {b.shape}")
    vec = b.ndim == 1
    b = b.reshape(n, -1)
    for k in range(n):  # forward elimination inside the band
        piv = a[k, k]
        if piv == 0.0:
            raise ValueError(f"matrix has a zero pivot at row {k}: the system is singular "
                             "(do the knots satisfy Schoenberg-Whitney?)")
        hi_r, hi_c = min(n, k + lower + 1), min(n, k + upper + 1)
        f = a[k + 1:hi_r, k] / piv
        a[k + 1:hi_r, k:hi_c] -= f[:, None] * a[k, k:hi_c]
        b[k + 1:hi_r] -= f[:, None] * b[k]
    x = np.empty_like(b)
    for k in range(n - 1, -1, -1):  # back substitution inside the band
        hi_c = min(n, k + upper + 1)
        x[k] = (b[k] - a[k, k + 1:hi_c] @ x[k + 1:hi_c]) / a[k, k]
    return x[:, 0] if vec else x


def _setup(points, degree, parametrization, params, min_points):
    p = as_int(degree, "degree", minimum=1)
    q = as_points(points, "points", min_points=max(2, min_points(p)))
    u = parameters(q, parametrization) if params is None else _params(params, q.shape[0])
    return q, p, u


def interpolate(points, degree: int = 3, *, parametrization: str = "chordal", params=None,
                knots=None) -> BSpline:
    """The B-spline of ``degree`` through every point: C(ū_k) = Q_k (The NURBS Book A9.1).

    ``params`` (default: from ``parametrization``) and ``knots`` (default: `averaging_knots`)
    may be given, e.g. to match another library. The square system N P = Q is solved inside
    its band (`solve_banded`).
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
    n_mat = collocation_matrix(u, kv, p)
    lo, up = bandwidth(n_mat, BAND_RTOL)  # p - 1 each with averaging knots
    ctrl = solve_banded(n_mat, q, lo, up)
    return BSpline(kv, ctrl, p)


def least_squares(points, n_ctrl: int, degree: int = 3, *, parametrization: str = "chordal",
                  params=None, knots=None, interpolate_ends: bool = True) -> BSpline:
    """The B-spline with ``n_ctrl`` control points closest to the points in the least-squares
    sense, sum_k |Q_k - C(ū_k)|² minimal (The NURBS Book §9.4.1).

    With ``interpolate_ends`` (the default) P_0 = Q_0 and P_n = Q_m are fixed and the inner
    control points solve the normal equations (N^T N) P = N^T R, R_k = Q_k - N_0(ū_k) Q_0 -
    N_n(ū_k) Q_m (eqs. 9.63-9.67); without it every control point is free (scipy's
    make_lsq_spline). ``knots`` default to `approximation_knots`.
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
    D_2 rows are (1, -2, 1)."""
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
    collinear, equally spaced control points), so the curve tends to the least-squares line.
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
    """|Q_k - C(ū_k)| for every data point, shape (len(points),)."""
    if not isinstance(curve, BSpline):
        raise TypeError(f"curve must be a BSpline, got {type(curve).__name__}")
    q = as_points(points, "points", dim=curve.dim)
    u = as_vector(params, "params", length=q.shape[0])
    return np.linalg.norm(q - curve(u), axis=1)
