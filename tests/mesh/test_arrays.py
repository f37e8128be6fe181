"""The array mesh (CSR faces) and its vectorized operations against simple reference loops
written here, against trimesh on the same meshes, and against the counts the math predicts."""

import io
from collections import defaultdict

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import splinelab.mesh as M
from splinelab.mesh._adjacency import Adjacency
from splinelab.mesh.obj import _fast_arrays, _read_lines

BASES = {
    "icosphere": lambda: M.icosphere(1),
    "torus quads": lambda: M.torus_grid(5, 4),
    "torus triangles": lambda: M.torus_grid(4, 3, triangles=True),
    "cylinder (quads + n-gons)": lambda: M.cylinder(5),
    "uv sphere (triangles + quads)": lambda: M.uv_sphere(5, 4),
    "open tube": lambda: M.cylinder(6, capped=False),
    "disk": lambda: M.disk(7),
    "grid": lambda: M.grid(np.random.default_rng(0).normal(size=(4, 3, 3))),
}


@st.composite
def shuffled(draw, bases=tuple(BASES)):
    """A base mesh with its vertices renumbered, faces reordered and each face's corners
    rotated at random: the same surface, a different array layout."""
    mesh = BASES[draw(st.sampled_from(bases))]()
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    perm = rng.permutation(mesh.n_vertices)
    verts = np.empty_like(mesh.vertices)
    verts[perm] = mesh.vertices
    faces = []
    for f in (mesh.faces[k] for k in rng.permutation(mesh.n_faces)):
        r = int(rng.integers(len(f)))
        faces.append(tuple(int(perm[v]) for v in f[r:] + f[:r]))
    return M.Mesh(verts, faces)


SETTINGS = settings(max_examples=25, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


# --------------------------------------------------------------------------- references
def ref_edges(faces):
    seen = {}
    for f in faces:
        for i in range(len(f)):
            a, b = f[i], f[(i + 1) % len(f)]
            seen.setdefault((min(a, b), max(a, b)), len(seen))
    return list(seen)


def ref_catmull_clark(vertices, faces):
    """Catmull & Clark (1978) with Hoppe et al.'s boundary rules, one dictionary at a time."""
    p = np.asarray(vertices, float)
    edges = ref_edges(faces)
    index = {e: i for i, e in enumerate(edges)}
    edge_faces = defaultdict(list)
    vertex_faces = defaultdict(list)
    for k, f in enumerate(faces):
        for i in range(len(f)):
            a, b = f[i], f[(i + 1) % len(f)]
            edge_faces[(min(a, b), max(a, b))].append(k)
            vertex_faces[f[i]].append(k)
    fp = np.array([p[list(f)].mean(axis=0) for f in faces])
    ep = []
    for a, b in edges:
        fs = edge_faces[(a, b)]
        if len(fs) == 2:
            ep.append((p[a] + p[b] + fp[fs[0]] + fp[fs[1]]) / 4)
        else:
            ep.append((p[a] + p[b]) / 2)
    vp = p.copy()
    for v in range(len(p)):
        my = [e for e in edges if v in e]
        if not my:
            continue
        border = [e for e in my if len(edge_faces[e]) == 1]
        if border:
            if len(vertex_faces[v]) == 1:
                continue                                    # a corner stays put
            a, b = (e[0] if e[1] == v else e[1] for e in border)
            vp[v] = (p[a] + 6 * p[v] + p[b]) / 8
            continue
        n = len(my)
        q = np.mean([fp[k] for k in vertex_faces[v]], axis=0)
        r = np.mean([(p[a] + p[b]) / 2 for a, b in my], axis=0)
        vp[v] = (q + 2 * r + (n - 3) * p[v]) / n
    nv, ne = len(p), len(edges)
    quads = []
    for k, f in enumerate(faces):
        for i in range(len(f)):
            a, b, z = f[i], f[(i + 1) % len(f)], f[i - 1]
            quads.append((a, nv + index[(min(a, b), max(a, b))], nv + ne + k,
                          nv + index[(min(a, z), max(a, z))]))
    return np.vstack([vp, ep, fp]), quads


# --------------------------------------------------------------------------- storage
def test_faces_are_arrays_with_a_dense_view_for_uniform_meshes():
    ico = M.icosphere(2)
    assert ico.face_array.shape == (320, 3) and ico.face_array.dtype.kind == "i"
    assert M.cube().face_array.shape == (6, 4)
    cyl = M.cylinder(5)
    assert cyl.face_array is None
    assert cyl.face_sizes.tolist() == [4] * 5 + [5, 5]
    assert cyl.face_offsets.tolist() == [0, 4, 8, 12, 16, 20, 25, 30]
    assert cyl.faces[5] == (4, 3, 2, 1, 0)
    with pytest.raises(ValueError):
        ico.face_array[0, 0] = 1


def test_grid_helpers_return_arrays():
    g = M.grid(np.zeros((3, 4, 3)))
    assert isinstance(g.face_array, np.ndarray) and g.face_array.shape == (6, 4)
    assert M.torus_grid(4, 3, triangles=True).face_array.shape == (24, 3)
    assert M.uv_sphere(6, 3).face_sizes.tolist() == [3] * 6 + [4] * 6 + [3] * 6


def test_from_csr_and_its_argument_errors():
    m = M.Mesh.from_csr(np.eye(4), [0, 3, 6], [0, 1, 2, 0, 2, 3])
    assert m.faces == ((0, 1, 2), (0, 2, 3))
    with pytest.raises(ValueError, match="offsets"):
        M.Mesh.from_csr(np.eye(4), [0, 3, 5], [0, 1, 2, 0, 2, 3])
    with pytest.raises(TypeError, match="offsets"):
        M.Mesh.from_csr(np.eye(4), [0.0, 3.0], [0, 1, 2])
    with pytest.raises(ValueError, match=r"faces\[1\] refers to vertex 7"):
        M.Mesh.from_csr(np.eye(4), [0, 3, 6], [0, 1, 2, 0, 2, 7])
    with pytest.raises(ValueError, match=r"faces\[0\] repeats"):
        M.Mesh.from_csr(np.eye(4), [0, 4], [0, 1, 2, 1])


@pytest.mark.parametrize("faces, error, match", [
    (np.array([[0, 1, 2], [0, 1, 1]]), ValueError, r"faces\[1\] repeats"),
    (np.array([[0, 1, 2], [0, 1, 9]]), ValueError, r"faces\[1\] refers to vertex 9"),
    (np.array([[0, 1, 2.5]]), TypeError, r"faces\[0\] must be a sequence of integer"),
    (np.array([[0, 1]]), ValueError, "at least 3"),
    (np.zeros((2, 2, 3), dtype=int), TypeError, "shape"),
    ([(0, 1, 2), (0, 2, 3, 3)], ValueError, r"faces\[1\] repeats"),
    ([(0, 1, 2), (0, 2, 2**70)], ValueError, r"faces\[1\]"),
])
def test_bad_face_arrays_name_the_face(faces, error, match):
    with pytest.raises(error, match=match):
        M.Mesh(np.eye(4, 3), faces)


@given(shuffled())
@SETTINGS
def test_edges_in_first_appearance_order_as_a_loop_finds_them(mesh):
    assert [tuple(e) for e in mesh.edges.tolist()] == ref_edges(mesh.faces)
    table = mesh.edge_table
    pairs = [(f[i], f[(i + 1) % len(f)]) for f in mesh.faces for i in range(len(f))]
    for c, (a, b) in enumerate(pairs):
        assert tuple(mesh.edges[table.corner_edge[c]]) == (min(a, b), max(a, b))
        assert table.forward[c] == (a < b)


@given(shuffled())
@SETTINGS
def test_canonical_and_triangles_match_the_tuple_definitions(mesh):
    want = sorted(f[f.index(min(f)):] + f[:f.index(min(f))] for f in mesh.faces)
    assert list(mesh.canonical().faces) == want
    fan = [(f[0], f[i], f[i + 1]) for f in mesh.faces for i in range(1, len(f) - 1)]
    assert [tuple(t) for t in mesh.triangles().tolist()] == fan


@given(shuffled())
@SETTINGS
def test_adjacency_matches_a_loop(mesh):
    adj = Adjacency(mesh)
    faces_of = defaultdict(list)
    for k, f in enumerate(mesh.faces):
        for i in range(len(f)):
            a, b = f[i], f[(i + 1) % len(f)]
            faces_of[(min(a, b), max(a, b))].append(k)
    for e, (a, b) in enumerate(mesh.edges.tolist()):
        assert adj.faces_of_edge(e) == faces_of[(a, b)]
        assert adj.edge_id(a, b) == e
    for v in range(mesh.n_vertices):
        nbrs = {b if a == v else a for a, b in faces_of if v in (a, b)}
        assert set(adj.neighbours(v)) == nbrs
        assert adj.vertex_faces(v) == [k for k, f in enumerate(mesh.faces) if v in f]


# --------------------------------------------------------------------------- subdivision
@given(shuffled(("icosphere", "torus triangles", "disk")))
@SETTINGS
def test_split_triangles_counts_euler_and_midpoints(mesh):
    out = M.split_triangles(mesh)
    v, e, f = mesh.n_vertices, mesh.n_edges, mesh.n_faces
    assert (out.n_vertices, out.n_edges, out.n_faces) == (v + e, 2 * e + 3 * f, 4 * f)
    assert out.euler_characteristic() == mesh.euler_characteristic()
    idx = {edge: v + i for i, edge in enumerate(ref_edges(mesh.faces))}

    def m(a, b):
        return idx[(min(a, b), max(a, b))]

    want = []
    for a, b, c in mesh.faces:
        want += [(a, m(a, b), m(c, a)), (b, m(b, c), m(a, b)), (c, m(c, a), m(b, c)),
                 (m(a, b), m(b, c), m(c, a))]
    assert out.faces == tuple(want)
    e_arr = mesh.edges
    assert np.allclose(out.vertices[v:], 0.5 * (mesh.vertices[e_arr[:, 0]]
                                                + mesh.vertices[e_arr[:, 1]]))


@given(shuffled())
@SETTINGS
def test_catmull_clark_matches_the_reference_loop(mesh):
    out = M.catmull_clark(mesh)
    verts, quads = ref_catmull_clark(mesh.vertices, mesh.faces)
    assert out.faces == tuple(quads)
    np.testing.assert_allclose(out.vertices, verts, atol=1e-12)


@given(shuffled(("icosphere", "torus quads", "torus triangles", "cylinder (quads + n-gons)",
                 "uv sphere (triangles + quads)")))
@SETTINGS
def test_catmull_clark_counts_on_closed_meshes(mesh):
    v, e, f, c = mesh.n_vertices, mesh.n_edges, mesh.n_faces, mesh.n_corners
    out = M.catmull_clark(mesh)
    assert (out.n_vertices, out.n_edges, out.n_faces) == (v + e + f, 2 * e + c, c)
    assert out.euler_characteristic() == mesh.euler_characteristic()
    ds = M.doo_sabin(mesh)
    assert (ds.n_vertices, ds.n_edges, ds.n_faces) == (c, 2 * c, f + e + v)
    assert ds.euler_characteristic() == mesh.euler_characteristic()


def test_catmull_clark_of_the_cube_counts_and_limit():
    counts = [(M.catmull_clark(M.cube(), k).n_vertices, M.catmull_clark(M.cube(), k).n_faces)
              for k in (1, 2, 3)]
    assert counts == [(26, 24), (98, 96), (386, 384)]
    # the cube's corners (valence 3) converge towards the centre: limit radius below sqrt(3)
    r = [np.linalg.norm(M.catmull_clark(M.cube(), k).vertices[0]) for k in (1, 2, 3, 4)]
    assert all(a > b for a, b in zip(r, r[1:], strict=False)) and r[-1] < np.sqrt(3)
    assert abs(r[-1] - r[-2]) < abs(r[1] - r[0]) / 4                # geometric convergence


# --------------------------------------------------------------------------- half-edge
@given(shuffled())
@SETTINGS
def test_half_edge_arrays_match_a_loop(mesh):
    he = M.HalfEdge.from_mesh(mesh)
    edges = ref_edges(mesh.faces)
    index = {e: i for i, e in enumerate(edges)}

    def half(a, b):
        return 2 * index[(min(a, b), max(a, b))] + (0 if a < b else 1)

    for k, f in enumerate(mesh.faces):
        hs = [half(f[i], f[(i + 1) % len(f)]) for i in range(len(f))]
        assert he.face_half[k] == hs[0]
        assert [int(he.face[h]) for h in hs] == [k] * len(f)
        assert [int(he.next[h]) for h in hs] == hs[1:] + hs[:1]
        assert [int(he.origin[h]) for h in hs] == list(f)
    assert he.to_mesh() == mesh


@pytest.mark.parametrize("faces, kind", [
    ([(0, 1, 2), (0, 1, 3)], "inconsistent orientation"),
    ([(0, 1, 2), (0, 2, 3), (0, 3, 1), (0, 2, 4)], "edge on more than two faces"),
    ([(0, 1, 2), (0, 3, 4)], "non-manifold vertex"),                     # a bow tie
])
def test_half_edge_refuses_what_validate_reports(faces, kind):
    mesh = M.Mesh(np.random.default_rng(1).normal(size=(5, 3)), faces)
    assert kind in M.validate(mesh).kinds()
    with pytest.raises(ValueError, match=kind):
        M.HalfEdge.from_mesh(mesh)


def test_two_closed_fans_at_a_vertex_are_refused():
    """Two octahedra sharing one vertex: every edge has two faces, orientation is
    consistent, but the shared vertex has two separate fans."""
    octa = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5),
            (0, 3, 5)]
    second = [tuple(v + 6 if v != 4 else 4 for v in f) for f in octa]
    second = [tuple(11 if v == 10 else v for v in f) for f in second]
    mesh = M.Mesh(np.random.default_rng(2).normal(size=(12, 3)), octa + second)
    assert "non-manifold vertex" in M.validate(mesh).kinds()
    with pytest.raises(ValueError, match="non-manifold vertex"):
        M.HalfEdge.from_mesh(mesh)


# --------------------------------------------------------------------------- OBJ
@given(shuffled())
@SETTINGS
def test_obj_round_trip_and_bulk_reader_equals_line_reader(mesh):
    text = M.dumps_obj(mesh)
    assert _fast_arrays(text) is not None                       # the bulk path is taken
    assert M.loads_obj(text) == mesh == _read_lines(text)
    slashed = text.replace("\nf ", "\nf  ").replace(" 1 ", " 1/1 ")
    assert M.loads_obj(slashed) == _read_lines(slashed)


@pytest.mark.parametrize("text", [
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",         # out of range
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n",         # repeat
    "v 0 0 0\nv 1 0 0\nv 0 1 nan\nf 1 2 3\n",       # not finite
    "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n",           # two coordinates
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n",           # two corners
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n",         # not an index
])
def test_bad_obj_is_left_to_the_line_reader_which_names_the_line(text):
    assert _fast_arrays(text) is None
    with pytest.raises(ValueError, match="line"):
        M.loads_obj(text)


# --------------------------------------------------------------------------- trimesh
trimesh = pytest.importorskip("trimesh")


def _tm(mesh):
    return trimesh.Trimesh(np.array(mesh.vertices), np.array(mesh.face_array), process=False)


def test_split_triangles_gives_trimesh_subdivide_vertices_and_faces():
    mesh = M.icosphere(2)
    ours = M.split_triangles(mesh)
    v, f = trimesh.remesh.subdivide(mesh.vertices, mesh.face_array)
    assert np.allclose(np.unique(np.round(ours.vertices, 12), axis=0),
                       np.unique(np.round(v, 12), axis=0))
    # same triangles, written as sets of vertex positions
    def tri_set(verts, faces):
        return {frozenset(map(tuple, np.round(verts[t], 9).tolist())) for t in faces}

    assert tri_set(ours.vertices, ours.face_array) == tri_set(v, f)


@pytest.mark.parametrize("make", [lambda: M.icosphere(2), lambda: M.disk(9),
                                  lambda: M.torus_grid(6, 4, triangles=True)])
def test_adjacency_and_normals_agree_with_trimesh(make):
    mesh = make()
    tm = _tm(mesh)
    adj = Adjacency(mesh)
    inner = adj.edge_faces[adj.n_edge_faces == 2]
    assert {frozenset(p) for p in inner.tolist()} == {frozenset(p) for p in
                                                      tm.face_adjacency.tolist()}
    for v in range(mesh.n_vertices):
        assert set(adj.neighbours(v)) == set(tm.vertex_neighbors[v])
    np.testing.assert_allclose(M.face_normals(mesh), tm.face_normals, atol=1e-12)


def test_obj_files_read_the_same_by_trimesh():
    mesh = M.icosphere(2)
    kwargs = trimesh.exchange.obj.load_obj(io.StringIO(M.dumps_obj(mesh)),
                                           maintain_order=True)
    loaded = next(iter(kwargs["geometry"].values()))
    np.testing.assert_array_equal(loaded["faces"], mesh.face_array)
    np.testing.assert_allclose(loaded["vertices"], mesh.vertices, atol=1e-12)
    back = M.loads_obj(trimesh.exchange.obj.export_obj(_tm(mesh), digits=17))
    np.testing.assert_array_equal(back.face_array, mesh.face_array)
    np.testing.assert_allclose(back.vertices, mesh.vertices, atol=1e-15)
