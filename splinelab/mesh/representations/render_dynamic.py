"""Render-dynamic: face-vertex lists both ways plus an edge list with vertices and faces.

The DTU slides: a render-dynamic mesh "explicitly stores both the vertices of a face and the
faces of a vertex (like face-vertex meshes), and the faces and vertices of an edge (like
winged-edge)", but no wing edges: "these can be found by traversing from edge to face, then
face to neighbouring edge". Arrays: ``vertices`` (V, dim); ``face_offsets``, ``face_vertex``;
``vf_offsets``, ``vf_faces``; ``edge_vertex`` (E, 2) and ``edge_face`` (E, 2, -1 where
missing). The face lists can go to the graphics hardware as they are.

The edge list is kept sorted by (a, b), a < b (that is this implementation's edge
numbering): the edge between two vertices is then found by binary search, about log2(E)
reads, which is how the edges of a vertex or a face are found without wing pointers (the
vertex's faces give its neighbours, each neighbour's edge is looked up).

Lossless: ``to_mesh()`` equals the mesh exactly; a mesh with an edge on more than two faces
cannot be stored (ValueError).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _build
from .base import IDX, Representation

__all__ = ["RenderDynamic"]


class RenderDynamic(Representation):
    """Face->vertices, vertex->faces, edge->(vertices, faces); sorted edges (docstring).

    Parameters
    ----------
    vertices : ndarray, shape (V, dim)
        Vertex positions.
    face_offsets, face_vertex : ndarray of int
        Face -> vertex lists (CSR).
    vf_offsets, vf_faces : ndarray of int
        Vertex -> face lists (CSR).
    edge_vertex, edge_face : ndarray of int, shape (E, 2)
        Vertices and faces of each edge, edges sorted by vertex pair.

    Examples
    --------
    The cube: 12 edges; vertex 0, the corner (-1, -1, -1), is on three faces.

    >>> from splinelab.mesh import RenderDynamic, cube
    >>> r = RenderDynamic.from_mesh(cube())
    >>> r.n_vertices, r.n_edges, r.n_faces, sorted(r.vertex_faces(0))
    (8, 12, 6, [0, 2, 4])
    >>> r.to_mesh().canonical() == cube().canonical()
    True
    """

    name = "render-dynamic"
    STORED = (
        "vertices", "face_offsets", "face_vertex", "vf_offsets", "vf_faces",
        "edge_vertex", "edge_face",
    )

    def __init__(self, vertices: Any, face_offsets: Any, face_vertex: Any, vf_offsets: Any,
                 vf_faces: Any,
                 edge_vertex: Any, edge_face: Any) -> None:
        super().__init__()
        self.vertices = np.array(vertices, dtype=float)
        self.face_offsets, self.face_vertex = face_offsets, face_vertex
        self.vf_offsets, self.vf_faces = vf_offsets, vf_faces
        self.edge_vertex, self.edge_face = edge_vertex, edge_face

    @classmethod
    def from_mesh(cls, mesh: Any) -> Any:
        mesh = cls._as_mesh(mesh)
        edges = mesh.edges
        order = np.lexsort((edges[:, 1], edges[:, 0]))
        sorted_edges = edges[order]
        renumber = np.empty(len(order), dtype=np.int64)
        renumber[order] = np.arange(len(order))
        ef = _build.edge_faces(mesh, oriented=False, renumber=renumber)
        return cls(mesh.vertices, *_build.face_csr(mesh), *_build.vertex_faces(mesh),
                   sorted_edges.astype(IDX), ef)

    def to_mesh(self) -> Any:
        return _build.mesh_from_csr(self.vertices, self.face_offsets, self.face_vertex)

    @property
    def n_edges(self) -> Any:
        return len(self.edge_vertex)

    @property
    def n_faces(self) -> Any:
        return len(self.face_offsets) - 1

    def _lookup(self, a: int, b: int) -> int:
        """Binary search of the sorted edge list for (min, max): two reads per probe."""
        key = (min(a, b), max(a, b))
        lo, hi = 0, len(self.edge_vertex)
        while lo < hi:
            mid = (lo + hi) // 2
            probe = tuple(int(x) for x in self._read(self.edge_vertex[mid]))
            if probe < key:
                lo = mid + 1
            elif probe > key:
                hi = mid
            else:
                return mid
        raise ValueError(f"there is no edge between vertices {a} and {b}")

    def vertex_faces(self, v: Any) -> Any:
        return tuple(self._row(self.vf_offsets, self.vf_faces, self._v(v)).tolist())

    def face_vertices(self, f: Any) -> Any:
        return tuple(self._row(self.face_offsets, self.face_vertex, self._f(f)).tolist())

    def edge_faces(self, e: Any) -> Any:
        return tuple(int(f) for f in self._read(self.edge_face[self._e(e)]) if f >= 0)

    def edge_vertices(self, e: Any) -> Any:
        return tuple(int(i) for i in self._read(self.edge_vertex[self._e(e)]))

    def vertex_edges(self, v: Any) -> Any:
        v = self._v(v)
        nbrs = []
        for f in self.vertex_faces(v):
            face = self.face_vertices(f)
            i = face.index(v)
            for w in (face[i - 1], face[(i + 1) % len(face)]):
                if w not in nbrs:
                    nbrs.append(w)
        return tuple(self._lookup(v, w) for w in nbrs)

    def face_edges(self, f: Any) -> Any:
        face = self.face_vertices(f)
        n = len(face)
        return tuple(self._lookup(face[i], face[(i + 1) % n]) for i in range(n))

    def find_edge(self, a: Any, b: Any) -> Any:
        return self._lookup(self._v(a), self._v(b))

    def move_vertex(self, v: Any, xyz: Any) -> None:
        v = self._v(v)
        self.vertices[v] = self._point(xyz, self.vertices.shape[1])
        self.touched += self.vertices.shape[1]
