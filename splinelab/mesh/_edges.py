"""The edge table of a face-vertex mesh, built by sorting integer edge keys.

Every corner c of face f starts the directed edge (a, b) = (indices[c], indices[next(c)]).
Its undirected key is min(a, b)·V + max(a, b); sorting the C keys once groups the corners
of each edge (sorted with the corner index packed below the key, or by a stable argsort,
so the first corner of each group comes first). That replaces the dictionary walk of a
textbook implementation by O(C log C) array work (the sorted-key edge table of Botsch et
al., "Polygon Mesh Processing", 2010, §2.2).

Edges are numbered by first appearance: edge 0 is the edge of corner 0, the next new edge
is the first corner whose key was not seen before, and so on.
"""

from __future__ import annotations

import numpy as np

from ._faces import INDEX, gather, next_corner, scatter

_CHUNK = 1 << 20


class EdgeTable:
    """``edges`` (E, 2) with a < b in first-appearance order, ``corner_edge`` (C,) the edge
    of each corner's outgoing edge, ``forward`` (C,) whether that corner walks its edge from
    the smaller to the larger vertex, ``edge_uses`` (E,) how many corners walk each edge,
    ``next`` (C,) the following corner in the face (these two recomputed on access: the
    table keeps only what a sort is needed for)."""

    __slots__ = ("edges", "corner_edge", "forward", "_offsets", "_ids")

    def __init__(self, offsets: np.ndarray, indices: np.ndarray, n_vertices: int) -> None:
        small = len(indices) < 2**31 - 1          # corner and edge ids fit in int32
        ids = np.int32 if small else INDEX
        nxt = next_corner(offsets, ids)
        a = indices
        b = gather(indices, nxt)
        forward = a < b
        key = np.maximum(a, b)
        np.minimum(a, b, out=b)                     # b now holds the smaller end
        b *= np.int64(max(n_vertices, 1))
        key += b                                    # min(a, b)·V + max(a, b)
        del b
        n_c = len(key)
        if len(key) and int(key.max()) < (2**62) // max(n_c, 1):
            # pack the corner index under the key: a plain sort (much cheaper than an
            # argsort) orders corners by edge and, within an edge, by corner
            key *= n_c
            chunks = [(lo, min(lo + _CHUNK, n_c)) for lo in range(0, n_c, _CHUNK)]
            for lo, hi in chunks:                       # + corner index, chunked: no big temp
                key[lo:hi] += np.arange(lo, hi, dtype=np.int64)
            key.sort()
            order = np.empty(n_c, dtype=ids)
            for lo, hi in chunks:
                order[lo:hi] = key[lo:hi] % n_c
            key //= n_c
            sk = key
        else:
            order = np.argsort(key, kind="stable").astype(ids)
            sk = key[order]
        del key
        start = np.empty(len(sk), dtype=bool)
        if len(sk):
            start[0] = True
            np.not_equal(sk[1:], sk[:-1], out=start[1:])
        del sk
        starts = np.flatnonzero(start)
        group = np.cumsum(start, dtype=ids)
        group -= 1                                                   # sorted group per slot
        del start
        first = order[starts]                       # stable: the first corner of each edge
        is_first = np.zeros(len(order), dtype=bool)                 # first corner of an edge
        is_first[first] = True
        rank = np.cumsum(is_first, dtype=ids)                     # edge id + 1 at a first
        rank = rank[first] - 1                                       # group -> edge id
        corner_edge = np.empty(len(order), dtype=ids)
        scatter(corner_edge, order, gather(rank, group))
        del group, order, rank
        first_sorted = np.flatnonzero(is_first)
        ea, eb = a[first_sorted], indices[nxt[first_sorted]]
        del first_sorted
        edges = np.empty((len(ea), 2), dtype=INDEX)
        np.minimum(ea, eb, out=edges[:, 0])
        np.maximum(ea, eb, out=edges[:, 1])
        del ea, eb
        self.edges = edges
        self.corner_edge = corner_edge
        self.forward = forward
        self._offsets, self._ids = offsets, ids
        for arr in (self.edges, self.corner_edge, self.forward):
            arr.setflags(write=False)

    @property
    def edge_uses(self) -> np.ndarray:
        """(E,) number of corners walking each edge (recomputed by one bincount)."""
        return np.bincount(self.corner_edge, minlength=len(self.edges)).astype(self._ids)

    @property
    def next(self) -> np.ndarray:
        """(C,) the following corner of each corner in its face (recomputed: it is one
        arange, cheaper to rebuild than to keep)."""
        return next_corner(self._offsets, self._ids)
