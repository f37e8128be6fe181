"""Subdivision surfaces: Doo–Sabin and Catmull–Clark on any manifold polygon mesh.

Both refine a control mesh by local averaging; on a regular region (quads, valence 4) each
step is exactly one uniform knot-insertion round of a tensor-product B-spline surface, so
the meshes converge to that surface: biquadratic for Doo–Sabin (the surface analogue of
Chaikin's corner cutting), bicubic for Catmull–Clark. Elsewhere (an n-gon, a vertex of
valence n != 4) the limit is still smooth but special: an *extraordinary* point.

* `doo_sabin`: one new point per face corner; F-faces (one per old face), E-faces (one
  quad per interior edge), V-faces (one per interior vertex). Doo & Sabin (1978).
* `catmull_clark`: face points, edge points, moved vertices (Q + 2R + (n - 3) S) / n;
  every face becomes quads. Catmull & Clark (1978); boundaries with the crease rules of
  Hoppe et al. (1994): boundary edges follow the cubic B-spline curve rules, a vertex on a
  single face is a corner and stays put.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_int, check_output_size
from ._adjacency import Adjacency, corners, edge_corners, face_centroids, vertex_rings
from ._faces import INDEX, prev_corner
from .core import Mesh, check_mesh
from .primitives import grid

__all__ = ["doo_sabin", "catmull_clark", "valences", "extraordinary_vertices",
           "extraordinary_faces", "DOO_SABIN_RULES", "subdivide_net", "greville_knots"]

DOO_SABIN_RULES = ("average", "doo-sabin", "notes")


def _check(mesh: Any, levels: Any) -> Any:
    check_mesh(mesh)
    return as_int(levels, "levels", minimum=0)


# --------------------------------------------------------------------------- Catmull–Clark
def _catmull_clark_step(mesh: Mesh) -> Mesh:
    """One step, all array arithmetic: face points by bincount over the CSR corners, edge
    points from the edge table, vertex points by bincount, quads by index arithmetic."""
    adj = Adjacency(mesh)
    p = mesh.vertices
    n_v, dim = p.shape
    e = mesh.edges
    n_e = len(e)
    fp = face_centroids(mesh)                                     # face points
    mid = 0.5 * (p[e[:, 0]] + p[e[:, 1]])
    ef = adj.edge_faces
    ep = fp[ef[:, 0]]
    ep += fp[ef[:, 1]]                                           # (f1 + f2), -1 on a boundary
    ep *= 0.25
    ep += 0.5 * mid
    border = np.flatnonzero(adj.boundary_edge)
    ep[border] = mid[border]                                      # boundary: the midpoint

    cv, cf = mesh.face_indices, adj.corner_face
    n_faces = adj.corner_count
    n = adj.valence.astype(float)
    ends = e.reshape(-1)
    q = np.empty((n_v, dim))
    r = np.empty((n_v, dim))
    at_corner = fp[cf].T.copy()                                  # (dim, C) face points
    for d in range(dim):
        q[:, d] = np.bincount(cv, at_corner[d], minlength=n_v)
        r[:, d] = np.bincount(ends, np.repeat(mid[:, d], 2), minlength=n_v)
    del at_corner
    with np.errstate(invalid="ignore", divide="ignore"):
        q /= np.maximum(n_faces, 1)[:, None]
        r /= np.maximum(n, 1)[:, None]
        vp = (q + 2 * r + (n - 3)[:, None] * p) / n[:, None]     # interior rule

    be = e[adj.boundary_edge]
    if len(be):
        count = np.bincount(be.reshape(-1), minlength=n_v)
        bad = np.flatnonzero(adj.boundary_vertex & (count != 2))
        if len(bad):
            raise ValueError(f"mesh is not manifold at boundary vertex {bad[0]} "
                             f"({count[bad[0]]} boundary edges)")
        nb = np.empty((n_v, dim))
        for d in range(dim):
            nb[:, d] = (np.bincount(be[:, 0], p[be[:, 1], d], minlength=n_v)
                        + np.bincount(be[:, 1], p[be[:, 0], d], minlength=n_v))
        bv = adj.boundary_vertex
        vp[bv] = (nb[bv] + 6 * p[bv]) / 8                          # crease: (a + 6S + b)/8
        corner = bv & (n_faces == 1)
        vp[corner] = p[corner]
    unused = np.flatnonzero(n_faces == 0)
    vp[unused] = p[unused]                                        # unused vertices stay

    # face (v_0..v_{k-1}) -> quads (v_i, e_i, f, e_{i-1}): one quad per corner
    prev = prev_corner(mesh.face_offsets)
    quads = np.empty((len(cv), 4), dtype=INDEX)
    quads[:, 0] = cv
    quads[:, 1] = n_v + adj.corner_edge
    quads[:, 2] = n_v + n_e + cf
    quads[:, 3] = n_v + adj.corner_edge[prev]
    return Mesh._trusted(np.concatenate([vp, ep, fp]), dense=quads)


def catmull_clark(mesh: Mesh, levels: int = 1) -> Mesh:
    """``levels`` Catmull–Clark steps. Per step, with V, E, F the old counts:

    * face point  f = centroid of the face;
    * edge point  e = (a + b + f_1 + f_2) / 4 for an interior edge ab between faces 1, 2,
      the midpoint (a + b) / 2 on the boundary;
    * vertex      S' = (Q + 2R + (n - 3) S) / n for an interior vertex of valence n, with Q
      the average of its face points and R of its edge midpoints; (a + 6S + b) / 8 on the
      boundary (a, b its boundary neighbours); unchanged on a corner (a single face).

    New vertices: V moved old ones, E edge points (``mesh.edges`` order), F face points.
    Face (v_0..v_{k-1}) becomes the quads (v_i, e_i, f, e_{i-1}), e_i on edge v_i v_{i+1}.
    A closed mesh goes from (V, E, F) to (V + E + F, 2E + sum|f|, sum|f|).

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).
    levels : int
        Number of steps.

    Returns
    -------
    Mesh
        A quad mesh (after one step) with the same V - E + F.

    Raises
    ------
    ValueError
        If the mesh is not manifold at a boundary vertex, or ``levels`` would produce more
        faces than fit in memory.

    Examples
    --------
    >>> import splinelab as sl
    >>> catmull_clark(sl.mesh.cube())              # (8 + 12 + 6, 2·12 + 24, 4·6)
    <Mesh V=26 E=48 F=24>

    >>> m = sl.mesh.catmull_clark(sl.mesh.cube(), 2)
    >>> m.n_vertices, m.n_faces, m.euler_characteristic()
    (98, 96, 2)
    """
    levels = _check(mesh, levels)
    if levels:
        # the first step makes sum|f| quads, every later one multiplies the count by 4
        corners_ = mesh.n_corners
        check_output_size((corners_, 4, levels - 1), "levels", "faces")
    for _ in range(levels):
        mesh = _catmull_clark_step(mesh)
    return mesh


# --------------------------------------------------------------------------- Doo–Sabin
def _doo_sabin_weights(n: int) -> np.ndarray:
    """Doo & Sabin's (1978) corner weights for an n-gon: a_0 = 1/4 + 5/(4n),
    a_k = (3 + 2 cos(2 pi k / n)) / (4n); on a quad (9, 3, 1, 3)/16 = Chaikin ⊗ Chaikin."""
    k = np.arange(n)
    w = (3 + 2 * np.cos(2 * np.pi * k / n)) / (4 * n)
    w[0] = 0.25 + 5 / (4 * n)
    return w


def _doo_sabin_points(mesh: Mesh, rule: str) -> np.ndarray:
    p = mesh.vertices
    cv, cf, cprev, cnext = corners(mesh)
    fc = face_centroids(mesh)
    if rule == "notes":            # midpoint of the vertex and its face's centroid
        return 0.5 * (p[cv] + fc[cf])
    if rule == "average":          # centroid of vertex, both edge midpoints, face centroid
        return 0.5 * p[cv] + 0.125 * (p[cprev] + p[cnext]) + 0.25 * fc[cf]
    out = np.empty((len(cv), p.shape[1]))
    sizes = mesh.face_sizes
    off = mesh.face_offsets
    for n in np.unique(sizes):     # one weight matrix per face size
        fs = np.flatnonzero(sizes == n)
        w = _doo_sabin_weights(int(n))
        idx = np.arange(n)
        mat = w[(idx[None, :] - idx[:, None]) % n]               # row i: weights around corner i
        cols = off[fs][:, None] + idx[None, :]                   # (k, n) corner ids
        out[cols] = np.einsum("ij,kjd->kid", mat, p[cv[cols]])
    return out


def _doo_sabin_step(mesh: Mesh, rule: str) -> Mesh:
    """New point c = corner c (CSR order). F-faces are the old faces' corner ranges; the
    E-face of interior edge ab, with f the face walking a -> b and g the other, is
    (g at a, g at b, f at b, f at a); V-faces are the corner rings of interior vertices."""
    adj = Adjacency(mesh)
    c = np.arange(mesh.n_corners, dtype=INDEX)
    nxt = mesh.edge_table.next
    two = np.flatnonzero(adj.n_edge_faces == 2)
    first, last = edge_corners(adj.corner_edge, len(adj.n_edge_faces))
    c0, c1 = first[two], last[two]                               # corners leaving each edge
    fwd = mesh.edge_table.forward
    # f: the corner walking a -> b (a the smaller vertex) starts at a; g's corner starts at b
    f_at_a = np.where(fwd[c0], c0, c1)
    g_at_b = np.where(fwd[c0], c1, c0)
    f_at_b, g_at_a = nxt[f_at_a], nxt[g_at_b]
    e_faces = np.stack([g_at_a, g_at_b, f_at_b, f_at_a], axis=1)
    inner, ring_off, ring = vertex_rings(mesh, adj)
    sizes = np.concatenate([mesh.face_sizes, np.full(len(two), 4, dtype=INDEX),
                            np.diff(ring_off)])
    offsets = np.zeros(len(sizes) + 1, dtype=INDEX)
    np.cumsum(sizes, out=offsets[1:])
    flat = np.concatenate([c, e_faces.reshape(-1), ring])
    return Mesh._trusted(_doo_sabin_points(mesh, rule), offsets, flat)


def doo_sabin(mesh: Mesh, levels: int = 1, *, rule: str = "average") -> Mesh:
    """``levels`` Doo–Sabin steps. Per step, one new point per face corner (face by face,
    corner by corner), then the faces: F-faces (the new points of each old face), E-faces
    (the quad of the four points at an interior edge's ends) and V-faces (the points around
    an interior vertex, counter-clockwise). Boundary edges and vertices get no E-/V-face.

    ``rule`` says where the new point of vertex v in face f goes:

    * ``"average"``: the average of v, the midpoints of f's two edges at v, and f's centroid.
      On a quad this is (9 v + 3 a + 3 b + d) / 16, the tensor product of Chaikin's
      (3/4, 1/4): the biquadratic B-spline refinement.
    * ``"doo-sabin"``: Doo & Sabin's eigen-analysed weights (the same on quads).
    * ``"notes"``: the midpoint of v and the centroid, as [UCT] words it. On a quad that
      is (5 v + a + b + d) / 8, not a tensor-product rule: it does *not* converge to the
      quadratic B-spline surface (lesson 19 measures the gap).

    A closed mesh goes from (V, E, F) to (sum|f|, 2 sum|f|, F + E + V) = (2E, 4E, F + E + V).

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).
    levels : int
        Number of steps.
    rule : {"average", "doo-sabin", "notes"}
        Where the new corner points go (above).

    Returns
    -------
    Mesh
        The refined mesh.

    Raises
    ------
    ValueError
        If ``rule`` is unknown.

    Examples
    --------
    Cube: (8, 12, 6) goes to (2·12, 4·12, 6 + 12 + 8) = (24, 48, 26).

    >>> from splinelab.mesh import cube
    >>> doo_sabin(cube())
    <Mesh V=24 E=48 F=26>
    """
    if rule not in DOO_SABIN_RULES:
        raise ValueError(f"rule must be one of {DOO_SABIN_RULES}, got {rule!r}")
    levels = _check(mesh, levels)
    if levels:
        # one point per corner, and each step about quadruples the corners
        corners_ = mesh.n_corners
        check_output_size((corners_, 4, levels - 1), "levels", "vertices")
    for _ in range(levels):
        mesh = _doo_sabin_step(mesh, rule)
    return mesh


# --------------------------------------------------------------------------- irregularity
def valences(mesh: Mesh) -> np.ndarray:
    """(V,) number of edges at each vertex.

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).

    Returns
    -------
    ndarray of int, shape (V,)
        The valence of each vertex.

    Examples
    --------
    >>> from splinelab.mesh import pyramid
    >>> valences(pyramid()).tolist()          # base corners, then the apex
    [3, 3, 3, 3, 4]
    """
    _check(mesh, 0)
    return np.bincount(mesh.edges.reshape(-1), minlength=mesh.n_vertices)


def extraordinary_vertices(mesh: Mesh) -> np.ndarray:
    """Indices of the extraordinary vertices of a quad-mesh scheme: interior vertices whose
    valence is not 4, boundary vertices whose valence is not 3 (corners, on a single face,
    count as regular).

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).

    Returns
    -------
    ndarray of int
        The vertex indices, increasing.

    Examples
    --------
    Every cube vertex has valence 3; one Catmull–Clark step adds only regular vertices.

    >>> from splinelab.mesh import cube
    >>> extraordinary_vertices(cube()).tolist()
    [0, 1, 2, 3, 4, 5, 6, 7]
    >>> extraordinary_vertices(catmull_clark(cube())).tolist()
    [0, 1, 2, 3, 4, 5, 6, 7]
    """
    adj = Adjacency(_as_checked(mesh))
    n_faces = np.bincount(mesh.face_indices, minlength=mesh.n_vertices)
    interior = ~adj.boundary_vertex & (adj.valence != 4)
    boundary = adj.boundary_vertex & (adj.valence != 3) & (n_faces != 1)
    return np.flatnonzero(interior | boundary)


def extraordinary_faces(mesh: Mesh) -> np.ndarray:
    """Indices of faces that are not quads (Doo–Sabin keeps them as extraordinary faces).

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).

    Returns
    -------
    ndarray of int
        The face indices, increasing.

    Examples
    --------
    >>> from splinelab.mesh import pyramid
    >>> extraordinary_faces(pyramid()).tolist()   # the four triangles
    [1, 2, 3, 4]
    """
    _check(mesh, 0)
    return np.flatnonzero(mesh.face_sizes != 4).astype(np.int64)


def _as_checked(mesh: Any) -> Any:
    _check(mesh, 0)
    return mesh


# --------------------------------------------------------------------------- regular grids
def subdivide_net(net: ArrayLike, levels: int = 1, scheme: str = "catmull-clark", *,
                  rule: str = "average") -> Any:
    """Subdivide the quad grid of a control net (n_u, n_v, dim) and read the result back as
    a net: returns (refined net, u, v), u and v the grid parameters the refined rows and
    columns stand for, with the original net's point (i, j) at (u, v) = (i, j).

    The parameters are tracked by subdividing two extra coordinates (i, j) along with the
    points: both schemes reproduce linear functions on a regular grid, so those coordinates
    stay a uniform grid (Catmull–Clark: spacing 2^-k from 0; Doo–Sabin: spacing 2^-k from
    2^-k / 2 - 1/2 + ... , i.e. the corner points at v ± 1/4 after one step).

    Parameters
    ----------
    net : array_like, shape (n_u, n_v, dim)
        The control net.
    levels : int
        Number of subdivision steps.
    scheme : {"catmull-clark", "doo-sabin"}
        The subdivision scheme.
    rule : str
        The Doo–Sabin rule (see `doo_sabin`).

    Returns
    -------
    net : ndarray, shape (m_u, m_v, dim)
        The refined net.
    u, v : ndarray
        The grid parameters of its rows and columns.

    Raises
    ------
    ValueError
        If ``net`` is not (n_u, n_v, dim) or ``scheme`` is unknown.

    Examples
    --------
    A 3 x 3 net (2 x 2 quads): Catmull–Clark keeps the points at the integers and adds the
    halves; Doo–Sabin puts 2 points inside each quad, at 1/4 from its sides.

    >>> import numpy as np
    >>> u, v = np.meshgrid(np.arange(3.0), np.arange(3.0), indexing="ij")
    >>> net = np.stack([u, v, 0 * u], axis=-1)
    >>> fine, fu, fv = subdivide_net(net)
    >>> fine.shape, fu.tolist()
    ((5, 5, 3), [0.0, 0.5, 1.0, 1.5, 2.0])
    >>> fine, fu, fv = subdivide_net(net, scheme="doo-sabin")
    >>> fine.shape, fu.tolist()
    ((4, 4, 3), [0.25, 0.75, 1.25, 1.75])
    """
    arr = np.asarray(net, dtype=float)
    if arr.ndim != 3:
        raise ValueError(f"net must have shape (n_u, n_v, dim), got shape {arr.shape}")
    n_u, n_v, dim = arr.shape
    i, j = np.meshgrid(np.arange(n_u, dtype=float), np.arange(n_v, dtype=float), indexing="ij")
    mesh = grid(np.concatenate([arr, i[..., None], j[..., None]], axis=-1))
    if scheme == "catmull-clark":
        out = catmull_clark(mesh, levels)
    elif scheme == "doo-sabin":
        out = doo_sabin(mesh, levels, rule=rule)
    else:
        raise ValueError(f"scheme must be 'catmull-clark' or 'doo-sabin', got {scheme!r}")
    h = 0.5 ** as_int(levels, "levels", minimum=0)
    uv = out.vertices[:, dim:]
    lo = uv.min(axis=0)
    k = np.rint((uv - lo) / h).astype(np.int64)
    shape = tuple(k.max(axis=0) + 1)
    if shape[0] * shape[1] != out.n_vertices:
        raise ValueError("the subdivided grid is not a regular grid")  # pragma: no cover
    refined = np.empty(shape + (dim,))
    refined[k[:, 0], k[:, 1]] = out.vertices[:, :dim]
    return refined, lo[0] + h * np.arange(shape[0]), lo[1] + h * np.arange(shape[1])


def greville_knots(params: ArrayLike, degree: int) -> np.ndarray:
    """Uniform knots t_j = p_0 + (j - (degree + 1)/2) h (j = 0..n + degree) whose Greville
    abscissae (t_{i+1} + ... + t_{i+degree}) / degree are the uniform parameters p_i =
    p_0 + i h: the knot vector under which a subdivided net is a B-spline control net.

    Parameters
    ----------
    params : array_like, shape (n,)
        Uniform parameters p_0, ..., p_{n-1} (spacing h), one per control point.
    degree : int
        The B-spline degree.

    Returns
    -------
    ndarray, shape (n + degree + 1,)
        The knots t_0, ..., t_{n+degree}, as a B-spline with n control points needs.

    Examples
    --------
    For p = 0, 1, 2, 3 and degree 3: t_j = j - 2 (8 knots); the Greville abscissae are
    (-1 + 0 + 1)/3 = 0, ..., (2 + 3 + 4)/3 = 3.

    >>> greville_knots([0.0, 1.0, 2.0, 3.0], 3).tolist()
    [-2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    """
    p = np.asarray(params, dtype=float)
    d = as_int(degree, "degree", minimum=1)
    h = p[1] - p[0]
    return p[0] + (np.arange(len(p) + d + 1) - (d + 1) / 2) * h
