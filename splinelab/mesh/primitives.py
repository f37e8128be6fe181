"""Mesh primitives: the predefined meshes a modeling environment starts from.

[MESH] lists cubes, pyramids, cylinders, spheres and 2D primitives (squares, triangles,
disks). Every primitive here is a 3-D `Mesh` whose faces run counter-clockwise seen from
outside (the flat ones face +z); the solids are closed, so V - E + F = 2.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_count, as_int, as_point, as_real, check_output_size
from .core import Mesh
from .modeling import split_triangles

__all__ = ["triangle", "square", "disk", "cube", "pyramid", "cylinder", "uv_sphere",
           "icosphere", "grid"]


def _placed(vertices: Any, center: Any, scale: Any = 1.0) -> Any:
    c = as_point(center, "center", dim=3)
    return np.asarray(vertices, dtype=float) * scale + c


def _ring(n: int, radius: float, z: float = 0.0) -> np.ndarray:
    a = 2 * np.pi * np.arange(n) / n
    return np.column_stack([radius * np.cos(a), radius * np.sin(a), np.full(n, z)])


def triangle(size: float = 1.0, *, center: ArrayLike = (0.0, 0.0, 0.0)) -> Mesh:
    """The equilateral triangle of side ``size`` in the plane z = 0, centred, facing +z.

    Parameters
    ----------
    size : float
        Side length.
    center : array_like, shape (3,)
        Where the centre goes.

    Returns
    -------
    Mesh
        3 vertices, 3 edges, 1 face.

    Examples
    --------
    >>> m = triangle()
    >>> m, m.euler_characteristic()
    (<Mesh V=3 E=3 F=1>, 1)
    """
    s = as_real(size, "size", positive=True)
    return Mesh(_placed(_ring(3, s / np.sqrt(3)), center), [(0, 1, 2)])


def square(size: float = 1.0, *, center: ArrayLike = (0.0, 0.0, 0.0)) -> Mesh:
    """The axis-aligned square of side ``size`` in z = 0, one quad facing +z.

    Parameters
    ----------
    size : float
        Side length.
    center : array_like, shape (3,)
        Where the centre goes.

    Returns
    -------
    Mesh
        4 vertices, 4 edges, 1 quad.

    Examples
    --------
    >>> m = square()
    >>> m, m.vertices[0].tolist()
    (<Mesh V=4 E=4 F=1>, [-0.5, -0.5, 0.0])
    """
    s = as_real(size, "size", positive=True)
    v = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]) * 0.5
    return Mesh(_placed(v, center, s), [(0, 1, 2, 3)])


def disk(n: int = 16, radius: float = 1.0, *, center: ArrayLike = (0.0, 0.0, 0.0)) -> Mesh:
    """A disk in z = 0: a centre vertex (index 0) and ``n`` rim vertices, ``n`` triangles.

    Parameters
    ----------
    n : int
        Number of rim vertices (and triangles).
    radius : float
        Rim radius.
    center : array_like, shape (3,)
        Where the centre goes.

    Returns
    -------
    Mesh
        V = n + 1, E = 2n (n spokes, n rim edges), F = n: V - E + F = 1.

    Examples
    --------
    >>> m = disk(6)
    >>> m, m.euler_characteristic()
    (<Mesh V=7 E=12 F=6>, 1)
    """
    n = as_count(n, "n", minimum=3)
    r = as_real(radius, "radius", positive=True)
    v = np.vstack([np.zeros((1, 3)), _ring(n, r)])
    i = np.arange(n)
    faces = np.stack([np.zeros(n, dtype=int), 1 + i, 1 + (i + 1) % n], axis=1)
    return Mesh(_placed(v, center), faces)


def cube(size: float = 2.0, *, center: ArrayLike = (0.0, 0.0, 0.0)) -> Mesh:
    """The axis-aligned cube of edge ``size`` (default [-1, 1]^3): 8 vertices, 6 quads.

    Vertex i has coordinates (±, ±, ±) from the bits of i: x from bit 0, y bit 1, z bit 2.

    Parameters
    ----------
    size : float
        Edge length.
    center : array_like, shape (3,)
        Where the centre goes.

    Returns
    -------
    Mesh
        V - E + F = 8 - 12 + 6 = 2 (a sphere).

    Examples
    --------
    >>> m = cube()
    >>> m, m.euler_characteristic(), m.vertices[7].tolist()
    (<Mesh V=8 E=12 F=6>, 2, [1.0, 1.0, 1.0])
    """
    s = as_real(size, "size", positive=True)
    bits = np.arange(8)
    v = np.column_stack([bits & 1, (bits >> 1) & 1, (bits >> 2) & 1]) - 0.5
    faces = [(0, 2, 3, 1), (4, 5, 7, 6),   # z = -, z = +
             (0, 1, 5, 4), (2, 6, 7, 3),   # y = -, y = +
             (0, 4, 6, 2), (1, 3, 7, 5)]   # x = -, x = +
    return Mesh(_placed(v, center, s), faces)


def pyramid(size: float = 2.0, height: float = 1.0, *, center: ArrayLike = (0.0, 0.0, 0.0)) -> Mesh:
    """A square pyramid: base of edge ``size`` in z = 0 (facing -z), apex at height ``height``.

    Parameters
    ----------
    size : float
        Edge of the square base.
    height : float
        Height of the apex above the base.
    center : array_like, shape (3,)
        Where the centre goes.

    Returns
    -------
    Mesh
        One quad and four triangles: 5 - 8 + 5 = 2.

    Examples
    --------
    >>> m = pyramid()
    >>> m, m.face_sizes.tolist()
    (<Mesh V=5 E=8 F=5>, [4, 3, 3, 3, 3])
    """
    s = as_real(size, "size", positive=True)
    h = as_real(height, "height", positive=True)
    base = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]) * 0.5 * s
    v = np.vstack([base, [[0.0, 0.0, h]]])
    faces = [(0, 3, 2, 1)] + [(i, (i + 1) % 4, 4) for i in range(4)]
    return Mesh(_placed(v, center), faces)


def cylinder(n: int = 16, capped: bool = True, *, radius: float = 1.0, height: float = 2.0,
             center: ArrayLike = (0.0, 0.0, 0.0)) -> Mesh:
    """A prism around the z axis: ``n`` rim vertices at z = ±height/2 (bottom first), ``n``
    side quads and, when ``capped``, an n-gon at each end. Uncapped it is an open tube.

    Parameters
    ----------
    n : int
        Number of vertices around each rim.
    capped : bool
        Close the ends with n-gons.
    radius, height : float
        Radius and length of the prism.
    center : array_like, shape (3,)
        Where the centre goes.

    Returns
    -------
    Mesh
        V = 2n, E = 3n, F = n + 2 (capped, V - E + F = 2) or n (a tube, 0).

    Examples
    --------
    >>> cylinder(6), cylinder(6, capped=False).euler_characteristic()
    (<Mesh V=12 E=18 F=8>, 0)
    """
    n = as_count(n, "n", minimum=3)
    r = as_real(radius, "radius", positive=True)
    h = as_real(height, "height", positive=True)
    v = np.vstack([_ring(n, r, -h / 2), _ring(n, r, h / 2)])
    i = np.arange(n)
    sides = np.stack([i, (i + 1) % n, n + (i + 1) % n, n + i], axis=1)
    if not capped:
        return Mesh(_placed(v, center), sides)
    caps = np.concatenate([np.arange(n - 1, -1, -1), np.arange(n, 2 * n)])
    offsets = np.concatenate([np.arange(0, 4 * n + 1, 4), [5 * n, 6 * n]])
    return Mesh.from_csr(_placed(v, center), offsets,
                         np.concatenate([sides.reshape(-1), caps]))


def uv_sphere(n_u: int = 16, n_v: int = 8, radius: float = 1.0, *,
              center: ArrayLike = (0.0, 0.0, 0.0)) -> Mesh:
    """Sphere from ``n_u`` meridians and ``n_v`` latitude bands: poles (index 0 south, 1
    north), ``n_v - 1`` rings of ``n_u`` vertices, triangle fans at the poles, quads between.

    Parameters
    ----------
    n_u : int
        Number of meridians.
    n_v : int
        Number of latitude bands.
    radius : float
        Sphere radius.
    center : array_like, shape (3,)
        Where the centre goes.

    Returns
    -------
    Mesh
        V = 2 + n_u (n_v - 1), F = n_u n_v, E = n_u (2 n_v - 1): V - E + F = 2.

    Examples
    --------
    With 8 meridians and 4 bands: V = 2 + 8·3 = 26, F = 32, E = 56.

    >>> uv_sphere(8, 4)
    <Mesh V=26 E=56 F=32>
    """
    n_u = as_count(n_u, "n_u", minimum=3)
    n_v = as_count(n_v, "n_v", minimum=2)
    check_output_size(n_u * n_v, "n_u, n_v", "vertices")
    r = as_real(radius, "radius", positive=True)
    phi = np.pi * np.arange(1, n_v) / n_v - np.pi / 2           # latitudes, south to north
    th = 2 * np.pi * np.arange(n_u) / n_u
    ring = np.stack([np.outer(np.cos(phi), np.cos(th)), np.outer(np.cos(phi), np.sin(th)),
                     np.repeat(np.sin(phi)[:, None], n_u, axis=1)], axis=-1).reshape(-1, 3)
    v = np.vstack([[[0, 0, -1.0], [0, 0, 1.0]], ring]) * r

    def idx(j: Any, i: Any) -> Any:
        return 2 + j * n_u + i % n_u

    i = np.arange(n_u)
    south = np.stack([np.zeros(n_u, dtype=int), idx(0, i + 1), idx(0, i)], axis=1)
    north = np.stack([np.ones(n_u, dtype=int), idx(n_v - 2, i), idx(n_v - 2, i + 1)], axis=1)
    j, i2 = (a.reshape(-1) for a in np.meshgrid(np.arange(n_v - 2), i, indexing="ij"))
    quads = np.stack([idx(j, i2), idx(j, i2 + 1), idx(j + 1, i2 + 1), idx(j + 1, i2)], axis=1)
    sizes = np.concatenate([np.full(n_u, 3), np.full(len(quads), 4), np.full(n_u, 3)])
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    flat = np.concatenate([south.reshape(-1), quads.reshape(-1), north.reshape(-1)])
    return Mesh.from_csr(_placed(v, center), offsets, flat)


def _icosahedron() -> tuple[np.ndarray, list[tuple[int, int, int]]]:
    g = (1 + np.sqrt(5)) / 2
    v = np.array([[-1, g, 0], [1, g, 0], [-1, -g, 0], [1, -g, 0],
                  [0, -1, g], [0, 1, g], [0, -1, -g], [0, 1, -g],
                  [g, 0, -1], [g, 0, 1], [-g, 0, -1], [-g, 0, 1]], dtype=float)
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    return v / np.linalg.norm(v, axis=1, keepdims=True), f


def icosphere(level: int = 1, radius: float = 1.0, *, center: ArrayLike = (0.0, 0.0, 0.0)) -> Mesh:
    """Icosahedron refined ``level`` times: each triangle into four through its (shared)
    edge midpoints, pushed out to the sphere. 10·4^level + 2 vertices, 20·4^level faces.

    Parameters
    ----------
    level : int
        Number of 1-to-4 refinements of the icosahedron.
    radius : float
        Sphere radius.
    center : array_like, shape (3,)
        Where the centre goes.

    Returns
    -------
    Mesh
        A triangle mesh with every vertex at distance ``radius`` from ``center``.

    Examples
    --------
    >>> import splinelab as sl
    >>> sl.mesh.icosphere(2).n_faces
    320
    """
    level = as_int(level, "level", minimum=0)
    check_output_size((20, 4, level), "level", "faces")
    r = as_real(radius, "radius", positive=True)
    v, f = _icosahedron()
    mesh = Mesh(v, f)
    for _ in range(level):
        mesh = split_triangles(mesh)
        mesh = Mesh._trusted(mesh.vertices / np.linalg.norm(mesh.vertices, axis=1,
                                                            keepdims=True),
                             dense=mesh.face_array)
    return Mesh._trusted(_placed(mesh.vertices, center, r), dense=mesh.face_array)


def grid(points: ArrayLike) -> Mesh:
    """The quad mesh of a control net (n_u, n_v, dim): vertex (i, j) has index i·n_v + j, and
    face (i, j) is (i,j), (i+1,j), (i+1,j+1), (i,j+1): counter-clockwise when u runs along x
    and v along y. For the nets of `splinelab.surfaces.BSplinePatch`.

    Parameters
    ----------
    points : array_like, shape (n_u, n_v, dim)
        The control net.

    Returns
    -------
    Mesh
        n_u n_v vertices and (n_u - 1)(n_v - 1) quads.

    Raises
    ------
    ValueError
        If ``points`` is not (n_u, n_v, dim) with n_u, n_v >= 2.

    Examples
    --------
    A 3 x 4 net: 12 vertices, 2·3 = 6 quads, 3·3 + 2·4 = 17 edges.

    >>> import numpy as np
    >>> u, v = np.meshgrid(np.arange(3.0), np.arange(4.0), indexing="ij")
    >>> m = grid(np.stack([u, v, 0 * u], axis=-1))
    >>> m, m.faces[0]
    (<Mesh V=12 E=17 F=6>, (0, 4, 5, 1))
    """
    net = np.asarray(points, dtype=float)
    if net.ndim != 3 or net.shape[0] < 2 or net.shape[1] < 2:
        raise ValueError(f"points must have shape (n_u, n_v, dim) with n_u, n_v >= 2, "
                         f"got shape {net.shape}")
    n_u, n_v, _ = net.shape
    i, j = np.meshgrid(np.arange(n_u - 1), np.arange(n_v - 1), indexing="ij")
    k = (i * n_v + j).reshape(-1)
    faces = np.column_stack([k, k + n_v, k + n_v + 1, k + 1])
    return Mesh(net.reshape(n_u * n_v, -1), faces)
