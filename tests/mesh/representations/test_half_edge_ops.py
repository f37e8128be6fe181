"""Half-edge edge split and collapse: the same surfaces as the face-vertex versions, valid
pointer structures, untouched inputs, and work that depends on the valence, not the size."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from mesh_checks import closed, consistently_oriented
from test_representations import SETTINGS, answers, brute_force, meshes

import splinelab as sl
from splinelab import mesh as M
from splinelab.mesh import HalfEdge, half_edge_collapse, half_edge_split
from splinelab.mesh.validate import PROBLEM_KINDS

# the face-vertex result counts as valid when it has none of these problems (the random
# meshes may be disconnected to begin with, which neither operation changes)
INVALID = set(PROBLEM_KINDS) - {"disconnected"}


def primitives():
    rng = np.random.default_rng(7)
    return {"cube": M.cube(), "icosphere": M.icosphere(0), "uv_sphere": M.uv_sphere(6, 4),
            "disk": M.disk(6), "grid": M.grid(rng.normal(size=(4, 5, 3))),
            "pyramid": M.pyramid(), "cylinder": M.cylinder(5), "open cylinder":
            M.cylinder(5, capped=False), "triangle": M.triangle(), "square": M.square()}


def snapshot(he):
    return {k: v.copy() for k, v in he.arrays().items()}


def assert_unchanged(he, before):
    assert he.touched == 0
    for k, v in he.arrays().items():
        assert np.array_equal(v, before[k]), k


def assert_valid_half_edge(he: HalfEdge):
    """The pointer invariants of half_edge.py checked straight on the arrays, then every
    query against brute force over the faces it stores."""
    o, f, n = (np.asarray(x) for x in (he.origin, he.face, he.next))
    vh, fh = np.asarray(he.vertex_half), np.asarray(he.face_half)
    H = len(o)
    assert len(f) == len(n) == H and H % 2 == 0
    assert sorted(n.tolist()) == list(range(H))                # next is a permutation
    twin = np.arange(H) ^ 1
    assert np.array_equal(o[n], o[twin])                       # h ends where next[h] starts
    assert np.array_equal(f[n], f)                             # next stays in the face
    assert np.all(o[0::2] < o[1::2])                           # 2e starts at the smaller vertex
    assert np.all((f >= -1) & (f < he.n_faces)) and set(f[f >= 0].tolist()) == set(
        range(he.n_faces))
    assert np.all(f[fh] == np.arange(he.n_faces))
    used = vh >= 0
    assert np.all(o[vh[used]] == np.flatnonzero(used))
    on_boundary = np.zeros(he.n_vertices, dtype=bool)
    on_boundary[o[f < 0]] = True
    assert np.all(f[vh[on_boundary]] < 0)                      # the boundary half, if any
    mesh = he.to_mesh()
    assert not (M.validate(mesh).kinds() & INVALID)
    assert answers(he) == brute_force(mesh)


def relabel(want: M.Mesh, n_vertices: int, a: int, b: int) -> M.Mesh:
    """The face-vertex collapse result (b removed, higher indices shifted down) in the
    half-edge numbering (the last vertex takes index b; a keeps its own unless it is last)."""
    last = n_vertices - 1

    def half_edge_index(old):
        old = a if old == b else old
        return b if old == last and last != b else old

    new = [half_edge_index(i + (i >= b)) for i in range(n_vertices - 1)]
    p = np.empty_like(want.vertices)
    p[new] = want.vertices
    return M.Mesh(p, [tuple(new[v] for v in face) for face in want.faces])


def check_split(mesh, a, b, t, triangles):
    he = HalfEdge.from_mesh(mesh)
    before = snapshot(he)
    got = half_edge_split(he, a, b, t, triangles=triangles)
    assert_unchanged(he, before)
    want = M.split_edge(mesh, a, b, t, triangles=triangles)
    assert got.to_mesh().canonical() == want.canonical()
    assert got.to_mesh().euler_characteristic() == mesh.euler_characteristic()
    assert_valid_half_edge(got)
    return got


def check_collapse(mesh, a, b, t):
    """Half-edge collapse succeeds exactly when the face-vertex one gives a valid manifold,
    and then gives the same surface."""
    he = HalfEdge.from_mesh(mesh)
    before = snapshot(he)
    try:
        want = M.collapse_edge(mesh, a, b, t)
        valid = not (M.validate(want).kinds() & INVALID)
    except ValueError:
        valid = False
    if not valid:
        with pytest.raises(ValueError, match=rf"\({a}, {b}\)"):
            half_edge_collapse(he, a, b, t)
        assert_unchanged(he, before)
        return None
    got = half_edge_collapse(he, a, b, t)
    assert_unchanged(he, before)
    assert got.to_mesh().canonical() == relabel(want, mesh.n_vertices, a, b).canonical()
    assert got.to_mesh().euler_characteristic() == mesh.euler_characteristic()
    assert_valid_half_edge(got)
    return got


edge_picks = st.tuples(st.integers(0, 10**6), st.booleans(),
                       st.sampled_from([0.5, 0.25, 0.9]), st.booleans())


def pick(mesh, choice):
    k, flip, t, triangles = choice
    a, b = (int(x) for x in mesh.edges[k % mesh.n_edges])
    return (b, a, t, triangles) if flip else (a, b, t, triangles)


# ------------------------------------------------------------------------------ split
@SETTINGS
@given(meshes(), edge_picks)
def test_split_matches_the_face_vertex_split_on_random_meshes(mesh, choice):
    check_split(mesh, *pick(mesh, choice))


@pytest.mark.parametrize("name", list(primitives()))
@pytest.mark.parametrize("triangles", [False, True])
def test_split_every_edge_of_the_primitives(name, triangles):
    mesh = primitives()[name]
    for k, (a, b) in enumerate(mesh.edges.tolist()):
        a, b = (a, b) if k % 2 else (b, a)
        check_split(mesh, a, b, 0.3, triangles)


def test_split_counts_and_the_new_vertex_by_hand():
    c = M.cube()
    a, b = (int(x) for x in c.edges[0])
    s = half_edge_split(HalfEdge.from_mesh(c), a, b, 0.25)
    assert (s.n_vertices, s.n_edges, s.n_faces) == (9, 13, 6)
    assert np.allclose(s.position(8), 0.75 * c.vertices[a] + 0.25 * c.vertices[b])
    assert len(s.vertex_edges(8)) == 2 and len(s.vertex_faces(8)) == 2
    assert all(len(s.face_vertices(f)) == 5 for f in s.vertex_faces(8))
    ico = half_edge_split(HalfEdge.from_mesh(M.icosphere(0)), 0, 11, triangles=True)
    m = ico.to_mesh()
    assert (m.n_vertices, m.n_edges, m.n_faces) == (13, 33, 22)
    assert all(len(f) == 3 for f in m.faces) and closed(m) and consistently_oriented(m)


def test_split_on_a_boundary_edge_keeps_the_hole():
    sq = HalfEdge.from_mesh(M.square())
    s = half_edge_split(sq, 0, 1)
    report = M.validate(s.to_mesh())
    assert report.ok and report.boundary_edges == 5 and report.boundary_loops == 1
    assert s.edge_faces(s.find_edge(0, 4)) == s.edge_faces(s.find_edge(1, 4)) == (0,)


# ------------------------------------------------------------------------------ collapse
@SETTINGS
@given(meshes(), edge_picks)
def test_collapse_matches_the_face_vertex_collapse_on_random_meshes(mesh, choice):
    a, b, t, _ = pick(mesh, choice)
    check_collapse(mesh, a, b, t)


@pytest.mark.parametrize("name", list(primitives()))
def test_collapse_every_edge_of_the_primitives_both_ways(name):
    mesh = primitives()[name]
    done = 0
    for a, b in mesh.edges.tolist():
        done += check_collapse(mesh, a, b, 0.3) is not None
        done += check_collapse(mesh, b, a, 0.7) is not None
    if name not in ("triangle", "pyramid"):
        assert done > 0


def test_collapse_counts_on_an_icosphere():
    ico = M.icosphere(1)
    he = HalfEdge.from_mesh(ico)
    for a, b in ico.edges[:10].tolist():
        c = half_edge_collapse(he, a, b)
        assert (c.n_vertices, c.n_edges, c.n_faces) == (ico.n_vertices - 1, ico.n_edges - 3,
                                                        ico.n_faces - 2)
        assert np.allclose(c.position(a if a != ico.n_vertices - 1 else b),
                           0.5 * (ico.vertices[a] + ico.vertices[b]))


def test_split_then_collapse_the_new_vertex_gives_the_mesh_back():
    """Split ab of a triangle mesh (triangle mode), then collapse the new vertex m into a
    with t = 0: m is the last vertex, so nothing is renumbered and the mesh is restored."""
    for mesh in (M.icosphere(0), M.icosphere(1), M.disk(5)):
        he = HalfEdge.from_mesh(mesh)
        for a, b in mesh.edges[:8].tolist():
            s = half_edge_split(he, a, b, triangles=True)
            back = half_edge_collapse(s, a, mesh.n_vertices, 0.0)
            assert back.to_mesh().canonical() == mesh.canonical()


def test_link_condition_failures_name_the_edge():
    tet = HalfEdge.from_mesh(M.Mesh(np.eye(4)[:, :3], [(0, 2, 1), (0, 1, 3), (0, 3, 2),
                                                        (1, 2, 3)]))
    for a, b in ((0, 1), (1, 0), (2, 3), (1, 3)):
        c, d = sorted(set(range(4)) - {a, b})
        with pytest.raises(ValueError, match=rf"\({a}, {b}\).*link condition.*edge \({c}, {d}\)"):
            half_edge_collapse(tet, a, b)
    coned = M.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0], [0.4, 0.4, 0.4]],
                   [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 4), (2, 3, 4), (3, 1, 4)])
    with pytest.raises(ValueError, match=r"\(1, 2\).*link condition"):
        half_edge_collapse(HalfEdge.from_mesh(coned), 1, 2)
    with pytest.raises(ValueError, match=r"\(1, 2\).*link condition.*edge \(0, 3\)"):
        M.collapse_edge(coned, 1, 2)


def test_collapsing_an_inner_edge_between_two_boundary_vertices_is_refused():
    """Two quads side by side: the shared edge joins two boundary vertices. The face-vertex
    collapse returns two triangles touching at one vertex (not a manifold); the half-edge
    one refuses."""
    strip = M.Mesh([[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0], [1, 1, 0], [2, 1, 0.0]],
                   [(0, 1, 4, 3), (1, 2, 5, 4)])
    assert "non-manifold vertex" in M.validate(M.collapse_edge(strip, 1, 4)).kinds()
    with pytest.raises(ValueError, match=r"\(1, 4\).*boundary"):
        half_edge_collapse(HalfEdge.from_mesh(strip), 1, 4)


def test_an_ear_triangle_is_refused():
    with pytest.raises(ValueError, match=r"\(0, 1\).*single edge"):
        half_edge_collapse(HalfEdge.from_mesh(M.triangle()), 0, 1)


# ------------------------------------------------------------------------------ cost
def grid_half_edge(n):
    u, v = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij")
    return HalfEdge.from_mesh(M.grid(np.dstack([u, v, u * v])))


def max_work(he, op, n):
    """Largest work over the inner edges at grid rows/columns 1..2 (valence 4 everywhere)."""
    out = 0
    for i in (1, 2):
        for j in (1, 2):
            a = i * n + j
            for b in (a + 1, a + n):
                out = max(out, op(he, a, b).touched)
    return out


@pytest.mark.parametrize("op", [half_edge_split, half_edge_collapse,
                                lambda he, a, b: half_edge_split(he, a, b, triangles=True)],
                         ids=["split", "collapse", "split triangles"])
def test_work_is_local_not_growing_with_the_mesh(op):
    small, large = grid_half_edge(6), grid_half_edge(60)
    assert large.n_edges > 100 * small.n_edges / 2
    w_small, w_large = max_work(small, op, 6), max_work(large, op, 60)
    assert 0 < w_large <= 100 * 4              # a constant times the valence (4 here)
    assert w_large <= w_small + 20             # the same local pattern: the same cost


def test_bad_arguments_name_the_argument():
    he = HalfEdge.from_mesh(M.cube())
    for op in (half_edge_split, half_edge_collapse):
        with pytest.raises(TypeError, match="he"):
            op(M.cube(), 0, 1)
        with pytest.raises(ValueError, match="a"):
            op(he, 99, 1)
        with pytest.raises(ValueError, match=r"\(0, 7\).*not an edge"):
            op(he, 0, 7)
    with pytest.raises(ValueError, match="t"):
        half_edge_split(he, *M.cube().edges[0].tolist(), 1.5)


def test_exported_names():
    assert sl.mesh.half_edge_split is sl.mesh.representations.half_edge_split
    assert sl.mesh.half_edge_collapse is sl.mesh.representations.half_edge_collapse
