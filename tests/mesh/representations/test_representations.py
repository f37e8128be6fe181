"""Mesh representations: lossless round trips as each class defines them, and every query
answering the same on every representation (compared with brute force over the faces)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from splinelab.mesh import Mesh
from splinelab.mesh.examples import box_cylinder, torus_grid
from splinelab.mesh.representations import (
    QUERIES,
    REPRESENTATIONS,
    EdgeList,
    FaceVertex,
    HalfEdge,
    PolygonList,
    RenderDynamic,
    VertexVertex,
    WingedEdge,
    convert,
    renumber_by_first_appearance,
)
from splinelab.mesh.validate import validate

MANIFOLD_ONLY = (VertexVertex, WingedEdge, HalfEdge)
SETTINGS = settings(max_examples=25, deadline=None,
                    suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])


def grid_mesh(n_u, n_v, wrap_u, wrap_v, tri, keep, rng):
    """Quads of an n_u x n_v grid (wrapped into a cylinder or torus), some cut into triangles
    by either diagonal, some removed; vertices shuffled, faces shuffled and rotated."""
    def idx(i, j):
        return (i % n_u) * n_v + (j % n_v)

    faces = []
    for i in range(n_u if wrap_u else n_u - 1):
        for j in range(n_v if wrap_v else n_v - 1):
            q = [idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)]
            if rng.random() < tri:
                k = int(rng.integers(2))
                q = q[k:] + q[:k]
                faces += [(q[0], q[1], q[2]), (q[0], q[2], q[3])]
            else:
                faces.append(tuple(q))
    faces = [f for f in faces if rng.random() < keep] or faces[:1]
    perm = rng.permutation(n_u * n_v)
    faces = [tuple(int(perm[v]) for v in f) for f in faces]
    faces = [f[k:] + f[:k] for f in faces for k in [int(rng.integers(len(f)))]]
    order = rng.permutation(len(faces))
    used = sorted({v for f in faces for v in f})
    verts = rng.normal(size=(n_u * n_v, 3))
    # drop unused vertices (keep the numbering dense) -- isolated ones are tested apart
    new = {v: i for i, v in enumerate(used)}
    return Mesh(verts[used], [tuple(new[v] for v in faces[k]) for k in order])


@st.composite
def meshes(draw, manifold=True):
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    m = grid_mesh(draw(st.integers(3, 6)), draw(st.integers(3, 6)), draw(st.booleans()),
                  draw(st.booleans()), draw(st.sampled_from([0.0, 0.5, 1.0])),
                  draw(st.sampled_from([1.0, 1.0, 0.85, 0.6])), rng)
    if manifold:
        rep = validate(m)
        assume(rep.manifold and rep.oriented)
    return m


def stored(cls, mesh: Mesh) -> Mesh:
    """What the class promises to give back (its docstring's definition of lossless)."""
    if cls is PolygonList:
        return renumber_by_first_appearance(mesh)
    return mesh


def same(cls, got: Mesh, want: Mesh) -> bool:
    if cls is VertexVertex:  # face order and starting corners are not stored
        return got.canonical() == want.canonical()
    return got == want


@SETTINGS
@given(meshes())
def test_every_representation_round_trips_as_defined(mesh):
    for cls in REPRESENTATIONS:
        back = cls.from_mesh(mesh).to_mesh()
        assert same(cls, back, stored(cls, mesh)), cls.name
        if cls is not VertexVertex:  # the exact ones are not just equal up to canonical form
            assert back.faces == stored(cls, mesh).faces


def relabel_by_coordinates(got: Mesh, want: Mesh) -> Mesh:
    """``got`` with its vertices renumbered to the indices of the same coordinates in
    ``want`` (generated vertices are distinct, so coordinates identify them)."""
    where = {tuple(p): i for i, p in enumerate(want.vertices.tolist())}
    new = [where[tuple(p)] for p in got.vertices.tolist()]
    return Mesh(want.vertices, [tuple(new[v] for v in f) for f in got.faces])


@SETTINGS
@given(meshes(), st.sampled_from(list(itertools.product(REPRESENTATIONS, repeat=2))))
def test_conversion_between_any_two(mesh, pair):
    """Through any two schemes the mesh comes back exactly, except for what the two lose:
    vertex numbers (polygon list: restored from the coordinates) and face order and
    starting corners (vertex-vertex: compare canonical forms)."""
    a, b = pair
    out = convert(a.from_mesh(mesh), b)
    assert isinstance(out, b)
    back = out.to_mesh()
    if PolygonList in pair:
        if VertexVertex not in pair:  # vertex-vertex then reorders the faces themselves
            assert back == renumber_by_first_appearance(back)   # numbered by first appearance
        back = relabel_by_coordinates(back, mesh)
    if VertexVertex in pair:
        assert back.canonical() == mesh.canonical()
    else:
        assert back == mesh


def brute_force(mesh: Mesh):
    """Answers computed straight from the face lists, in numbering-free terms."""
    edges = {}
    for f, face in enumerate(mesh.faces):
        n = len(face)
        for i in range(n):
            key = tuple(sorted((face[i], face[(i + 1) % n])))
            edges.setdefault(key, set()).add(f)
    key = {f: face[face.index(min(face)):] + face[:face.index(min(face))]
           for f, face in enumerate(mesh.faces)}
    out = {}
    for v in range(mesh.n_vertices):
        out[("vertex_edges", v)] = sorted(e for e in edges if v in e)
        out[("vertex_faces", v)] = sorted(key[f] for f, face in enumerate(mesh.faces)
                                          if v in face)
    for e, fs in edges.items():
        out[("edge_faces", e)] = sorted(key[f] for f in fs)
        out[("edge_vertices", e)] = e
    for f, face in enumerate(mesh.faces):
        n = len(face)
        out[("face_vertices", key[f])] = key[f]
        out[("face_edges", key[f])] = sorted(tuple(sorted((face[i], face[(i + 1) % n])))
                                             for i in range(n))
    return out


def answers(rep):
    """The same answers, asked of the representation and translated to keys."""
    out = {}
    for v in range(rep.n_vertices):
        out[("vertex_edges", v)] = sorted(rep.edge_key(e) for e in rep.vertex_edges(v))
        out[("vertex_faces", v)] = sorted(rep.face_key(f) for f in rep.vertex_faces(v))
    for e in range(rep.n_edges):
        k = rep.edge_key(e)
        out[("edge_faces", k)] = sorted(rep.face_key(f) for f in rep.edge_faces(e))
        out[("edge_vertices", k)] = rep.edge_vertices(e)
        assert rep.find_edge(*k[::-1]) == e
    for f in range(rep.n_faces):
        k = rep.face_key(f)
        out[("face_vertices", k)] = k
        fe = rep.face_edges(f)
        out[("face_edges", k)] = sorted(rep.edge_key(e) for e in fe)
        fv = rep.face_vertices(f)  # edges in order around the face, from its first corner
        assert [rep.edge_key(e) for e in fe] == [tuple(sorted((fv[i], fv[(i + 1) % len(fv)])))
                                                 for i in range(len(fv))]
        assert rep.find_face(fv[1:] + fv[:1]) == f
    return out


@settings(max_examples=10, deadline=None,
          suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(meshes())
def test_every_query_agrees_with_brute_force_on_every_representation(mesh):
    mesh = renumber_by_first_appearance(mesh)  # so the polygon list numbers vertices alike
    want = brute_force(mesh)
    for cls in REPRESENTATIONS:
        rep = cls.from_mesh(mesh)
        assert answers(rep) == want, cls.name
        assert rep.touched > 0


@pytest.mark.parametrize("cls", REPRESENTATIONS, ids=lambda c: c.name)
def test_move_vertex_moves_it_everywhere(cls):
    mesh = box_cylinder()
    rep = cls.from_mesh(mesh)
    rep.reset()
    rep.move_vertex(8, [0.5, 0.5, 1.5])
    assert rep.touched >= 3
    back = rep.to_mesh()
    want = mesh.vertices.copy()
    want[8, 2] = 1.5
    if cls is PolygonList:
        want = renumber_by_first_appearance(Mesh(want, mesh.faces)).vertices
    assert np.array_equal(back.vertices, want)
    assert np.array_equal(rep.position(8 if cls is not PolygonList else
                                       int(np.flatnonzero(want[:, 2] == 1.5)[0])),
                          [0.5, 0.5, 1.5])


def test_box_cylinder_as_the_notes_describe_it():
    m = box_cylinder()
    assert (m.n_vertices, m.n_edges, m.n_faces) == (10, 24, 16)
    vv = VertexVertex.from_mesh(m)
    degree = [len(vv.vertex_edges(v)) for v in range(10)]
    assert degree == [5] * 8 + [4, 4]  # "8 and 9 ... have four connected vertices, not five"
    assert np.allclose(m.vertices[8], [0.5, 0.5, 1]) and np.allclose(m.vertices[9], [0.5, 0.5, 0])
    # outward orientation: the divergence theorem gives the volume of the unit box, +1
    t = m.triangles()
    p = m.vertices
    assert np.isclose(np.einsum("ij,ij->i", p[t[:, 0]], np.cross(p[t[:, 1]], p[t[:, 2]])).sum()
                      / 6, 1.0)


def test_winged_edge_wings_and_half_edge_pointers_follow_the_faces():
    m = torus_grid(5, 4, triangles=True)
    we, he = WingedEdge.from_mesh(m), HalfEdge.from_mesh(m)
    for f, face in enumerate(m.faces):
        n = len(face)
        ids = [we.find_edge(face[i], face[(i + 1) % n]) for i in range(n)]
        for i, e in enumerate(ids):
            a, b = we.edge_vertex[e]
            side = 0 if (face[i], face[(i + 1) % n]) == (a, b) else 2
            assert we.edge_face[e, side // 2] == f
            assert we.wings[e, side] == ids[i - 1] and we.wings[e, side + 1] == ids[(i + 1) % n]
    h = np.arange(len(he.next))
    assert sorted(he.next) == list(h)                          # next is a permutation
    assert np.array_equal(he.origin[he.next], he.origin[h ^ 1])  # next starts where h ends
    assert np.array_equal(he.face[he.next], he.face)


def test_boundary_meshes_keep_their_holes():
    sq = Mesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [(0, 1, 2, 3)])
    for cls in REPRESENTATIONS:
        rep = cls.from_mesh(sq)
        assert rep.n_faces == 1 and rep.to_mesh().canonical() == sq.canonical()
        assert all(len(rep.edge_faces(e)) == 1 for e in range(4))


_P = np.random.default_rng(1).normal(size=(5, 3))
NON_MANIFOLD = {
    "three faces on an edge": Mesh(_P, [(0, 1, 2), (1, 0, 3), (0, 1, 4)]),
    "bowtie": Mesh(_P, [(0, 1, 2), (0, 3, 4)]),
    "flipped face": Mesh(_P[:4], [(0, 1, 2), (0, 1, 3)]),
}


@pytest.mark.parametrize("name", NON_MANIFOLD)
def test_pointer_schemes_refuse_what_they_cannot_walk(name):
    mesh = NON_MANIFOLD[name]
    for cls in MANIFOLD_ONLY:
        with pytest.raises(ValueError, match="consistently oriented manifold"):
            cls.from_mesh(mesh)
    for cls in (PolygonList, FaceVertex):
        assert same(cls, cls.from_mesh(mesh).to_mesh(), stored(cls, mesh))
    for cls in (EdgeList, RenderDynamic):
        if name == "three faces on an edge":
            with pytest.raises(ValueError, match="more than two faces"):
                cls.from_mesh(mesh)
        else:
            assert cls.from_mesh(mesh).to_mesh() == mesh


def test_polygon_list_cannot_store_coincident_vertices():
    m = Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 0]], [(0, 1, 2), (3, 2, 1)])
    with pytest.raises(ValueError, match="same coordinates"):
        PolygonList.from_mesh(m)


def test_isolated_vertices_survive_except_in_polygon_lists():
    m = Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]], [(0, 1, 2)])
    for cls in REPRESENTATIONS:
        back = cls.from_mesh(m).to_mesh()
        assert back.n_vertices == (3 if cls is PolygonList else 4), cls.name


def storage_formula(cls, m: Mesh) -> int:
    """Bytes derived by hand from each class's docstring: 8 per coordinate, 4 per index."""
    V, E, F, d = m.n_vertices, m.n_edges, m.n_faces, m.vertices.shape[1]
    C = sum(len(f) for f in m.faces)     # corners = sum of face sizes
    B = validate(m).boundary_edges       # boundary vertices of a manifold = boundary edges
    coords = 8 * d * V
    return {PolygonList: 8 * d * C + 4 * (F + 1),
            FaceVertex: coords + 4 * ((F + 1) + C + (V + 1) + C),
            EdgeList: coords + 4 * (2 * E + 2 * E + (F + 1) + C),
            VertexVertex: coords + 4 * ((V + 1) + 2 * E + B),
            WingedEdge: coords + 4 * (8 * E + (V + 1) + 2 * E + (F + 1) + C),
            RenderDynamic: coords + 4 * ((F + 1) + C + (V + 1) + C + 4 * E),
            HalfEdge: coords + 4 * (3 * 2 * E + V + F)}[cls]


@pytest.mark.parametrize("mesh", [box_cylinder(), torus_grid(6, 5),
                                  Mesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
                                       [(0, 1, 2, 3)])], ids=["box", "torus", "square"])
def test_storage_is_what_the_arrays_hold(mesh):
    for cls in REPRESENTATIONS:
        assert cls.from_mesh(mesh).nbytes == storage_formula(cls, mesh), cls.name


def test_notes_storage_claims_on_a_large_triangle_mesh():
    m = torus_grid(30, 20, triangles=True)
    size = {cls: cls.from_mesh(m).nbytes for cls in REPRESENTATIONS}
    assert min(size, key=size.get) is VertexVertex            # "small storage space"
    assert size[RenderDynamic] < size[WingedEdge]              # "slightly less storage"
    assert size[FaceVertex] < size[PolygonList]                # sharing vertices saves space


@pytest.mark.parametrize("cls", REPRESENTATIONS, ids=lambda c: c.name)
def test_bad_arguments_name_the_argument(cls):
    rep = cls.from_mesh(box_cylinder())
    with pytest.raises(ValueError, match="v must be"):
        rep.vertex_edges(10)
    with pytest.raises(ValueError, match="e must be"):
        rep.edge_faces(-1)
    with pytest.raises(ValueError, match="f must be"):
        rep.face_edges(16)
    with pytest.raises(TypeError, match="v must be an integer"):
        rep.vertex_faces(1.5)
    with pytest.raises(ValueError, match="xyz"):
        rep.move_vertex(0, [1, 2])
    with pytest.raises(TypeError, match="mesh"):
        cls.from_mesh([[0, 0, 0]])
    with pytest.raises(ValueError, match="query"):
        rep.measure("neighbours", 0)
    assert set(QUERIES) <= set(dir(rep))


def test_convert_checks_its_arguments():
    rep = FaceVertex.from_mesh(box_cylinder())
    with pytest.raises(TypeError, match="target_cls"):
        convert(rep, Mesh)
    with pytest.raises(TypeError, match="rep"):
        convert(box_cylinder(), HalfEdge)
