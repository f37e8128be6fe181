"""The link condition for an edge collapse, shared by the face-vertex and half-edge versions.

The link Lk(v) of a vertex of a triangle mesh is the cycle of vertices and edges opposite v
in its triangles; Lk(ab) of an edge is the tips of the triangles on it. Contracting ab keeps
the surface a manifold iff Lk(a) ∩ Lk(b) = Lk(ab) (Dey, Edelsbrunner, Guha & Nekhayev,
"Topology preserving edge contraction", 1999; lesson 18).
"""

from __future__ import annotations

from typing import Any


def check_link_condition(a: int, b: int, common_vertices: Any, common_edges: Any) -> None:
    """ValueError unless Lk(a) ∩ Lk(b) = Lk(ab) (Dey, Edelsbrunner et al., "Topology
    preserving edge contraction", 1999): the links of the ends may share only the tips of
    the triangles on the edge, no other vertex and no edge."""
    edge = f"collapsing ({a}, {b})"
    if common_edges:
        c, d = min(common_edges)
        raise ValueError(f"{edge} breaks the link condition Lk(a) ∩ Lk(b) = Lk(ab): both "
                         f"links contain the edge ({c}, {d}) (triangles ({a}, {c}, {d}) and "
                         f"({b}, {c}, {d}) would become one), so the surface would fold")
    if common_vertices:
        c = min(common_vertices)
        raise ValueError(f"{edge} breaks the link condition Lk(a) ∩ Lk(b) = Lk(ab): vertex "
                         f"{c} is a neighbour of both ends but not the tip of a triangle on "
                         "the edge, so the surface would pinch there")
