"""Vertex-vertex: each vertex lists its neighbours in rotation order; faces are implicit.

The DTU slides: "an object as a set of vertices connected to other vertices ... the face and
edge information is implicit", small and good for moving vertices, but faces must be found
by traversal. Arrays: ``vertices`` (V, dim), ``offsets`` (V+1,), ``neighbours``: the
neighbours of each vertex counter-clockwise seen from outside; a boundary vertex's list is
an open fan closed by a -1 sentinel (its first neighbour is across the boundary edge that
ends at it).

Traversal: for a corner (u, v, w) of a face, u follows w around v. So walking a face along
a -> b, the next vertex is the neighbour *before* a in b's list; when a is first in an open
list there is no face on that side (a boundary). Every directed edge with a face lies on
exactly one such cycle, and the cycles are the faces. Edges are numbered by walking the
vertices in order and their lists in order, keeping (v, w) with v < w; faces in order of
the first directed edge (same walk) that lies on them, starting there.

Lossless means: ``to_mesh().canonical() == mesh.canonical()``: the face order and each
face's starting corner are lost, vertex numbers, positions and orientation are kept. Only
consistently oriented manifolds (with or without boundary) can be stored (ValueError).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import Mesh
from . import _build
from .base import Representation

__all__ = ["VertexVertex"]


class VertexVertex(Representation):
    """Neighbour lists in rotation order; edges and faces by traversal (module docstring).

    Parameters
    ----------
    vertices : ndarray, shape (V, dim)
        Vertex positions.
    offsets, neighbours : ndarray of int
        Vertex -> neighbour lists in rotation order (CSR).

    Examples
    --------
    The cube: 12 edges; vertex 0, the corner (-1, -1, -1), is on three faces.

    >>> from splinelab.mesh import VertexVertex, cube
    >>> r = VertexVertex.from_mesh(cube())
    >>> r.n_vertices, r.n_edges, r.n_faces, len(r.vertex_faces(0))
    (8, 12, 6, 3)
    >>> r.to_mesh().canonical() == cube().canonical()
    True
    """

    name = "vertex-vertex"
    STORED = ("vertices", "offsets", "neighbours")

    def __init__(self, vertices: Any, offsets: Any, neighbours: Any) -> None:
        super().__init__()
        self.vertices = np.array(vertices, dtype=float)
        self.offsets, self.neighbours = offsets, neighbours

    @classmethod
    def from_mesh(cls, mesh: Any) -> Any:
        mesh = cls._as_mesh(mesh)
        _build.require_oriented_manifold(mesh, "vertex-vertex")
        off, nbrs, boundary = _build.rotations(mesh)
        # an open fan gets a -1 sentinel after its last neighbour
        extra = np.cumsum(np.concatenate([[0], boundary]))
        new_off = (off + extra).astype(off.dtype)
        out = np.full(int(new_off[-1]), -1, dtype=nbrs.dtype)
        owner = np.repeat(np.arange(len(boundary)), np.diff(off))
        out[np.arange(len(nbrs)) + extra[owner]] = nbrs
        return cls(mesh.vertices, new_off, out)

    @property
    def n_edges(self) -> Any:
        return int(np.count_nonzero(self.neighbours >= 0)) // 2

    @property
    def n_faces(self) -> Any:
        before = self.touched
        n = len(self._faces())
        self.touched = before
        return n

    # -- traversal ---------------------------------------------------------------------
    def _owners(self, off: Any) -> Any:
        return np.repeat(np.arange(len(off) - 1), np.diff(off))

    def _edges(self) -> Any:
        """(E, 2) edges numbered by the vertex walk: reads every list."""
        off, nb = self._read(self.offsets), self._read(self.neighbours)
        owner = self._owners(off)
        keep = (nb >= 0) & (owner < nb)
        return np.stack([owner[keep], nb[keep]], axis=1)

    def _next_slots(self) -> Any:
        """For every slot (directed edge a -> b) the slot of the next directed edge around
        its face, or -1 when a -> b has no face; vectorized. Reads every list."""
        off, nb = self._read(self.offsets), self._read(self.neighbours)
        n = len(off) - 1
        owner = self._owners(off)
        valid = nb >= 0
        keys = np.where(valid, owner.astype(np.int64) * n + nb, -1)
        order = np.argsort(keys, kind="stable")
        sorted_keys = keys[order]

        def slot_of(src: Any, dst: Any) -> Any:
            return order[np.searchsorted(sorted_keys, src.astype(np.int64) * n + dst)]

        nxt = np.full(len(nb), -1, dtype=np.int64)
        s = np.flatnonzero(valid)
        a, b = owner[s], nb[s].astype(np.int64)
        k = slot_of(b, a)                                  # a's slot in b's list
        first = k == off[b]
        open_fan = nb[off[b + 1] - 1] < 0
        has_face = ~(first & open_fan)
        k = np.where(first, off[b + 1], k) - 1             # the slot before a (cyclically)
        s, b, k = s[has_face], b[has_face], k[has_face]
        nxt[s] = slot_of(b, nb[k])
        return owner, nxt

    def _faces(self) -> Any:
        """Every face as a vertex cycle: follow 'the neighbour before a in b's list' from
        each unvisited directed edge in slot order. Reads every list."""
        owner, nxt = self._next_slots()
        done = nxt < 0
        faces = []
        for s in range(len(nxt)):
            if done[s]:
                continue
            cycle, cur = [], s
            while not done[cur]:
                done[cur] = True
                cycle.append(int(owner[cur]))
                cur = int(nxt[cur])
            faces.append(tuple(cycle))
        return faces

    def to_mesh(self) -> Any:
        before = self.touched
        faces = self._faces()
        self.touched = before
        return Mesh(self.vertices, faces)

    # -- queries -------------------------------------------------------------------------
    def _nbrs(self, v: Any) -> Any:
        row = self._row(self.offsets, self.neighbours, v)
        return row[row >= 0]

    def vertex_edges(self, v: Any) -> Any:
        v = self._v(v)
        nbrs = self._nbrs(v)
        edges = self._edges()
        index = {(int(a), int(b)): e for e, (a, b) in enumerate(edges.tolist())}
        return tuple(index[(min(v, w), max(v, w))] for w in nbrs.tolist())

    def edge_vertices(self, e: Any) -> Any:
        edges = self._edges()
        return tuple(int(i) for i in edges[self._e(e)])

    def _faces_with(self, test: Any) -> Any:
        return tuple(f for f, face in enumerate(self._faces()) if test(face))

    def vertex_faces(self, v: Any) -> Any:
        v = self._v(v)
        return self._faces_with(lambda face: v in face)

    def edge_faces(self, e: Any) -> Any:
        a, b = self.edge_vertices(e)
        return self._faces_with(lambda face: a in face and b in face and
                                abs(face.index(a) - face.index(b)) in (1, len(face) - 1))

    def face_vertices(self, f: Any) -> Any:
        faces = self._faces()
        return faces[self._f(f)]

    def face_edges(self, f: Any) -> Any:
        face = self.face_vertices(f)
        edges = self._edges()
        index = {(int(a), int(b)): e for e, (a, b) in enumerate(edges.tolist())}
        n = len(face)
        return tuple(index[tuple(sorted((face[i], face[(i + 1) % n])))] for i in range(n))

    def move_vertex(self, v: Any, xyz: Any) -> None:
        v = self._v(v)
        self.vertices[v] = self._point(xyz, self.vertices.shape[1])
        self.touched += self.vertices.shape[1]
