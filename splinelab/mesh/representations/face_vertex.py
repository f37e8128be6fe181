"""Face-vertex: a shared vertex list, faces as index lists, and each vertex's face list.

The second scheme of [CS325] ( "face-vertex meshes", the input graphics hardware
takes): ``vertices`` (V, dim), faces as ordered index lists (``face_offsets``,
``face_vertex``) and, as the DTU slides add, "the vertex list contains a list of faces
connected to each vertex" (``vf_offsets``, ``vf_faces``). Vertex -> faces and face ->
vertices are direct; edges are not stored, so any question about an edge first enumerates
the edges by walking every face ("still hard to find all polygons that share an edge").

Edges are numbered by first appearance (as `Mesh.edges`). Lossless: ``to_mesh()`` equals the
mesh exactly (vertices, faces, face order, starting corners). Any `Mesh` can be stored.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _build
from .base import Representation

__all__ = ["FaceVertex", "enumerate_edges"]


def enumerate_edges(offsets: Any, flat: Any) -> Any:
    """(E, 2) undirected edges a < b in first-appearance order and, per corner, its edge id:
    vectorized over the face lists (offsets, flat)."""
    if len(flat) == 0:
        return np.zeros((0, 2), dtype=np.int64), np.zeros(0, dtype=np.int64)
    nxt = np.arange(len(flat)) + 1
    last = offsets[1:] - 1
    nxt[last] = offsets[:-1]
    a, b = flat.astype(np.int64), flat[nxt].astype(np.int64)
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    keys = np.stack([lo, hi], axis=1)
    uniq, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    order = np.argsort(first, kind="stable")
    rank = np.empty(len(order), dtype=np.int64)
    rank[order] = np.arange(len(order))
    return uniq[order], rank[inverse.ravel()]


class FaceVertex(Representation):
    """Shared vertices + face index lists + vertex->face lists (module docstring).

    Parameters
    ----------
    vertices : ndarray, shape (V, dim)
        Vertex positions.
    face_offsets, face_vertex : ndarray of int
        Face -> vertex lists (CSR).
    vf_offsets, vf_faces : ndarray of int
        Vertex -> face lists (CSR).

    Examples
    --------
    The cube: 12 edges; vertex 0, the corner (-1, -1, -1), is on three faces.

    >>> from splinelab.mesh import FaceVertex, cube
    >>> r = FaceVertex.from_mesh(cube())
    >>> r.n_vertices, r.n_edges, r.n_faces, sorted(r.vertex_faces(0))
    (8, 12, 6, [0, 2, 4])
    >>> r.to_mesh().canonical() == cube().canonical()
    True
    """

    name = "face-vertex"
    STORED = ("vertices", "face_offsets", "face_vertex", "vf_offsets", "vf_faces")

    def __init__(self, vertices: Any, face_offsets: Any, face_vertex: Any, vf_offsets: Any,
                 vf_faces: Any) -> None:
        super().__init__()
        self.vertices = np.array(vertices, dtype=float)
        self.face_offsets, self.face_vertex = face_offsets, face_vertex
        self.vf_offsets, self.vf_faces = vf_offsets, vf_faces

    @classmethod
    def from_mesh(cls, mesh: Any) -> Any:
        mesh = cls._as_mesh(mesh)
        return cls(mesh.vertices, *_build.face_csr(mesh), *_build.vertex_faces(mesh))

    def to_mesh(self) -> Any:
        return _build.mesh_from_csr(self.vertices, self.face_offsets, self.face_vertex)

    @property
    def n_faces(self) -> Any:
        return len(self.face_offsets) - 1

    @property
    def n_edges(self) -> Any:
        return len(enumerate_edges(self.face_offsets, self.face_vertex)[0])

    def _edges(self) -> Any:
        """Enumerate the edges: reads every face list."""
        return enumerate_edges(self._read(self.face_offsets), self._read(self.face_vertex))

    # -- direct queries ----------------------------------------------------------------
    def vertex_faces(self, v: Any) -> Any:
        return tuple(self._row(self.vf_offsets, self.vf_faces, self._v(v)).tolist())

    def face_vertices(self, f: Any) -> Any:
        return tuple(self._row(self.face_offsets, self.face_vertex, self._f(f)).tolist())

    def move_vertex(self, v: Any, xyz: Any) -> None:
        v = self._v(v)
        self.vertices[v] = self._point(xyz, self.vertices.shape[1])
        self.touched += self.vertices.shape[1]

    # -- edge queries: enumerate the edges first ----------------------------------------
    def vertex_edges(self, v: Any) -> Any:
        v = self._v(v)
        edges, _ = self._edges()
        return tuple(np.flatnonzero((edges == v).any(axis=1)).tolist())

    def edge_vertices(self, e: Any) -> Any:
        edges, _ = self._edges()
        return tuple(int(i) for i in edges[self._e(e)])

    def edge_faces(self, e: Any) -> Any:
        edges, corner_edge = self._edges()
        e = self._e(e)
        corners = np.flatnonzero(corner_edge == e)
        return tuple((np.searchsorted(self.face_offsets, corners, side="right") - 1).tolist())

    def face_edges(self, f: Any) -> Any:
        f = self._f(f)
        _, corner_edge = self._edges()
        return tuple(corner_edge[self.face_offsets[f]:self.face_offsets[f + 1]].tolist())
