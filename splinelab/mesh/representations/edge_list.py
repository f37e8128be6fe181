"""Vertex and edge lists, polygons as lists of edges, each edge pointing to its faces.

The third scheme of [CS325]: "store all the vertices in a list, and all the
edges in an edge list and represent a polygon as an ordered list of pointers into the edge
list; the edge list contains pointers to two vertices and pointers to one or two polygons".
Arrays: ``vertices`` (V, dim), ``edge_vertex`` (E, 2) with a < b, ``edge_face`` (E, 2)
(-1 where an edge has one face), ``face_offsets``, ``face_edge`` (the edges of each face in
order). The faces of an edge are direct; the edges of a vertex still need a scan of the
whole edge list ([CS325]: "still not easy to find all the edges containing a vertex").

A face's vertex i is the vertex its edges i-1 and i share. Edges are numbered by first
appearance (`Mesh.edges`). Lossless: ``to_mesh()`` equals the mesh exactly; a mesh with an
edge on more than two faces cannot be stored (ValueError).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import Mesh
from . import _build
from .base import IDX, Representation

__all__ = ["EdgeList", "face_vertices_from_edges"]


def face_vertices_from_edges(edge_pairs: np.ndarray) -> list[int]:
    """Vertex cycle of a face given its edges' vertex pairs in order: vertex i is the one
    edges i-1 and i have in common."""
    n = len(edge_pairs)
    out = []
    for i in range(n):
        prev, cur = set(edge_pairs[i - 1].tolist()), set(edge_pairs[i].tolist())
        common = prev & cur
        if n == 2 or len(common) != 1:  # pragma: no cover - impossible for valid faces
            raise ValueError("consecutive face edges must share exactly one vertex")
        out.append(common.pop())
    return out


class EdgeList(Representation):
    """Vertex list, edge list with edge->face pointers, faces as edge lists (docstring).

    Parameters
    ----------
    vertices : ndarray, shape (V, dim)
        Vertex positions.
    edge_vertex : ndarray of int, shape (E, 2)
        The two vertices of each edge.
    edge_face : ndarray of int, shape (E, 2)
        The faces on each edge (-1: none).
    face_offsets, face_edge : ndarray of int
        Face -> edge lists (CSR).

    Examples
    --------
    The cube: 12 edges; vertex 0, the corner (-1, -1, -1), is on three faces.

    >>> from splinelab.mesh import EdgeList, cube
    >>> r = EdgeList.from_mesh(cube())
    >>> r.n_vertices, r.n_edges, r.n_faces, sorted(r.vertex_faces(0))
    (8, 12, 6, [0, 2, 4])
    >>> r.to_mesh().canonical() == cube().canonical()
    True
    """

    name = "edge list"
    STORED = ("vertices", "edge_vertex", "edge_face", "face_offsets", "face_edge")

    def __init__(self, vertices: Any, edge_vertex: Any, edge_face: Any, face_offsets: Any,
                 face_edge: Any) -> None:
        super().__init__()
        self.vertices = np.array(vertices, dtype=float)
        self.edge_vertex, self.edge_face = edge_vertex, edge_face
        self.face_offsets, self.face_edge = face_offsets, face_edge

    @classmethod
    def from_mesh(cls, mesh: Any) -> Any:
        mesh = cls._as_mesh(mesh)
        ef = _build.edge_faces(mesh, oriented=False)
        off, _ = _build.face_csr(mesh)
        return cls(mesh.vertices, mesh.edges.astype(IDX), ef, off, _build.corner_edges(mesh))

    def to_mesh(self) -> Any:
        off = self.face_offsets
        faces = [face_vertices_from_edges(self.edge_vertex[self.face_edge[off[f]:off[f + 1]]])
                 for f in range(self.n_faces)]
        return Mesh(self.vertices, faces)

    @property
    def n_edges(self) -> Any:
        return len(self.edge_vertex)

    @property
    def n_faces(self) -> Any:
        return len(self.face_offsets) - 1

    def vertex_edges(self, v: Any) -> Any:
        v = self._v(v)
        ev = self._read(self.edge_vertex)  # a scan of the whole edge list
        return tuple(np.flatnonzero((ev == v).any(axis=1)).tolist())

    def edge_faces(self, e: Any) -> Any:
        row = self._read(self.edge_face[self._e(e)])
        return tuple(int(f) for f in row if f >= 0)

    def vertex_faces(self, v: Any) -> Any:
        faces = set()
        for e in self.vertex_edges(v):
            faces.update(self.edge_faces(e))
        return tuple(sorted(faces))

    def edge_vertices(self, e: Any) -> Any:
        return tuple(int(i) for i in self._read(self.edge_vertex[self._e(e)]))

    def face_edges(self, f: Any) -> Any:
        return tuple(self._row(self.face_offsets, self.face_edge, self._f(f)).tolist())

    def face_vertices(self, f: Any) -> Any:
        edges = self.face_edges(f)
        return tuple(face_vertices_from_edges(self._read(self.edge_vertex[list(edges)])))

    def move_vertex(self, v: Any, xyz: Any) -> None:
        v = self._v(v)
        self.vertices[v] = self._point(xyz, self.vertices.shape[1])
        self.touched += self.vertices.shape[1]
