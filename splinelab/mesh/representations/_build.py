"""Shared construction steps: the arrays several schemes derive from a face-vertex `Mesh`."""

from __future__ import annotations

import numpy as np

from ..core import Mesh, edge_key
from ..validate import validate
from .base import IDX, csr

NEEDS_MANIFOLD = {"edge on more than two faces", "inconsistent orientation",
                  "non-manifold vertex", "non-orientable"}


def require_oriented_manifold(mesh: Mesh, scheme: str) -> None:
    """ValueError naming the first problem if ``mesh`` is not a consistently oriented manifold
    (with or without boundary): the pointer schemes walk around vertices and faces."""
    bad = [p for p in validate(mesh).problems if p.kind in NEEDS_MANIFOLD]
    if bad:
        raise ValueError(f"mesh cannot be stored as {scheme}: it must be a consistently "
                         f"oriented manifold, but {bad[0]}")


def face_csr(mesh: Mesh):
    return csr(mesh.faces)


def faces_from_csr(offsets: np.ndarray, flat: np.ndarray) -> list[tuple[int, ...]]:
    """The inverse of `face_csr`: face f is flat[offsets[f]:offsets[f + 1]]."""
    return [tuple(flat[offsets[f]:offsets[f + 1]].tolist()) for f in range(len(offsets) - 1)]


def edge_index(mesh: Mesh) -> dict[tuple[int, int], int]:
    """{(a, b) with a < b: edge id} in the mesh's first-appearance numbering."""
    return {(int(a), int(b)): e for e, (a, b) in enumerate(mesh.edges.tolist())}


def corner_edges(mesh: Mesh, index=None) -> np.ndarray:
    """Edge id of (face[i], face[i+1]) for every corner, aligned with ``face_csr``'s flat."""
    index = edge_index(mesh) if index is None else index
    return np.array([index[edge_key(f[i], f[(i + 1) % len(f)])]
                     for f in mesh.faces for i in range(len(f))], dtype=IDX)


def edge_faces(mesh: Mesh, *, oriented: bool, index=None) -> np.ndarray:
    """(E, 2) faces of each edge, -1 where missing. With ``oriented``: column 0 is the face
    that walks the edge from its smaller to its larger vertex (the face on the left of
    a -> b), column 1 the other one; otherwise in order of appearance."""
    index = edge_index(mesh) if index is None else index
    out = np.full((len(index), 2), -1, dtype=IDX)
    for f, face in enumerate(mesh.faces):
        n = len(face)
        for i in range(n):
            a, b = face[i], face[(i + 1) % n]
            e = index[edge_key(a, b)]
            slot = (0 if a < b else 1) if oriented else (0 if out[e, 0] < 0 else 1)
            if out[e, slot] >= 0:
                raise ValueError(f"mesh has more than two faces on edge {edge_key(a, b)} "
                                 "(or two walking it the same way)")
            out[e, slot] = f
    return out


def vertex_faces(mesh: Mesh):
    """CSR of the faces containing each vertex, in increasing face order."""
    lists = [[] for _ in range(mesh.n_vertices)]
    for f, face in enumerate(mesh.faces):
        for v in face:
            lists[v].append(f)
    return csr(lists)


def rotations(mesh: Mesh) -> tuple[list[list[int]], np.ndarray]:
    """Neighbours of every vertex in counter-clockwise order seen from outside, and whether
    the vertex is on the boundary (then the list is an open fan, from the neighbour across
    the boundary edge that ends at v to the one across the boundary edge that starts at v).

    For a corner (u, v, w) of a face (u before v, w after it) u follows w around v:
    succ_v(w) = u. Needs an oriented manifold (``require_oriented_manifold``).
    """
    succ = [dict() for _ in range(mesh.n_vertices)]
    for face in mesh.faces:
        n = len(face)
        for i, v in enumerate(face):
            succ[v][face[(i + 1) % n]] = face[i - 1]
    lists, boundary = [], np.zeros(mesh.n_vertices, dtype=bool)
    for v, s in enumerate(succ):
        if not s:
            lists.append([])
            continue
        starts = set(s) - set(s.values())
        boundary[v] = bool(starts) or len(set(s) | set(s.values())) > len(s)
        start = min(starts) if starts else min(s)
        order = [start]
        while order[-1] in s and s[order[-1]] != start:
            order.append(s[order[-1]])
        lists.append(order)
    return lists, boundary
