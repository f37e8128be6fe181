"""Box, extrusion and mirror modeling, edge split and collapse: topology, orientation, sizes."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from mesh_checks import all_quads, closed, consistently_oriented, outward, volume

import splinelab as sl
from splinelab import mesh as M


def areas(m):
    return np.linalg.norm(M.face_area_vectors(m), axis=1)


# ----------------------------------------------------------------------------- subdivide
def test_square_subdivides_into_four_squares():
    s = M.subdivide(M.square(2.0))
    assert (s.n_vertices, s.n_faces) == (9, 4) and all_quads(s)
    assert {tuple(p) for p in s.vertices[:, :2].tolist()} == {
        (x, y) for x in (-1, 0, 1) for y in (-1, 0, 1)}
    assert np.allclose(areas(s), 1.0)
    assert np.allclose(M.face_area_vectors(s)[:, :2], 0) and consistently_oriented(s)


def test_subdividing_one_cube_face_keeps_the_solid_watertight():
    c = M.cube()
    s = M.subdivide(c, faces=[5])                    # the x = +1 face
    assert s.n_vertices == 8 + 4 + 1 and s.n_faces == 6 - 1 + 4
    assert closed(s) and consistently_oriented(s) and s.euler_characteristic() == 2
    assert np.isclose(volume(s), 8.0)
    # the four neighbours got the shared midpoints inserted (pentagons), the far face did not
    sizes = sorted(len(f) for f in s.faces)
    assert sizes == [4] * 5 + [5] * 4
    assert np.allclose(s.vertices[-1], [1, 0, 0])    # the centre of the face


@settings(max_examples=15, deadline=None)
@given(st.sampled_from(["cube", "pyramid", "cylinder", "icosphere"]), st.data())
def test_subdivide_preserves_surface_and_topology(name, data):
    m = {"cube": M.cube(), "pyramid": M.pyramid(), "cylinder": M.cylinder(5),
         "icosphere": M.icosphere(0)}[name]
    chosen = data.draw(st.lists(st.integers(0, m.n_faces - 1), min_size=1, max_size=m.n_faces))
    s = M.subdivide(m, chosen)
    assert closed(s) and consistently_oriented(s) and s.euler_characteristic() == 2
    assert np.isclose(volume(s), volume(m))          # planar faces: same solid
    assert np.allclose(M.face_area_vectors(s).sum(axis=0), 0, atol=1e-12)


# ----------------------------------------------------------------------------- extrude
def test_extruding_an_isolated_square_makes_a_box():
    box = M.extrude(M.square(), 0, 0.5, keep_base=True)
    assert (box.n_vertices, box.n_edges, box.n_faces) == (8, 12, 6)
    assert closed(box) and consistently_oriented(box) and outward(box)
    assert np.isclose(volume(box), 0.5)
    open_box = M.extrude(M.square(), 0, 0.5)
    assert open_box.n_faces == 5 and not closed(open_box)


def test_extruding_a_cube_face_grows_the_cube():
    c = M.extrude(M.cube(), 5, 0.75)                 # x = +1 face out to x = 1.75
    assert (c.n_vertices, c.n_faces) == (12, 10)
    assert closed(c) and consistently_oriented(c) and c.euler_characteristic() == 2
    assert np.isclose(volume(c), 8 + 4 * 0.75)
    assert np.isclose(c.vertices[:, 0].max(), 1.75)
    inward = M.extrude(M.cube(), 5, -0.5)            # a negative distance pushes it in
    assert np.isclose(volume(inward), 8 - 4 * 0.5) and closed(inward)


def test_extruding_a_face_group_makes_walls_only_on_its_boundary():
    top = M.subdivide(M.cube(), faces=[1])           # z = +1 face into 4 quads: faces 5..8
    group = [k for k, f in enumerate(top.faces) if np.allclose(top.vertices[list(f), 2], 1)]
    assert len(group) == 4
    e = M.extrude(top, group, 1.0)
    # the 8 rim vertices are copied, the centre just moves; 8 boundary edges get walls
    assert e.n_vertices == top.n_vertices + 8 and e.n_faces == top.n_faces + 8
    assert closed(e) and consistently_oriented(e)
    assert np.isclose(volume(e), 8 + 4)
    used = {v for f in e.faces for v in f}
    assert used == set(range(e.n_vertices))               # no vertex left behind
    assert np.isclose(e.vertices[top.n_vertices - 1, 2], 2.0)   # the old centre moved up


@pytest.mark.parametrize("reverse", [False, True])
def test_extrude_outline_faces_outward_whichever_way_the_outline_turns(reverse):
    square = np.array([[0, 0], [2, 0], [2, 1], [0, 1.0]])
    p = M.extrude_outline(square[::-1] if reverse else square, 3.0)
    assert closed(p) and consistently_oriented(p) and outward(p)
    assert np.isclose(volume(p), 2 * 3) and p.euler_characteristic() == 2


def test_extrude_a_sampled_curve_and_a_slanted_direction():
    circle = sl.NURBS.circle((0.0, 0.0), 1.0)
    p = M.extrude_outline(circle, 2.0, samples=401)
    assert closed(p) and consistently_oriented(p)
    assert abs(volume(p) - np.pi * 2.0) < 1e-3
    slanted = M.extrude_outline([[0, 0], [1, 0], [1, 1], [0, 1]], 2.0, direction=(0, 1, 1))
    assert np.isclose(volume(slanted), 2.0 / np.sqrt(2))   # base area × height along z
    assert closed(slanted) and consistently_oriented(slanted)


def test_open_polyline_extrudes_to_a_ribbon():
    r = M.extrude_outline([[0, 0], [1, 0], [2, 1], [3, 1]], 1.0, closed=False)
    assert r.n_faces == 3 and not closed(r) and consistently_oriented(r)
    assert r.euler_characteristic() == 1


# ----------------------------------------------------------------------------- mirror
def half_cube():
    """[0, 1] x [-1, 1]^2: the cube's x >= 0 half, open on the plane x = 0."""
    c = M.cube(center=(0, 0, 0))
    v = np.array(c.vertices)
    v[:, 0] = np.maximum(v[:, 0], 0)
    faces = [f for f in c.faces if not np.all(v[list(f), 0] == 0)]
    return M.Mesh(v, faces)


def test_mirror_welds_the_seam_into_a_closed_solid():
    h = half_cube()
    assert not closed(h)
    m = M.mirror(h, normal=(1, 0, 0))
    assert m.n_vertices == 8 + 4                     # the 4 seam vertices are shared
    assert closed(m) and consistently_oriented(m) and outward(m)
    assert np.isclose(volume(m), 8.0)
    unwelded = M.mirror(h, weld=False)
    assert unwelded.n_vertices == 16 and not closed(unwelded)


def test_mirrored_faces_are_reversed_so_normals_reflect():
    t = M.Mesh([[1, 0, 0], [2, 0, 0], [1, 1, 1.0]], [(0, 1, 2)])
    n = np.array([0.0, 1.0, 1.0]) / np.sqrt(2)
    m = M.mirror(t, normal=n, point=(0, 0, -1))
    a = M.face_area_vectors(m)
    reflect = np.eye(3) - 2 * np.outer(n, n)
    assert np.allclose(a[1], reflect @ a[0])         # R n, not -R n
    assert np.allclose(m.vertices[3:], (m.vertices[:3] - [0, 0, -1]) @ reflect + [0, 0, -1])


# ----------------------------------------------------------------------------- split / collapse
def test_split_edge_inserts_one_vertex_into_both_faces():
    c = M.cube()
    a, b = (int(x) for x in c.edges[0])
    s = M.split_edge(c, a, b, 0.25)
    assert (s.n_vertices, s.n_edges, s.n_faces) == (9, 13, 6)
    assert np.allclose(s.vertices[8], 0.75 * c.vertices[a] + 0.25 * c.vertices[b])
    assert sum(8 in f for f in s.faces) == 2
    assert closed(s) and consistently_oriented(s) and np.isclose(volume(s), 8)


def test_split_edge_in_triangle_mode_keeps_a_triangle_mesh():
    ico = M.icosphere(0)
    s = M.split_edge(ico, 0, 11, triangles=True)
    assert all(len(f) == 3 for f in s.faces)
    assert (s.n_vertices, s.n_edges, s.n_faces) == (13, 33, 22)
    assert closed(s) and consistently_oriented(s) and s.euler_characteristic() == 2


def test_collapse_edge_removes_a_vertex_three_edges_and_two_triangles():
    ico = M.icosphere(1)
    a, b = (int(x) for x in ico.edges[3])
    c = M.collapse_edge(ico, a, b)
    assert (c.n_vertices, c.n_edges, c.n_faces) == (ico.n_vertices - 1, ico.n_edges - 3,
                                                    ico.n_faces - 2)
    assert closed(c) and consistently_oriented(c) and c.euler_characteristic() == 2
    assert np.allclose(c.vertices[min(a, b) if a < b else a - 1],
                       0.5 * (ico.vertices[a] + ico.vertices[b]))


def test_collapse_refuses_to_pinch():
    tet = M.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]],
                 [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)])
    # every edge of a tetrahedron: the links of its ends share the opposite edge
    for a, b in tet.edges.tolist():
        c, d = sorted(set(range(4)) - {a, b})
        with pytest.raises(ValueError, match=rf"\({a}, {b}\).*link condition.*edge \({c}, {d}\)"):
            M.collapse_edge(tet, a, b)
    # a tetrahedron with face (1, 2, 3) coned to a new vertex 4: 1 and 2 share the neighbour
    # 3, which is not the opposite corner of either triangle on edge 12 (link condition)
    coned = M.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0], [0.4, 0.4, 0.4]],
                   [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 4), (2, 3, 4), (3, 1, 4)])
    assert closed(coned) and consistently_oriented(coned)
    with pytest.raises(ValueError, match="link condition"):
        M.collapse_edge(coned, 1, 2)


@settings(max_examples=20, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 10**6), st.floats(0.1, 0.9)), min_size=1, max_size=6))
def test_random_splits_and_collapses_keep_a_closed_sphere(ops):
    m = M.icosphere(1)
    for pick, t in ops:
        a, b = (int(x) for x in m.edges[pick % m.n_edges])
        m = M.split_edge(m, a, b, t, triangles=True)
        a, b = (int(x) for x in m.edges[(pick // 7) % m.n_edges])
        try:
            m = M.collapse_edge(m, a, b, t)
        except ValueError:
            pass
        assert closed(m) and consistently_oriented(m) and m.euler_characteristic() == 2


@pytest.mark.parametrize("call,exc,word", [
    (lambda: M.extrude(M.cube(), 6), ValueError, "faces"),
    (lambda: M.extrude("cube", 0), TypeError, "mesh"),
    (lambda: M.subdivide(M.cube(), []), ValueError, "faces"),
    (lambda: M.split_edge(M.cube(), 0, 7), ValueError, "edge"),
    (lambda: M.split_edge(M.cube(), 0, 1, 1.5), ValueError, "t"),
    (lambda: M.mirror(M.cube(), normal=(0, 0, 0)), ValueError, "normal"),
    (lambda: M.extrude_outline([[0, 0], [1, 0]], 1.0), ValueError, "outline"),
    (lambda: M.extrude_outline([[0, 0], [1, 0], [0, 1]], -1.0), ValueError, "height")])
def test_bad_input_names_the_argument(call, exc, word):
    with pytest.raises(exc, match=word):
        call()
