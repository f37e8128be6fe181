"""Modeling tools on the face-vertex `Mesh` (the "elements of mesh modeling" of [MESH]).

* Box modeling: `subdivide` (a face into one quad per corner through its centre and edge
  midpoints: a square into four squares) and `extrude` (a face or a face group moved along
  its normal, joined to the rest by side quads).
* Extrusion modeling: `extrude_outline` turns a 2-D outline, a polyline or a sampled
  `Curve` into a prism (walls plus two caps).
* Mirror modeling: `mirror` reflects a half model across a plane, reverses the mirrored
  faces (a reflection flips orientation) and welds the seam on the plane.
* Split and merge: `split_edge`, `collapse_edge`.

All work on the face-vertex `Mesh` directly and return new meshes; orientation (faces
counter-clockwise seen from outside) is preserved. `face_areas_vectors`, `signed_volume`
and `split_triangles` are the small geometric helpers they share with the primitives.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_count, as_int, as_point, as_points, as_real
from ..curves.base import Curve
from ..geometry import cross
from ._adjacency import Adjacency, face_centroids
from ._faces import corner_faces
from ._link import check_link_condition
from .core import Mesh, check_mesh, edge_key, face_edges

__all__ = ["face_area_vectors", "face_normals", "signed_volume", "split_triangles",
           "subdivide", "extrude", "extrude_outline", "mirror", "split_edge", "collapse_edge"]


# --------------------------------------------------------------------------- geometry
def _require_3d(mesh: Mesh, name: str = "mesh") -> None:
    check_mesh(mesh, name)
    if mesh.vertices.shape[1] != 3:
        raise ValueError(f"{name} must be 3-D, got vertices of dimension {mesh.vertices.shape[1]}")


def _as_mesh(mesh: Any, name: str = "mesh") -> Mesh:
    check_mesh(mesh, name)
    return mesh


def face_area_vectors(mesh: Mesh) -> np.ndarray:
    """(F, 3) vector areas A_f = 1/2 sum_i p_i x p_{i+1} (Newell's method): the normal
    direction times the area, exact for planar faces and a least-squares normal otherwise.
    On a triangle this is 1/2 (p_1 - p_0) x (p_2 - p_0).

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).

    Returns
    -------
    ndarray, shape (F, 3)
        A_f; |A_f| is the area of face f.

    Examples
    --------
    >>> from splinelab.mesh import square
    >>> face_area_vectors(square(2.0)).tolist()
    [[0.0, 0.0, 4.0]]
    """
    _require_3d(mesh)
    p = mesh.vertices
    dense = mesh.face_array
    if dense is not None and dense.shape[1] == 3:
        a = p[dense[:, 0]]
        return 0.5 * cross(p[dense[:, 1]] - a, p[dense[:, 2]] - a)
    idx = mesh.face_indices
    terms = cross(p[idx], p[idx[mesh.edge_table.next]])
    owner = corner_faces(mesh.face_offsets)
    return 0.5 * np.stack([np.bincount(owner, terms[:, d], minlength=mesh.n_faces)
                           for d in range(3)], axis=1)


def face_normals(mesh: Mesh) -> np.ndarray:
    """(F, 3) unit normals (Newell); a face of zero area raises ValueError.

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).

    Returns
    -------
    ndarray, shape (F, 3)
        A_f / |A_f|.

    Raises
    ------
    ValueError
        If a face has zero area.

    Examples
    --------
    The cube's face 0, (0, 2, 3, 1), lies in z = -1 and faces outward:

    >>> from splinelab.mesh import cube
    >>> face_normals(cube())[0].tolist()
    [0.0, 0.0, -1.0]
    """
    a = face_area_vectors(mesh)
    norm = np.linalg.norm(a, axis=1)
    if np.any(norm == 0):
        raise ValueError(f"mesh has a face of zero area (face {int(np.argmin(norm))})")
    return a / norm[:, None]


def signed_volume(mesh: Mesh) -> float:
    """Enclosed volume by the divergence theorem, V = 1/6 sum det(a, b, c) over the fan
    triangles: positive for a closed mesh whose faces are counter-clockwise seen from outside.

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).

    Returns
    -------
    float
        The signed volume (negative when the faces are oriented inward).

    Examples
    --------
    >>> from splinelab.mesh import cube
    >>> signed_volume(cube()), signed_volume(cube(1.0))
    (8.0, 1.0)
    """
    _require_3d(mesh)
    t = mesh.triangles()
    p = mesh.vertices
    return float(np.einsum("ij,ij->i", p[t[:, 0]], cross(p[t[:, 1]], p[t[:, 2]])).sum() / 6)


# --------------------------------------------------------------------------- refinement
def _face_selection(mesh: Mesh, faces: Any, name: str = "faces") -> list[int]:
    if faces is None:
        return list(range(mesh.n_faces))
    items = [faces] if np.ndim(faces) == 0 else list(np.asarray(faces).reshape(-1))
    out = []
    for f in items:
        k = as_int(f.item() if hasattr(f, "item") else f, name)
        if not 0 <= k < mesh.n_faces:
            raise ValueError(f"{name} refers to face {k}, but the mesh has {mesh.n_faces} faces")
        out.append(k)
    if not out:
        raise ValueError(f"{name} must select at least one face")
    return sorted(set(out))


def _insert_on_edges(face: Any, new_vertex: dict[Any, Any]) -> tuple[int, ...]:
    """The face with ``new_vertex[edge_key(a, b)]`` inserted between a and b where present."""
    out = []
    for a, b in face_edges(face):
        out.append(a)
        m = new_vertex.get(edge_key(a, b))
        if m is not None:
            out.append(m)
    return tuple(out)


def _edge_midpoints(mesh: Mesh, keys: Any) -> tuple[np.ndarray, dict[Any, Any]]:
    """Midpoints of the edges ``keys`` (list of (a, b)) and {key: new index} after the old
    vertices."""
    keys = list(keys)
    e = np.array(keys, dtype=np.int64).reshape(-1, 2)
    mid = 0.5 * (mesh.vertices[e[:, 0]] + mesh.vertices[e[:, 1]])
    return mid, {k: mesh.n_vertices + i for i, k in enumerate(keys)}


def split_triangles(mesh: Mesh) -> Mesh:
    """Split every triangle into four through its edge midpoints (shared by neighbours).

    New vertices: the old ones, then one midpoint per edge in ``mesh.edges`` order. Face
    (a, b, c) becomes (a, m_ab, m_ca), (b, m_bc, m_ab), (c, m_ca, m_bc), (m_ab, m_bc, m_ca).
    V, E, F go to V + E, 2E + 3F, 4F, so V - E + F is kept.

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).

    Returns
    -------
    Mesh
        The 1-to-4 refined triangle mesh.

    Raises
    ------
    ValueError
        If ``mesh`` has a face that is not a triangle.

    Examples
    --------
    Icosahedron: (12, 30, 20) becomes (12 + 30, 2·30 + 3·20, 4·20).

    >>> from splinelab.mesh import icosphere
    >>> split_triangles(icosphere(0))
    <Mesh V=42 E=120 F=80>
    """
    _as_mesh(mesh)
    tri = mesh.face_array
    if tri is None and mesh.n_faces == 0:
        tri = np.zeros((0, 3), dtype=np.int64)
    if tri is None or tri.shape[1] != 3:
        raise ValueError("mesh must be a triangle mesh")
    e = mesh.edges
    mid = 0.5 * (mesh.vertices[e[:, 0]] + mesh.vertices[e[:, 1]])
    m = mesh.n_vertices + mesh.edge_table.corner_edge.reshape(-1, 3)   # m_ab, m_bc, m_ca
    faces = np.empty((len(tri), 4, 3), dtype=np.int64)
    faces[:, :3, 0] = tri                                      # a, b, c
    faces[:, :3, 1] = m                                        # m_ab, m_bc, m_ca
    faces[:, :3, 2] = m[:, [2, 0, 1]]                          # m_ca, m_ab, m_bc
    faces[:, 3] = m
    return Mesh._trusted(np.concatenate([mesh.vertices, mid]), dense=faces.reshape(-1, 3))


def subdivide(mesh: Mesh, faces: Any = None) -> Mesh:
    """Box-modeling subdivide: each selected face (default: all) with corners v_0..v_{n-1}
    gets a centre c (average of its corners) and the midpoints m_i of its edges v_i v_{i+1},
    and becomes the n quads (v_i, m_i, c, m_{i-1}); a square becomes four squares.

    A midpoint is shared by both faces of its edge; an unselected neighbour gets it inserted
    into its boundary (one more corner, no T-junction). New vertices: the old ones, the
    midpoints in ``mesh.edges`` order, then the centres in face order.

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).
    faces : sequence of int, optional
        Indices of the faces to subdivide (default: all).

    Returns
    -------
    Mesh
        All faces subdivided: V + E + F vertices and sum|f| quads.

    Examples
    --------
    A square becomes 4 quads on 9 vertices; a cube gets 8 + 12 + 6 = 26 vertices, 24 quads.

    >>> from splinelab.mesh import cube, square
    >>> subdivide(square()), subdivide(cube())
    (<Mesh V=9 E=12 F=4>, <Mesh V=26 E=48 F=24>)
    """
    _as_mesh(mesh)
    chosen = _face_selection(mesh, faces)
    split = {edge_key(a, b) for k in chosen for a, b in face_edges(mesh.faces[k])}
    keys = [k for k in map(tuple, mesh.edges.tolist()) if k in split]
    mid, idx = _edge_midpoints(mesh, keys)
    centres = face_centroids(mesh)[chosen]
    c0 = mesh.n_vertices + len(keys)
    centre = {k: c0 + i for i, k in enumerate(chosen)}
    out = []
    for k, f in enumerate(mesh.faces):
        if k not in centre:
            out.append(_insert_on_edges(f, idx))
            continue
        n = len(f)
        m = [idx[edge_key(f[i], f[(i + 1) % n])] for i in range(n)]
        out += [(f[i], m[i], centre[k], m[i - 1]) for i in range(n)]
    return Mesh(np.vstack([mesh.vertices, mid, centres]), out)


# --------------------------------------------------------------------------- extrusion
def _walls(bottom_top: dict[Any, Any], directed_edges: Any) -> list[tuple[int, ...]]:
    """Side quads (a, b, b', a') over directed boundary edges a -> b (outward for a face
    whose interior lies left of a -> b seen from outside)."""
    return [(a, b, bottom_top[b], bottom_top[a]) for a, b in directed_edges]


def extrude(mesh: Mesh, faces: int, distance: float = 1.0, *, keep_base: bool = False) -> Mesh:
    """Extrude a face or a face group along its normal.

    The group moves by ``distance`` along the unit of its summed vector areas. A group vertex
    on the group's boundary (on a boundary edge of the group, or also used by a face outside
    it) is copied, the copies appended in increasing index order, and every boundary edge
    a -> b of the group gets the side quad (a, b, b', a'); a vertex inside the group just
    moves with it. With ``keep_base`` the original faces stay, reversed, as a bottom: an
    isolated square then becomes a closed box (only meaningful when the group has no
    neighbours).

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).
    faces : int or sequence of int
        The face group to extrude.
    distance : float
        How far it moves along its normal.
    keep_base : bool
        Keep the original faces, reversed, as a bottom.

    Returns
    -------
    Mesh
        The extruded mesh.

    Raises
    ------
    ValueError
        If ``faces`` selects no face or a missing one, or the group has zero vector area.

    Examples
    --------
    The unit square extruded by 1 with its base kept is the unit cube, volume 1.

    >>> from splinelab.mesh import signed_volume, square
    >>> box = extrude(square(), [0], 1.0, keep_base=True)
    >>> box, signed_volume(box)
    (<Mesh V=8 E=12 F=6>, 1.0)
    """
    _require_3d(mesh)
    chosen = _face_selection(mesh, faces)
    d = as_real(distance, "distance")
    area = face_area_vectors(mesh)[chosen].sum(axis=0)
    norm = np.linalg.norm(area)
    if norm == 0:
        raise ValueError("faces have zero total vector area: no normal to extrude along")
    shift = d * area / norm
    chosen_set = set(chosen)
    directed = [e for k in chosen for e in face_edges(mesh.faces[k])]
    inside = set(directed)
    boundary = [(a, b) for a, b in directed if (b, a) not in inside]
    rim = {v for e in boundary for v in e}
    rim |= {v for k, f in enumerate(mesh.faces) if k not in chosen_set for v in f}
    group = {v for k in chosen for v in mesh.faces[k]}
    copied = sorted(group & rim)
    top = {v: v for v in group}
    top.update({v: mesh.n_vertices + i for i, v in enumerate(copied)})
    p = np.array(mesh.vertices)
    moved = sorted(group - rim)
    p[moved] += shift
    out = [f for k, f in enumerate(mesh.faces) if k not in chosen_set]
    if keep_base:
        out += [tuple(reversed(mesh.faces[k])) for k in chosen]
    out += _walls(top, boundary)
    out += [tuple(top[v] for v in mesh.faces[k]) for k in chosen]
    return Mesh(np.vstack([p, mesh.vertices[copied] + shift]), out)


def _outline_points(outline: Any, samples: int) -> np.ndarray:
    if isinstance(outline, Curve):
        pts = outline.sample(as_count(samples, "samples", minimum=3))
        if np.allclose(pts[0], pts[-1]):
            pts = pts[:-1]
    else:
        pts = np.asarray(as_points(outline, "outline", min_points=2))
    if pts.shape[1] == 2:
        pts = np.column_stack([pts, np.zeros(len(pts))])
    if pts.shape[1] != 3:
        raise ValueError(f"outline must be 2-D or 3-D, got dimension {pts.shape[1]}")
    return pts


def extrude_outline(outline: ArrayLike, height: float = 1.0, *, direction: ArrayLike = (0.0, 0.0,
                    1.0),
                    closed: bool = True, capped: bool = True, samples: int = 64) -> Mesh:
    """Extrusion modeling: sweep an outline (points (n, 2) in z = 0 or (n, 3), or a `Curve`
    sampled at ``samples`` parameters) by ``height`` along ``direction``.

    Vertices: the outline (0..n-1), then its translate (n..2n-1). A closed outline gives the
    walls (i, i+1, n+i+1, n+i) and, when ``capped``, the bottom (reversed) and top caps:
    a closed prism. The outline is reversed first if it turns clockwise about ``direction``
    (its Newell normal points against it), so the result faces outward either way. An open
    polyline (``closed=False``) gives a ribbon of walls only.

    Parameters
    ----------
    outline : array_like, shape (n, 2) or (n, 3), or Curve
        The profile.
    height : float
        Length of the sweep.
    direction : array_like, shape (3,)
        Sweep direction (normalised).
    closed : bool
        The outline is a closed polygon (else an open polyline: a ribbon).
    capped : bool
        Add the bottom and top caps (closed outlines).
    samples : int
        Number of samples of a `Curve` outline.

    Returns
    -------
    Mesh
        2n vertices; n walls (n - 1 if open) and the two caps.

    Raises
    ------
    ValueError
        If the outline is not 2-D or 3-D, a closed outline has fewer than 3 points, or
        ``direction`` is zero.

    Examples
    --------
    A clockwise unit square swept by 1 is still an outward unit cube: volume +1.

    >>> from splinelab.mesh import signed_volume
    >>> box = extrude_outline([(0, 0), (0, 1), (1, 1), (1, 0)], 1.0)
    >>> box, signed_volume(box)
    (<Mesh V=8 E=12 F=6>, 1.0)
    """
    pts = _outline_points(outline, samples)
    h = as_real(height, "height", positive=True)
    u = as_point(direction, "direction", dim=3)
    if np.linalg.norm(u) == 0:
        raise ValueError("direction must be a nonzero vector")
    u = u / np.linalg.norm(u)
    n = len(pts)
    if closed:
        if n < 3:
            raise ValueError(f"outline needs at least 3 points to be closed, got {n}")
        if np.dot(0.5 * cross(pts, np.roll(pts, -1, axis=0)).sum(axis=0), u) < 0:
            pts = pts[::-1]
    top = {i: n + i for i in range(n)}
    edges = [(i, (i + 1) % n) for i in range(n if closed else n - 1)]
    faces = _walls(top, edges)
    if closed and capped:
        faces += [tuple(range(n - 1, -1, -1)), tuple(range(n, 2 * n))]
    return Mesh(np.vstack([pts, pts + h * u]), faces)


# --------------------------------------------------------------------------- mirroring
def mirror(mesh: Mesh, normal: ArrayLike = (1.0, 0.0, 0.0), point: ArrayLike = (0.0, 0.0, 0.0), *,
           weld: bool = True,
           tol: float = 1e-9) -> Mesh:
    """Mirror modeling: the mesh plus its reflection p' = p - 2((p - o)·n) n across the plane
    through ``point`` with normal ``normal``.

    A reflection reverses orientation, so each mirrored face lists its corners backwards to
    stay counter-clockwise from outside. With ``weld``, vertices within ``tol`` of the plane
    are snapped onto it and shared by both halves (the seam closes; faces lying in the plane
    would be doubled and are dropped). Mirrored vertices follow the originals, skipping the
    welded ones.

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).
    normal : array_like, shape (3,)
        Normal n of the mirror plane (normalised).
    point : array_like, shape (3,)
        A point o of the plane.
    weld : bool
        Share the vertices on the plane between both halves.
    tol : float
        Distance to the plane within which a vertex is welded.

    Returns
    -------
    Mesh
        The mesh and its mirror image.

    Raises
    ------
    ValueError
        If ``normal`` is zero.

    Examples
    --------
    A unit square with its left edge on x = 0 and its mirror image share that edge:
    V = 4 + 4 - 2, E = 4 + 4 - 1.

    >>> from splinelab.mesh import square
    >>> mirror(square(center=(0.5, 0.0, 0.0)))
    <Mesh V=6 E=7 F=2>
    """
    _require_3d(mesh)
    o = as_point(point, "point", dim=3)
    n = as_point(normal, "normal", dim=3)
    if np.linalg.norm(n) == 0:
        raise ValueError("normal must be a nonzero vector")
    n = n / np.linalg.norm(n)
    tol = as_real(tol, "tol", nonnegative=True)
    p = np.array(mesh.vertices)
    dist = (p - o) @ n
    on = np.abs(dist) <= tol if weld else np.zeros(len(p), dtype=bool)
    p[on] -= np.outer(dist[on], n)
    image = np.arange(len(p))
    moved = np.flatnonzero(~on)
    image[moved] = len(p) + np.arange(len(moved))
    reflected = p[moved] - 2 * np.outer(dist[moved], n)
    keep = [f for f in mesh.faces if not all(on[list(f)])]
    faces = keep + [tuple(int(image[v]) for v in reversed(f)) for f in keep]
    return Mesh(np.vstack([p, reflected]), faces)


# --------------------------------------------------------------------------- split / merge
def _check_edge(mesh: Mesh, a: Any, b: Any) -> tuple[int, int]:
    a, b = as_int(a, "a"), as_int(b, "b")
    key = edge_key(a, b)
    e = mesh.edges
    if not np.any((e[:, 0] == key[0]) & (e[:, 1] == key[1])):
        raise ValueError(f"(a, b) = ({a}, {b}) is not an edge of the mesh")
    return a, b


def split_edge(mesh: Mesh, a: int, b: int, t: float = 0.5, *, triangles: bool = False) -> Mesh:
    """Insert the vertex (1 - t) p_a + t p_b (index V) into edge ab of every face on it.

    V, E and F change by +1, +1, 0 (V - E + F is kept). With ``triangles`` a triangle on the
    edge is also cut from the new vertex to its opposite corner, so a triangle mesh stays a
    triangle mesh (then F and E grow by the number of those triangles too).

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).
    a, b : int
        The edge.
    t : float
        Position of the new vertex, 0 < t < 1.
    triangles : bool
        Also cut the triangles on the edge.

    Returns
    -------
    Mesh
        The mesh with vertex V inserted.

    Raises
    ------
    ValueError
        If ab is not an edge or t is not strictly between 0 and 1.

    Examples
    --------
    >>> from splinelab.mesh import cube
    >>> m = split_edge(cube(), 0, 1)
    >>> m, m.euler_characteristic(), m.vertices[-1].tolist()
    (<Mesh V=9 E=13 F=6>, 2, [0.0, -1.0, -1.0])
    """
    _as_mesh(mesh)
    a, b = _check_edge(mesh, a, b)
    t = as_real(t, "t")
    if not 0 < t < 1:
        raise ValueError(f"t must lie strictly between 0 and 1, got {t}")
    m = mesh.n_vertices
    new = (1 - t) * mesh.vertices[a] + t * mesh.vertices[b]
    key = edge_key(a, b)
    out: list[tuple[int, ...]] = []
    for f in mesh.faces:
        g = _insert_on_edges(f, {key: m})
        if triangles and len(f) == 3 and len(g) == 4:
            i = g.index(m)
            x, y, z = g[i - 1], g[(i + 1) % 4], g[(i + 2) % 4]
            out += [(x, m, z), (m, y, z)]
        else:
            out.append(g)
    return Mesh(np.vstack([mesh.vertices, new]), out)


def _link_edges(faces: Any, a: int, b: int) -> set[Any]:
    """Edges of the link of a that avoid b: the opposite edge (c, d) of each triangle
    (a, c, d) without b."""
    out = set()
    for f in faces:
        if len(f) == 3 and a in f and b not in f:
            c, d = (v for v in f if v != a)
            out.add(edge_key(c, d))
    return out


def collapse_edge(mesh: Mesh, a: int, b: int, t: float = 0.5) -> Mesh:
    """Merge vertex b into vertex a, placed at (1 - t) p_a + t p_b; b is removed and the
    higher indices shift down by one. Triangles on the edge vanish; larger faces lose a corner.

    Raises ValueError when the result would not be a manifold mesh: where the link
    condition Lk(a) ∩ Lk(b) = Lk(ab) fails (a and b share a neighbour that is not the tip of
    a triangle on the edge, or their links share an edge, as on a tetrahedron), a face holds
    a and b as non-neighbours, or two faces would become the same.

    Parameters
    ----------
    mesh : Mesh
        The input mesh (not modified).
    a, b : int
        The edge; ``a`` survives.
    t : float
        Where the merged vertex goes.

    Returns
    -------
    Mesh
        V - 1 vertices.

    Raises
    ------
    ValueError
        If ab is not an edge or the collapse would break the manifold (above).

    Examples
    --------
    On the icosahedron (12, 30, 20) an edge collapse removes 1 vertex, the edge and the two
    triangles on it with one edge each: (11, 27, 18), still V - E + F = 2.

    >>> from splinelab.mesh import icosphere
    >>> ico = icosphere(0)
    >>> a, b = (int(i) for i in ico.edges[0])
    >>> collapse_edge(ico, a, b)
    <Mesh V=11 E=27 F=18>
    """
    _as_mesh(mesh)
    a, b = _check_edge(mesh, a, b)
    t = as_real(t, "t")
    adj = Adjacency(mesh)
    on_edge = adj.faces_of_edge(adj.edge_id(a, b))
    allowed = set()
    for k in on_edge:
        f = mesh.faces[k]
        if len(f) == 3:
            allowed |= set(f) - {a, b}
    common = (set(adj.neighbours(a)) & set(adj.neighbours(b))) - allowed
    link_edges = _link_edges(mesh.faces, a, b) & _link_edges(mesh.faces, b, a)
    check_link_condition(a, b, common, link_edges)
    faces = []
    for k, f in enumerate(mesh.faces):
        if a in f and b in f and k not in on_edge:
            raise ValueError(f"collapsing ({a}, {b}) would pinch face {k}")
        g = [a if v == b else v for v in f]
        g = [v for i, v in enumerate(g) if v != g[i - 1]]  # drop the doubled corner
        if len(g) >= 3:
            faces.append(tuple(v - (v > b) for v in g))
    if len({frozenset(f) for f in faces}) != len(faces):
        raise ValueError(f"collapsing ({a}, {b}) would make two faces coincide")
    p = np.array(mesh.vertices)
    p[a] = (1 - t) * p[a] + t * p[b]
    return Mesh(np.delete(p, b, axis=0), faces)
