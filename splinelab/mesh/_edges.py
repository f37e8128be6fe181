"""The edge table of a face-vertex mesh, built by sorting integer edge keys.

Every corner c of face f starts the directed edge (a, b) = (indices[c], indices[next(c)]).
Its undirected key is min(a, b)·V + max(a, b); sorting the C keys once groups the corners
of each edge (a stable-free sort plus a minimum per group recovers the first corner), which
replaces the dictionary walk of a textbook implementation by O(C log C) array work (the
sorted-key edge table of Botsch et al., "Polygon Mesh Processing", 2010, §2.2).

Edges are numbered by first appearance: edge 0 is the edge of corner 0, the next new edge
is the first corner whose key was not seen before, and so on.
"""

from __future__ import annotations

import numpy as np

from ._faces import INDEX, next_corner


class EdgeTable:
    """``edges`` (E, 2) with a < b in first-appearance order, ``corner_edge`` (C,) the edge
    of each corner's outgoing edge, ``forward`` (C,) whether that corner walks its edge from
    the smaller to the larger vertex, ``edge_uses`` (E,) how many corners walk each edge."""

    __slots__ = ("edges", "corner_edge", "forward", "edge_uses", "next")

    def __init__(self, offsets: np.ndarray, indices: np.ndarray, n_vertices: int):
        nxt = next_corner(offsets)
        a = indices
        b = indices[nxt]
        forward = a < b
        lo = np.minimum(a, b)
        key = np.maximum(a, b)
        key += lo * np.int64(max(n_vertices, 1))
        order = np.argsort(key)
        sk = key[order]
        del key
        start = np.empty(len(sk), dtype=bool)
        if len(sk):
            start[0] = True
            np.not_equal(sk[1:], sk[:-1], out=start[1:])
        del sk
        starts = np.flatnonzero(start)
        group = np.cumsum(start, dtype=INDEX)
        group -= 1                                                   # sorted group per slot
        del start
        first = np.minimum.reduceat(order, starts) if len(starts) else starts
        is_first = np.zeros(len(order), dtype=bool)                 # first corner of an edge
        is_first[first] = True
        rank = np.cumsum(is_first, dtype=INDEX)                     # edge id + 1 at a first
        rank = rank[first] - 1                                       # group -> edge id
        corner_edge = np.empty(len(order), dtype=INDEX)
        corner_edge[order] = rank[group]
        del group, order, rank
        first_sorted = np.flatnonzero(is_first)
        hi = np.maximum(a[first_sorted], b[first_sorted])
        self.edges = np.stack([lo[first_sorted], hi], axis=1)
        self.corner_edge = corner_edge
        self.forward = forward
        self.edge_uses = np.bincount(corner_edge, minlength=len(starts)).astype(INDEX)
        self.next = nxt
        for arr in (self.edges, self.corner_edge, self.forward, self.edge_uses, self.next):
            arr.setflags(write=False)
