"""Continuity where curve a ends and curve b starts: numeric C^k / G^k analysis and join builders.

Convention (used by `junction` and every builder): the tangent ratio k is defined by
a'(end) = k·b'(start).

* C^k: a^(j)(end) = b^(j)(start) for j = 0..k.
* G0: the curves meet. G1: and the unit tangents agree, i.e. a' = k·b' with k > 0 (both
  tangents nonzero). G2: and the curvature vectors κN = (r'' - (r''·T)T)/|r'|^2 agree.

Why G2 has that form: b is G2-joined to a iff some regular reparametrization s = φ(t) with
φ' > 0 makes b∘φ meet a to second order. The chain rule gives (b∘φ)' = φ'·b' and
(b∘φ)'' = φ'^2·b'' + φ''·b', so G1 forces φ' = k and G2 reads
    a''(end) = k^2·b''(start) + γ·b'(start)   for some real γ,
equivalently b''(start) = β1^2·a''(end) + β2·a'(end) with β1 = 1/k and β2 = -γ/k^3 (the
form `splinelab.symbolic.junction` reports). Subtracting the tangential part of both sides
shows this is exactly "equal curvature vectors". It is NOT "a'' proportional to b''" (the
some slide decks ([UCT]) state G2 that way; wrong in general, see `junction` tests and lesson 07).

Tolerances are relative to scale: two vectors u, v count as equal when
|u - v| <= tol·max(1, |u|, |v|).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._validate import as_int, as_point, as_real
from .curves.base import check_curve
from .curves.bezier import Bezier
from .curves.hermite import Hermite
from .curves.power import PolynomialSpline
from .geometry import curvature_binormal_from, curvature_vector_from

__all__ = [
    "Junction",
    "junction",
    "junctions",
    "cross_curvature_condition",
    "join_c0",
    "join_c1",
    "join_g1",
    "join_c2",
    "join_g2",
    "hermite_join",
]

_ORD = {0: "point", 1: "1st derivative", 2: "2nd derivative", 3: "3rd derivative"}


def _close(u, v, tol) -> bool:
    nu, nv = float(np.linalg.norm(u)), float(np.linalg.norm(v))
    return float(np.linalg.norm(np.subtract(u, v))) <= tol * max(1.0, nu, nv)


def _fmt(v) -> str:
    if v is None:
        return "—"
    a = np.atleast_1d(np.asarray(v, dtype=float))
    parts = ", ".join(f"{x:.6g}" if abs(x) > 5e-16 else "0" for x in a)
    return f"({parts})" if a.size > 1 else parts


def _ord_name(j: int) -> str:
    return _ORD.get(j, f"{j}th derivative")


def _check_curve(c, name):
    check_curve(c, name)


def summarize(meets: bool, c: int, g: int, ratio, *, capped: bool = False) -> str:
    """One-line classification, e.g. "C0, G1, ratio k = 2" (shared by curve and patch joins)."""
    if not meets:
        return "no contact (C = G = -1)"
    k = "" if ratio is None else f", ratio k = {ratio:.6g}"
    return f"C{c}{'+' if capped else ''}, G{g}{k}"


@dataclass(frozen=True, eq=False)
class Junction:
    """Result of `junction`: where a ends (at[0]) and b starts (at[1]).

    C, G: highest parametric / geometric order that holds (-1: the curves do not meet).
    ratio: k with a'(end) = k·b'(start) (None if the tangents are not parallel or one is 0).
    beta2: β2 in b'' = β1^2·a'' + β2·a' with β1 = 1/k, when G >= 2.
    zero_tangent: None, "a", "b" or "both": which tangent vanishes (G1 is then undefined
    and G stays at 0 however well the derivatives match).

    Parameters
    ----------
    meets, C, G, ratio, beta2, zero_tangent, max_order, capped, tol, at
        The classification above (``capped``: C reached ``max_order``, the last order
        compared; ``at``: the two parameters).
    derivatives_a, derivatives_b : tuple of ndarray
        a^(j)(end) and b^(j)(start) for j = 0 .. max_order.
    curvature_a, curvature_b, curvature_vector_a, curvature_vector_b
        κ and κN at the joint (None where the tangent vanishes).
    explanation : str
        The reasoning, one line per order.

    Examples
    --------
    >>> import splinelab as sl
    >>> a = sl.Bezier([[0, 0], [1, 1], [2, 1], [3, 0]])
    >>> b = sl.continuity.join_c2(a, sl.Bezier([[3, 0], [4, -1], [5, 0], [6, 2]]))
    >>> sl.continuity.junction(a, b).summary
    'C2, G2, ratio k = 1'
    """

    meets: bool
    C: int
    G: int
    ratio: float | None
    beta2: float | None
    zero_tangent: str | None
    max_order: int
    capped: bool
    tol: float
    at: tuple[float, float]
    derivatives_a: tuple
    derivatives_b: tuple
    curvature_a: float | None
    curvature_b: float | None
    curvature_vector_a: np.ndarray | None
    curvature_vector_b: np.ndarray | None
    explanation: str

    @property
    def summary(self) -> str:
        """One line: "C1, G1, ratio k = 1" (or why the curves do not meet)."""
        return summarize(self.meets, self.C, self.G, self.ratio, capped=self.capped)

    def __repr__(self) -> str:
        return f"Junction({self.summary})\n" + self.explanation

    def __str__(self) -> str:
        return self.__repr__()

    def _repr_markdown_(self) -> str:
        ta, tb = self.at
        rows = [
            f"**Junction: {self.summary}**",
            "",
            f"| | end of a (t = {ta:g}) | start of b (t = {tb:g}) | equal? |",
            "|---|---|---|---|",
        ]
        for j, (u, v) in enumerate(zip(self.derivatives_a, self.derivatives_b, strict=True)):
            same = "yes" if _close(u, v, self.tol) else "no"
            rows.append(f"| {_ord_name(j)} | {_fmt(u)} | {_fmt(v)} | {same} |")
        ka, kb = self.curvature_vector_a, self.curvature_vector_b
        if ka is not None and kb is not None:
            same = "yes" if _close(ka, kb, self.tol) else "no"
            rows.append(f"| curvature vector κN | {_fmt(ka)} | {_fmt(kb)} | {same} |")
        rows.append(f"| curvature κ | {_fmt(self.curvature_a)} | {_fmt(self.curvature_b)} | |")
        rows.append("")
        rows.extend(f"- {line}" for line in self.explanation.splitlines())
        return "\n".join(rows)


def _derivs_at(c, t, order):
    return tuple(np.array(c.derivative(j)(t), dtype=float) for j in range(order + 1))


def _readonly(v):
    if v is not None:
        v.setflags(write=False)
    return v


def junction(a, b, tol: float = 1e-9, max_order: int = 3) -> Junction:
    """Classify the joint a(a.domain[1]) -> b(b.domain[0]) of two Curves, in any dimension.

    Derivatives are compared up to ``max_order`` (>= 2), so C is capped there. G is decided
    directly up to 2 (meet, parallel tangents with k > 0, equal κN); a C^k joint with a
    nonzero tangent is also G^k (the identity reparametrization), so G >= C then.

    Parameters
    ----------
    a, b : Curve
        The curve that ends and the curve that starts at the joint, of one dimension.
    tol : float
        Relative tolerance of every comparison.
    max_order : int
        Highest derivative compared, at least 2.

    Returns
    -------
    Junction

    Raises
    ------
    TypeError
        If a or b is not a `Curve`.
    ValueError
        If the dimensions differ, tol is not positive or max_order < 2.

    Examples
    --------
    >>> import splinelab as sl
    >>> a = sl.Bezier([[0, 0], [1, 0], [2, 1]])
    >>> b = sl.Bezier([[2, 1], [3, 2], [5, 2]])
    >>> j = sl.continuity.junction(a, b)
    >>> j.C, j.G
    (1, 1)
    """
    _check_curve(a, "a")
    _check_curve(b, "b")
    if a.dim != b.dim:
        raise ValueError(f"a and b must have the same dimension, got {a.dim} and {b.dim}")
    tol = as_real(tol, "tol", positive=True)
    max_order = as_int(max_order, "max_order", minimum=2)
    ta, tb = float(a.domain[1]), float(b.domain[0])
    da, db = _derivs_at(a, ta, max_order), _derivs_at(b, tb, max_order)
    for v in da + db:
        v.setflags(write=False)

    meets = _close(da[0], db[0], tol)
    c = -1
    for j in range(max_order + 1):
        if not _close(da[j], db[j], tol):
            break
        c = j
    capped = c == max_order

    scale = max(1.0, float(np.linalg.norm(da[1])), float(np.linalg.norm(db[1])))
    zero_a = float(np.linalg.norm(da[1])) <= tol * scale
    zero_b = float(np.linalg.norm(db[1])) <= tol * scale
    zero = {(False, False): None, (True, False): "a", (False, True): "b"}.get(
        (zero_a, zero_b), "both")

    ratio = None
    if zero is None:
        k = float(np.dot(da[1], db[1]) / np.dot(db[1], db[1]))
        if _close(da[1], k * db[1], tol):
            ratio = k
    kva = None if zero_a else _readonly(curvature_vector_from(da[1], da[2]))
    kvb = None if zero_b else _readonly(curvature_vector_from(db[1], db[2]))
    kap_a = None if kva is None else float(np.linalg.norm(kva))
    kap_b = None if kvb is None else float(np.linalg.norm(kvb))

    lines = []
    if not meets:
        g = -1
        lines.append(f"a ends at {_fmt(da[0])} but b starts at {_fmt(db[0])}: "
                     "they do not meet (C = G = -1).")
    else:
        lines.append(f"a ends where b starts, at {_fmt(da[0])}: C0 and G0.")
        lines.append(f"Tangents: a' = {_fmt(da[1])}, b' = {_fmt(db[1])}.")
        g1 = ratio is not None and ratio > 0
        if zero is not None:
            who = {"a": "a's", "b": "b's", "both": "both"}[zero]
            lines.append(f"Zero-length tangent ({who}): the unit tangent is undefined there, "
                         "so G1 is not decided and G stays 0 (a cusp may hide here).")
        elif ratio is None:
            lines.append("The tangents are not parallel: a corner, no G1.")
        elif not g1:
            lines.append(f"a' = {ratio:.6g}·b': parallel but opposite, so the unit tangents "
                         "point opposite ways: no G1.")
        elif _close(da[1], db[1], tol):
            lines.append("a' = b': same tangent vector, C1 and G1.")
        else:
            lines.append(f"a' = {ratio:.6g}·b' with k > 0: same unit tangent, G1; "
                         "not C1 (k != 1).")
        g2 = g1 and _close(kva, kvb, tol)
        g = 2 if g2 else 1 if g1 else 0
        if g1:
            lines.append(f"Curvature vectors κN: {_fmt(kva)} and {_fmt(kvb)} "
                         f"(κ = {kap_a:.6g} and {kap_b:.6g}): "
                         + ("equal, G2." if g2 else "different, not G2."))
            kk = np.dot(da[2], db[2]) / max(np.dot(db[2], db[2]), 1e-300)
            proportional = kk > 0 and _close(da[2], kk * db[2], tol)
            if proportional and not g2:
                lines.append(f"Note: a'' = {kk:.6g}·b'' is proportional, which the slides' "
                             "G2 test would accept, yet the curvature differs.")
        if c > g and zero is None:
            lines.append(f"C{c} with a nonzero tangent implies G{c}.")
            g = c
        lines.append(f"Derivatives agree up to order {c}"
                     + (f" (compared up to {max_order} only)" if capped else "") + f": C{c}.")
    beta2 = None
    if meets and g >= 2 and ratio is not None:
        beta1 = 1.0 / ratio
        beta2 = float(np.dot(db[2] - beta1**2 * da[2], da[1]) / np.dot(da[1], da[1]))
        lines.append(f"b'' = β1²·a'' + β2·a' with β1 = 1/k = {beta1:.6g}, β2 = {beta2:.6g}.")
    return Junction(meets=meets, C=c, G=g, ratio=ratio, beta2=beta2, zero_tangent=zero,
                    max_order=max_order, capped=capped, tol=tol, at=(ta, tb),
                    derivatives_a=da, derivatives_b=db, curvature_a=kap_a, curvature_b=kap_b,
                    curvature_vector_a=kva, curvature_vector_b=kvb,
                    explanation="\n".join(lines))


def _segments_of(curve):
    segments = getattr(curve, "segments", None)
    if segments is not None:
        return list(segments)
    if isinstance(curve, PolynomialSpline):  # HermiteSpline, CubicSpline, ...: one piece each
        c, brk = curve.coefficients, curve.breaks
        if c.ndim == 2:  # PowerCurve exposes its single segment as (degree + 1, dim)
            return [curve]
        return [PolynomialSpline(c[i:i + 1], brk[i:i + 2]) for i in range(c.shape[0])]
    raise TypeError("piecewise must be a PiecewiseCurve (with .segments) or a "
                    f"PolynomialSpline, got {type(curve).__name__}")


def junctions(piecewise, tol: float = 1e-9, max_order: int = 3) -> list[Junction]:
    """`junction` at every interior joint of a PiecewiseCurve (consecutive ``segments``) or
    of a PolynomialSpline (HermiteSpline, CubicSpline, ...: consecutive polynomial pieces).

    Parameters
    ----------
    piecewise : PiecewiseCurve or PolynomialSpline
    tol, max_order
        As for `junction`.

    Returns
    -------
    list of Junction
        One per interior joint, in order.

    Examples
    --------
    >>> import splinelab as sl
    >>> s = sl.CubicSpline([[0, 0], [1, 1], [2, 0], [3, 1]])
    >>> [j.summary for j in sl.continuity.junctions(s)]
    ['C2, G2, ratio k = 1', 'C2, G2, ratio k = 1']
    """
    segments = _segments_of(piecewise)
    return [junction(segments[i], segments[i + 1], tol=tol, max_order=max_order)
            for i in range(len(segments) - 1)]


def cross_curvature_condition(a, b, tol: float = 1e-9) -> bool:
    """The curvature-continuity test of [CAD] for blended curves (CAD chapter, Eq. 2.63).

        a'(end) x a''(end) / |a'(end)|^3  =  b'(start) x b''(start) / |b'(start)|^3

    Both sides are κB (curvature times binormal, Eq. 2.62); in 2D the cross product is the
    scalar x'y'' - y'x'' and the test compares signed curvatures. Derivation: with a common
    unit tangent T, κB = T x κN and κN ⊥ T, so equal κB <=> equal κN. Hence the test is a
    correct G2 test *only together with G1* (G2 <=> G1 and Eq. 2.63): on its own it accepts a
    corner between two arcs of equal curvature in one plane (same B, different T).
    [CAD]'s follow-up Eq. 2.65, b''(0) = (α2/α1)^2·a''(end), is sufficient but not
    necessary: the general solution adds any multiple of the tangent (the β2·a' term of
    `junction`), because r' x r'' ignores the tangential part of r''.
    Raises ValueError if a tangent vanishes or the curves are not 2D/3D.

    Parameters
    ----------
    a, b : Curve
        2-D or 3-D curves, a ending where b starts.
    tol : float
        Relative tolerance.

    Returns
    -------
    bool

    Raises
    ------
    ValueError
        If a tangent vanishes at the joint or the dimension is not 2 or 3.

    Examples
    --------
    >>> import splinelab as sl
    >>> from splinelab.continuity import cross_curvature_condition, join_c2
    >>> a = sl.Bezier([[0, 0], [1, 1], [2, 1], [3, 0]])
    >>> b = sl.Bezier([[3, 0], [4, -1], [5, 0], [6, 2]])
    >>> cross_curvature_condition(a, join_c2(a, b)), cross_curvature_condition(a, b)
    (True, False)
    """
    _check_curve(a, "a")
    _check_curve(b, "b")
    if a.dim != b.dim or a.dim not in (2, 3):
        raise ValueError(f"a and b must both be 2D or both 3D, got {a.dim} and {b.dim}")
    tol = as_real(tol, "tol", positive=True)
    da = _derivs_at(a, float(a.domain[1]), 2)
    db = _derivs_at(b, float(b.domain[0]), 2)
    sides = []
    for name, d in (("a", da), ("b", db)):
        try:
            sides.append(np.atleast_1d(curvature_binormal_from(d[1], d[2])))  # κ_s or κB
        except ValueError:
            raise ValueError(f"{name}: the tangent vanishes at the joint; "
                             "Eq. 2.63 is undefined") from None
    return _close(sides[0], sides[1], tol)


# -- join builders -------------------------------------------------------------------------

def _bezier_parts(b):
    # polynomial Bézier only: a rational curve's derivatives are not differences of its
    # control points, and a B-spline's are not either (use to_bezier first)
    if not isinstance(b, Bezier):
        raise TypeError(f"b must be a Bézier curve (polynomial Bezier), got {type(b).__name__}")
    return np.array(b.control_points, dtype=float)


def _join_bezier(a, b, order: int, k: float = 1.0, beta2: float = 0.0):
    """Move q_0..q_order of Bézier b so that b^(j)(start) matches the target from a's end.

    Targets: e0 = a(end), e1 = a'(end)/k, e2 = a''(end)/k^2 + β2·a'(end) (β1 = 1/k).
    A degree-m Bézier on [t0, t1] (h = t1 - t0) has b^(j)(t0) = m!/((m-j)! h^j)·Δ^j q_0, so
    q_j = e_j·h^j·(m-j)!/m! - sum_{i<j} (-1)^(j-i) C(j, i) q_i (solve the j-th difference).
    """
    _check_curve(a, "a")
    q = _bezier_parts(b)
    if a.dim != b.dim:
        raise ValueError(f"a and b must have the same dimension, got {a.dim} and {b.dim}")
    m = q.shape[0] - 1
    if m < order:
        raise ValueError(f"b: a degree-{m} Bézier has too few control points for a join of "
                         f"order {order}; it needs degree >= {order}")
    d = _derivs_at(a, float(a.domain[1]), order)
    beta1 = 1.0 / k
    targets = [d[0]]
    if order >= 1:
        targets.append(beta1 * d[1])
    if order >= 2:
        targets.append(beta1**2 * d[2] + beta2 * d[1])
    t0, t1 = b.domain
    h = float(t1) - float(t0)
    for j, e in enumerate(targets):
        diff = e * h**j * math.factorial(m - j) / math.factorial(m)
        rest = sum((-1) ** (j - i) * math.comb(j, i) * q[i] for i in range(j))
        q[j] = diff - rest
    return type(b)(q, extrapolate=b.extrapolate)


def join_c0(a, b):
    """New Bézier b with q0 = a(end): a C0 joint (only q0 moves).

    Parameters
    ----------
    a : Curve
    b : Bezier

    Returns
    -------
    Bezier

    Raises
    ------
    TypeError
        If b is not a polynomial `Bezier` (or a is not a `Curve`).

    Examples
    --------
    >>> import splinelab as sl
    >>> a = sl.Bezier([[0, 0], [1, 1], [3, 0]])
    >>> sl.continuity.join_c0(a, sl.Bezier([[9, 9], [4, -1], [5, 0]])).control_points[0].tolist()
    [3.0, 0.0]
    """
    return _join_bezier(a, b, 0)


def join_g1(a, b, k):
    """New Bézier b with a'(end) = k·b'(start), k > 0: a G1 joint (q0, q1 move).

    For a degree-n Bézier a (points p) and degree-m b on [0, 1]: q0 = p_n and
    q1 = p_n + (n/m)(p_n - p_{n-1})/k; for cubics q1 = p3 + (p3 - p2)/k. (The slides'
    "p3 - p2 = q1 - q3" for C1 is a typo for q1 - q0.)

    Parameters
    ----------
    a : Curve
    b : Bezier
    k : float
        Positive ratio.

    Returns
    -------
    Bezier

    Raises
    ------
    TypeError
        If b is not a polynomial `Bezier` (or a is not a `Curve`).
    ValueError
        If k is not positive.

    Examples
    --------
    >>> import splinelab as sl
    >>> a = sl.Bezier([[0, 0], [1, 1], [2, 1], [3, 0]])
    >>> b = sl.Bezier([[3, 0], [4, -1], [5, 0], [6, 2]])
    >>> sl.continuity.join_g1(a, b, 2.0).control_points[1].tolist()    # p3 + (p3 - p2)/2
    [3.5, -0.5]
    """
    k = as_real(k, "k", positive=True)
    return _join_bezier(a, b, 1, k)


def join_c1(a, b):
    """`join_g1` with k = 1: q1 = p_n + (n/m)(p_n - p_{n-1}); cubics q1 = 2p3 - p2.

    Parameters
    ----------
    a : Curve
    b : Bezier

    Returns
    -------
    Bezier

    Raises
    ------
    TypeError
        If b is not a polynomial `Bezier` (or a is not a `Curve`).

    Examples
    --------
    >>> import splinelab as sl
    >>> a = sl.Bezier([[0, 0], [1, 1], [2, 1], [3, 0]])
    >>> b = sl.Bezier([[3, 0], [4, -1], [5, 0], [6, 2]])
    >>> sl.continuity.join_c1(a, b).control_points[1].tolist()        # 2 p3 - p2
    [4.0, -1.0]
    """
    return _join_bezier(a, b, 1, 1.0)


def join_c2(a, b):
    """New Bézier b with equal derivatives 0, 1, 2 at the joint (q0, q1, q2 move).

    From b''(0) = m(m-1)(q2 - 2q1 + q0) = a''(1) = n(n-1)(p_n - 2p_{n-1} + p_{n-2}):
    q2 = 2q1 - q0 + n(n-1)/(m(m-1))·(p_n - 2p_{n-1} + p_{n-2}); for two cubics
    q2 = p1 - 4p2 + 4p3 (derived with SymPy in tests/test_continuity.py).

    Parameters
    ----------
    a : Curve
    b : Bezier
        Degree at least 2.

    Returns
    -------
    Bezier

    Raises
    ------
    TypeError
        If b is not a polynomial `Bezier` (or a is not a `Curve`).

    Examples
    --------
    >>> import splinelab as sl
    >>> a = sl.Bezier([[0, 0], [1, 1], [2, 1], [3, 0]])
    >>> b = sl.continuity.join_c2(a, sl.Bezier([[3, 0], [4, -1], [5, 0], [6, 2]]))
    >>> b.control_points[2].tolist()                          # p1 - 4 p2 + 4 p3
    [5.0, -3.0]
    """
    return _join_bezier(a, b, 2, 1.0)


def join_g2(a, b, k, beta2=0.0):
    """New Bézier b with a G2 joint: b' = a'/k and b'' = a''/k^2 + β2·a' (q0..q2 move).

    `junction(a, join_g2(a, b, k, beta2))` reports G2 with ratio k and this β2; the joint
    is C2 only for k = 1, β2 = 0.

    Parameters
    ----------
    a : Curve
    b : Bezier
        Degree at least 2.
    k : float
        Positive ratio.
    beta2 : float

    Returns
    -------
    Bezier

    Raises
    ------
    TypeError
        If b is not a polynomial `Bezier` (or a is not a `Curve`).
    ValueError
        If k is not positive.

    Examples
    --------
    >>> import splinelab as sl
    >>> a = sl.Bezier([[0, 0], [1, 1], [2, 1], [3, 0]])
    >>> b = sl.continuity.join_g2(a, sl.Bezier([[3, 0], [4, -1], [5, 0], [6, 2]]), 2.0, 0.5)
    >>> j = sl.continuity.junction(a, b)
    >>> j.G, j.ratio, j.beta2
    (2, 2.0, 0.5)
    """
    k = as_real(k, "k", positive=True)
    beta2 = as_real(beta2, "beta2")
    return _join_bezier(a, b, 2, k, beta2)


def hermite_join(a, p1, v1, k=1.0):
    """Next Hermite segment after curve a: Hermite(a(end), p1, a'(end)/k, v1).

    Same convention as `junction`: a'(end) = k·b'(start), so the joint is G1 for k > 0 and
    C1 for k = 1. The Skidmore slides write the next geometry as [P4, P7, k·R4, R7], i.e.
    b'(0) = k·R4: their k is our 1/k.

    Parameters
    ----------
    a : Curve
    p1, v1 : array_like
        End point and end tangent of the new segment.
    k : float
        Positive ratio.

    Returns
    -------
    Hermite

    Raises
    ------
    TypeError
        If a is not a `Curve`.
    ValueError
        If k is not positive or the points do not match a's dimension.

    Examples
    --------
    >>> import splinelab as sl
    >>> a = sl.Bezier([[0, 0], [1, 1], [2, 1], [3, 0]])
    >>> h = sl.continuity.hermite_join(a, [5, 0], [1, 0])
    >>> h.p0.tolist(), h.v0.tolist()                        # a(1), a'(1)
    ([3.0, 0.0], [3.0, -3.0])
    """
    _check_curve(a, "a")
    k = as_real(k, "k", positive=True)
    p1 = as_point(p1, "p1", dim=a.dim)
    v1 = as_point(v1, "v1", dim=a.dim)
    t = float(a.domain[1])
    return Hermite(a(t), p1, np.asarray(a.derivative(1)(t)) / k, v1)
