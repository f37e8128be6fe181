"""Exact continuity analysis where curve p ends and curve q starts.

Parametric continuity C^k: p^(j)(a) = q^(j)(b) for j = 0..k.
Geometric continuity (independent of the parametrization):
  G0  the curves meet;
  G1  and their unit tangents agree: p'(a) = k·q'(b) with k > 0 (both nonzero);
  G2  and their curvature vectors κN = (x'' - (x''·u)u)/|x'|^2, u = x'/|x'|, agree.
G2 is equivalent to q''(b) = β1²·p''(a) + β2·p'(a) with β1 = 1/k > 0 and any β2 (the
chain rule for a reparametrization). The lecture notes state G2 as "p'' = k·q'' with k > 0";
that is wrong in general: proportional second derivatives can bend differently (the part
of x'' along the tangent only changes speed), and a G2 join can have non-proportional
second derivatives (any β2 ≠ 0). See tests/symbolic/test_symbolic.py for both counter-examples.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .._validate import as_int
from ._core import exact

__all__ = ["Junction", "junction", "curvature_vector"]


@dataclass(frozen=True)
class Junction:
    """Result of :func:`junction` (all values exact sympy objects).

    Parameters
    ----------
    meets, C, G, ratio, beta2, max_order, capped
        The classification (see the field comments).
    derivatives_p, derivatives_q : tuple of sympy.Matrix
    curvature_p, curvature_q, curvature_vector_p, curvature_vector_q
    explanation : str

    Examples
    --------
    >>> import sympy as sp
    >>> import splinelab.symbolic as S
    >>> t = S.T
    >>> j = S.junction(sp.Matrix([t, t**2]), sp.Matrix([1 + t, 1 + 2 * t]), t)
    >>> j.C, j.G
    (1, 1)
    """

    meets: bool
    C: int                  # highest k with equal derivatives 0..k (-1: no meet), <= max_order
    G: int                  # highest geometric order that holds (-1: no meet)
    ratio: sp.Expr | None   # k with p'(a) = k·q'(b), None if not parallel (or q'(b) = 0)
    beta2: sp.Expr | None   # β2 in q'' = β1²p'' + β2p' (β1 = 1/ratio) when G >= 2
    max_order: int          # derivatives compared up to this order
    capped: bool            # True if C == max_order: higher orders were not compared
    derivatives_p: tuple    # p^(j)(a) for j = 0..max_order, column matrices
    derivatives_q: tuple    # q^(j)(b)
    curvature_p: sp.Expr | None   # |κ| of p at a (None if p'(a) = 0)
    curvature_q: sp.Expr | None
    curvature_vector_p: sp.Matrix | None
    curvature_vector_q: sp.Matrix | None
    explanation: str

    def __str__(self) -> str:
        return self.explanation


def _curve(value, name: str) -> sp.Matrix:
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be a sympy Matrix or a sequence of expressions")
    if isinstance(value, sp.MatrixBase):
        if 1 not in value.shape:
            raise ValueError(f"{name} must be a row or column vector, got shape {value.shape}")
        items = list(value)
    else:
        try:
            items = list(value)
        except TypeError as exc:
            raise TypeError(f"{name} must be a sympy Matrix or a sequence of expressions") from exc
    if not items:
        raise ValueError(f"{name} must have at least one coordinate")
    return sp.Matrix([exact(x, name) for x in items])


def _is_zero(v) -> bool:
    return all(sp.simplify(x) == 0 for x in v)


def _dot(a: sp.Matrix, b: sp.Matrix) -> sp.Expr:
    return (a.T * b)[0, 0]


def curvature_vector(d1: sp.Matrix, d2: sp.Matrix) -> sp.Matrix | None:
    """κN = (x'' - (x''·x')/(x'·x') x') / (x'·x') in any dimension; None if x' = 0.

    Parameters
    ----------
    d1, d2 : sympy.Matrix
        First and second derivative values.

    Returns
    -------
    sympy.Matrix or None

    Examples
    --------
    >>> import sympy as sp
    >>> import splinelab.symbolic as S
    >>> S.curvature_vector(sp.Matrix([1, 0]), sp.Matrix([0, 2])).T
    Matrix([[0, 2]])
    """
    speed2 = sp.simplify(_dot(d1, d1))
    if speed2 == 0:
        return None
    normal_part = d2 - _dot(d2, d1) / speed2 * d1
    return (normal_part / speed2).applyfunc(sp.simplify)


def _ratio(dp: sp.Matrix, dq: sp.Matrix) -> sp.Expr | None:
    """k with dp = k·dq, or None if there is none (or dq = 0, so k is not defined)."""
    nonzero = [j for j in range(dq.rows) if sp.simplify(dq[j]) != 0]
    if not nonzero:
        return None
    k = sp.simplify(dp[nonzero[0]] / dq[nonzero[0]])
    return k if _is_zero(dp - k * dq) else None


def _positive(k: sp.Expr) -> bool:
    pos = sp.simplify(k).is_positive
    if pos is None:
        raise ValueError(f"cannot decide whether the tangent ratio {k} is positive; "
                         "give the free symbols assumptions or numeric values")
    return bool(pos)


def junction(p, q, t, at=(1, 0), max_order: int = 4) -> Junction:
    """Exact C^k / G^k analysis of sympy curves p and q (in symbol t) at p(at[0]) = q(at[1]).

    Derivatives are compared up to ``max_order`` (>= 2), so C is capped there. G is decided
    directly up to 2; a C^k join with a nonzero velocity is also G^k (identity reparametrization).

    Parameters
    ----------
    p, q : sympy.Matrix or sequence of expressions
        The two curves in t.
    t : sympy.Symbol
    at : (number, number)
        The parameters of the end of p and the start of q.
    max_order : int
        At least 2.

    Returns
    -------
    Junction

    Raises
    ------
    TypeError
        If p or q is not a vector of expressions.
    ValueError
        If the dimensions differ, max_order < 2, or the sign of the tangent ratio cannot be
        decided.

    Examples
    --------
    >>> import sympy as sp
    >>> import splinelab.symbolic as S
    >>> t = S.T
    >>> j = S.junction(sp.Matrix([t, t**2]), sp.Matrix([1 + t, 1 + 2 * t]), t)
    >>> j.C, j.G, j.ratio
    (1, 1, 1)
    """
    if not isinstance(t, sp.Symbol):
        raise TypeError(f"t must be a sympy Symbol, got {type(t).__name__}")
    pm, qm = _curve(p, "p"), _curve(q, "q")
    if pm.rows != qm.rows:
        raise ValueError(f"p and q must have the same dimension, got {pm.rows} and {qm.rows}")
    if isinstance(at, (str, bytes)) or not hasattr(at, "__len__") or len(at) != 2:
        raise ValueError("at must be a pair (parameter of p, parameter of q)")
    a, b = exact(at[0], "at"), exact(at[1], "at")
    max_order = as_int(max_order, "max_order", minimum=2)

    dps = tuple(pm.diff(t, j).subs(t, a).applyfunc(sp.simplify) for j in range(max_order + 1))
    dqs = tuple(qm.diff(t, j).subs(t, b).applyfunc(sp.simplify) for j in range(max_order + 1))
    lines = []
    meets = _is_zero(dps[0] - dqs[0])
    c = -1
    for j in range(max_order + 1):
        if not _is_zero(dps[j] - dqs[j]):
            break
        c = j
    capped = c == max_order

    ratio = _ratio(dps[1], dqs[1])
    kp, kq = curvature_vector(dps[1], dps[2]), curvature_vector(dqs[1], dqs[2])
    curv_p = None if kp is None else sp.simplify(sp.sqrt(_dot(kp, kp)))
    curv_q = None if kq is None else sp.simplify(sp.sqrt(_dot(kq, kq)))

    if not meets:
        g = -1
        lines.append(f"p({a}) = {list(dps[0])} but q({b}) = {list(dqs[0])}: they do not meet "
                     "(C = G = -1).")
    else:
        lines.append(f"p({a}) = q({b}) = {list(dps[0])}: they meet (C0, G0).")
        lines.append(f"p'({a}) = {list(dps[1])}, q'({b}) = {list(dqs[1])}.")
        g1 = ratio is not None and _positive(ratio)
        if _is_zero(dps[1]) or _is_zero(dqs[1]):
            lines.append("A first derivative vanishes, so that side has no unit tangent: "
                         "G1 cannot be decided from p', q' (reported as G0), even if C >= 1.")
        elif ratio is None:
            lines.append("The first derivatives are not parallel: no G1.")
        elif not g1:
            lines.append(f"p' = {ratio}·q': parallel, but the ratio is not positive, so the "
                         "unit tangents differ: no G1.")
        else:
            lines.append(f"p' = {ratio}·q' with {ratio} > 0: same unit tangent, G1"
                         + (" and C1." if ratio == 1 else f", but not C1 (ratio {ratio} != 1)."))
        g2 = g1 and _is_zero(kp - kq)
        g = 2 if g2 else 1 if g1 else 0
        if g1:
            lines.append(f"p''({a}) = {list(dps[2])}, q''({b}) = {list(dqs[2])}; curvature "
                         f"vectors κN: {list(kp)} and {list(kq)}, |κ| = {curv_p} and {curv_q}.")
            p2_prop = _ratio(dps[2], dqs[2])
            if g2:
                lines.append("Equal curvature vectors: G2.")
            else:
                lines.append("The curvature vectors differ: not G2.")
            if p2_prop is not None and sp.simplify(p2_prop).is_positive and not g2:
                lines.append(f"Note: p'' = {p2_prop}·q'' is proportional with a positive factor, "
                             "which a proportional-second-derivative test would call G2, "
                             "yet the curvature differs.")
            if g2 and p2_prop is None:
                lines.append("Note: p'' and q'' are not proportional (the proportionality test "
                             "says no), yet the curvature vectors agree: G2 holds.")
        if c > g and not _is_zero(dps[1]):
            lines.append(f"C{c} with a nonzero velocity implies G{c}.")
            g = c
        lines.append(
            f"Derivatives agree up to order {c}" + (f" (compared up to {max_order} only)"
                                                    if capped else "") + f": C{c}.")
    beta2 = None
    if meets and g >= 2:
        beta1 = 1 / ratio
        beta2 = sp.simplify(_dot(dqs[2] - beta1**2 * dps[2], dps[1]) / _dot(dps[1], dps[1]))
        lines.append(f"Check: q'' = β1²·p'' + β2·p' with β1 = {beta1}, β2 = {beta2}.")
    return Junction(meets=meets, C=c, G=g, ratio=ratio, beta2=beta2, max_order=max_order,
                    capped=capped, derivatives_p=dps, derivatives_q=dqs, curvature_p=curv_p,
                    curvature_q=curv_q, curvature_vector_p=kp, curvature_vector_q=kq,
                    explanation="\n".join(lines))
