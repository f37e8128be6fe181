"""Explicit polygon lists: every polygon stores the coordinates of its own corners.

The first scheme of [CS325]: "represent each polygon as a list of vertices
in order around the polygon"; edges run between successive corners and from the last back
to the first. Arrays: ``corners`` (sum of face sizes, dim) float64 and ``offsets`` (F+1,).

Nothing is shared, so a vertex is only its coordinates: finding the faces (or edges) of a
vertex, or moving it, compares coordinates across *every* corner. Vertices are numbered by
first appearance walking the polygons, edges by first appearance as in `Mesh.edges`.

Lossless means: ``PolygonList.from_mesh(m).to_mesh() == renumber_by_first_appearance(m)``,
i.e. the same faces in the same order with the same starting corners, vertices renumbered in
the order the faces first use them and unused vertices dropped. A mesh whose distinct used
vertices share coordinates cannot be stored (they would merge): ValueError.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import Mesh
from .base import IDX, Representation
from .face_vertex import enumerate_edges

__all__ = ["PolygonList", "renumber_by_first_appearance"]


def renumber_by_first_appearance(mesh: Mesh) -> Mesh:
    """The same mesh with vertices numbered in the order the faces first use them; vertices
    no face uses are dropped.

    Parameters
    ----------
    mesh : Mesh

    Returns
    -------
    Mesh
        The same faces on renumbered vertices.

    Examples
    --------
    >>> import numpy as np
    >>> from splinelab.mesh import Mesh
    >>> m = Mesh(np.eye(4)[:, :3], [(2, 0, 3)])                # vertex 1 is unused
    >>> renumber_by_first_appearance(m).faces, renumber_by_first_appearance(m).n_vertices
    (((0, 1, 2),), 3)
    """
    idx = mesh.face_indices
    first = np.full(mesh.n_vertices, len(idx), dtype=np.int64)
    np.minimum.at(first, idx, np.arange(len(idx)))
    old = np.flatnonzero(first < len(idx))
    old = old[np.argsort(first[old])]                   # used vertices by first use
    new = np.empty(mesh.n_vertices, dtype=np.int64)
    new[old] = np.arange(len(old))
    verts = mesh.vertices[old] if len(old) else np.zeros((0, mesh.vertices.shape[1]))
    return Mesh.from_csr(verts, mesh.face_offsets, new[idx])


class PolygonList(Representation):
    """Polygons as lists of corner coordinates (module docstring: storage and losslessness).

    Parameters
    ----------
    corners : ndarray, shape (C, dim)
        The corner coordinates of all faces, face after face.
    offsets : ndarray of int, shape (F + 1,)
        Start of each face in ``corners``.

    Examples
    --------
    The cube: 12 edges; vertex 0, the corner (-1, -1, -1), is on three faces.

    >>> from splinelab.mesh import PolygonList, cube
    >>> r = PolygonList.from_mesh(cube())
    >>> r.n_vertices, r.n_edges, r.n_faces, sorted(r.vertex_faces(0))
    (8, 12, 6, [0, 2, 4])
    """

    name = "polygon list"
    STORED = ("corners", "offsets")

    def __init__(self, corners: Any, offsets: Any) -> None:
        super().__init__()
        self.corners = np.array(corners, dtype=float)
        self.offsets = np.array(offsets, dtype=IDX)

    @classmethod
    def from_mesh(cls, mesh: Any) -> Any:
        mesh = renumber_by_first_appearance(cls._as_mesh(mesh))
        _, first, inverse = np.unique(mesh.vertices, axis=0, return_index=True,
                                      return_inverse=True)
        if len(first) != mesh.n_vertices:
            dup = np.flatnonzero(np.bincount(inverse.ravel()) > 1)[0]
            same = np.flatnonzero(inverse.ravel() == dup)
            raise ValueError(f"mesh vertices {same[0]} and {same[1]} have the same coordinates; "
                             "a polygon list cannot tell them apart")
        return cls(mesh.vertices[mesh.face_indices], mesh.face_offsets.astype(IDX))

    # -- implicit numbering (this is where the work goes) ------------------------------
    def _corner_vertices(self) -> Any:
        """Vertex number of every corner: distinct coordinates in order of first appearance.
        Reads every stored coordinate."""
        pts = self._read(self.corners)
        _, first, inverse = np.unique(pts, axis=0, return_index=True, return_inverse=True)
        rank = np.empty(len(first), dtype=np.int64)
        rank[np.argsort(first, kind="stable")] = np.arange(len(first))
        return rank[inverse.ravel()]

    def _faces(self, corner_v: Any) -> Any:
        off = self.offsets
        return [tuple(corner_v[off[f]:off[f + 1]].tolist()) for f in range(len(off) - 1)]

    def to_mesh(self) -> Any:
        cv = self._corner_vertices()
        self.touched -= self.corners.size
        n = int(cv.max()) + 1 if len(cv) else 0
        verts = np.zeros((n, self.corners.shape[1]))
        verts[cv] = self.corners
        return Mesh(verts, self._faces(cv))

    def _edges(self) -> Any:
        """Vertex numbers, then edges (E, 2) and each corner's edge id: reads everything."""
        cv = self._corner_vertices()
        edges, corner_edge = enumerate_edges(self._read(self.offsets), cv)
        return cv, edges, corner_edge

    @property
    def n_vertices(self) -> Any:
        return int(len(np.unique(self.corners, axis=0)))

    @property
    def n_faces(self) -> Any:
        return len(self.offsets) - 1

    @property
    def n_edges(self) -> Any:
        before = self.touched
        n = len(self._edges()[1])
        self.touched = before
        return n

    def position(self, v: Any) -> Any:
        v = self._v(v)
        before = self.touched
        cv = self._corner_vertices()
        self.touched = before
        return self.corners[np.flatnonzero(cv == v)[0]].copy()

    # -- queries -------------------------------------------------------------------------
    def vertex_faces(self, v: Any) -> Any:
        v = self._v(v)
        cv = self._corner_vertices()
        off = self._read(self.offsets)
        corners = np.flatnonzero(cv == v)
        return tuple(np.unique(np.searchsorted(off, corners, side="right") - 1).tolist())

    def vertex_edges(self, v: Any) -> Any:
        v = self._v(v)
        _, edges, _ = self._edges()
        return tuple(np.flatnonzero((edges == v).any(axis=1)).tolist())

    def edge_vertices(self, e: Any) -> Any:
        _, edges, _ = self._edges()
        return tuple(int(i) for i in edges[self._e(e)])

    def edge_faces(self, e: Any) -> Any:
        _, _, corner_edge = self._edges()
        corners = np.flatnonzero(corner_edge == self._e(e))
        return tuple((np.searchsorted(self.offsets, corners, side="right") - 1).tolist())

    def face_vertices(self, f: Any) -> Any:
        f = self._f(f)
        cv = self._corner_vertices()
        lo, hi = self.offsets[f], self.offsets[f + 1]
        self.touched += 2
        return tuple(cv[lo:hi].tolist())

    def face_edges(self, f: Any) -> Any:
        f = self._f(f)
        _, _, corner_edge = self._edges()
        return tuple(corner_edge[self.offsets[f]:self.offsets[f + 1]].tolist())

    def move_vertex(self, v: Any, xyz: Any) -> None:
        v = self._v(v)
        p = self._point(xyz, self.corners.shape[1])
        cv = self._corner_vertices()
        hit = cv == v
        self.corners[hit] = p
        self.touched += int(hit.sum()) * self.corners.shape[1]
