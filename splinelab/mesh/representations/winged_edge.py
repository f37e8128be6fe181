"""Winged-edge: per edge its 2 vertices, 2 faces and the 4 "wing" edges next to it.

The DTU slides (after Baumgart, "A polyhedron representation for computer vision", 1975):
"the total data for an edge consists of 2 vertices (endpoints), 2 faces (on each side), and
4 edges (winged-edge)";
vertices and faces are explicit as well, each listing its edges as in the figure of [MESH] of
the box-cylinder. Arrays: ``vertices`` (V, dim); ``edge_vertex`` (E, 2) = (a, b) with
a < b; ``edge_face`` (E, 2) = (left, right): the face walking a -> b and the one walking
b -> a (-1 on a boundary); ``wings`` (E, 4) = (left_prev, left_next, right_prev,
right_next): the edges before and after e in its left and right face; ``ve_offsets``,
``vertex_edge`` (each vertex's edges, counter-clockwise from outside); ``fe_offsets``,
``face_edge`` (each face's edges in order from its first corner). The wings make local
edits (split, collapse, flip) cheap: every neighbour of an edge is one pointer away.

Edges are numbered by first appearance (`Mesh.edges`). Lossless: ``to_mesh()`` equals the
mesh exactly. Only consistently oriented manifolds can be stored (ValueError).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._faces import prev_corner
from ..core import Mesh
from . import _build
from .base import IDX, Representation

__all__ = ["WingedEdge"]


def _edge_ids(mesh: Mesh, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Ids of the edges (a[i], b[i]) (all existing), by binary search in the sorted keys."""
    e = mesh.edges
    n = np.int64(max(mesh.n_vertices, 1))
    keys = e[:, 0] * n + e[:, 1]
    order = np.argsort(keys)
    want = np.minimum(a, b) * n + np.maximum(a, b)
    return order[np.searchsorted(keys[order], want)].astype(IDX)


class WingedEdge(Representation):
    """Edges with vertices, faces and wings; vertex and face edge lists (module docstring).

    Parameters
    ----------
    vertices : ndarray, shape (V, dim)
        Vertex positions.
    edge_vertex, edge_face : ndarray of int, shape (E, 2)
        The vertices and faces of each edge.
    wings : ndarray of int, shape (E, 4)
        The neighbouring edges of each edge (its wings).
    ve_offsets, vertex_edge : ndarray of int
        Vertex -> edge lists (CSR).
    fe_offsets, face_edge : ndarray of int
        Face -> edge lists (CSR).

    Examples
    --------
    The cube: 12 edges; vertex 0, the corner (-1, -1, -1), is on three faces.

    >>> from splinelab.mesh import WingedEdge, cube
    >>> r = WingedEdge.from_mesh(cube())
    >>> r.n_vertices, r.n_edges, r.n_faces, sorted(r.vertex_faces(0))
    (8, 12, 6, [0, 2, 4])
    >>> r.to_mesh().canonical() == cube().canonical()
    True
    """

    name = "winged-edge"
    STORED = (
        "vertices", "edge_vertex", "edge_face", "wings", "ve_offsets", "vertex_edge",
        "fe_offsets", "face_edge",
    )

    def __init__(self, vertices: Any, edge_vertex: Any, edge_face: Any, wings: Any,
                 ve_offsets: Any, vertex_edge: Any,
                 fe_offsets: Any, face_edge: Any) -> None:
        super().__init__()
        self.vertices = np.array(vertices, dtype=float)
        self.edge_vertex, self.edge_face, self.wings = edge_vertex, edge_face, wings
        self.ve_offsets, self.vertex_edge = ve_offsets, vertex_edge
        self.fe_offsets, self.face_edge = fe_offsets, face_edge

    @classmethod
    def from_mesh(cls, mesh: Any) -> Any:
        mesh = cls._as_mesh(mesh)
        _build.require_oriented_manifold(mesh, "winged-edge")
        ef = _build.edge_faces(mesh, oriented=True)
        ce = _build.corner_edges(mesh)
        off = mesh.face_offsets
        prev_e = ce[prev_corner(off)]
        next_e = ce[mesh.edge_table.next]
        side = np.where(mesh.edge_table.forward, 0, 2)
        wings = np.full((mesh.n_edges, 4), -1, dtype=IDX)
        wings[ce, side] = prev_e                     # the edge before, around that face
        wings[ce, side + 1] = next_e                 # the edge after
        ve_off, nbrs, _ = _build.rotations(mesh)
        owner = np.repeat(np.arange(mesh.n_vertices), np.diff(ve_off))
        ve = _edge_ids(mesh, owner, nbrs)
        return cls(mesh.vertices, mesh.edges.astype(IDX), ef, wings, ve_off, ve,
                   off.astype(IDX), ce)

    def to_mesh(self) -> Any:
        owner = np.repeat(np.arange(self.n_faces), np.diff(self.fe_offsets))
        es = self.face_edge
        left = self.edge_face[es, 0] == owner
        flat = np.where(left, self.edge_vertex[es, 0], self.edge_vertex[es, 1])
        return Mesh.from_csr(self.vertices, self.fe_offsets, flat)

    @property
    def n_edges(self) -> Any:
        return len(self.edge_vertex)

    @property
    def n_faces(self) -> Any:
        return len(self.fe_offsets) - 1

    def vertex_edges(self, v: Any) -> Any:
        return tuple(self._row(self.ve_offsets, self.vertex_edge, self._v(v)).tolist())

    def edge_faces(self, e: Any) -> Any:
        return tuple(int(f) for f in self._read(self.edge_face[self._e(e)]) if f >= 0)

    def vertex_faces(self, v: Any) -> Any:
        v = self._v(v)
        out = []
        for e in self.vertex_edges(v):  # the face on the left of v -> w, counter-clockwise
            a = int(self._read(self.edge_vertex[e, 0]))
            f = int(self._read(self.edge_face[e, 0 if a == v else 1]))
            if f >= 0:
                out.append(f)
        return tuple(out)

    def edge_vertices(self, e: Any) -> Any:
        return tuple(int(i) for i in self._read(self.edge_vertex[self._e(e)]))

    def face_edges(self, f: Any) -> Any:
        return tuple(self._row(self.fe_offsets, self.face_edge, self._f(f)).tolist())

    def face_vertices(self, f: Any) -> Any:
        f = self._f(f)
        out = []
        for e in self.face_edges(f):
            side = 0 if int(self._read(self.edge_face[e, 0])) == f else 1
            out.append(int(self._read(self.edge_vertex[e, side])))
        return tuple(out)

    def move_vertex(self, v: Any, xyz: Any) -> None:
        v = self._v(v)
        self.vertices[v] = self._point(xyz, self.vertices.shape[1])
        self.touched += self.vertices.shape[1]
