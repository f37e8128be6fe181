"""`Representation`: the one query interface every mesh storage scheme implements.

Every scheme stores a mesh in numpy arrays (``arrays()``; ``nbytes`` is their total size,
float64 coordinates and int32 indices) and answers the queries of [CS325] (
"Polygonal meshes: some operations that are common"):

================  ==========================================================
vertex_edges(v)   the edges containing vertex v
edge_faces(e)     the faces sharing edge e (one on a boundary, two inside)
vertex_faces(v)   the faces around vertex v
edge_vertices(e)  the two vertices of edge e, as (smaller, larger)
face_edges(f)     the edges of face f, in order around it
face_vertices(f)  the vertices of face f, in order (counter-clockwise from outside)
move_vertex(v, p) give vertex v the position p (everywhere it is stored)
================  ==========================================================

Elements are integers in the representation's *own* numbering. Vertices keep the mesh's
numbers (a polygon list numbers them by first appearance); edges and faces are numbered as
the scheme stores them, and schemes that do not store them (edges of face-vertex, faces of
vertex-vertex) number them by enumerating them, which is part of the cost. ``edge_key`` and
``face_key`` translate an element to numbering-free terms (a vertex pair, a rotated vertex
cycle), ``find_edge`` / ``find_face`` go back.

Work is measured, not asserted: every query adds to ``touched`` the number of stored array
elements it reads (or writes, for ``move_vertex``). Answers are tuples of ints; the order of
``vertex_edges`` / ``vertex_faces`` / ``edge_faces`` is whatever the scheme gives naturally
(rotation order for the pointer schemes), so compare them as sets.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..._validate import as_point
from ..core import Mesh, check_mesh

__all__ = ["Representation", "convert", "IDX", "QUERIES", "csr"]

IDX = np.int32  # index arrays: 4 bytes per pointer
QUERIES = ("vertex_edges", "edge_faces", "vertex_faces", "edge_vertices", "face_edges",
           "face_vertices", "move_vertex")


def csr(lists: Any) -> tuple[np.ndarray, np.ndarray]:
    """Ragged lists as (offsets (n+1,), flat): row i is flat[offsets[i]:offsets[i+1]]."""
    lengths = np.fromiter((len(x) for x in lists), dtype=np.int64, count=len(lists))
    offsets = np.zeros(len(lists) + 1, dtype=IDX)
    np.cumsum(lengths, out=offsets[1:])
    flat = np.fromiter((i for x in lists for i in x), dtype=IDX, count=int(offsets[-1]))
    return offsets, flat


def cyclic_min_rotation(face: Any) -> tuple[int, ...]:
    """The vertex cycle rotated to start at its smallest vertex (orientation kept)."""
    face = tuple(int(i) for i in face)
    k = face.index(min(face))
    return face[k:] + face[:k]


class Representation(ABC):
    """Abstract mesh storage with the common queries and a work counter (module docstring).

    Examples
    --------
    Every scheme answers the same queries; only the work (``touched``) differs.

    >>> from splinelab.mesh import FaceVertex, HalfEdge, cube
    >>> [sorted(cls.from_mesh(cube()).vertex_faces(0)) for cls in (FaceVertex, HalfEdge)]
    [[0, 2, 4], [0, 2, 4]]
    """

    name = "representation"
    vertices: np.ndarray  # (V, dim) positions, set by every scheme's constructor

    def __init__(self) -> None:
        self.touched = 0

    # -- construction ------------------------------------------------------------------
    @classmethod
    @abstractmethod
    def from_mesh(cls, mesh: Mesh) -> Representation:
        """Store ``mesh`` in this scheme.

        Parameters
        ----------
        mesh : Mesh

        Returns
        -------
        Representation

        Raises
        ------
        TypeError
            If ``mesh`` is not a `Mesh`.
        ValueError
            If the scheme cannot hold it (e.g. a non-manifold mesh in a pointer scheme).

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.n_faces, h.n_edges
        (1, 4)
        """

    @abstractmethod
    def to_mesh(self) -> Mesh:
        """The face-vertex `Mesh` this representation stores (see each class for what is kept
        exactly and what only up to renumbering).

        Returns
        -------
        Mesh

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.to_mesh().faces
        ((0, 1, 2, 3),)
        """

    @staticmethod
    def _as_mesh(mesh: Any) -> Mesh:
        check_mesh(mesh)
        return mesh

    # -- sizes and storage -------------------------------------------------------------
    @property
    def n_vertices(self) -> int:
        """Number of vertices (schemes that keep a ``vertices`` array share this)."""
        return len(self.vertices)

    @property
    @abstractmethod
    def n_edges(self) -> int:
        """Number of edges.
        """

    @property
    @abstractmethod
    def n_faces(self) -> int:
        """Number of faces.
        """

    STORED: tuple[str, ...] = ()  # the attributes that make up the scheme's storage

    def arrays(self) -> dict[str, np.ndarray]:
        """Every array the scheme stores, by name (the attributes listed in ``STORED``).

        Returns
        -------
        dict of str to ndarray

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> sorted(h.arrays())[:3]
        ['face', 'face_half', 'next']
        """
        return {name: getattr(self, name) for name in self.STORED}

    @property
    def nbytes(self) -> int:
        """Storage in bytes: the total size of ``arrays()``."""
        return int(sum(a.nbytes for a in self.arrays().values()))

    # -- work accounting ---------------------------------------------------------------
    def _read(self, arr: Any) -> Any:
        """Return ``arr`` (a stored array or a slice of one), counting its elements."""
        self.touched += int(np.size(arr))
        return arr

    def _row(self, offsets: Any, flat: Any, i: Any) -> Any:
        """Row i of a CSR pair, counting the two offsets and the row."""
        lo, hi = (int(x) for x in self._read(offsets[i:i + 2]))
        return self._read(flat[lo:hi])

    def reset(self) -> None:
        """Set the work counter ``touched`` to zero.

        Returns
        -------
        None

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> _ = h.vertex_faces(0)
        >>> h.reset(); h.touched
        0
        """
        self.touched = 0

    def measure(self, query: str, *args: Any) -> tuple[Any, ...]:
        """(answer, elements touched) of one query, leaving the counter as it was.

        Parameters
        ----------
        query : str
            One of `QUERIES` (or "face_key", "edge_key").
        *args
            The query's arguments.

        Returns
        -------
        (object, int)

        Raises
        ------
        ValueError
            For an unknown query.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.measure("vertex_faces", 0)
        ((0,), 5)
        """
        if query not in QUERIES + ("face_key", "edge_key"):
            raise ValueError(f"query must be one of {QUERIES}, got {query!r}")
        before = self.touched
        answer = getattr(self, query)(*args)
        work = self.touched - before
        self.touched = before
        return answer, work

    # -- argument checks ---------------------------------------------------------------
    def _check(self, i: Any, count: int, name: str) -> int:
        if isinstance(i, (bool, np.bool_)) or not isinstance(i, (int, np.integer)):
            raise TypeError(f"{name} must be an integer index, got {type(i).__name__}")
        if not 0 <= int(i) < count:
            raise ValueError(f"{name} must be in [0, {count - 1}], got {i}")
        return int(i)

    def _v(self, v: Any) -> Any:
        return self._check(v, self.n_vertices, "v")

    def _e(self, e: Any) -> Any:
        return self._check(e, self.n_edges, "e")

    def _f(self, f: Any) -> Any:
        return self._check(f, self.n_faces, "f")

    def _point(self, xyz: Any, dim: Any) -> Any:
        return as_point(xyz, "xyz", dim=dim)

    # -- the queries -------------------------------------------------------------------
    @abstractmethod
    def vertex_edges(self, v: int) -> tuple[int, ...]:
        """The edges at vertex v, in the scheme's order.

        Parameters
        ----------
        v : int

        Returns
        -------
        tuple of int

        Raises
        ------
        TypeError
            If the index is not an integer.
        ValueError
            If it is out of range.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.vertex_edges(0)
        (3, 0)
        """

    @abstractmethod
    def edge_faces(self, e: int) -> tuple[int, ...]:
        """The faces on edge e (one on the boundary, two inside).

        Parameters
        ----------
        e : int

        Returns
        -------
        tuple of int

        Raises
        ------
        TypeError
            If the index is not an integer.
        ValueError
            If it is out of range.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.edge_faces(0)
        (0,)
        """

    @abstractmethod
    def vertex_faces(self, v: int) -> tuple[int, ...]:
        """The faces around vertex v.

        Parameters
        ----------
        v : int

        Returns
        -------
        tuple of int

        Raises
        ------
        TypeError
            If the index is not an integer.
        ValueError
            If it is out of range.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.vertex_faces(0)
        (0,)
        """

    @abstractmethod
    def edge_vertices(self, e: int) -> tuple[int, int]:
        """The two end vertices of edge e.

        Parameters
        ----------
        e : int

        Returns
        -------
        (int, int)

        Raises
        ------
        TypeError
            If the index is not an integer.
        ValueError
            If it is out of range.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.edge_vertices(0)
        (0, 1)
        """

    @abstractmethod
    def face_edges(self, f: int) -> tuple[int, ...]:
        """The edges of face f, in cycle order.

        Parameters
        ----------
        f : int

        Returns
        -------
        tuple of int

        Raises
        ------
        TypeError
            If the index is not an integer.
        ValueError
            If it is out of range.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.face_edges(0)
        (0, 1, 2, 3)
        """

    @abstractmethod
    def face_vertices(self, f: int) -> tuple[int, ...]:
        """The vertices of face f, in cycle order.

        Parameters
        ----------
        f : int

        Returns
        -------
        tuple of int

        Raises
        ------
        TypeError
            If the index is not an integer.
        ValueError
            If it is out of range.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.face_vertices(0)
        (0, 1, 2, 3)
        """

    @abstractmethod
    def move_vertex(self, v: int, xyz: ArrayLike) -> None:
        """Move vertex v to ``xyz`` (the work counts what the scheme must update).

        Parameters
        ----------
        v : int
        xyz : array_like, shape (dim,)

        Returns
        -------
        None

        Raises
        ------
        TypeError
            If v is not an integer.
        ValueError
            If v is out of range or xyz has the wrong dimension.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.move_vertex(0, [0.0, 0.0, 1.0])
        >>> h.position(0).tolist()
        [0.0, 0.0, 1.0]
        """

    def position(self, v: int) -> np.ndarray:
        """A copy of the coordinates of vertex v (not counted as work).

        Parameters
        ----------
        v : int

        Returns
        -------
        ndarray, shape (dim,)

        Raises
        ------
        TypeError
            If v is not an integer.
        ValueError
            If it is out of range.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.position(2).tolist()
        [1.0, 1.0, 0.0]
        """
        return self.vertices[self._v(v)].copy()

    # -- numbering-free keys -------------------------------------------------------------
    def edge_key(self, e: int) -> tuple[int, int]:
        """Edge e as its vertex pair (a, b), a < b: a name that does not depend on numbering.

        Parameters
        ----------
        e : int

        Returns
        -------
        (int, int)

        Raises
        ------
        ValueError
            If e is out of range.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.edge_key(1)
        (1, 2)
        """
        a, b = self.edge_vertices(e)
        return (a, b) if a < b else (b, a)

    def face_key(self, f: int) -> tuple[int, ...]:
        """Face f as its vertex cycle rotated to start at the smallest vertex.

        Parameters
        ----------
        f : int

        Returns
        -------
        tuple of int

        Raises
        ------
        ValueError
            If f is out of range.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.face_key(0)
        (0, 1, 2, 3)
        """
        return cyclic_min_rotation(self.face_vertices(f))

    def find_edge(self, a: int, b: int) -> int:
        """The id of the edge joining vertices a and b.

        Parameters
        ----------
        a, b : int
            Vertex indices.

        Returns
        -------
        int

        Raises
        ------
        ValueError
            If there is no such edge.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.find_edge(1, 0)
        0
        """
        key = (min(a, b), max(a, b))
        for e in self.vertex_edges(self._v(a)):
            if self.edge_key(e) == key:
                return e
        raise ValueError(f"there is no edge between vertices {a} and {b}")

    def find_face(self, vertices: Any) -> int:
        """The id of the face with this vertex cycle (any rotation).

        Parameters
        ----------
        vertices : sequence of int

        Returns
        -------
        int

        Raises
        ------
        ValueError
            If there is no such face.

        Examples
        --------
        >>> from splinelab.mesh import square
        >>> from splinelab.mesh.representations import HalfEdge
        >>> h = HalfEdge.from_mesh(square(2.0))
        >>> h.find_face([2, 3, 0, 1])
        0
        """
        key = cyclic_min_rotation(vertices)
        for f in self.vertex_faces(self._v(key[0])):
            if self.face_key(f) == key:
                return f
        raise ValueError(f"there is no face {tuple(vertices)}")

    def __repr__(self) -> str:
        return (f"<{type(self).__name__} V={self.n_vertices} E={self.n_edges} "
                f"F={self.n_faces} {self.nbytes} bytes>")


def convert(rep: Representation, target_cls: type[Representation]) -> Representation:
    """Store the mesh of ``rep`` in scheme ``target_cls``: target_cls.from_mesh(rep.to_mesh()).

    Every scheme converts to and from the face-vertex `Mesh` losslessly in the sense its
    class docstring states, so any two convert into each other through it.

    Parameters
    ----------
    rep : Representation
        The stored mesh.
    target_cls : type
        A `Representation` subclass.

    Returns
    -------
    Representation
        The same mesh in ``target_cls``.

    Raises
    ------
    TypeError
        If ``rep`` is not a `Representation` or ``target_cls`` not a subclass of it.

    Examples
    --------
    >>> from splinelab.mesh import FaceVertex, HalfEdge, cube
    >>> he = convert(FaceVertex.from_mesh(cube()), HalfEdge)
    >>> type(he).__name__, he.to_mesh() == cube()
    ('HalfEdge', True)
    """
    if not isinstance(rep, Representation):
        raise TypeError(f"rep must be a Representation, got {type(rep).__name__}")
    if not (isinstance(target_cls, type) and issubclass(target_cls, Representation)):
        raise TypeError(f"target_cls must be a Representation subclass, got {target_cls!r}")
    return target_cls.from_mesh(rep.to_mesh())
