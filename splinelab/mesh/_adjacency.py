"""Adjacency tables of a face-vertex `Mesh`, shared by the modeling tools and subdivision.

Built once per mesh in O(sum of face sizes): edge ids in the order of ``mesh.edges``, the
faces on each edge, the faces and edges of each vertex, and which edges and vertices lie
on the boundary (an edge on exactly one face).
"""

from __future__ import annotations

import numpy as np

from .core import Mesh, edge_key


class Adjacency:
    """Lookup tables for one mesh; raises ValueError for an edge on more than two faces."""

    def __init__(self, mesh: Mesh):
        self.mesh = mesh
        edges = mesh.edges
        self.edge_id = {(int(a), int(b)): i for i, (a, b) in enumerate(edges)}
        n_e, n_v = len(edges), mesh.n_vertices
        self.edge_faces: list[list[int]] = [[] for _ in range(n_e)]
        self.face_edge_ids: list[list[int]] = []
        self.vertex_faces: list[list[int]] = [[] for _ in range(n_v)]
        for f, face in enumerate(mesh.faces):
            ids = [self.edge_id[edge_key(face[i], face[(i + 1) % len(face)])]
                   for i in range(len(face))]
            self.face_edge_ids.append(ids)
            for e in ids:
                self.edge_faces[e].append(f)
            for v in face:
                self.vertex_faces[v].append(f)
        crowded = [i for i, fs in enumerate(self.edge_faces) if len(fs) > 2]
        if crowded:
            a, b = edges[crowded[0]]
            raise ValueError(f"mesh is not manifold: edge ({a}, {b}) lies on "
                             f"{len(self.edge_faces[crowded[0]])} faces")
        self.n_edge_faces = np.array([len(fs) for fs in self.edge_faces], dtype=np.int64)
        self.boundary_edge = self.n_edge_faces == 1
        self.valence = np.bincount(edges.reshape(-1), minlength=n_v).astype(np.int64)
        self.boundary_vertex = np.zeros(n_v, dtype=bool)
        self.boundary_vertex[edges[self.boundary_edge].reshape(-1)] = True

    def neighbours(self, v: int) -> list[int]:
        """Vertices joined to ``v`` by an edge."""
        e = self.mesh.edges
        return [int(b if a == v else a) for a, b in e[(e[:, 0] == v) | (e[:, 1] == v)]]

    def boundary_neighbours(self, v: int) -> list[int]:
        """Vertices joined to ``v`` by a boundary edge."""
        e = self.mesh.edges[self.boundary_edge]
        return [int(b if a == v else a) for a, b in e[(e[:, 0] == v) | (e[:, 1] == v)]]

    def faces_around(self, v: int) -> list[int] | None:
        """The faces around an interior vertex, counter-clockwise seen from outside; None on
        the boundary. From face f (…, u, v, w, …) the next face is the one whose corner at v is
        followed by u (it holds the directed edge v -> u)."""
        by_next = {}
        for f in self.vertex_faces[v]:
            face = self.mesh.faces[f]
            i = face.index(v)
            by_next[face[(i + 1) % len(face)]] = f
        if self.boundary_vertex[v] or not by_next:
            return None
        start = self.vertex_faces[v][0]
        ring, f = [], start
        for _ in range(len(by_next)):
            ring.append(f)
            face = self.mesh.faces[f]
            u = face[face.index(v) - 1]
            f = by_next.get(u)
            if f is None:  # inconsistent orientation around v
                raise ValueError(f"faces around vertex {v} are not consistently oriented")
            if f == start:
                break
        if len(ring) != len(self.vertex_faces[v]):
            raise ValueError(f"vertex {v} is not manifold (its faces form several fans)")
        return ring


def face_centroids(mesh: Mesh) -> np.ndarray:
    """(F, dim) average of each face's vertices."""
    sizes = np.array([len(f) for f in mesh.faces])
    flat = np.concatenate([np.asarray(f) for f in mesh.faces]) if mesh.faces else np.zeros(0, int)
    owner = np.repeat(np.arange(mesh.n_faces), sizes)
    out = np.zeros((mesh.n_faces, mesh.vertices.shape[1]))
    np.add.at(out, owner, mesh.vertices[flat])
    return out / sizes[:, None]


def corners(mesh: Mesh):
    """Flattened face corners: (vertex, face, previous vertex, next vertex) index arrays."""
    v, f, prev, nxt = [], [], [], []
    for k, face in enumerate(mesh.faces):
        n = len(face)
        for i in range(n):
            v.append(face[i])
            f.append(k)
            prev.append(face[i - 1])
            nxt.append(face[(i + 1) % n])
    return tuple(np.array(x, dtype=np.int64) for x in (v, f, prev, nxt))
