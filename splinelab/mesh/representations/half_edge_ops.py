"""Edge split and edge collapse as local pointer surgery on a `HalfEdge` mesh.

[MESH] says of the pointer schemes that "split and merge operations can be done quickly":
in a half-edge mesh an operation on edge ab only rewrites the pointers of the half-edges
around a, b and the faces beside the edge, never the rest of the mesh. These functions do
exactly that on a copy of the arrays (the input stays unchanged; the copy is the price of
immutability, a plain O(n) memory copy that reads no topology) and count in the result's
``touched`` every stored element the surgery reads or writes, so the cost can be measured:
it is a constant times the valences involved, independent of the mesh size.

``half_edge_split(he, a, b, t)`` inserts vertex m = (1 - t) p_a + t p_b into edge ab; its index is
V (appended), the new edge m-max(a, b) is edge E. Edge e = ab becomes min(a, b)-m:

    before   2e: lo -> hi (face f0)            2e+1: hi -> lo (face f1)
    after    2e: lo -> m,  2E+1: m -> hi (f0)   2E: hi -> m,  2e+1: m -> lo (f1)

so the halves starting at lo and hi keep their slots (their predecessors need no change
except the one in front of 2e+1). With ``triangles`` each triangle beside the edge is cut
from m to its opposite corner c (new edge c-m, new face appended), as
`splinelab.mesh.split_edge` does.

``half_edge_collapse(he, a, b, t)`` merges b into a at (1 - t) p_a + t p_b. A triangle beside the
edge (a, b, c) vanishes and its two other edges fold into one: the half c -> a of the triangle
is kept and takes the place of c -> b in the face across (``sub``); likewise a -> d of a
triangle (b, a, d) replaces b -> d. Every other predecessor of a removed half is relinked
past it. Removed elements are *compacted*, not marked: each removed edge, face and the
vertex b gets its slot filled by the currently last one (swap-with-last, descending), so the
arrays stay dense with O(valence) work instead of shifting every later index. Hence the
numbering differs from `splinelab.mesh.collapse_edge` (which shifts indices above b down):
here vertex V - 1 takes index b (a keeps its index unless a = V - 1, then it becomes b), and
the last edges/faces move into the freed slots. A moved or merged edge has its halves swapped
where needed so 2e still starts at the smaller vertex.

A collapse is refused (ValueError naming the edge) where the face-vertex version refuses,
and where its result would not be storable as an oriented manifold without isolated
vertices: the link condition (a and b share a neighbour that is not the opposite corner of
a triangle on the edge), a face holding a and b but not the edge, two faces becoming one,
both ends on the boundary but the edge inside (Dey et al.'s link condition with a virtual
vertex joined to the boundary: the merged vertex would have two boundary gaps), a triangle
whose other two edges are boundary (its corner would be left dangling), and two triangles on
the edge with the same third vertex. (Hoppe, "Progressive meshes", 1996, for the collapse;
Dey, Edelsbrunner et al., "Topology preserving edge contraction", 1999, for the condition.)
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..._validate import as_int, as_real
from .._link import check_link_condition
from .base import IDX
from .half_edge import HalfEdge

__all__ = ["half_edge_split", "half_edge_collapse"]


class _Surgery:
    """Copies of a HalfEdge's arrays with counted reads and writes (``work``)."""

    def __init__(self, he: HalfEdge, vertices: Any = 0, edges: Any = 0, faces: Any = 0) -> None:
        if not isinstance(he, HalfEdge):
            raise TypeError(f"he must be a HalfEdge, got {type(he).__name__}")

        def grown(arr: Any, extra: Any, fill: Any = -1) -> Any:
            out = np.full((len(arr) + extra,) + arr.shape[1:], fill, dtype=arr.dtype)
            out[:len(arr)] = arr
            return out

        self.n_v, self.n_e, self.n_f = he.n_vertices, he.n_edges, he.n_faces
        self.p = grown(np.asarray(he.vertices, dtype=float), vertices, 0.0)
        self.org = grown(np.asarray(he.origin, dtype=IDX), 2 * edges)
        self.fc = grown(np.asarray(he.face, dtype=IDX), 2 * edges)
        self.nx = grown(np.asarray(he.next, dtype=IDX), 2 * edges)
        self.vh = grown(np.asarray(he.vertex_half, dtype=IDX), vertices)
        self.fh = grown(np.asarray(he.face_half, dtype=IDX), faces)
        self.work = 0

    # -- counted access -------------------------------------------------------------------
    def get(self, arr: Any, i: Any) -> int:
        self.work += 1
        return int(arr[i])

    def put(self, arr: Any, i: Any, value: Any) -> None:
        self.work += 1
        arr[i] = value

    def next(self, h: Any) -> Any:
        return self.get(self.nx, h)

    def origin(self, h: Any) -> Any:
        return self.get(self.org, h)

    def face(self, h: Any) -> Any:
        return self.get(self.fc, h)

    # -- traversal ------------------------------------------------------------------------
    def around(self, v: Any) -> list[int]:
        """Outgoing halves of v by h -> next[h ^ 1]."""
        h0 = self.get(self.vh, v)
        if h0 < 0:
            return []
        out, h = [h0], self.next(h0 ^ 1)
        while h != h0:
            out.append(h)
            h = self.next(h ^ 1)
        return out

    def prev(self, x: Any) -> int:
        """The half whose next is x: circulate around x's origin (O(valence), also on a
        boundary loop, where walking the loop would cost its length)."""
        y = x
        while True:
            z = self.next(y ^ 1)
            if z == x:
                return y ^ 1
            y = z

    def cycle(self, h: Any) -> list[int]:
        out, x = [h], self.next(h)
        while x != h:
            out.append(x)
            x = self.next(x)
        return out

    def find_half(self, a: Any, b: Any) -> int:
        for h in self.around(a):
            if self.origin(h ^ 1) == b:
                return h
        raise ValueError(f"(a, b) = ({a}, {b}) is not an edge of the mesh")

    def pick_vertex_half(self, v: Any, start: Any) -> None:
        """vertex_half[v] = the boundary outgoing half if v has one, else ``start``."""
        self.put(self.vh, v, start)
        for h in self.around(v):
            if self.face(h) < 0:
                self.put(self.vh, v, h)
                return

    # -- renumbering ----------------------------------------------------------------------
    def relocate(self, moves: dict[Any, Any]) -> None:
        """Give live halves new slots, {old: new} (a permutation of live slots or moves
        into dead ones), fixing every reference: predecessors' next, vertex_half, face_half."""
        prevs = {s: self.prev(s) for s in moves}
        data = {s: (self.origin(s), self.face(s), self.next(s)) for s in moves}
        for s, (o, f, n) in data.items():
            d = moves[s]
            self.put(self.org, d, o)
            self.put(self.fc, d, f)
            self.put(self.nx, d, moves.get(n, n))
        for s, p in prevs.items():
            if p not in moves:
                self.put(self.nx, p, moves[s])
        for v in {o for o, _, _ in data.values()}:
            h = self.get(self.vh, v)
            self.put(self.vh, v, moves.get(h, h))
        for f in {f for _, f, _ in data.values() if f >= 0}:
            h = self.get(self.fh, f)
            self.put(self.fh, f, moves.get(h, h))

    def orient(self, v: Any) -> None:
        """Swap the halves of every edge at v whose even half starts at the larger vertex."""
        for h in self.around(v):
            e = h >> 1
            if self.origin(2 * e) > self.origin(2 * e + 1):
                self.relocate({2 * e: 2 * e + 1, 2 * e + 1: 2 * e})

    def drop_edges(self, dead: Any) -> None:
        for e in sorted(dead, reverse=True):
            last = self.n_e - 1
            if e != last:
                self.relocate({2 * last: 2 * e, 2 * last + 1: 2 * e + 1})
            self.n_e -= 1

    def drop_faces(self, dead: Any) -> None:
        for f in sorted(dead, reverse=True):
            last = self.n_f - 1
            if f != last:
                h0 = self.get(self.fh, last)
                for h in self.cycle(h0):
                    self.put(self.fc, h, f)
                self.put(self.fh, f, h0)
            self.n_f -= 1

    def drop_vertex(self, b: Any) -> int:
        """Remove vertex b (it must have no live halves); the last vertex takes its slot.
        Returns the new index of the moved vertex."""
        last = self.n_v - 1
        if b != last:
            for h in self.around(last):
                self.put(self.org, h, b)
            self.put(self.vh, b, self.get(self.vh, last))
            self.p[b] = self.p[last]
            self.work += self.p.shape[1]
        self.n_v -= 1
        return b

    def result(self) -> HalfEdge:
        e2, nf = 2 * self.n_e, self.n_f
        out = HalfEdge(self.p[:self.n_v], self.org[:e2].copy(), self.fc[:e2].copy(),
                       self.nx[:e2].copy(), self.vh[:self.n_v].copy(), self.fh[:nf].copy())
        out.touched = self.work
        return out


def _vertex(he: HalfEdge, v: Any, name: str) -> int:
    v = as_int(v, name)
    if not 0 <= v < he.n_vertices:
        raise ValueError(f"{name} must be a vertex index in [0, {he.n_vertices - 1}], got {v}")
    return v


def _is_triangle(s: _Surgery, h: Any) -> bool:
    return s.face(h) >= 0 and s.next(s.next(s.next(h))) == h


# --------------------------------------------------------------------------- split
def _cut(s: _Surgery, x: Any, edge: Any, new_face: Any) -> None:
    """Cut the quad whose half x leaves vertex m, from m to the opposite corner c, with the
    new edge ``edge`` (2·edge: c -> m, as c < m) into (x, next x, c -> m), a new face, and
    (the other two halves, m -> c), keeping the old face."""
    f = s.face(x)
    y = s.next(x)
    z = s.next(y)
    w = s.next(z)
    c, m = s.origin(z), s.origin(x)
    cm, mc = 2 * edge, 2 * edge + 1
    s.put(s.org, cm, c)
    s.put(s.org, mc, m)
    for h, n in ((x, y), (y, cm), (cm, x)):
        s.put(s.nx, h, n)
        s.put(s.fc, h, new_face)
    for h, n in ((z, w), (w, mc), (mc, z)):
        s.put(s.nx, h, n)
    s.put(s.fc, mc, f)
    s.put(s.fh, new_face, x)
    s.put(s.fh, f, z)


def half_edge_split(he: HalfEdge, a: int, b: int, t: float = 0.5, *,
               triangles: bool = False) -> HalfEdge:
    """Insert vertex (1 - t) p_a + t p_b (index V) into edge ab, rewiring O(valence)
    pointers (module docstring); the same surface as `splinelab.mesh.split_edge`.

    V, E and F change by +1, +1, 0; with ``triangles`` each triangle on the edge is also cut
    from the new vertex to its opposite corner (one more edge and face each).

    Parameters
    ----------
    he : HalfEdge
        The mesh (not modified).
    a, b : int
        The edge.
    t : float
        Position of the new vertex, 0 < t < 1.
    triangles : bool
        Also cut the triangles on the edge.

    Returns
    -------
    HalfEdge
        The mesh with vertex V inserted.

    Raises
    ------
    TypeError
        If ``he`` is not a `HalfEdge`.
    ValueError
        If ab is not an edge or t is not strictly between 0 and 1.

    Examples
    --------
    >>> import splinelab.mesh as sm
    >>> he = sm.half_edge_split(sm.HalfEdge.from_mesh(sm.cube()), 0, 1)
    >>> he.n_vertices, he.n_edges, he.n_faces
    (9, 13, 6)
    >>> he.to_mesh().canonical() == sm.split_edge(sm.cube(), 0, 1).canonical()
    True
    """
    if not isinstance(he, HalfEdge):
        raise TypeError(f"he must be a HalfEdge, got {type(he).__name__}")
    a, b = _vertex(he, a, "a"), _vertex(he, b, "b")
    t = as_real(t, "t")
    if not 0 < t < 1:
        raise ValueError(f"t must lie strictly between 0 and 1, got {t}")
    s = _Surgery(he, vertices=1, edges=3, faces=2)   # room for the most it can add
    h = s.find_half(a, b)
    cuts = [side for side in (h & ~1, h | 1) if triangles and _is_triangle(s, side)]
    m, new = s.n_v, s.n_e
    hi = max(a, b)
    h0, h1 = h & ~1, h | 1                     # lo -> hi, hi -> lo
    n0, n1 = 2 * new, 2 * new + 1              # hi -> m, m -> hi
    f0, f1 = s.face(h0), s.face(h1)
    after0 = s.next(h0)
    before1 = s.prev(h1)
    s.put(s.org, h1, m)
    s.put(s.org, n0, hi)
    s.put(s.org, n1, m)
    s.put(s.nx, h0, n1)
    s.put(s.nx, n1, after0)
    s.put(s.fc, n1, f0)
    s.put(s.nx, before1, n0)
    s.put(s.nx, n0, h1)
    s.put(s.fc, n0, f1)
    s.put(s.vh, m, h1 if f1 < 0 else n1)       # the boundary half if the edge is one
    if s.get(s.vh, hi) == h1:
        s.put(s.vh, hi, n0)
    if f1 >= 0 and s.get(s.fh, f1) == h1:
        s.put(s.fh, f1, n0)                    # the face keeps its first corner
    s.p[m] = (1 - t) * s.p[a] + t * s.p[b]
    s.work += 3 * s.p.shape[1]
    s.n_v, s.n_e = s.n_v + 1, s.n_e + 1
    for side in cuts:                          # the half leaving m in that face
        _cut(s, n1 if side == h0 else h1, s.n_e, s.n_f)
        s.n_e, s.n_f = s.n_e + 1, s.n_f + 1
    return s.result()


# --------------------------------------------------------------------------- collapse
def _merged_face(vs: Any, a: Any, b: Any) -> tuple[int, ...]:
    g = [a if v == b else v for v in vs]
    return tuple(v for i, v in enumerate(g) if v != g[i - 1])


def half_edge_collapse(he: HalfEdge, a: int, b: int, t: float = 0.5) -> HalfEdge:
    """Merge vertex b into a, placed at (1 - t) p_a + t p_b, by O(valence) pointer surgery;
    the same surface as `splinelab.mesh.collapse_edge` up to the vertex numbering (module
    docstring: the last vertex takes b's index). V, E, F change by -1, -1 - k, -k for the k
    triangles on the edge; ValueError where the result would not be a manifold.

    Parameters
    ----------
    he : HalfEdge
        The mesh (not modified).
    a, b : int
        The edge; ``a`` survives.
    t : float
        Where the merged vertex goes.

    Returns
    -------
    HalfEdge
        The mesh with V - 1 vertices.

    Raises
    ------
    TypeError
        If ``he`` is not a `HalfEdge`.
    ValueError
        If ab is not an edge or the result would not be a manifold.

    Examples
    --------
    On the icosahedron (12, 30, 20), k = 2 triangles are on an edge: (11, 27, 18).

    >>> import splinelab.mesh as sm
    >>> ico = sm.icosphere(0)
    >>> a, b = (int(i) for i in ico.edges[0])
    >>> he = sm.half_edge_collapse(sm.HalfEdge.from_mesh(ico), a, b)
    >>> he.n_vertices, he.n_edges, he.n_faces
    (11, 27, 18)
    """
    if not isinstance(he, HalfEdge):
        raise TypeError(f"he must be a HalfEdge, got {type(he).__name__}")
    a, b = _vertex(he, a, "a"), _vertex(he, b, "b")
    t = as_real(t, "t")
    s = _Surgery(he)
    h = s.find_half(a, b)
    g = h ^ 1
    edge = f"collapsing ({a}, {b})"
    out_a, out_b = s.around(a), s.around(b)
    sides = []                                 # (triangle side, kept half, dropped half)
    for side in (h, g):
        if _is_triangle(s, side):
            s1 = s.next(side)
            s2 = s.next(s1)
            sides.append((side, s2, s1) if side == h else (side, s1, s2))
    opposite = [s.origin(s.next(s.next(side))) for side, _, _ in sides]
    if len(opposite) == 2 and opposite[0] == opposite[1]:
        raise ValueError(f"{edge} would flatten the two triangles on it, both with corner "
                         f"{opposite[0]}, into nothing")
    common = ({s.origin(x ^ 1) for x in out_a} & {s.origin(x ^ 1) for x in out_b}) - set(opposite)

    def link_edges(out: Any, other: Any) -> Any:
        # the opposite edge (c, d) of every triangle around the vertex that avoids ``other``
        edges = set()
        for x in out:
            if s.face(x) >= 0 and _is_triangle(s, x):
                c, d = s.origin(s.next(x)), s.origin(s.next(s.next(x)))
                if other not in (c, d):
                    edges.add((min(c, d), max(c, d)))
        return edges

    check_link_condition(a, b, common, link_edges(out_a, b) & link_edges(out_b, a))
    gone = {s.face(side) for side, _, _ in sides}
    merged = {}
    for x in out_a + out_b:
        f = s.face(x)
        if f < 0 or f in gone or f in merged:
            continue
        vs = [s.origin(y) for y in s.cycle(x)]
        if a in vs and b in vs and f not in (s.face(h), s.face(g)):
            raise ValueError(f"{edge} would pinch face {f}")
        merged[f] = frozenset(_merged_face(vs, a, b))
    if len(set(merged.values())) != len(merged):
        raise ValueError(f"{edge} would make two faces coincide")
    on_boundary = [any(s.face(x) < 0 for x in out) for out in (out_a, out_b)]
    if all(on_boundary) and s.face(h) >= 0 and s.face(g) >= 0:
        raise ValueError(f"{edge} would pinch the boundary: both vertices are on it but the "
                         "edge is not (the merged vertex would not be a manifold vertex)")
    for (_, keep, drop), c in zip(sides, opposite):
        if s.face(keep ^ 1) < 0 and s.face(drop ^ 1) < 0:
            raise ValueError(f"{edge} would leave vertex {c} on a single edge (the triangle "
                             "on the edge has two boundary edges)")

    # -- surgery: read everything first, then write ----------------------------------------
    dead = {h, g} | {x for _, _, drop in sides for x in (drop, drop ^ 1)}
    sub = {drop ^ 1: keep for _, keep, drop in sides}
    keeps = set(sub.values())

    def resolve(y: Any) -> Any:
        while y in (h, g):
            y = s.next(y)
        return sub.get(y, y)

    relink = {}
    for x in [h, g] + list(sub):
        p = s.prev(x)
        if p not in dead and p not in keeps:
            relink[p] = resolve(x)
    for old, keep in sub.items():
        relink[keep] = resolve(s.next(old))
    faces = {keep: s.face(old) for old, keep in sub.items()}
    touched_faces = {s.face(x) for x in (h, g, *sub)} - gone - {-1}
    for p, n in relink.items():
        s.put(s.nx, p, n)
    for keep, f in faces.items():
        s.put(s.fc, keep, f)
    for x in out_b:
        if x not in dead:
            s.put(s.org, x, a)
    for f in touched_faces:
        s.put(s.fh, f, resolve(s.get(s.fh, f)))
    s.pick_vertex_half(a, next(x for x in out_a + out_b if x not in dead))
    for (side, keep, _), c in zip(sides, opposite):
        s.pick_vertex_half(c, keep if side == h else keep ^ 1)   # c -> a or d -> a
    s.p[a] = (1 - t) * s.p[a] + t * s.p[b]
    s.work += 3 * s.p.shape[1]

    # -- compaction: the last element fills each freed slot --------------------------------
    s.drop_edges({h >> 1} | {drop >> 1 for _, _, drop in sides})
    s.drop_faces(gone)
    last = s.n_v - 1
    s.drop_vertex(b)
    a_new = b if a == last else a
    s.orient(a_new)
    if last not in (a, b):
        s.orient(b)                            # the moved vertex: its edges' order changed
    return s.result()
