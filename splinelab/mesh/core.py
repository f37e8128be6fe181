"""`Mesh`: the face-vertex polygon mesh every other representation converts to and from.

A mesh is a float64 vertex array (V, dim) and a tuple of faces, each a tuple of vertex
indices in counter-clockwise order seen from outside. Edges are unordered vertex pairs
(a, b) with a < b, numbered in order of first appearance when walking the faces.
Meshes are immutable values: operations return new meshes.
"""

from __future__ import annotations

import numpy as np

from .._validate import as_points


def as_faces(faces, n_vertices: int, name: str = "faces") -> tuple[tuple[int, ...], ...]:
    """Validated faces: tuples of >= 3 distinct in-range vertex indices."""
    if isinstance(faces, (str, bytes)):
        raise TypeError(f"{name} must be a sequence of index sequences")
    out = []
    try:
        items = list(faces)
    except TypeError as exc:
        raise TypeError(f"{name} must be a sequence of index sequences") from exc
    for f, face in enumerate(items):
        try:
            idx = tuple(int(i) for i in face)
            if any(float(i) != int(i) for i in face):
                raise ValueError
        except (TypeError, ValueError, OverflowError) as exc:
            raise TypeError(f"{name}[{f}] must be a sequence of integer vertex indices") from exc
        if len(idx) < 3:
            raise ValueError(f"{name}[{f}] has {len(idx)} vertices; a face needs at least 3")
        if len(set(idx)) != len(idx):
            raise ValueError(f"{name}[{f}] repeats a vertex: {idx}")
        bad = [i for i in idx if not 0 <= i < n_vertices]
        if bad:
            raise ValueError(f"{name}[{f}] refers to vertex {bad[0]}, but there are only "
                             f"{n_vertices} vertices")
        out.append(idx)
    return tuple(out)


def face_edges(face) -> list[tuple[int, int]]:
    """The directed edges (a, b) around a face, in order."""
    return [(face[i], face[(i + 1) % len(face)]) for i in range(len(face))]


def edge_key(a: int, b: int) -> tuple[int, int]:
    """The undirected edge (min, max)."""
    return (a, b) if a < b else (b, a)


class Mesh:
    """Face-vertex polygon mesh: ``vertices`` (V, dim) and ``faces`` (index tuples)."""

    def __init__(self, vertices, faces):
        self._vertices = as_points(vertices, "vertices")
        self._faces = as_faces(faces, self._vertices.shape[0])
        self._edges = None

    @property
    def vertices(self) -> np.ndarray:
        return self._vertices

    @property
    def faces(self) -> tuple[tuple[int, ...], ...]:
        return self._faces

    @property
    def n_vertices(self) -> int:
        return self._vertices.shape[0]

    @property
    def n_faces(self) -> int:
        return len(self._faces)

    @property
    def edges(self) -> np.ndarray:
        """Undirected edges (E, 2), a < b, in order of first appearance."""
        if self._edges is None:
            seen = {}
            for face in self._faces:
                for a, b in face_edges(face):
                    seen.setdefault(edge_key(a, b), len(seen))
            e = np.array(list(seen), dtype=np.int64).reshape(-1, 2)
            e.setflags(write=False)
            self._edges = e
        return self._edges

    @property
    def n_edges(self) -> int:
        return self.edges.shape[0]

    def euler_characteristic(self) -> int:
        """V - E + F."""
        return self.n_vertices - self.n_edges + self.n_faces

    def canonical(self) -> Mesh:
        """The same mesh with each face rotated to start at its smallest index and the
        faces sorted: two meshes are the same surface iff their canonical forms are equal."""
        faces = []
        for f in self._faces:
            k = f.index(min(f))
            faces.append(f[k:] + f[:k])
        return Mesh(self._vertices, sorted(faces))

    def __eq__(self, other) -> bool:
        if not isinstance(other, Mesh):
            return NotImplemented
        return (self._faces == other._faces
                and self._vertices.shape == other._vertices.shape
                and bool(np.array_equal(self._vertices, other._vertices)))

    def __hash__(self):
        return hash((self._faces, self._vertices.tobytes()))

    def triangulate(self) -> Mesh:
        """Fan-triangulate every face (exact for convex faces)."""
        tris = [(f[0], f[i], f[i + 1]) for f in self._faces for i in range(1, len(f) - 1)]
        return Mesh(self._vertices, tris)

    def triangles(self) -> np.ndarray:
        """Fan triangles as an (T, 3) integer array, for plotting and rendering."""
        return np.array(self.triangulate().faces, dtype=np.int64).reshape(-1, 3)

    def __repr__(self) -> str:
        return f"<Mesh V={self.n_vertices} E={self.n_edges} F={self.n_faces}>"
