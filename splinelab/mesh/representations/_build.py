"""Shared construction steps: the arrays several schemes derive from a face-vertex `Mesh`."""

from __future__ import annotations

from typing import Any

import numpy as np

from .._adjacency import Adjacency, corner_fans, edge_corners, twin_corners
from .._faces import corner_faces, gather, prev_corner, scatter
from ..core import Mesh
from ..validate import validate
from .base import IDX

NEEDS_MANIFOLD = {"edge on more than two faces", "inconsistent orientation",
                  "non-manifold vertex", "non-orientable"}


def half_edge_arrays(mesh: Mesh) -> Any:
    """(origin, face, next, vertex_half, face_half) of the half-edge scheme (`HalfEdge`),
    and whether the mesh is a consistently oriented manifold, from the edge table alone.

    Half 2e walks edge e = (a, b), a < b, from a; 2e + 1 from b; so a corner walking its
    edge forward owns half 2e, else 2e + 1, and twin(h) = h ^ 1 needs no matching.
    The test, all array work: no half owned by two corners (two faces walking an edge the
    same way; with three or more faces on an edge two of them would); at most one boundary
    half leaving each vertex; and the rotation h -> next[h ^ 1], which permutes the halves
    leaving each vertex, has exactly one cycle per used vertex (one fan: the faces at a
    vertex form a disk or half-disk, Botsch et al. 2010, §2.1).
    """
    table = mesh.edge_table
    n_half = 2 * mesh.n_edges
    corner_half = table.corner_edge.astype(IDX)
    corner_half *= 2
    corner_half += ~table.forward
    origin = mesh.edges.astype(IDX).reshape(-1)          # 2e: a -> b, 2e+1: b -> a
    face = np.full(n_half, -1, dtype=IDX)
    buf = _corner_faces_into(mesh, np.empty(mesh.n_corners, dtype=IDX))  # one spare buffer
    scatter(face, corner_half, buf)
    nxt = np.full(n_half, -1, dtype=IDX)
    _next_corner_into(mesh.face_offsets, buf)
    gather(corner_half, buf, out=buf)
    scatter(nxt, corner_half, buf)
    face_half = corner_half[mesh.face_offsets[:-1]]
    del corner_half, buf
    boundary = np.flatnonzero(face < 0).astype(IDX)
    # every corner its own half: no two faces walk an edge the same way, hence (pigeonhole)
    # also no edge on more than two faces
    ok = n_half - len(boundary) == mesh.n_corners
    vertex_half = np.full(mesh.n_vertices, -1, dtype=IDX)
    down = _ramp_into(np.empty(n_half, dtype=IDX), 1)
    np.subtract(n_half, down, out=down)                  # n_half - 1, ..., 0
    scatter(vertex_half, origin[::-1], down)             # the first outgoing half
    del down
    out_b = origin[boundary]
    if ok and len(boundary):
        ok = int(np.bincount(out_b, minlength=mesh.n_vertices).max()) <= 1
    vertex_half[out_b] = boundary                        # the boundary one
    # a boundary half a -> b continues with the boundary half leaving b
    nxt[boundary] = vertex_half[origin[boundary ^ 1]]
    del out_b, boundary
    if ok and n_half:
        ok = _one_cycle_per_vertex(origin, nxt, vertex_half)
    return (origin, face, nxt, vertex_half, face_half), ok


def _ramp_into(out: np.ndarray, start: int) -> np.ndarray:
    """out[:] = start, start + 1, ... without a temporary."""
    out.fill(1)
    np.cumsum(out, out=out, dtype=out.dtype)
    out += start - 1
    return out


def _next_corner_into(offsets: np.ndarray, out: np.ndarray) -> np.ndarray:
    """`_faces.next_corner` written into ``out``."""
    _ramp_into(out, 1)
    if len(offsets) > 1:
        out[offsets[1:] - 1] = offsets[:-1]
    return out


def _corner_faces_into(mesh: Mesh, out: np.ndarray) -> np.ndarray:
    """`_faces.corner_faces` written into ``out`` (in place for a dense mesh)."""
    dense = mesh.face_array
    if dense is None:
        out[:] = corner_faces(mesh.face_offsets)
        return out
    _ramp_into(out, 0)
    out //= max(dense.shape[1], 1)
    return out


def _one_cycle_per_vertex(origin: np.ndarray, nxt: np.ndarray,
                          vertex_half: np.ndarray) -> bool:
    """Walk h -> next[h ^ 1] from each vertex's ``vertex_half`` for as many steps as it has
    outgoing halves, all vertices at once: one fan iff the walk first comes back at the
    last step (O(V) memory per step, as many steps as the largest valence)."""
    deg = np.zeros(len(vertex_half), dtype=np.int64)
    for lo in range(0, len(origin), 1 << 18):            # chunks: bincount copies to intp
        deg += np.bincount(origin[lo:lo + (1 << 18)], minlength=len(vertex_half))
    used = np.flatnonzero(deg > 0)
    start = vertex_half[used]
    left = deg[used] - 1                                 # steps before the walk must close
    keep = left > 0
    start, left = start[keep], left[keep]
    cur = start.copy()
    while len(cur):
        cur = nxt[cur ^ 1]
        if (cur == start).any():                         # back too early: several fans
            return False
        left -= 1
        keep = left > 0
        start, left, cur = start[keep], left[keep], cur[keep]
    return True


def _fast_manifold_check(mesh: Mesh) -> bool:
    """True if ``mesh`` is certainly a consistently oriented manifold (`half_edge_arrays`)."""
    return half_edge_arrays(mesh)[1]


def require_oriented_manifold(mesh: Mesh, scheme: str, ok: bool | None = None) -> None:
    """ValueError naming the first problem if ``mesh`` is not a consistently oriented manifold
    (with or without boundary): the pointer schemes walk around vertices and faces. The
    vectorized test of `half_edge_arrays` first (or its result ``ok``); the full
    `validate` report only to name what is wrong."""
    if ok is None:
        ok = _fast_manifold_check(mesh)
    if ok:
        return
    bad = [p for p in validate(mesh).problems if p.kind in NEEDS_MANIFOLD]
    if bad:
        raise ValueError(f"mesh cannot be stored as {scheme}: it must be a consistently "
                         f"oriented manifold, but {bad[0]}")


def face_csr(mesh: Mesh) -> tuple[np.ndarray, np.ndarray]:
    """(offsets, corner vertices) of the faces, as IDX arrays."""
    return mesh.face_offsets.astype(IDX), mesh.face_indices.astype(IDX)


def mesh_from_csr(vertices: Any, offsets: np.ndarray, flat: np.ndarray) -> Mesh:
    """The inverse of `face_csr`: face f is flat[offsets[f]:offsets[f + 1]]."""
    return Mesh.from_csr(vertices, offsets, flat)


def corner_edges(mesh: Mesh, renumber: Any = None) -> np.ndarray:
    """Edge id of (face[i], face[i+1]) for every corner, aligned with ``face_csr``'s flat;
    ``renumber`` maps the mesh's edge ids (first appearance) to the scheme's."""
    ce = mesh.edge_table.corner_edge
    return (ce if renumber is None else renumber[ce]).astype(IDX)


def edge_faces(mesh: Mesh, *, oriented: bool, renumber: Any = None) -> np.ndarray:
    """(E, 2) faces of each edge, -1 where missing. With ``oriented``: column 0 is the face
    that walks the edge from its smaller to its larger vertex (the face on the left of
    a -> b), column 1 the other one; otherwise in order of appearance."""
    table = mesh.edge_table
    ce = corner_edges(mesh, renumber)
    n_e = len(table.edges)
    cf = corner_faces(mesh.face_offsets)
    if (table.edge_uses > 2).any():
        e = int(np.flatnonzero(table.edge_uses > 2)[0])
        raise ValueError(f"mesh has more than two faces on edge {tuple(table.edges[e])} "
                         "(or two walking it the same way)")
    out = np.full((n_e, 2), -1, dtype=IDX)
    if oriented:
        slot = np.where(table.forward, 0, 1)
        hits = np.bincount(ce * 2 + slot, minlength=2 * n_e)
        if (hits > 1).any():
            e = int(np.flatnonzero(hits > 1)[0]) // 2
            old = e if renumber is None else int(np.flatnonzero(renumber == e)[0])
            raise ValueError(f"mesh has more than two faces on edge "
                             f"{tuple(int(x) for x in table.edges[old])} "
                             "(or two walking it the same way)")
        out[ce, slot] = cf
        return out
    first, last = edge_corners(ce, n_e)
    out[:, 0] = cf[first]
    two = np.flatnonzero(np.bincount(ce, minlength=n_e) == 2)
    out[two, 1] = cf[last[two]]
    return out


def vertex_faces(mesh: Mesh) -> tuple[np.ndarray, np.ndarray]:
    """CSR of the faces containing each vertex, in increasing face order."""
    idx = mesh.face_indices
    order = np.argsort(idx, kind="stable")
    offsets = np.zeros(mesh.n_vertices + 1, dtype=IDX)
    np.cumsum(np.bincount(idx, minlength=mesh.n_vertices), out=offsets[1:])
    return offsets, corner_faces(mesh.face_offsets)[order].astype(IDX)


def rotations(mesh: Mesh) -> Any:
    """Neighbours of every vertex in counter-clockwise order seen from outside, as CSR
    (offsets (V+1,), neighbours), and whether each vertex is on the boundary (then its list
    is an open fan, from the neighbour across the boundary edge that ends at v to the one
    across the boundary edge that starts at v: k corners give k + 1 neighbours).

    For a corner (u, v, w) of a face (u before v, w after it) u follows w around v; a
    closed fan starts at the smallest neighbour. Needs an oriented manifold
    (``require_oriented_manifold``).
    """
    idx = mesh.face_indices
    adj = Adjacency(mesh)
    twin = twin_corners(mesh, adj)
    used, ring_off, ring, is_open, _ = corner_fans(mesh, adj, twin, start="min_next")
    prev_v = idx[prev_corner(mesh.face_offsets)]
    next_v = idx[mesh.edge_table.next]
    k = np.diff(ring_off)
    n_v = mesh.n_vertices
    length = np.zeros(n_v, dtype=np.int64)
    length[used] = k + is_open
    offsets = np.zeros(n_v + 1, dtype=IDX)
    np.cumsum(length, out=offsets[1:])
    out = np.empty(int(offsets[-1]), dtype=IDX)
    # entry 0: the next vertex of the first corner; then the previous vertex of corner j
    # (j = 0..k-1 on an open fan, 0..k-2 on a closed one, whose last equals entry 0)
    base = offsets[used]
    out[base] = next_v[ring[ring_off[:-1]]]
    owner = np.repeat(np.arange(len(used)), k)
    j = np.arange(len(ring)) - ring_off[:-1][owner]
    keep = j < k[owner] - 1 + is_open[owner]
    out[base[owner[keep]] + 1 + j[keep]] = prev_v[ring[keep]]
    boundary = np.zeros(n_v, dtype=bool)
    boundary[used] = is_open
    return offsets, out, boundary
