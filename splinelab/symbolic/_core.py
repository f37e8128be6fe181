"""Shared exact machinery: the power row T(t), coefficient extraction, exact scalars.

Convention (Foley–van Dam §11.2): Q(t) = T·M·G with T = [t^n, ..., t, 1]; row r of M holds the
coefficient of t^(n-r), column j the blending function of geometry row j.
"""

from __future__ import annotations

import math
import numbers
from fractions import Fraction

import sympy as sp

from .._validate import as_int

T = sp.Symbol("t")
HALF = sp.Rational(1, 2)  # default tension: Catmull–Rom
"""The default curve parameter (a plain ``Symbol('t')``, so ``sp.symbols('t')`` matches it)."""


def parameter(t=None) -> sp.Symbol:
    """Return ``t`` if it is a sympy Symbol, the default ``T`` if it is None."""
    if t is None:
        return T
    if not isinstance(t, sp.Symbol):
        raise TypeError(f"t must be a sympy Symbol, got {type(t).__name__}")
    return t


def exact(value, name: str) -> sp.Expr:
    """``value`` as an exact sympy number or expression.

    Integers, fractions and sympy expressions pass through exactly; a float becomes the
    Rational with the same binary value (so 0.1 is 3602879701896397/36028797018963968,
    the number numpy actually holds). Strings, bools, NaN and infinities are rejected.
    """
    if isinstance(value, bool) or isinstance(value, (str, bytes)):
        raise TypeError(
            f"{name} must be a number or a sympy expression, got {type(value).__name__}"
        )
    if isinstance(value, sp.Basic):
        if not isinstance(value, sp.Expr):
            raise TypeError(f"{name} must be a sympy expression, got {type(value).__name__}")
        if value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
            raise ValueError(f"{name} must be finite, got {value}")
        return value
    if isinstance(value, (numbers.Integral, Fraction)):
        value = Fraction(value)
        return sp.Rational(value.numerator, value.denominator)
    if isinstance(value, numbers.Real):
        x = float(value)
        if not math.isfinite(x):
            raise ValueError(f"{name} must be finite, got {x}")
        f = Fraction(x)
        return sp.Rational(f.numerator, f.denominator)
    raise TypeError(f"{name} must be a number or a sympy expression, got {type(value).__name__}")


def degree_arg(degree, minimum: int = 1) -> int:
    """Validate a ``degree`` argument (an integer >= ``minimum``)."""
    return as_int(degree, "degree", minimum=minimum)


def power_row(degree: int, t=None) -> sp.Matrix:
    """The row T(t) = [t^n, ..., t, 1] as a 1 x (n+1) sympy Matrix.

    Parameters
    ----------
    degree : int
    t : sympy.Symbol, optional
        Default `T`.
    Returns
    -------
    sympy.Matrix
        1 x (degree + 1).

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.power_row(2)
    Matrix([[t**2, t, 1]])
    """
    t = parameter(t)
    return sp.Matrix([[t**p for p in range(degree, -1, -1)]])


def coefficient_matrix(columns, t, degree: int) -> sp.Matrix:
    """Matrix M with T·M = columns: M[r, j] = coefficient of t^(degree - r) in columns[j].

    Raises ValueError if a column is not a polynomial of degree <= ``degree`` in t.

    Parameters
    ----------
    columns : sequence of sympy expressions
        Polynomials in t, one per column.
    t : sympy.Symbol
    degree : int

    Returns
    -------
    sympy.Matrix
        (degree + 1) x len(columns).

    Raises
    ------
    ValueError
        If a column is not a polynomial of degree <= ``degree`` in t.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.coefficient_matrix([S.T**2, 1 - S.T], S.T, 2)
    Matrix([
    [1,  0],
    [0, -1],
    [0,  1]])
    """
    cols = []
    for j, expr in enumerate(columns):
        poly = sp.Poly(sp.expand(expr), t)
        if poly.degree() > degree:
            raise ValueError(f"column {j} has degree {poly.degree()} > {degree}")
        coeffs = poly.all_coeffs()  # highest power first
        coeffs = [sp.Integer(0)] * (degree + 1 - len(coeffs)) + coeffs
        cols.append(coeffs)
    return sp.Matrix(degree + 1, len(cols), lambda r, j: cols[j][r])
