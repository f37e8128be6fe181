"""Example meshes: the box-cylinder of [MESH], and torus grids for measuring large meshes.

The box-cylinder (DTU slides, figures of the vertex-vertex and winged-edge meshes) is a
four-sided box whose caps are fans: vertices 0-3 are the top square, 4-7 the bottom square,
8 and 9 the top and bottom centres. [MESH] says 8 and 9 "have four connected vertices
rather than five": so every other vertex has five neighbours, which happens exactly when
each side square is cut into two triangles by a diagonal and all four diagonals turn the
same way (top vertex i joins bottom vertex i-1). Hence V = 10, E = 24, F = 16 triangles,
V - E + F = 2 (a sphere).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validate import as_count, check_output_size
from .core import Mesh

__all__ = ["box_cylinder", "torus_grid"]


def box_cylinder() -> Mesh:
    """The box-cylinder of [MESH]: 10 vertices, 24 edges, 16 outward-oriented triangles.

    Returns
    -------
    Mesh
        A closed triangle mesh of genus 0: 10 - 24 + 16 = 2.

    Examples
    --------
    >>> m = box_cylinder()
    >>> m, m.euler_characteristic()
    (<Mesh V=10 E=24 F=16>, 2)
    """
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
    top = np.column_stack([square, np.ones(4)])
    bottom = np.column_stack([square, np.zeros(4)])
    verts = np.vstack([top, bottom, [[0.5, 0.5, 1.0], [0.5, 0.5, 0.0]]])
    faces = []
    for i in range(4):
        j = (i + 1) % 4
        faces += [(4 + i, 4 + j, j), (4 + i, j, i)]       # side i, cut by diagonal 4+i .. j
    faces += [(8, i, (i + 1) % 4) for i in range(4)]        # top fan, normal +z
    faces += [(9, 4 + (i + 1) % 4, 4 + i) for i in range(4)]  # bottom fan, normal -z
    return Mesh(verts, faces)


def torus_grid(n_u: int = 8, n_v: int = 6, *, triangles: bool = False, radii: Any = (2.0,
               0.75)) -> Any:
    """A closed torus (genus 1) as an n_u x n_v grid of quads (or 2 triangles each):
    V = n_u n_v, E = 2V (quads) or 3V (triangles), F = V or 2V, so V - E + F = 0.

    Parameters
    ----------
    n_u, n_v : int
        Grid size around the tube's axis and around the tube.
    triangles : bool
        Split each quad into two triangles.
    radii : tuple of float
        (R, r): distance of the tube's centre from the axis, and tube radius.

    Returns
    -------
    Mesh
        The torus.

    Examples
    --------
    >>> torus_grid(), torus_grid(triangles=True).euler_characteristic()
    (<Mesh V=48 E=96 F=48>, 0)
    """
    n_u, n_v = as_count(n_u, "n_u", minimum=3), as_count(n_v, "n_v", minimum=3)
    check_output_size(n_u * n_v, "n_u, n_v", "vertices")
    big, small = (float(r) for r in radii)
    u = 2 * np.pi * np.arange(n_u) / n_u
    v = 2 * np.pi * np.arange(n_v) / n_v
    uu, vv = np.meshgrid(u, v, indexing="ij")
    ring = big + small * np.cos(vv)
    verts = np.stack([ring * np.cos(uu), ring * np.sin(uu), small * np.sin(vv)], -1)

    i, j = (a.reshape(-1) for a in np.meshgrid(np.arange(n_u), np.arange(n_v), indexing="ij"))

    def idx(i: Any, j: Any) -> Any:
        return (i % n_u) * n_v + (j % n_v)

    q = np.stack([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)], axis=1)
    faces = np.stack([q[:, [0, 1, 2]], q[:, [0, 2, 3]]], axis=1).reshape(-1, 3) \
        if triangles else q
    return Mesh(verts.reshape(-1, 3), faces)
