"""Half-edge: every edge split into two directed halves; the modern standard.

Each half-edge h stores the vertex it starts at (``origin``), the face on its left
(``face``, -1 on a boundary) and the next half-edge around that face (``next``); its
opposite half is ``h ^ 1`` (halves 2e and 2e+1 form edge e, 2e starting at the smaller
vertex), so no twin array is stored. ``vertex_half`` holds one outgoing half-edge per
vertex (the boundary one on a boundary, -1 if isolated), ``face_half`` the half-edge from
each face's first corner. Boundary halves are linked around each hole by ``next`` too, so
circulating around any vertex, ``h -> next[h ^ 1]``, visits all its edges (clockwise seen
from outside) in as many steps as the vertex has edges. (OpenMesh and CGAL store the same.)

Edges are numbered by first appearance (`Mesh.edges`). Lossless: ``to_mesh()`` equals the
mesh exactly. Only consistently oriented manifolds can be stored (ValueError).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import Mesh
from . import _build
from .base import Representation

__all__ = ["HalfEdge"]


class HalfEdge(Representation):
    """origin / face / next per half-edge, twin = h ^ 1 (module docstring).

    Parameters
    ----------
    vertices : ndarray, shape (V, dim)
        Vertex positions.
    origin, face, next_ : ndarray of int, shape (2E,)
        Per half-edge: its start vertex, its face (-1 on the boundary), the next half-edge
        around that face; the twin of h is h ^ 1.
    vertex_half : ndarray of int, shape (V,)
        One outgoing half-edge per vertex.
    face_half : ndarray of int, shape (F,)
        One half-edge per face.

    Examples
    --------
    The cube: 12 edges; vertex 0, the corner (-1, -1, -1), is on three faces.

    >>> from splinelab.mesh import HalfEdge, cube
    >>> r = HalfEdge.from_mesh(cube())
    >>> r.n_vertices, r.n_edges, r.n_faces, sorted(r.vertex_faces(0))
    (8, 12, 6, [0, 2, 4])
    >>> r.to_mesh().canonical() == cube().canonical()
    True
    """

    name = "half-edge"
    STORED = ("vertices", "origin", "face", "next", "vertex_half", "face_half")

    def __init__(self, vertices: Any, origin: Any, face: Any, next_: Any, vertex_half: Any,
                 face_half: Any) -> None:
        super().__init__()
        self.vertices = np.array(vertices, dtype=float)
        self.origin, self.face, self.next = origin, face, next_
        self.vertex_half, self.face_half = vertex_half, face_half

    @classmethod
    def from_mesh(cls, mesh: Any) -> Any:
        mesh = cls._as_mesh(mesh)
        arrays, ok = _build.half_edge_arrays(mesh)
        _build.require_oriented_manifold(mesh, "half-edge", ok)
        return cls(mesh.vertices, *arrays)

    def to_mesh(self) -> Any:
        """The face-vertex mesh: each face's cycle from its ``face_half``, all faces at once by
        following ``next`` (as many rounds as the largest face has corners).

        Returns
        -------
        Mesh

        Examples
        --------
        >>> from splinelab.mesh import cube
        >>> HalfEdge.from_mesh(cube()).to_mesh().canonical() == cube().canonical()
        True
        """
        n_f = self.n_faces
        start = self.face_half.astype(np.int64)
        sizes = np.zeros(n_f, dtype=np.int64)
        cur, active, rounds = start.copy(), np.arange(n_f), []
        while len(active):
            rounds.append((active, cur))
            sizes[active] += 1
            cur = self.next[cur].astype(np.int64)
            go = cur != start[active]
            active, cur = active[go], cur[go]
        offsets = np.zeros(n_f + 1, dtype=np.int64)
        np.cumsum(sizes, out=offsets[1:])
        flat = np.empty(int(offsets[-1]), dtype=np.int64)
        for step, (act, h) in enumerate(rounds):
            flat[offsets[act] + step] = self.origin[h]
        return Mesh.from_csr(self.vertices, offsets, flat)

    @property
    def n_edges(self) -> Any:
        return len(self.origin) // 2

    @property
    def n_faces(self) -> Any:
        return len(self.face_half)

    def _around_vertex(self, v: Any) -> Any:
        """Outgoing half-edges of v: h, next[h ^ 1], ... (one read of next per step)."""
        h0 = int(self._read(self.vertex_half[v]))
        if h0 < 0:
            return []
        out, h = [], h0
        while True:
            out.append(h)
            h = int(self._read(self.next[h ^ 1]))
            if h == h0:
                return out

    def _around_face(self, f: Any) -> Any:
        h0 = int(self._read(self.face_half[f]))
        out, h = [], h0
        while True:
            out.append(h)
            h = int(self._read(self.next[h]))
            if h == h0:
                return out

    def vertex_edges(self, v: Any) -> Any:
        return tuple(h >> 1 for h in self._around_vertex(self._v(v)))

    def vertex_faces(self, v: Any) -> Any:
        faces = (int(self._read(self.face[h])) for h in self._around_vertex(self._v(v)))
        return tuple(f for f in faces if f >= 0)

    def edge_faces(self, e: Any) -> Any:
        e = self._e(e)
        return tuple(int(f) for f in self._read(self.face[2 * e:2 * e + 2]) if f >= 0)

    def edge_vertices(self, e: Any) -> Any:
        e = self._e(e)
        return tuple(int(v) for v in self._read(self.origin[2 * e:2 * e + 2]))

    def face_edges(self, f: Any) -> Any:
        return tuple(h >> 1 for h in self._around_face(self._f(f)))

    def face_vertices(self, f: Any) -> Any:
        return tuple(int(self._read(self.origin[h])) for h in self._around_face(self._f(f)))

    def move_vertex(self, v: Any, xyz: Any) -> None:
        v = self._v(v)
        self.vertices[v] = self._point(xyz, self.vertices.shape[1])
        self.touched += self.vertices.shape[1]
