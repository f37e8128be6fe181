"""Exact basis matrices, each derived from its defining constraints (never typed in).

Q(t) = T·M·G with T = [t^n, ..., t, 1]. A curve family is fixed by what its geometry rows
mean; M is whatever matrix makes T·M·G honour that meaning.
"""

from __future__ import annotations

import sympy as sp

from ._core import HALF, coefficient_matrix, degree_arg, exact, parameter, power_row
from .polynomials import bernstein, cox_de_boor_piece

__all__ = [
    "constraint_matrix", "line_matrix", "hermite_constraints", "hermite_matrix",
    "derivative_matrix", "hermite_derivative_matrix", "power_matrix", "bezier_matrix",
    "bspline_matrix", "cardinal_geometry", "cardinal_matrix",
]


def constraint_matrix(degree: int, conditions) -> sp.Matrix:
    """Rows d^k T/dt^k at t = a for each (a, k) in ``conditions``.

    If the geometry rows G are the values P^(k)(a), then A·M·G = G for every G, i.e. A·M = I
    and M = A^-1 (the derivation of the line and Hermite matrices in lesson 03).

    Parameters
    ----------
    degree : int
    conditions : sequence of (a, k)
        Parameter value and derivative order of each constraint.

    Returns
    -------
    sympy.Matrix
        len(conditions) x (degree + 1).

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.constraint_matrix(1, [(0, 0), (1, 0)])
    Matrix([
    [0, 1],
    [1, 1]])
    """
    t = parameter()
    row = power_row(degree, t)
    rows = [row.diff(t, k).subs(t, exact(a, "conditions")) for a, k in conditions]
    return sp.Matrix.vstack(*rows)


def line_matrix() -> sp.Matrix:
    """Line basis on T = [t, 1]: the inverse of the constraint matrix for P(0), P(1).

    Returns
    -------
    sympy.Matrix
        2 x 2.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.line_matrix()
    Matrix([
    [-1, 1],
    [ 1, 0]])
    """
    return constraint_matrix(1, [(0, 0), (1, 0)]).inv()


def hermite_constraints() -> sp.Matrix:
    """The 4x4 Hermite constraint matrix: rows T(0), T(1), T'(0), T'(1) for T = [t^3, t^2, t, 1].

    Returns
    -------
    sympy.Matrix
        4 x 4.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.hermite_constraints().row(3)
    Matrix([[3, 2, 1, 0]])
    """
    return constraint_matrix(3, [(0, 0), (1, 0), (0, 1), (1, 1)])


def hermite_matrix() -> sp.Matrix:
    """Hermite basis M_H = A^-1, A = hermite_constraints(); G = [P(0), P(1), P'(0), P'(1)].

    Returns
    -------
    sympy.Matrix
        4 x 4.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.hermite_matrix().row(0)
    Matrix([[2, -2, 1, 1]])
    """
    return hermite_constraints().inv()


def derivative_matrix(matrix) -> sp.Matrix:
    """M' with Q'(t) = T·M'·G on the same T = [t^n, ..., 1]: the coefficients of d/dt (T·M).

    The top row (coefficient of t^n) is zero since differentiating lowers the degree.

    Parameters
    ----------
    matrix : sympy.Matrix
        A square basis matrix.

    Returns
    -------
    sympy.Matrix

    Raises
    ------
    ValueError
        If the matrix is not square.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.derivative_matrix(S.bezier_matrix(2)).row(1)
    Matrix([[2, -4, 2]])
    """
    m = sp.Matrix(matrix)
    if not m.is_square:
        raise ValueError(f"matrix must be square, got shape {m.shape}")
    n = m.shape[0] - 1
    t = parameter()
    blend = power_row(n, t) * m
    return coefficient_matrix([sp.diff(b, t) for b in blend], t, n)


def hermite_derivative_matrix() -> sp.Matrix:
    """Hermite derivative matrix M'_H (Q'(t) = T·M'_H·G, first row zero).

    Returns
    -------
    sympy.Matrix
        4 x 4.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.hermite_derivative_matrix().row(1)
    Matrix([[6, -6, 3, 3]])
    """
    return derivative_matrix(hermite_matrix())


def power_matrix(degree: int = 3) -> sp.Matrix:
    """Power basis: the geometry rows are the coefficients themselves, so M = I.

    Parameters
    ----------
    degree : int
    Returns
    -------
    sympy.Matrix
        The identity.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.power_matrix(1)
    Matrix([
    [1, 0],
    [0, 1]])
    """
    return sp.eye(degree_arg(degree, minimum=0) + 1)


def bezier_matrix(degree: int = 3) -> sp.Matrix:
    """Bézier basis of any degree: column j = power coefficients of B_{j,n}(t).

    Parameters
    ----------
    degree : int
    Returns
    -------
    sympy.Matrix
        (degree + 1) x (degree + 1).

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.bezier_matrix(2).row(0)
    Matrix([[1, -2, 1]])
    """
    n = degree_arg(degree)
    t = parameter()
    return coefficient_matrix([bernstein(n, j, t) for j in range(n + 1)], t, n)


def bspline_matrix(degree: int = 3) -> sp.Matrix:
    """Uniform B-spline segment matrix of any degree d, from Cox–de Boor on integer knots.

    Knots 0, 1, ..., 2d+1 carry d+1 basis functions N_0..N_d, all nonzero on the span
    [d, d+1]; control j's blend on the unit segment is N_j(d + t), t in [0, 1].

    Parameters
    ----------
    degree : int
    Returns
    -------
    sympy.Matrix
        (degree + 1) x (degree + 1).

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.bspline_matrix(2).row(2)
    Matrix([[1/2, 1/2, 0]])
    """
    d = degree_arg(degree)
    t = parameter()
    x = sp.Dummy("x")
    knots = list(range(2 * d + 2))
    cols = [cox_de_boor_piece(knots, j, d, d, x).subs(x, t + d) for j in range(d + 1)]
    return coefficient_matrix(cols, t, d)


def cardinal_geometry(tension=HALF) -> sp.Matrix:
    """S with [P_i, P_{i+1}, R_i, R_{i+1}] = S·[P_{i-1}, P_i, P_{i+1}, P_{i+2}].

    From the tangent rule R_i = τ(P_{i+1} - P_{i-1}); derived as a Jacobian, not typed in.

    Parameters
    ----------
    tension : number
    Returns
    -------
    sympy.Matrix
        4 x 4.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.cardinal_geometry().row(2)
    Matrix([[-1/2, 0, 1/2, 0]])
    """
    tau = exact(tension, "tension")
    p = sp.symbols("P0:4")  # P_{i-1}, P_i, P_{i+1}, P_{i+2}
    hermite_geometry = [p[1], p[2], tau * (p[2] - p[0]), tau * (p[3] - p[1])]
    return sp.Matrix(hermite_geometry).jacobian(p)


def cardinal_matrix(tension=HALF) -> sp.Matrix:
    """Cardinal spline matrix M_H·S for tension τ (τ = 1/2: Catmull–Rom).

    G = [P[i-1], P[i], P[i+1], P[i+2]]; the segment runs from P[i] to P[i+1].

    Parameters
    ----------
    tension : number
    Returns
    -------
    sympy.Matrix
        4 x 4.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.cardinal_matrix().row(0)
    Matrix([[-1/2, 3/2, -3/2, 1/2]])
    """
    return (hermite_matrix() * cardinal_geometry(tension)).applyfunc(sp.expand)
