"""Mesh primitives: counts, closedness, outward orientation, sizes against closed forms."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from mesh_checks import closed, consistently_oriented, outward, volume

from splinelab import mesh as M

SOLIDS = {
    "cube": (M.cube(), 8.0),
    "pyramid": (M.pyramid(2.0, 3.0), 4.0 * 3.0 / 3),
    "cylinder": (M.cylinder(6, radius=1.0, height=2.0), 6 / 2 * np.sin(2 * np.pi / 6) * 2.0),
    "uv_sphere": (M.uv_sphere(12, 6), None),
    "icosphere": (M.icosphere(2), None),
}


@pytest.mark.parametrize("name", SOLIDS)
def test_solids_are_closed_outward_and_have_euler_characteristic_two(name):
    m, vol = SOLIDS[name]
    assert m.vertices.shape[1] == 3
    assert closed(m) and consistently_oriented(m) and outward(m)
    assert m.euler_characteristic() == 2
    assert volume(m) > 0
    assert np.isclose(M.signed_volume(m), volume(m))
    if vol is not None:
        assert np.isclose(volume(m), vol)


@pytest.mark.parametrize("name,area,chi", [("triangle", np.sqrt(3) / 4, 1), ("square", 1.0, 1),
                                           ("disk", 8 / 2 * np.sin(2 * np.pi / 8), 1)])
def test_flat_primitives_face_up(name, area, chi):
    m = M.disk(8) if name == "disk" else getattr(M, name)()
    assert np.allclose(m.vertices[:, 2], 0)
    assert consistently_oriented(m) and not closed(m)
    a = M.face_area_vectors(m)
    assert np.allclose(a[:, :2], 0) and np.all(a[:, 2] > 0)
    assert np.isclose(a[:, 2].sum(), area)
    assert m.euler_characteristic() == chi


def test_cube_is_the_cube():
    c = M.cube()
    assert {tuple(p) for p in c.vertices.tolist()} == {
        (x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)}
    assert (c.n_vertices, c.n_edges, c.n_faces) == (8, 12, 6)
    # every face lies in one coordinate plane x, y or z = ±1, each plane once
    planes = set()
    for f in c.faces:
        q = c.vertices[list(f)]
        axis = int(np.flatnonzero(np.ptp(q, axis=0) == 0)[0])
        planes.add((axis, q[0, axis]))
    assert len(planes) == 6


def test_sphere_counts_and_radius():
    s = M.uv_sphere(10, 5, radius=2.0, center=(1, 2, 3))
    assert s.n_vertices == 2 + 4 * 10 and s.n_faces == 10 * 5
    assert np.allclose(np.linalg.norm(s.vertices - [1, 2, 3], axis=1), 2.0)
    for level in range(3):
        ico = M.icosphere(level)
        assert (ico.n_vertices, ico.n_edges, ico.n_faces) == (
            10 * 4**level + 2, 30 * 4**level, 20 * 4**level)
        assert np.allclose(np.linalg.norm(ico.vertices, axis=1), 1.0)
        assert all(len(f) == 3 for f in ico.faces)
    # refined spheres approach the ball's volume from below
    vols = [volume(M.icosphere(k)) for k in range(4)]
    assert all(a < b < 4 / 3 * np.pi for a, b in zip(vols, vols[1:], strict=False))
    assert abs(vols[-1] - 4 / 3 * np.pi) < 0.05


def test_icosahedron_is_regular():
    ico = M.icosphere(0)
    e = ico.edges
    lengths = np.linalg.norm(ico.vertices[e[:, 0]] - ico.vertices[e[:, 1]], axis=1)
    assert np.allclose(lengths, lengths[0])
    assert set(np.bincount(e.reshape(-1))) == {5}


def test_open_cylinder_is_a_tube():
    t = M.cylinder(7, capped=False)
    assert consistently_oriented(t) and not closed(t)
    assert t.euler_characteristic() == 0 and t.n_faces == 7


@settings(max_examples=25, deadline=None)
@given(n=st.integers(3, 40), r=st.floats(0.1, 5), h=st.floats(0.1, 5))
def test_cylinder_volume_is_the_prism_volume(n, r, h):
    c = M.cylinder(n, radius=r, height=h)
    assert closed(c) and consistently_oriented(c) and outward(c)
    assert np.isclose(volume(c), n / 2 * r * r * np.sin(2 * np.pi / n) * h)


def test_grid_indexing_and_orientation():
    u, v = np.meshgrid(np.arange(3.0), np.arange(4.0), indexing="ij")
    g = M.grid(np.stack([u, v, np.zeros_like(u)], axis=-1))
    assert g.n_vertices == 12 and g.n_faces == 6
    assert np.allclose(g.vertices[1 * 4 + 2], [1, 2, 0])
    assert np.all(M.face_area_vectors(g)[:, 2] > 0)


@pytest.mark.parametrize("call,word", [
    (lambda: M.disk(2), "n"), (lambda: M.cube(-1.0), "size"),
    (lambda: M.cube(center=(0, 0)), "center"),
    (lambda: M.uv_sphere(8, 1), "n_v"), (lambda: M.icosphere(-1), "level"),
    (lambda: M.cylinder(3, radius=0), "radius"), (lambda: M.grid(np.zeros((3, 3))), "points")])
def test_bad_input_names_the_argument(call, word):
    with pytest.raises(ValueError, match=word):
        call()
