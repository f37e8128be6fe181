"""Continuity of two patches across a shared edge: C0, C1, G1, with a report.

Edges are named by the parameter held fixed: "u0" (u = u_min), "u1", "v0", "v1". Along the
edge both patches are sampled at matching parameters s (b's edge may run backwards). With
d_a the derivative of a leaving its edge outward (+Q_u on "u1", -Q_u on "u0", ...) and d_b
the derivative of b entering from its edge (+Q_u on "u0", -Q_u on "u1", ...):

* C0: the edge points agree (for Bézier nets: the edge rows of control points match);
* C1: additionally d_a = d_b along the edge (Bézier: each pair of control points on either
  side of an edge point is collinear with it and equidistant, [UCT]);
* G1: the tangent planes agree and the patches lie on opposite sides: the unit normals
  t x d_a and t x d_b (t the edge tangent) are equal. If d_a = k d_b with one constant k > 0
  the join is G1 ("C1 up to scale", `ratio` = k).

[UCT] asks C1 for collinear, equidistant control points and so leaves G1 as "collinear
only" (lessons/ERRATA.md, entry 27). That is not enough: collinear control-point pairs with
ratios k_j that change along the edge give d_a = sum_j B_j(s) k_j D_j, which is generally not
in the plane of t and d_b = sum_j B_j(s) D_j (see tests and lesson 15). A common ratio k
(or, more generally, d_a = k(s) d_b + h(s) t) is what G1 needs.

Tolerances are relative to scale as in `splinelab.continuity`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .._validate import as_count, as_real
from ..continuity import summarize
from ..geometry import cross
from .base import Surface
from .patches import BezierPatch

__all__ = ["PatchJunction", "patch_junction", "EDGE_NAMES"]

EDGE_NAMES = ("u0", "u1", "v0", "v1")
_OUT = {"u0": -1.0, "u1": 1.0, "v0": -1.0, "v1": 1.0}   # sign of a's outward partial


def _check_edge(edge: Any, name: str) -> Any:
    if edge not in EDGE_NAMES:
        raise ValueError(f"{name} must be one of {EDGE_NAMES}, got {edge!r}")
    return edge


def _edge_uv(surface: Any, edge: Any, s: Any) -> Any:
    """Parameter arrays (u, v) of points s (edge-relative in [0, 1]) on an edge."""
    (u0, u1), (v0, v1) = surface.domain
    if edge[0] == "u":
        u = np.full_like(s, u0 if edge == "u0" else u1)
        return u, v0 + s * (v1 - v0)
    v = np.full_like(s, v0 if edge == "v0" else v1)
    return u0 + s * (u1 - u0), v


def _edge_data(surface: Any, edge: Any, s: Any) -> Any:
    """(points, along-edge tangent d/ds, cross derivative leaving the surface at the edge)."""
    u, v = _edge_uv(surface, edge, s)
    (u0, u1), (v0, v1) = surface.domain
    qu = surface.derivative(1, 0)(u, v, grid=False)
    qv = surface.derivative(0, 1)(u, v, grid=False)
    if edge[0] == "u":
        along, cross = qv * (v1 - v0), qu * _OUT[edge]
    else:
        along, cross = qu * (u1 - u0), qv * _OUT[edge]
    return surface(u, v, grid=False), along, cross


def _close(x: Any, y: Any, tol: float) -> Any:
    scale = max(1.0, float(np.abs(x).max(initial=0)), float(np.abs(y).max(initial=0)))
    return float(np.abs(x - y).max(initial=0)) <= tol * scale


def _unit(x: Any) -> Any:
    n = np.linalg.norm(x, axis=-1, keepdims=True)
    return x / np.where(n == 0, 1.0, n), n[..., 0]


@dataclass(frozen=True, eq=False)
class PatchJunction:
    """Result of `patch_junction`.

    C, G: highest order that holds (-1: the edges do not meet; both at most 1).
    ratio: k with d_a = k d_b along the whole edge (None if there is no common k > 0).
    reversed: whether b's edge runs backwards relative to a's.
    gap, cross_gap, normal_gap: max |Q_a - Q_b|, |d_a - d_b| and |n_a - n_b| along the edge.
    net: for two Bézier patches, the control-point conditions {"C0", "C1", "collinear",
    "ratios"} (None otherwise).

    Parameters
    ----------
    meets, C, G, ratio, reversed, gap, cross_gap, normal_gap, edges, net, explanation
        The classification above.

    Examples
    --------
    >>> import splinelab as sl
    >>> a, b = sl.surfaces.cylinder_nurbs()
    >>> j = sl.surfaces.patch_junction(a, b)
    >>> j.C, j.G
    (1, 1)
    """

    meets: bool
    C: int
    G: int
    ratio: float | None
    reversed: bool
    gap: float
    cross_gap: float
    normal_gap: float
    edges: tuple[str, str]
    net: dict[Any, Any] | None
    explanation: str

    @property
    def summary(self) -> str:
        """One line: the C and G orders along the shared edge (or why the patches do not meet)."""
        return summarize(self.meets, self.C, self.G, self.ratio)

    def __repr__(self) -> str:
        return f"PatchJunction({self.summary})\n" + self.explanation

    __str__ = __repr__

    def _repr_markdown_(self) -> str:
        ea, eb = self.edges
        rows = [f"**Patch junction {ea} → {eb}: {self.summary}**", "",
                "| along the edge | max difference |", "|---|---|",
                f"| points Q_a − Q_b | {self.gap:.3g} |",
                f"| cross derivatives d_a − d_b | {self.cross_gap:.3g} |",
                f"| unit normals n_a − n_b | {self.normal_gap:.3g} |", ""]
        rows += [f"- {line}" for line in self.explanation.splitlines()]
        return "\n".join(rows)


def _net_conditions(a: Any, b: Any, edge_a: Any, edge_b: Any, rev: Any, tol: float) -> Any:
    """Control-point view for two Bézier patches: edge rows and the rows next to them."""
    def rows(p: Any, edge: Any, outward: Any) -> Any:
        p = np.asarray(p.control_points)
        if edge[0] == "v":
            p = p.swapaxes(0, 1)
        edge_row, inner = (p[-1], p[-2]) if edge[1] == "1" else (p[0], p[1])
        n = p.shape[0] - 1                             # degree across the edge
        return edge_row, n * ((edge_row - inner) if outward else (inner - edge_row))

    ea, da = rows(a, edge_a, True)
    eb, db = rows(b, edge_b, False)
    if rev:
        eb, db = eb[::-1], db[::-1]
    if ea.shape != eb.shape:
        return None
    c0 = _close(ea, eb, tol)
    c1 = c0 and _close(da, db, tol)
    ua, la = _unit(da)
    ub, lb = _unit(db)
    nonzero = (la > 0) & (lb > 0)
    collinear = c0 and bool(np.all(nonzero)) and _close(ua, ub, tol)
    ratios = (la / np.where(lb == 0, 1.0, lb)) if collinear else None
    return {"C0": c0, "C1": c1, "collinear": collinear, "ratios": ratios}


def patch_junction(a: Surface, b: Surface, edge_a: str = "u1", edge_b: str = "u0", *,
                   reverse: bool | None = None, tol: float = 1e-9,
                   samples: int = 41) -> PatchJunction:
    """Classify the join of surface a's ``edge_a`` with surface b's ``edge_b`` (3D).

    The edge functions are sampled at ``samples`` points; for polynomial patches of degree
    m along the edge every compared quantity is a polynomial of degree <= 3m - 1 in s, so
    more than 3m samples decide the identities exactly (up to rounding). ``reverse=None``
    detects whether b's edge runs backwards from the end points.

    Parameters
    ----------
    a, b : Surface
        3-D surfaces.
    edge_a, edge_b : {"u0", "u1", "v0", "v1"}
        The joined edges.
    reverse : bool, optional
        Whether b's edge runs backwards (None: detect).
    tol : float
    samples : int
        Points sampled along the edge.

    Returns
    -------
    PatchJunction

    Raises
    ------
    TypeError
        If a or b is not a `Surface`.
    ValueError
        For unknown edge names, surfaces not in 3-D, or invalid tol / samples.

    Examples
    --------
    >>> import splinelab as sl
    >>> a, b = sl.surfaces.cylinder_nurbs()
    >>> sl.surfaces.patch_junction(a, b).meets
    True
    """
    for s_, name in ((a, "a"), (b, "b")):
        if not isinstance(s_, Surface):
            raise TypeError(f"{name} must be a splinelab Surface, got {type(s_).__name__}")
        if s_.dim != 3:
            raise ValueError(f"{name} must be a surface in 3D, got dim={s_.dim}")
    _check_edge(edge_a, "edge_a")
    _check_edge(edge_b, "edge_b")
    tol = as_real(tol, "tol", positive=True)
    samples = as_count(samples, "samples", minimum=2)
    s = np.linspace(0.0, 1.0, samples)
    pa, ta, da = _edge_data(a, edge_a, s)
    if reverse is None:
        ends = _edge_data(b, edge_b, np.array([0.0, 1.0]))[0]
        reverse = (np.linalg.norm(ends[0] - pa[-1]) + np.linalg.norm(ends[1] - pa[0])
                   < np.linalg.norm(ends[0] - pa[0]) + np.linalg.norm(ends[1] - pa[-1]))
    pb, tb, db = _edge_data(b, edge_b, 1.0 - s if reverse else s)
    db = -db                                       # b's derivative entering from its edge
    gap = float(np.linalg.norm(pa - pb, axis=-1).max())
    cross_gap = float(np.linalg.norm(da - db, axis=-1).max())
    na, la = _unit(cross(ta, da))
    nb, lb = _unit(cross(ta, db))
    ok = (la > tol * max(1.0, float(la.max()))) & (lb > tol * max(1.0, float(lb.max())))
    normal_gap = float(np.linalg.norm(na[ok] - nb[ok], axis=-1).max(initial=0.0))
    meets = _close(pa, pb, tol)
    c1 = meets and _close(da, db, tol)
    g1 = meets and bool(ok.any()) and normal_gap <= tol * 10
    k = float(np.sum(da * db) / max(float(np.sum(db * db)), 1e-300))
    ratio = k if meets and k > 0 and _close(da, k * db, tol) else None

    net = None
    if isinstance(a, BezierPatch) and isinstance(b, BezierPatch):
        net = _net_conditions(a, b, edge_a, edge_b, reverse, tol)
    lines = []
    if not meets:
        lines.append(f"the edges do not meet: max |Q_a - Q_b| = {gap:.3g}")
    else:
        lines.append(f"C0: the edges coincide (max gap {gap:.3g})")
        lines.append("C1: cross derivatives agree along the edge" if c1 else
                     f"not C1: max |d_a - d_b| = {cross_gap:.3g}")
        lines.append("G1: one tangent plane along the whole edge, patches on opposite sides"
                     if g1 else f"not G1: the unit normals differ by up to {normal_gap:.3g}")
        if ratio is not None and not c1:
            lines.append(f"d_a = {ratio:.6g}·d_b along the edge (C1 up to scale)")
    if net is not None:
        if net["collinear"] and not g1:
            lines.append("control points are collinear across the edge, but with ratios "
                         "that vary along it: not G1 (collinearity alone is not enough)")
        elif net["collinear"]:
            lines.append("control points collinear across the edge, ratios "
                         + ", ".join(f"{r:.4g}" for r in net["ratios"]))
    return PatchJunction(meets, (1 if c1 else 0) if meets else -1,
                         (1 if g1 else 0) if meets else -1, ratio, bool(reverse), gap,
                         cross_gap, normal_gap, (edge_a, edge_b), net, "\n".join(lines))
