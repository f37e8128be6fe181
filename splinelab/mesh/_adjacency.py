"""Adjacency tables of a face-vertex `Mesh`, shared by the modeling tools and subdivision.

All arrays, built in O(C log C) for C corners from the mesh's sorted-key edge table
(`Mesh.edge_table`): the faces on each edge, the faces and neighbours of each vertex (CSR),
and which edges and vertices lie on the boundary (an edge on exactly one face). The
"adjacency" of Botsch et al., "Polygon Mesh Processing" (2010), §2.2, as flat arrays.
"""

from __future__ import annotations

import numpy as np

from ._faces import INDEX, corner_faces, prev_corner
from .core import Mesh


def _csr_by(keys: np.ndarray, values: np.ndarray, n: int):
    """CSR (offsets (n+1,), values grouped by key, in their original order within a key)."""
    order = np.argsort(keys, kind="stable")
    offsets = np.zeros(n + 1, dtype=INDEX)
    np.cumsum(np.bincount(keys, minlength=n), out=offsets[1:])
    return offsets, values[order]


class Adjacency:
    """Lookup tables for one mesh; raises ValueError for an edge on more than two faces.

    ``edge_faces`` (E, 2): the faces on each edge in corner order, -1 where there is none;
    ``corner_edge`` (C,): the edge leaving each corner; ``face_edge_ids(f)``: edges of face f
    in order; ``vertex_face_offsets`` / ``vertex_face_list``: faces of each vertex (CSR,
    increasing); ``neighbour_offsets`` / ``neighbour_list``: vertices joined to each vertex
    by an edge (CSR, in edge order); ``valence``, ``boundary_edge``, ``boundary_vertex``.
    """

    def __init__(self, mesh: Mesh):
        self.mesh = mesh
        table = mesh.edge_table
        edges = table.edges
        n_e, n_v = len(edges), mesh.n_vertices
        self.corner_edge = table.corner_edge
        self.n_edge_faces = table.edge_uses
        crowded = np.flatnonzero(self.n_edge_faces > 2)
        if len(crowded):
            a, b = edges[crowded[0]]
            raise ValueError(f"mesh is not manifold: edge ({a}, {b}) lies on "
                             f"{self.n_edge_faces[crowded[0]]} faces")
        cf = corner_faces(mesh.face_offsets)
        order = np.argsort(self.corner_edge, kind="stable")       # corners grouped by edge
        starts = np.zeros(n_e + 1, dtype=INDEX)
        np.cumsum(self.n_edge_faces, out=starts[1:])
        self.edge_faces = np.full((n_e, 2), -1, dtype=INDEX)
        self.edge_faces[:, 0] = cf[order[starts[:-1]]] if n_e else []
        two = np.flatnonzero(self.n_edge_faces == 2)
        self.edge_faces[two, 1] = cf[order[starts[two] + 1]]
        self.corner_face = cf
        self.boundary_edge = self.n_edge_faces == 1
        flat = edges.reshape(-1)
        self.valence = np.bincount(flat, minlength=n_v).astype(INDEX)
        self.boundary_vertex = np.zeros(n_v, dtype=bool)
        self.boundary_vertex[edges[self.boundary_edge].reshape(-1)] = True
        self.vertex_face_offsets, self.vertex_face_list = _csr_by(mesh.face_indices, cf, n_v)
        other = edges[:, ::-1].reshape(-1)                       # the far end of each end
        self.neighbour_offsets, self.neighbour_list = _csr_by(flat, other, n_v)
        self._edge_keys = None

    # -- per-element lookups (small, for the modeling tools) -----------------------------
    def face_edge_ids(self, f: int) -> np.ndarray:
        off = self.mesh.face_offsets
        return self.corner_edge[off[f]:off[f + 1]]

    def faces_of_edge(self, e: int) -> list[int]:
        return [int(f) for f in self.edge_faces[e] if f >= 0]

    def vertex_faces(self, v: int) -> list[int]:
        o = self.vertex_face_offsets
        return self.vertex_face_list[o[v]:o[v + 1]].tolist()

    def edge_id(self, a: int, b: int) -> int:
        """The id of edge ab (KeyError if there is none)."""
        if self._edge_keys is None:
            e = self.mesh.edges
            keys = e[:, 0] * np.int64(max(self.mesh.n_vertices, 1)) + e[:, 1]
            order = np.argsort(keys)
            self._edge_keys = (keys[order], order)
        keys, order = self._edge_keys
        lo, hi = min(a, b), max(a, b)
        k = lo * max(self.mesh.n_vertices, 1) + hi
        i = int(np.searchsorted(keys, k))
        if i == len(keys) or keys[i] != k:
            raise KeyError((lo, hi))
        return int(order[i])

    def neighbours(self, v: int) -> list[int]:
        """Vertices joined to ``v`` by an edge."""
        o = self.neighbour_offsets
        return self.neighbour_list[o[v]:o[v + 1]].tolist()

    def boundary_neighbours(self, v: int) -> list[int]:
        """Vertices joined to ``v`` by a boundary edge."""
        e = self.mesh.edges[self.boundary_edge]
        return [int(b if a == v else a) for a, b in e[(e[:, 0] == v) | (e[:, 1] == v)]]


def face_centroids(mesh: Mesh) -> np.ndarray:
    """(F, dim) average of each face's vertices (bincount over the CSR corners)."""
    p = mesh.vertices
    dense = mesh.face_array
    if dense is not None:
        return p[dense].mean(axis=1)
    sizes = mesh.face_sizes
    owner = corner_faces(mesh.face_offsets)
    pts = p[mesh.face_indices]
    out = np.stack([np.bincount(owner, pts[:, d], minlength=mesh.n_faces)
                    for d in range(p.shape[1])], axis=1)
    return out / sizes[:, None]


def corners(mesh: Mesh):
    """Flattened face corners: (vertex, face, previous vertex, next vertex) index arrays."""
    off, idx = mesh.face_offsets, mesh.face_indices
    return (idx, corner_faces(off), idx[prev_corner(off)], idx[mesh.edge_table.next])


def twin_corners(mesh: Mesh, adj: Adjacency) -> np.ndarray:
    """(C,) for each corner the corner of the other face on its outgoing edge (-1 on the
    boundary). ValueError if the two faces walk the edge the same way (inconsistent
    orientation)."""
    ce = adj.corner_edge
    order = np.argsort(ce, kind="stable")
    starts = np.zeros(len(adj.n_edge_faces) + 1, dtype=INDEX)
    np.cumsum(adj.n_edge_faces, out=starts[1:])
    twin = np.full(len(ce), -1, dtype=INDEX)
    two = np.flatnonzero(adj.n_edge_faces == 2)
    c0, c1 = order[starts[two]], order[starts[two] + 1]
    fwd = mesh.edge_table.forward
    same = np.flatnonzero(fwd[c0] == fwd[c1])
    if len(same):
        v = int(mesh.face_indices[c0[same[0]]])
        raise ValueError(f"faces around vertex {v} are not consistently oriented")
    twin[c0], twin[c1] = c1, c0
    return twin


def vertex_rings(mesh: Mesh, adj: Adjacency):
    """The corners around every interior vertex, counter-clockwise seen from outside, as CSR
    (vertices (n,), offsets (n+1,), corners): from corner c of face (..., u, v, w, ...) the
    next corner at v is in the face holding the directed edge v -> u, i.e. the twin of the
    edge u -> v leaving the previous corner. Each ring starts at v's first corner in face
    order. ValueError where the corners of a vertex form several fans (non-manifold)."""
    off, idx = mesh.face_offsets, mesh.face_indices
    twin = twin_corners(mesh, adj)
    succ = twin[prev_corner(off)]
    vo = adj.vertex_face_offsets
    deg = np.diff(vo)
    inner = np.flatnonzero(~adj.boundary_vertex & (deg > 0))
    order = np.argsort(idx, kind="stable")                  # corners grouped by vertex
    start = order[vo[inner]]
    ring_off = np.zeros(len(inner) + 1, dtype=INDEX)
    np.cumsum(deg[inner], out=ring_off[1:])
    ring = np.empty(int(ring_off[-1]), dtype=INDEX)
    active = np.arange(len(inner))
    cur = start.copy()
    step = 0
    while len(active):
        ring[ring_off[active] + step] = cur
        step += 1
        keep = deg[inner[active]] > step
        active, cur = active[keep], succ[cur[keep]]
        bad = cur == start[active]
        if bad.any():
            v = int(inner[active[np.flatnonzero(bad)[0]]])
            raise ValueError(f"vertex {v} is not manifold (its faces form several fans)")
    return inner, ring_off, ring
