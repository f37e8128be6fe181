"""`Mesh`: the face-vertex polygon mesh every other representation converts to and from.

A mesh is a float64 vertex array (V, dim) and its faces, each a cycle of vertex indices in
counter-clockwise order seen from outside. The faces are stored as numpy arrays in CSR
form: ``face_offsets`` (F+1,) and ``face_indices`` (C,), face f being
``face_indices[face_offsets[f]:face_offsets[f + 1]]``; a pure triangle or quad mesh also
has ``face_array``, the dense (F, 3) / (F, 4) view of the same memory (None otherwise).
``faces`` is a tuple-of-tuples view built on first use, for code that indexes single faces.

Edges are unordered vertex pairs (a, b) with a < b, numbered in order of first appearance
when walking the faces (`_edges.EdgeTable`). Meshes are immutable values: operations return
new meshes.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_instance, as_points
from . import _faces
from ._edges import EdgeTable


def face_edges(face: Any) -> list[tuple[int, int]]:
    """The directed edges (a, b) around a face, in order.

    Parameters
    ----------
    face : sequence of int
        The vertex cycle of one face.

    Returns
    -------
    list of tuple of int
        (f_i, f_{i+1}) for i = 0..k-1, the last edge closing the cycle.

    Examples
    --------
    >>> face_edges((0, 1, 2))
    [(0, 1), (1, 2), (2, 0)]
    """
    return [(face[i], face[(i + 1) % len(face)]) for i in range(len(face))]


def edge_key(a: int, b: int) -> tuple[int, int]:
    """The undirected edge (min, max).

    Parameters
    ----------
    a, b : int
        The two vertex indices.

    Returns
    -------
    tuple of int
        (min(a, b), max(a, b)), the key `Mesh.edges` uses.

    Examples
    --------
    >>> edge_key(5, 2)
    (2, 5)
    """
    return (a, b) if a < b else (b, a)


class Mesh:
    """Face-vertex polygon mesh: ``vertices`` (V, dim) and faces, given as an (F, k)
    integer array or a sequence of index sequences (ragged allowed), stored as CSR arrays.

    Parameters
    ----------
    vertices : array_like, shape (V, dim)
        Vertex positions (finite).
    faces : array_like of int, shape (F, k), or sequence of sequences of int
        Vertex cycles, counter-clockwise seen from outside.

    Raises
    ------
    ValueError
        If a face refers to a missing vertex, repeats a vertex or has fewer than 3 corners.

    Examples
    --------
    One triangle: V - E + F = 3 - 3 + 1 = 1 (a disk).

    >>> m = Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])
    >>> m, m.euler_characteristic(), m.face_array.shape
    (<Mesh V=3 E=3 F=1>, 1, (1, 3))
    """

    def __init__(self, vertices: Any, faces: Any) -> None:
        self._vertices = as_points(vertices, "vertices")
        self._set_faces(*_faces.as_face_arrays(faces, self._vertices.shape[0]))

    def _set_faces(self, offsets: Any, indices: Any, dense: Any) -> None:
        self._offsets, self._indices, self._dense = offsets, indices, dense
        self._faces: tuple[tuple[int, ...], ...] | None = None
        self._table: EdgeTable | None = None

    @classmethod
    def from_csr(cls, vertices: ArrayLike, offsets: ArrayLike, indices: ArrayLike) -> Mesh:
        """The mesh whose face f is ``indices[offsets[f]:offsets[f + 1]]`` (validated: sizes >= 3,
        indices in range, no vertex repeated in a face).

        Parameters
        ----------
        vertices : array_like, shape (V, dim)
        offsets : array_like of int, shape (F + 1,)
            Starting at 0, nondecreasing, ending at len(indices).
        indices : array_like of int, shape (C,)

        Returns
        -------
        Mesh

        Raises
        ------
        TypeError
            If offsets or indices are not 1-D integer arrays.
        ValueError
            If the offsets are inconsistent or a face is invalid (the message names ``faces[f]``).

        Examples
        --------
        >>> from splinelab.mesh import Mesh
        >>> Mesh.from_csr([[0, 0], [1, 0], [0, 1], [1, 1]], [0, 3, 6], [0, 1, 2, 1, 3, 2]).faces
        ((0, 1, 2), (1, 3, 2))
        """
        mesh = cls.__new__(cls)
        mesh._vertices = as_points(vertices, "vertices")
        off = np.asarray(offsets)
        idx = np.asarray(indices)
        for arr, name in ((off, "offsets"), (idx, "indices")):
            if arr.ndim != 1 or arr.dtype.kind not in "iu":
                raise TypeError(f"{name} must be a 1-D integer array")
        if len(off) == 0 or off[0] != 0 or off[-1] != len(idx) or np.any(np.diff(off) < 0):
            raise ValueError("offsets must start at 0, not decrease and end at len(indices)")
        off, idx = np.array(off, dtype=_faces.INDEX), np.array(idx, dtype=_faces.INDEX)
        _faces.check_csr(off, idx, mesh._vertices.shape[0], "faces")
        mesh._set_faces(*_faces.finish(off, idx))
        return mesh

    @classmethod
    def _trusted(cls, vertices: Any, offsets: Any = None, indices: Any = None, *,
                 dense: Any = None) -> Mesh:
        """A mesh from arrays an operation built from a valid mesh (finite float vertices,
        valid faces): no checks, and the arrays are taken over (made read-only), not
        copied. CSR ``offsets``/``indices`` or a ``dense`` (F, k)."""
        mesh = cls.__new__(cls)
        v = np.ascontiguousarray(vertices, dtype=float)
        if v.ndim != 2:
            raise ValueError(f"vertices must have shape (n_points, dim), got {v.shape}")
        v.setflags(write=False)
        mesh._vertices = v
        if dense is not None:
            dense = np.ascontiguousarray(dense, dtype=_faces.INDEX)
            n, k = dense.shape
            offsets = np.arange(0, n * k + 1, k, dtype=_faces.INDEX)
            indices = dense.reshape(-1)
        mesh._set_faces(*_faces.finish(offsets, indices))
        return mesh

    @property
    def vertices(self) -> np.ndarray:
        """The vertex positions, float64 (V, dim), read-only."""
        return self._vertices

    @property
    def face_offsets(self) -> np.ndarray:
        """(F+1,) start of each face in ``face_indices`` (read-only)."""
        return self._offsets

    @property
    def face_indices(self) -> np.ndarray:
        """(C,) the corners of all faces, face after face (read-only)."""
        return self._indices

    @property
    def face_array(self) -> np.ndarray | None:
        """(F, k) faces when every face has k corners (triangle or quad meshes), else None."""
        return self._dense

    @property
    def face_sizes(self) -> np.ndarray:
        """(F,) number of corners of each face."""
        return np.diff(self._offsets)

    @property
    def faces(self) -> tuple[tuple[int, ...], ...]:
        """The faces as a tuple of int tuples (a view built once, for per-face code)."""
        if self._faces is None:
            self._faces = _faces.as_tuples(self._offsets, self._indices, self._dense)
        return self._faces

    @property
    def n_vertices(self) -> int:
        """The number of vertices V."""
        return self._vertices.shape[0]

    @property
    def n_faces(self) -> int:
        """The number of faces F."""
        return len(self._offsets) - 1

    @property
    def n_corners(self) -> int:
        """The number of face corners C (the sum of the face sizes)."""
        return len(self._indices)

    @property
    def edge_table(self) -> EdgeTable:
        """The sorted-key edge table (built once): edges, corner edges, edge uses."""
        if self._table is None:
            self._table = EdgeTable(self._offsets, self._indices, self.n_vertices)
        return self._table

    @property
    def edges(self) -> np.ndarray:
        """Undirected edges (E, 2), a < b, in order of first appearance."""
        return self.edge_table.edges

    @property
    def n_edges(self) -> int:
        """The number of distinct edges E."""
        return self.edges.shape[0]

    def euler_characteristic(self) -> int:
        """V - E + F (2 for a closed surface of genus 0).

        Returns
        -------
        int

        Examples
        --------
        >>> from splinelab.mesh import cube
        >>> cube().euler_characteristic()
        2
        """
        return self.n_vertices - self.n_edges + self.n_faces

    def canonical(self) -> Mesh:
        """The same mesh with each face rotated to start at its smallest index and the faces
        sorted: two meshes are the same surface iff their canonical forms are equal.

        Returns
        -------
        Mesh

        Examples
        --------
        >>> from splinelab.mesh import Mesh
        >>> Mesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [(2, 3, 0, 1)]).canonical().faces
        ((0, 1, 2, 3),)
        """
        off, idx = self._offsets, self._indices
        sizes = np.diff(off)
        owner = _faces.corner_faces(off)
        if len(idx) == 0:
            return self
        # roll every face to start at its smallest vertex (unique: a face repeats none)
        local = np.arange(len(idx), dtype=_faces.INDEX) - off[:-1][owner]
        is_min = idx == np.minimum.reduceat(idx, off[:-1])[owner]
        k = np.zeros(len(sizes), dtype=_faces.INDEX)
        k[owner[is_min]] = local[is_min]
        rolled = idx[off[:-1][owner] + (local + k[owner]) % sizes[owner]]
        # sort faces lexicographically by (size-padded) vertex cycles, like sorted(tuples)
        width = int(sizes.max())
        pad = np.full((len(sizes), width), -1, dtype=_faces.INDEX)
        pad[owner, local] = rolled
        order = np.lexsort(pad.T[::-1])
        new_sizes = sizes[order]
        new_off = np.zeros(len(sizes) + 1, dtype=_faces.INDEX)
        np.cumsum(new_sizes, out=new_off[1:])
        rows = pad[order]
        flat = rows[rows >= 0] if (sizes != width).any() else rows.reshape(-1)
        return Mesh._trusted(self._vertices, new_off, flat)

    def __eq__(self, other: Any) -> bool:
        if not isinstance(other, Mesh):
            return NotImplemented
        return (np.array_equal(self._offsets, other._offsets)
                and np.array_equal(self._indices, other._indices)
                and self._vertices.shape == other._vertices.shape
                and bool(np.array_equal(self._vertices, other._vertices)))

    def __hash__(self) -> Any:
        return hash((self._offsets.tobytes(), self._indices.tobytes(),
                     self._vertices.tobytes()))

    def triangles(self) -> np.ndarray:
        """Fan triangles (f_0, f_i, f_{i+1}) of every face.

        Returns
        -------
        ndarray of int, shape (C - 2F, 3)

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> square(1.0).triangles().tolist()
        [[0, 1, 2], [0, 2, 3]]
        """
        off, idx = self._offsets, self._indices
        if self._dense is not None and self._dense.shape[1] == 3:
            return np.array(self._dense)
        owner = _faces.corner_faces(off)
        local = np.arange(len(idx)) - off[:-1][owner]
        sizes = np.diff(off)
        mid = np.flatnonzero((local >= 1) & (local <= sizes[owner] - 2))  # corners f_i
        return np.stack([idx[off[:-1][owner[mid]]], idx[mid], idx[mid + 1]], axis=1)

    def triangulate(self) -> Mesh:
        """Fan-triangulate every face (exact for convex faces).

        Returns
        -------
        Mesh
            A triangle mesh on the same vertices.

        Examples
        --------
        >>> from splinelab.mesh import cube
        >>> cube().triangulate().n_faces
        12
        """
        return Mesh._trusted(self._vertices, dense=self.triangles())

    def __repr__(self) -> str:
        return f"<Mesh V={self.n_vertices} E={self.n_edges} F={self.n_faces}>"


def check_mesh(value: Any, name: str = "mesh") -> Mesh:
    """``value`` if it is a `Mesh`, else TypeError naming ``name`` (every function that
    takes a mesh argument checks it here)."""
    return as_instance(value, Mesh, name, "splinelab.mesh.Mesh")
