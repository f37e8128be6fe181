"""Exact basis functions: Bernstein polynomials and the Cox–de Boor recursion.

B_{i,n}(t) = C(n,i) t^i (1-t)^(n-i)   (Bézier basis, the blending functions; Farin §4.1)

N_{i,0}(t) = 1 on [u_i, u_{i+1}), 0 elsewhere
N_{i,p}(t) = (t-u_i)/(u_{i+p}-u_i) N_{i,p-1}(t) + (u_{i+p+1}-t)/(u_{i+p+1}-u_{i+1}) N_{i+1,p-1}(t)
with 0/0 := 0 (a term whose denominator vanishes is dropped). (de Boor 1972; The NURBS
Book eq. 2.5.)
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from .._validate import as_int
from ._core import degree_arg, exact, parameter

__all__ = ["bernstein", "cox_de_boor", "cox_de_boor_piece", "exact_knots"]


def bernstein(degree, i, t=None) -> sp.Expr:
    """The Bernstein polynomial B_{i,n}(t) = C(n,i) t^i (1-t)^(n-i), unexpanded.

    Parameters
    ----------
    degree, i : int
        n and 0 <= i <= n.
    t : sympy.Symbol, optional

    Returns
    -------
    sympy.Expr

    Raises
    ------
    ValueError
        If i is not in 0..degree.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.bernstein(3, 1)
    3*t*(1 - t)**2
    """
    n = degree_arg(degree, minimum=0)
    i = as_int(i, "i")
    if not 0 <= i <= n:
        raise ValueError(f"i must be in 0..{n} for degree {n}, got {i}")
    t = parameter(t)
    return sp.binomial(n, i) * t**i * (1 - t) ** (n - i)


def exact_knots(knots, degree: int, i: int | None = None) -> tuple:
    """Validate a knot vector (nondecreasing, exact numbers) for basis function index ``i``."""
    if isinstance(knots, (str, bytes)) or not hasattr(knots, "__len__"):
        raise TypeError("knots must be a sequence of numbers")
    kv = tuple(exact(u, "knots") for u in knots)
    if any(not u.is_number for u in kv):
        raise ValueError("knots must be numbers, not symbolic expressions")
    for a, (u, w) in enumerate(zip(kv[:-1], kv[1:], strict=True)):
        if w < u:
            raise ValueError(f"knots must be nondecreasing: knots[{a}]={u} > knots[{a + 1}]={w}")
    if i is not None and not 0 <= i <= len(kv) - degree - 2:
        raise ValueError(
            f"i must be in 0..{len(kv) - degree - 2} for {len(kv)} knots and degree {degree}, "
            f"got {i}"
        )
    return kv


def cox_de_boor_piece(knots, i, degree, span, t=None) -> sp.Expr:
    """N_{i,degree}(t) restricted to the knot span [knots[span], knots[span+1]): a polynomial.

    The recursion is run with N_{j,0} = 1 for j == span (if that span is nonempty), else 0,
    so the result is the polynomial piece of N_{i,degree} on that span.

    Parameters
    ----------
    knots : sequence of exact numbers
    i, degree, span : int
    t : sympy.Symbol, optional

    Returns
    -------
    sympy.Expr

    Raises
    ------
    TypeError
        If the knots are not a sequence of numbers.
    ValueError
        For decreasing or symbolic knots, or i or span out of range.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.cox_de_boor_piece([0, 1, 2, 3], 0, 2, 1)       # the middle piece of the quadratic
    -t**2 + 3*t - 3/2
    """
    p = degree_arg(degree, minimum=0)
    i = as_int(i, "i")
    span = as_int(span, "span")
    kv = exact_knots(knots, p, i)
    if not 0 <= span < len(kv) - 1:
        raise ValueError(f"span must be in 0..{len(kv) - 2}, got {span}")
    t = parameter(t)
    return sp.expand(_piece(kv, i, p, span, t))


@lru_cache(maxsize=4096)
def _piece(kv: tuple, i: int, p: int, span: int, t: sp.Symbol) -> sp.Expr:
    if p == 0:
        return sp.Integer(1) if (i == span and kv[span] < kv[span + 1]) else sp.Integer(0)
    out = sp.Integer(0)
    d1 = kv[i + p] - kv[i]
    if d1 != 0:  # 0/0 := 0: the term vanishes with its denominator
        out += (t - kv[i]) / d1 * _piece(kv, i, p - 1, span, t)
    d2 = kv[i + p + 1] - kv[i + 1]
    if d2 != 0:
        out += (kv[i + p + 1] - t) / d2 * _piece(kv, i + 1, p - 1, span, t)
    return sp.expand(out)


def cox_de_boor(knots, i, degree, t=None) -> sp.Expr:
    """N_{i,degree}(t) on the whole real line as a sympy Piecewise of its span polynomials.

    Spans are half-open [u_k, u_{k+1}) (the Cox–de Boor convention), so the value at the very
    last knot is 0; numeric ``bspline_basis`` instead closes the domain on the right.

    Parameters
    ----------
    knots : sequence of exact numbers
    i, degree : int
    t : sympy.Symbol, optional

    Returns
    -------
    sympy.Piecewise

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.cox_de_boor([0, 1, 2], 0, 1)
    Piecewise((t, (t >= 0) & (t < 1)), (2 - t, (t >= 1) & (t < 2)), (0, True))
    """
    p = degree_arg(degree, minimum=0)
    i = as_int(i, "i")
    kv = exact_knots(knots, p, i)
    t = parameter(t)
    pieces = []
    for span in range(i, i + p + 1):  # the support of N_{i,p} is [u_i, u_{i+p+1})
        if kv[span] < kv[span + 1]:
            pieces.append((_piece(kv, i, p, span, t), (t >= kv[span]) & (t < kv[span + 1])))
    pieces.append((sp.Integer(0), True))
    return sp.Piecewise(*pieces)
