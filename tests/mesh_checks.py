"""Independent checks of mesh topology and orientation, shared by the mesh tests.

They read only ``mesh.faces``/``mesh.vertices`` and count directed edges directly, so they
do not reuse the code under test.
"""

from collections import Counter

import numpy as np


def directed_edges(mesh):
    return Counter((f[i], f[(i + 1) % len(f)]) for f in mesh.faces for i in range(len(f)))


def consistently_oriented(mesh) -> bool:
    """No directed edge is walked twice (two faces on an edge walk it opposite ways)."""
    return max(directed_edges(mesh).values()) == 1


def closed(mesh) -> bool:
    """Every directed edge has its reverse: each edge lies on exactly two faces."""
    d = directed_edges(mesh)
    return all(d.get((b, a), 0) == 1 for a, b in d)


def all_quads(mesh) -> bool:
    return all(len(f) == 4 for f in mesh.faces)


def volume(mesh) -> float:
    """Signed volume from tetrahedra to the vertex centroid (not the library's fan formula)."""
    p = mesh.vertices
    c = p.mean(axis=0)
    total = 0.0
    for f in mesh.faces:
        q = p[list(f)] - c
        for i in range(1, len(f) - 1):
            total += np.linalg.det(np.array([q[0], q[i], q[i + 1]])) / 6
    return total


def outward(mesh) -> bool:
    """Each face's corner-cross-product normal points away from the vertex centroid (for
    star-shaped solids around it)."""
    p = mesh.vertices
    c = p.mean(axis=0)
    for f in mesh.faces:
        q = p[list(f)]
        n = sum(np.cross(q[i] - q[0], q[i + 1] - q[0]) for i in range(1, len(f) - 1))
        if np.dot(n, q.mean(axis=0) - c) <= 0:
            return False
    return True
