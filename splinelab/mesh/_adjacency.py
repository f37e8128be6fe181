"""Adjacency tables of a face-vertex `Mesh`, shared by the modeling tools and subdivision.

All arrays, built in O(C log C) for C corners from the mesh's sorted-key edge table
(`Mesh.edge_table`): the faces on each edge, the faces and neighbours of each vertex (CSR),
and which edges and vertices lie on the boundary (an edge on exactly one face). The
"adjacency" of Botsch et al., "Polygon Mesh Processing" (2010), §2.2, as flat arrays.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ._faces import INDEX, corner_faces, prev_corner
from .core import Mesh


def _csr_by(keys: np.ndarray, values: np.ndarray, n: int) -> Any:
    """CSR (offsets (n+1,), values grouped by key, in their original order within a key)."""
    order = np.argsort(keys, kind="stable")
    offsets = np.zeros(n + 1, dtype=INDEX)
    np.cumsum(np.bincount(keys, minlength=n), out=offsets[1:])
    return offsets, values[order]


def edge_corners(corner_edge: np.ndarray, n_edges: int) -> Any:
    """(first, last) corner on each edge, by a minimum / maximum scatter (no sort); on an
    edge of two faces they are its two corners in face order."""
    c = np.arange(len(corner_edge), dtype=corner_edge.dtype)
    first = np.full(n_edges, len(c), dtype=c.dtype)
    np.minimum.at(first, corner_edge, c)
    last = np.full(n_edges, -1, dtype=c.dtype)
    np.maximum.at(last, corner_edge, c)
    return first, last


class Adjacency:
    """Lookup tables for one mesh; raises ValueError for an edge on more than two faces.

    ``edge_faces`` (E, 2): the faces on each edge in corner order, -1 where there is none;
    ``corner_edge`` (C,): the edge leaving each corner; ``face_edge_ids(f)``: edges of face f
    in order; ``valence``, ``boundary_edge``, ``boundary_vertex``; built on first use:
    ``vertex_face_offsets`` / ``vertex_face_list``: faces of each vertex (CSR, increasing);
    ``neighbour_offsets`` / ``neighbour_list``: vertices joined to each vertex by an edge
    (CSR, in edge order).
    """

    def __init__(self, mesh: Mesh) -> None:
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
        first, second = edge_corners(self.corner_edge, n_e)
        self.edge_faces = np.full((n_e, 2), -1, dtype=INDEX)
        self.edge_faces[:, 0] = cf[first]
        two = np.flatnonzero(self.n_edge_faces == 2)
        self.edge_faces[two, 1] = cf[second[two]]
        self.corner_face = cf
        self.boundary_edge = self.n_edge_faces == 1
        self.valence = np.bincount(edges.reshape(-1), minlength=n_v).astype(INDEX)
        self.boundary_vertex = np.zeros(n_v, dtype=bool)
        self.boundary_vertex[edges[self.boundary_edge].reshape(-1)] = True
        self._vertex_faces = self._neighbours = None
        self._edge_keys: tuple[np.ndarray, np.ndarray] | None = None

    # -- CSR tables built on first use (subdivision needs neither) ----------------------
    @property
    def vertex_face_offsets(self) -> np.ndarray:
        return self._vf()[0]

    @property
    def vertex_face_list(self) -> np.ndarray:
        return self._vf()[1]

    def _vf(self) -> Any:
        if self._vertex_faces is None:
            self._vertex_faces = _csr_by(self.mesh.face_indices, self.corner_face,
                                         self.mesh.n_vertices)
        return self._vertex_faces

    @property
    def neighbour_offsets(self) -> np.ndarray:
        return self._nb()[0]

    @property
    def neighbour_list(self) -> np.ndarray:
        return self._nb()[1]

    def _nb(self) -> Any:
        if self._neighbours is None:
            edges = self.mesh.edges
            self._neighbours = _csr_by(edges.reshape(-1), edges[:, ::-1].reshape(-1),
                                       self.mesh.n_vertices)
        return self._neighbours

    @property
    def corner_count(self) -> np.ndarray:
        """(V,) number of corners (faces) at each vertex."""
        return np.bincount(self.mesh.face_indices, minlength=self.mesh.n_vertices)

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
        out = p[dense[:, 0]]
        for i in range(1, dense.shape[1]):
            out += p[dense[:, i]]
        out /= max(dense.shape[1], 1)
        return out
    sizes = mesh.face_sizes
    owner = corner_faces(mesh.face_offsets)
    pts = p[mesh.face_indices]
    out = np.stack([np.bincount(owner, pts[:, d], minlength=mesh.n_faces)
                    for d in range(p.shape[1])], axis=1)
    return out / sizes[:, None]


def corners(mesh: Mesh) -> Any:
    """Flattened face corners: (vertex, face, previous vertex, next vertex) index arrays."""
    off, idx = mesh.face_offsets, mesh.face_indices
    return (idx, corner_faces(off), idx[prev_corner(off)], idx[mesh.edge_table.next])


def twin_corners(mesh: Mesh, adj: Adjacency, *, check: bool = True) -> np.ndarray:
    """(C,) for each corner the corner of the other face on its outgoing edge (-1 on the
    boundary). With ``check``, ValueError if two faces walk an edge the same way
    (inconsistent orientation); without, such corners get -2."""
    ce = adj.corner_edge
    first, last = edge_corners(ce, len(adj.n_edge_faces))
    twin = np.full(len(ce), -1, dtype=INDEX)
    two = np.flatnonzero(adj.n_edge_faces == 2)
    c0, c1 = first[two], last[two]
    fwd = mesh.edge_table.forward
    same = fwd[c0] == fwd[c1]
    if check and same.any():
        v = int(mesh.face_indices[c0[np.flatnonzero(same)[0]]])
        raise ValueError(f"faces around vertex {v} are not consistently oriented")
    twin[c0], twin[c1] = c1, c0
    twin[c0[same]] = twin[c1[same]] = -2
    return twin


def corner_fans(mesh: Mesh, adj: Adjacency, twin: np.ndarray, *, start: str = "first") -> Any:
    """The corners around every used vertex in counter-clockwise order seen from outside.

    From corner c of face (..., u, v, w, ...) the next corner at v is in the face holding
    the directed edge v -> u: the twin of the edge u -> v that leaves the previous corner.
    An open fan (a boundary vertex) starts at the corner whose outgoing edge is on the
    boundary and ends where the twin is missing; a closed one starts at v's first corner in
    face order (``start="first"``) or at the corner whose next vertex is smallest
    (``"min_next"``). Returns (vertices, offsets, corners, open, bad): CSR rings of the used
    vertices, whether each is open, and the vertices whose corners do not form one fan
    (non-manifold).
    """
    off, idx = mesh.face_offsets, mesh.face_indices
    succ = twin[prev_corner(off)]
    vo = adj.vertex_face_offsets
    deg = np.diff(vo)
    used = np.flatnonzero(deg > 0)
    order = np.argsort(idx, kind="stable")                  # corners grouped by vertex
    boundary_out = np.flatnonzero(twin < 0)                  # outgoing edge with no twin
    n_out = np.bincount(idx[boundary_out], minlength=mesh.n_vertices)
    first = order[vo[used]]
    if start == "min_next":
        nxt_v = idx[mesh.edge_table.next]
        key = idx * np.int64(max(mesh.n_vertices, 1)) + nxt_v
        best = np.argsort(key[order], kind="stable")        # within a vertex: smallest next
        first = order[best[vo[used]]]
    starts = first.copy()
    is_open = n_out[used] > 0
    open_start = np.full(mesh.n_vertices, -1, dtype=INDEX)
    open_start[idx[boundary_out]] = boundary_out             # any one (unique if manifold)
    starts[is_open] = open_start[used[is_open]]
    ring_off = np.zeros(len(used) + 1, dtype=INDEX)
    np.cumsum(deg[used], out=ring_off[1:])
    ring = np.full(int(ring_off[-1]), -1, dtype=INDEX)
    count = np.zeros(len(used), dtype=INDEX)
    active = np.arange(len(used))
    cur = starts.copy()
    step = 0
    while len(active):
        ring[ring_off[active] + step] = cur
        count[active] += 1
        step += 1
        cur = succ[cur]
        go = (cur >= 0) & (cur != starts[active]) & (deg[used[active]] > step)
        active, cur = active[go], cur[go]
    bad = used[(count != deg[used]) | (n_out[used] > 1) | np.isin(used, idx[twin == -2])]
    return used, ring_off, ring, is_open, bad


def vertex_rings(mesh: Mesh, adj: Adjacency) -> Any:
    """The corner rings of the interior vertices, counter-clockwise seen from outside, each
    starting at the vertex's first corner in face order (`corner_fans`): CSR (vertices,
    offsets, corners). ValueError for an inconsistent orientation or a non-manifold vertex."""
    twin = twin_corners(mesh, adj)
    used, ring_off, ring, is_open, bad = corner_fans(mesh, adj, twin)
    if len(bad):
        raise ValueError(f"vertex {int(bad[0])} is not manifold (its faces form several fans)")
    keep = ~is_open & ~adj.boundary_vertex[used]
    sizes = np.diff(ring_off)[keep]
    new_off = np.zeros(int(keep.sum()) + 1, dtype=INDEX)
    np.cumsum(sizes, out=new_off[1:])
    rows = np.repeat(keep, np.diff(ring_off))
    return used[keep], new_off, ring[rows]
