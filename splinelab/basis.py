"""Numeric basis matrices and basis functions (the float mirror of `splinelab.symbolic`).

Matrix convention (Foley–van Dam §11.2): Q(t) = T·M·G with T = [t^n, ..., t, 1], so row r of M
holds the coefficients of t^(n-r) and column j belongs to geometry row j. Every matrix
here is computed from its definition in exact integer/rational arithmetic and then
converted to float64; tests check each one against the SymPy derivation.
"""

from __future__ import annotations

from fractions import Fraction
from math import comb, factorial

import numpy as np

from . import _bernstein
from ._power import derivative_operator
from ._validate import as_int, as_knots, as_parameters, as_real, check_in_domain, check_output_size
from ._workspace import borrow, give_back

__all__ = [
    "HERMITE", "HERMITE_DERIVATIVE", "BEZIER", "BSPLINE", "CATMULL_ROM", "LINE",
    "line_matrix", "hermite_matrix", "hermite_derivative_matrix", "bezier_matrix",
    "bspline_matrix", "cardinal_matrix", "derivative_matrix", "power_basis", "blending",
    "conversion", "bernstein", "bspline_basis", "find_span", "nonzero_basis", "stack_ranks",
    "padded_basis",
]


# power-form matrices past this degree lose every digit to cancellation (the Bézier
# matrix's entries C(n,k)C(k,j) grow like 3^n) and their exact construction grows like n^3
MAX_MATRIX_DEGREE = 64
_MATRIX_WHY = ("power-form matrices of higher degree lose all precision to cancellation; "
               "evaluate with basis.bernstein or de Casteljau instead")


def _to_float(rows, name: str = "matrix") -> np.ndarray:
    try:
        m = np.array([[float(x) for x in row] for row in rows], dtype=float)
    except OverflowError as exc:
        raise ValueError(f"{name}: the matrix entries exceed the float range") from exc
    if not np.all(np.isfinite(m)):
        raise ValueError(f"{name}: the matrix entries exceed the float range")
    m.setflags(write=False)
    return m


def _inverse(a: list[list[Fraction]]) -> list[list[Fraction]]:
    """Exact Gauss–Jordan inverse of a small square rational matrix."""
    n = len(a)
    aug = [[Fraction(x) for x in row] + [Fraction(int(i == j)) for j in range(n)]
           for i, row in enumerate(a)]
    for col in range(n):
        pivot = next(r for r in range(col, n) if aug[r][col] != 0)
        aug[col], aug[pivot] = aug[pivot], aug[col]
        p = aug[col][col]
        aug[col] = [x / p for x in aug[col]]
        for r in range(n):
            if r != col and aug[r][col] != 0:
                f = aug[r][col]
                aug[r] = [x - f * y for x, y in zip(aug[r], aug[col], strict=True)]
    return [row[n:] for row in aug]


def _power_row(degree: int, t: Fraction, derivative: int = 0) -> list[Fraction]:
    """d^k/dt^k of T = [t^n, ..., t, 1] at t, exactly."""
    row = []
    for p in range(degree, -1, -1):
        if p < derivative:
            row.append(Fraction(0))
        else:
            falling = Fraction(factorial(p), factorial(p - derivative))
            row.append(falling * Fraction(t) ** (p - derivative))
    return row


def _exact_line() -> list[list[Fraction]]:
    # constraints P(0), P(1) on T = [t, 1]
    return _inverse([_power_row(1, Fraction(0)), _power_row(1, Fraction(1))])


def _exact_hermite() -> list[list[Fraction]]:
    # constraints P(0), P(1), P'(0), P'(1) on T = [t^3, t^2, t, 1]; M is their inverse
    a = [_power_row(3, Fraction(0)), _power_row(3, Fraction(1)),
         _power_row(3, Fraction(0), 1), _power_row(3, Fraction(1), 1)]
    return _inverse(a)


def _exact_bezier(degree: int) -> list[list[Fraction]]:
    # B_j(t) = C(n,j) t^j (1-t)^(n-j) = sum_p C(n,j) C(n-j,p-j) (-1)^(p-j) t^p
    return [[Fraction(x) for x in row] for row in _bernstein.power_matrix(degree)]


def _exact_bspline(degree: int) -> list[list[Fraction]]:
    # uniform B-spline N(x) = 1/d! sum_l (-1)^l C(d+1,l) (x-l)_+^d; control j's blend on
    # the unit segment is N(t + d - j), in which only the terms l <= d - j are active
    d = degree
    m = [[0] * (d + 1) for _ in range(d + 1)]  # integer numerators over d!
    for j in range(d + 1):
        for l in range(d - j + 1):
            a = d - j - l  # (t + a)^d = sum_p C(d,p) t^p a^(d-p)
            c = (-1) ** l * comb(d + 1, l)
            for p in range(d + 1):
                m[d - p][j] += c * comb(d, p) * a ** (d - p)
    f = factorial(d)
    return [[Fraction(x, f) for x in row] for row in m]


def _exact_derivative_operator(degree: int) -> list[list[Fraction]]:
    # T' = T·D for T = [t^n, ..., 1]: d/dt t^p = p t^(p-1)
    return [[Fraction(int(x)) for x in row] for row in derivative_operator(degree)]


def _matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(len(b))) for j in range(len(b[0]))]
            for i in range(len(a))]


def line_matrix() -> np.ndarray:
    """Line basis: P(t) = [t, 1]·M·[P0; P1], from inverting the constraints P(0), P(1).

    Returns
    -------
    ndarray, shape (2, 2)

    Examples
    --------
    >>> line_matrix().tolist()
    [[-1.0, 1.0], [1.0, 0.0]]
    """
    return _to_float(_exact_line())


def hermite_matrix() -> np.ndarray:
    """Hermite M_H = A^-1 with A the rows of T, T at t=0,1 and T' at t=0,1; G = [P0, P1, R0, R1].

    Returns
    -------
    ndarray, shape (4, 4)
        Foley–van Dam eq. 11.19.

    Examples
    --------
    >>> hermite_matrix().tolist()[0]                       # the t^3 row: 2, -2, 1, 1
    [2.0, -2.0, 1.0, 1.0]
    """
    return _to_float(_exact_hermite())


def _square(matrix) -> np.ndarray:
    if isinstance(matrix, (str, bytes)) or matrix is None:
        raise TypeError(f"matrix must be a square array of numbers, got {type(matrix).__name__}")
    try:
        m = np.asarray(matrix, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError("matrix must be a square array of real numbers") from exc
    if m.ndim != 2 or m.shape[0] != m.shape[1]:
        raise ValueError(f"matrix must be square, got shape {m.shape}")
    return m


def derivative_matrix(matrix) -> np.ndarray:
    """M' with Q'(t) = T·M'·G for T = [t^n, ..., 1] (top row zero): M' = D·M, T' = T·D.

    Parameters
    ----------
    matrix : array_like, shape (n + 1, n + 1)
        A basis matrix M for T = [t^n, ..., 1].

    Returns
    -------
    ndarray, shape (n + 1, n + 1)

    Raises
    ------
    TypeError
        If ``matrix`` is not a square array of numbers.

    Examples
    --------
    >>> derivative_matrix(bezier_matrix(2)).tolist()       # Q' = T·M'·P, t^2 row zero
    [[0.0, 0.0, 0.0], [2.0, -4.0, 2.0], [-2.0, 2.0, 0.0]]
    """
    m = _square(matrix)
    d = _to_float(_exact_derivative_operator(m.shape[0] - 1))
    return d @ m


def hermite_derivative_matrix() -> np.ndarray:
    """Hermite derivative matrix M'_H: Q'(t) = T·M'_H·G (first row zero).

    Returns
    -------
    ndarray, shape (4, 4)

    Examples
    --------
    >>> hermite_derivative_matrix()[1].tolist()             # the t^2 row of Q'
    [6.0, -6.0, 3.0, 3.0]
    """
    return _to_float(_matmul(_exact_derivative_operator(3), _exact_hermite()))


def bezier_matrix(degree: int = 3) -> np.ndarray:
    """Bézier basis matrix M of any degree: column j holds the power coefficients of
    B_{j,n}(t), so Q(t) = T·M·P with T = [tⁿ, …, t, 1] (Foley–van Dam §11.2.2).

    Parameters
    ----------
    degree : int
        1 <= degree <= `MAX_MATRIX_DEGREE` (past it the power form loses every digit).

    Returns
    -------
    ndarray, shape (degree + 1, degree + 1), read-only

    Raises
    ------
    ValueError
        If the degree is below 1 or above `MAX_MATRIX_DEGREE`.

    Examples
    --------
    >>> from splinelab import basis
    >>> basis.bezier_matrix(3).astype(int).tolist()
    [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]]
    """
    degree = as_int(degree, "degree", minimum=1, maximum=MAX_MATRIX_DEGREE, why=_MATRIX_WHY)
    return _to_float(_exact_bezier(degree), "degree")


def bspline_matrix(degree: int = 3) -> np.ndarray:
    """Uniform B-spline segment matrix of any degree (unit knot spacing).

    Parameters
    ----------
    degree : int
        1 <= degree <= `MAX_MATRIX_DEGREE`.

    Returns
    -------
    ndarray, shape (degree + 1, degree + 1)
        Q(t) = T·M·[P_i, ..., P_(i+degree)] on one unit segment.

    Raises
    ------
    ValueError
        If the degree is out of range.

    Examples
    --------
    >>> (6 * bspline_matrix(3)).round(12).tolist()[-1]      # the constant row: (1, 4, 1)/6
    [1.0, 4.0, 1.0, 0.0]
    """
    degree = as_int(degree, "degree", minimum=1, maximum=MAX_MATRIX_DEGREE, why=_MATRIX_WHY)
    return _to_float(_exact_bspline(degree), "degree")


def cardinal_matrix(tension: float = 0.5) -> np.ndarray:
    """Cardinal spline matrix: Hermite with R_i = tension·(P[i+1] - P[i-1]).

    G = [P[i-1], P[i], P[i+1], P[i+2]]; tension 1/2 gives Catmull–Rom.

    Parameters
    ----------
    tension : float

    Returns
    -------
    ndarray, shape (4, 4)

    Raises
    ------
    TypeError
        If ``tension`` is not a real number.

    Examples
    --------
    >>> cardinal_matrix(0.5).tolist()[0]                    # Catmull–Rom's t^3 row
    [-0.5, 1.5, -1.5, 0.5]
    """
    return _to_float(_exact_cardinal(Fraction(as_real(tension, "tension"))), "tension")


def power_basis(degree: int, t) -> np.ndarray:
    """The rows T(t) = [t^n, ..., t, 1], shape (m, degree + 1).

    Parameters
    ----------
    degree : int
    t : float or array_like

    Returns
    -------
    ndarray, shape (m, degree + 1)

    Raises
    ------
    ValueError
        If the output would not fit in memory.

    Examples
    --------
    >>> power_basis(2, [0.5, 2.0]).tolist()
    [[0.25, 0.5, 1.0], [4.0, 2.0, 1.0]]
    """
    degree = as_int(degree, "degree", minimum=0)
    arr, _ = as_parameters(t)
    check_output_size(arr.size * (degree + 1), "degree", "basis values")
    with np.errstate(over="ignore", invalid="ignore"):
        return _finite_basis(arr[:, None] ** np.arange(degree, -1, -1, dtype=float))


def blending(matrix, t) -> np.ndarray:
    """Blending functions T(t)·M evaluated at t, shape (m, n + 1): column j weights G row j.

    Parameters
    ----------
    matrix : array_like, shape (n + 1, n + 1)
    t : float or array_like

    Returns
    -------
    ndarray, shape (m, n + 1)

    Examples
    --------
    >>> blending(bezier_matrix(2), 0.5).tolist()          # the quadratic Bernstein values
    [[0.25, 0.5, 0.25]]
    """
    m = _square(matrix)
    return power_basis(m.shape[0] - 1, t) @ m


def _exact_cardinal(tension: Fraction) -> list[list[Fraction]]:
    s = tension
    z = Fraction(0)
    select = [[z, 1, z, z], [z, z, 1, z], [-s, z, s, z], [z, -s, z, s]]
    return _matmul(_exact_hermite(), select)


def _exact_named(name: str, tension) -> list[list[Fraction]]:
    table = {
        "power": lambda: [[Fraction(int(i == j)) for j in range(4)] for i in range(4)],
        "hermite": _exact_hermite,
        "bezier": lambda: _exact_bezier(3),
        "bspline": lambda: _exact_bspline(3),
        "catmull_rom": lambda: _exact_cardinal(Fraction(1, 2)),
        "cardinal": lambda: _exact_cardinal(Fraction(as_real(tension, "tension"))),
    }
    if not isinstance(name, str) or name not in table:
        raise ValueError(f"basis must be one of {sorted(table)}, got {name!r}")
    return table[name]()


def conversion(source: str, target: str, tension: float = 0.5) -> np.ndarray:
    """Change of basis C with G_target = C·G_source for the same cubic: C = M_target^-1·M_source.

    ``source``/``target`` name a cubic basis: power, hermite, bezier, bspline,
    catmull_rom or cardinal (with ``tension``; tension 0 is singular as a target).

    Parameters
    ----------
    source, target : str
        "power", "hermite", "bezier", "bspline", "catmull_rom" or "cardinal".
    tension : float
        Used by "cardinal".

    Returns
    -------
    ndarray, shape (4, 4)

    Raises
    ------
    ValueError
        For an unknown basis name, or "cardinal" with tension 0 as the target.

    Examples
    --------
    >>> (3 * conversion("hermite", "bezier")).round(12).tolist()   # P1 = P0 + R0/3, ...
    [[3.0, 0.0, 0.0, 0.0], [3.0, 0.0, 1.0, 0.0], [0.0, 3.0, 0.0, -1.0], [0.0, 3.0, 0.0, 0.0]]
    """
    m_src = _exact_named(source, tension)
    m_tgt = _exact_named(target, tension)
    if target == "cardinal" and as_real(tension, "tension") == 0:
        raise ValueError("tension=0 makes the cardinal matrix singular, so it cannot be a target")
    return _to_float(_matmul(_inverse(m_tgt), m_src))


# -- basis functions --------------------------------------------------------------

def bernstein(degree: int, t) -> np.ndarray:
    """Bernstein polynomials B_{j,n}(t) = C(n,j) t^j (1-t)^(n-j), shape (m, degree + 1).

    Computed from powers of t and 1 - t (no power-basis cancellation), so they stay
    accurate at high degree. Defined for every real t. They are `Bezier` evaluation with
    the identity as control points, so the high-degree switch to the triangle
    B_{j,n} = (1-t) B_{j,n-1} + t B_{j-1,n-1} (where C(n, j) nears the float range) is
    made in one place.

    Parameters
    ----------
    degree : int
    t : float or array_like

    Returns
    -------
    ndarray, shape (m, degree + 1)

    Raises
    ------
    ValueError
        If the values overflow (far outside [0, 1]) or would not fit in memory.

    Examples
    --------
    >>> from splinelab import basis
    >>> basis.bernstein(2, [0.0, 0.5]).tolist()
    [[1.0, 0.0, 0.0], [0.25, 0.5, 0.25]]
    """
    degree = as_int(degree, "degree", minimum=0)
    arr, _ = as_parameters(t)
    check_output_size(arr.size * (degree + 1), "degree", "basis values")
    # the basis values are the curve with the identity as control points: one evaluator
    with np.errstate(over="ignore", invalid="ignore"):
        return _finite_basis(_bernstein.evaluate(np.eye(degree + 1), arr))


def _finite_basis(values: np.ndarray) -> np.ndarray:
    if not np.all(np.isfinite(values)):
        raise ValueError("t: the basis values overflow the float range at these parameters "
                         "(far outside the domain)")
    return values


def find_span(knots: np.ndarray, degree: int, t: np.ndarray) -> np.ndarray:
    """Index i with knots[i] <= t < knots[i+1], clipped to [degree, n_ctrl - 1].

    The NURBS Book A2.1. The right end of the domain belongs to the last nonempty span.

    Parameters
    ----------
    knots : ndarray, shape (m,)
        A validated knot vector.
    degree : int
    t : ndarray
        Parameters in the domain.

    Returns
    -------
    ndarray of int

    Examples
    --------
    >>> import numpy as np
    >>> find_span(np.array([0, 0, 0, 1, 2, 2, 2.0]), 2, np.array([0.5, 1.5, 2.0])).tolist()
    [2, 3, 3]
    """
    n_ctrl = knots.size - degree - 1
    idx = np.searchsorted(knots, t, side="right") - 1
    idx = np.clip(idx, degree, n_ctrl - 1)
    # at t == knots[n_ctrl] with repeated end knots, step back to a nonempty span
    last = n_ctrl - 1
    while knots[last] == knots[last + 1] and last > degree:
        last -= 1
    return np.minimum(idx, np.where(t >= knots[last + 1], last, idx))


def nonzero_basis(knots: np.ndarray, degree: int, t: np.ndarray, span: np.ndarray,
                  out: np.ndarray | None = None) -> np.ndarray:
    """The degree + 1 nonzero basis values N_{span-degree..span}(t), shape (m, degree + 1).

    Triangular Cox–de Boor (The NURBS Book A2.2); denominators that vanish give 0 (0/0 := 0).
    The arguments are trusted (this is the kernel of `bspline_basis` and of the fits). The
    knots each point needs, u_(span-degree+1 .. span+degree), are gathered in one step, and
    the temporaries are kept between calls (`splinelab._workspace`).

    Parameters
    ----------
    knots : ndarray, shape (n_ctrl + degree + 1,)
        A valid full knot vector.
    degree : int
    t : ndarray, shape (m,)
        Parameters in the domain.
    span : ndarray of int, shape (m,)
        `find_span` of t.
    out : ndarray, shape (degree + 1, m), optional
        Where to write the values (row l: N_{span - degree + l}); its transpose is returned.

    Returns
    -------
    ndarray, shape (m, degree + 1)
        Column l holds N_{span - degree + l}(t).

    Examples
    --------
    >>> kv = np.array([0, 0, 0, 1, 2, 2, 2.0])
    >>> t = np.array([0.5])
    >>> nonzero_basis(kv, 2, t, find_span(kv, 2, t)).tolist()
    [[0.25, 0.625, 0.125]]
    """
    m, p = t.size, degree
    values = np.empty((p + 1, m)) if out is None else out
    values[0] = 1.0
    if p == 0:
        return values.T
    work = borrow((2 * p + max(2 * p, 3)) * m)
    # win[d + p - 1] = u_(span + d), d = 1 - p .. p; then in place: row p - j is left[j] =
    # t - u_(span + 1 - j), row p - 1 + j is right[j] = u_(span + j) - t (j = 1 .. p)
    win = work[:2 * p * m].reshape(2 * p, m)
    index = work[2 * p * m:4 * p * m].view(np.intp).reshape(2 * p, m)
    np.add(span, np.arange(1 - p, p + 1)[:, None], out=index)
    np.take(knots, index, out=win)
    # every denominator u_(span+r+1) - u_(span+1-j+r) spans [u_span, u_(span+1)]: positive
    # unless a span is empty (only where an extrapolated parameter is clipped to one)
    nonempty = bool(np.all(win[p] > win[p - 1]))
    np.subtract(t, win[:p], out=win[:p])
    np.subtract(win[p:], t, out=win[p:])
    temp, saved, denom = work[2 * p * m:(2 * p + 3) * m].reshape(3, m)
    for j in range(1, p + 1):
        saved[:] = 0.0
        for r in range(j):
            right, left = win[p + r], win[r + p - j]          # right[r + 1], left[j - r]
            np.add(right, left, out=denom)
            if nonempty:
                np.divide(values[r], denom, out=temp)
            else:
                temp[:] = 0.0
                np.divide(values[r], denom, out=temp, where=denom != 0)
            np.multiply(right, temp, out=values[r])
            values[r] += saved
            np.multiply(left, temp, out=saved)
        values[j] = saved
    del win, index, temp, saved, denom
    give_back(work)
    return values.T


def bspline_basis(knots, degree: int, t, *, extrapolate: bool = False) -> np.ndarray:
    """All B-spline basis values N_{i,degree}(t) on a full knot vector, shape (m, n_ctrl).

    Cox–de Boor: N_{i,0} = 1 on [u_i, u_{i+1}), N_{i,p} = (t-u_i)/(u_{i+p}-u_i) N_{i,p-1}
    + (u_{i+p+1}-t)/(u_{i+p+1}-u_{i+1}) N_{i+1,p-1}, with 0/0 := 0. The domain is
    [knots[degree], knots[n_ctrl]]; its right end belongs to the last nonempty span.

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
        Nondecreasing knots.
    degree : int
    t : float or array_like
    extrapolate : bool
        Accept parameters outside the domain.

    Returns
    -------
    ndarray, shape (m, n_ctrl)

    Raises
    ------
    ValueError
        For an invalid knot vector, non-finite parameters or parameters outside the domain.

    Examples
    --------
    >>> bspline_basis([0, 0, 0, 1, 2, 2, 2], 2, [0.5]).tolist()
    [[0.25, 0.625, 0.125, 0.0]]
    """
    degree = as_int(degree, "degree", minimum=0)
    kv = as_knots(knots, degree)
    arr, _ = as_parameters(t)
    n_ctrl = kv.size - degree - 1
    if not np.all(np.isfinite(arr)):  # also when extrapolating: never a silent NaN
        raise ValueError("t must be finite")
    check_in_domain(arr, (kv[degree], kv[n_ctrl]), extrapolate=extrapolate)
    span = find_span(kv, degree, arr)
    local = nonzero_basis(kv, degree, arr, span)
    out = np.zeros((arr.size, n_ctrl))
    cols = span[:, None] - degree + np.arange(degree + 1)
    np.put_along_axis(out, cols, local, axis=1)
    return out


LINE = line_matrix()
HERMITE = hermite_matrix()
HERMITE_DERIVATIVE = hermite_derivative_matrix()
BEZIER = bezier_matrix(3)
BSPLINE = bspline_matrix(3)
CATMULL_ROM = cardinal_matrix(0.5)


def stack_ranks(knots) -> np.ndarray:
    """For each knot, how many equal knots precede it (0 for the first of a stack).

    Parameters
    ----------
    knots : array_like, shape (m,)
        A nondecreasing knot vector.

    Returns
    -------
    ndarray of int, shape (m,)
        Rank of each knot within its run of equal values (multiplicity - 1 at the last).

    Examples
    --------
    >>> stack_ranks([0, 0, 0, 1, 2, 2]).tolist()
    [0, 1, 2, 0, 0, 1]
    """
    kv = np.asarray(knots, dtype=float)
    starts = np.r_[True, kv[1:] != kv[:-1]]
    first = np.maximum.accumulate(np.where(starts, np.arange(kv.size), 0))
    return np.arange(kv.size) - first


def padded_basis(knots, degree: int, t) -> np.ndarray:
    """Every N_{i,degree} of ``knots`` (m - degree - 1 functions) on [knots[0], knots[-1]].

    N_{i,p} depends only on u_i ... u_{i+p+1} (Piegl–Tiller P2.5, local support), so
    padding the vector with ``degree`` extra knots at each end leaves these functions
    unchanged and widens the domain of the Cox–de Boor evaluation (`bspline_basis`) to
    the whole knot range, as a knot-vector editor shows them.

    Parameters
    ----------
    knots : array_like, shape (m,)
        A nondecreasing knot vector.
    degree : int
        The degree p >= 0.
    t : array_like, shape (k,)
        Parameters in [knots[0], knots[-1]].

    Returns
    -------
    ndarray, shape (k, m - p - 1)
        N_{i,p}(t) for every basis function of the knot vector.

    Raises
    ------
    ValueError
        If the knots, degree or parameters are invalid (as for `bspline_basis`).

    Examples
    --------
    >>> import numpy as np
    >>> padded_basis([0, 1, 2, 3], 1, [0.5, 1.5]).round(3).tolist()   # two hat functions
    [[0.5, 0.0], [0.5, 0.5]]
    """
    kv = np.asarray(knots, dtype=float)
    p = as_int(degree, "degree", minimum=0)
    width = max(float(kv[-1] - kv[0]), 1.0)
    pad = np.arange(1, p + 1, dtype=float) * width
    full = np.concatenate([kv[0] - pad[::-1], kv, kv[-1] + pad])
    return bspline_basis(full, p, t)[:, p:p + kv.size - p - 1]
