"""validate(): each kind of broken mesh is caught and reported where it is; Euler and genus
of closed and open surfaces against hand counts."""

from __future__ import annotations

import numpy as np
import pytest

from splinelab.mesh import Mesh
from splinelab.mesh.examples import box_cylinder, torus_grid
from splinelab.mesh.validate import PROBLEM_KINDS, MeshReport, validate

P = np.random.default_rng(0).normal(size=(12, 3))
CUBE_V = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]
CUBE_F = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


def strip(n, twist):
    """A band of n quads; with ``twist`` the ends are glued reversed: a Möbius strip."""
    top, bot = list(range(n)), list(range(n, 2 * n))
    faces = [(top[i], top[i + 1], bot[i + 1], bot[i]) for i in range(n - 1)]
    faces.append((top[-1], bot[0], top[0], bot[-1]) if twist else
                 (top[-1], top[0], bot[0], bot[-1]))
    return Mesh(np.random.default_rng(n).normal(size=(2 * n, 3)), faces)


def test_good_closed_meshes():
    for mesh, chi, genus in [(Mesh(CUBE_V, CUBE_F), 2, 0), (box_cylinder(), 2, 0),
                             (torus_grid(5, 4), 0, 1), (torus_grid(4, 3, triangles=True), 0, 1)]:
        r = validate(mesh)
        assert r.ok and r.closed and r.manifold and r.oriented and r.orientable, r
        assert r.euler_characteristic == chi == mesh.n_vertices - mesh.n_edges + mesh.n_faces
        assert r.genus == genus and r.components == 1 and r.boundary_loops == 0
        assert "OK" in repr(r) and "**Mesh report: OK**" in r._repr_markdown_()


def test_open_surfaces_count_boundary_loops_and_genus():
    disk = Mesh(CUBE_V, CUBE_F[1:])                       # cube without its bottom
    r = validate(disk)
    assert r.ok and not r.closed and r.boundary_loops == 1 and r.boundary_edges == 4
    assert r.euler_characteristic == 1 and r.genus == 0   # 1 = 2 - 2g - b with g=0, b=1
    band = strip(5, twist=False)                           # an annulus: chi 0, two loops
    r = validate(band)
    assert r.ok and r.boundary_loops == 2 and r.euler_characteristic == 0 and r.genus == 0
    holed = Mesh(torus_grid(5, 4).vertices, torus_grid(5, 4).faces[1:])
    r = validate(holed)                                    # a torus with one face removed
    assert r.ok and r.boundary_loops == 1 and r.genus == 1 and r.euler_characteristic == -1


def test_edge_on_three_faces():
    m = Mesh(P[:5], [(0, 1, 2), (1, 0, 3), (0, 1, 4)])
    r = validate(m)
    [p] = [p for p in r.problems if p.kind == "edge on more than two faces"]
    assert p.where == {"edge": (0, 1), "faces": [0, 1, 2]}
    assert not r.manifold and r.genus is None and "(0, 1)" in repr(r)


def test_isolated_vertex():
    r = validate(Mesh(P[:4], [(0, 1, 2)]))
    [p] = r.problems
    assert p.kind == "isolated vertex" and p.where == {"vertex": 3} and "vertex 3" in str(p)


def test_flipped_face_is_inconsistent_orientation_but_orientable():
    faces = list(CUBE_F)
    faces[3] = faces[3][::-1]                              # turn face 3 inside out
    r = validate(Mesh(CUBE_V, faces))
    bad = [p for p in r.problems if p.kind == "inconsistent orientation"]
    assert len(bad) == 4                                   # each edge of face 3
    assert all(3 in p.where["faces"] for p in bad)
    assert {p.where["edge"] for p in bad} == {(1, 2), (2, 6), (5, 6), (1, 5)}
    assert r.manifold and not r.oriented and r.orientable  # flipping face 3 back fixes it
    assert r.kinds() == {"inconsistent orientation"}


def test_bowtie_vertex_is_non_manifold():
    r = validate(Mesh(P[:5], [(0, 1, 2), (0, 3, 4)]))
    [p] = [p for p in r.problems if p.kind == "non-manifold vertex"]
    assert p.where == {"vertex": 0, "fans": 2}
    assert not r.manifold


def test_moebius_strip_is_non_orientable():
    r = validate(strip(5, twist=True))
    assert "non-orientable" in r.kinds() and not r.orientable and r.genus is None
    assert r.boundary_loops == 1                           # a Möbius strip has one edge


def test_duplicate_face_and_disconnected_pieces():
    r = validate(Mesh(P[:3], [(0, 1, 2), (0, 2, 1)]))      # a two-triangle "pillow"
    assert r.kinds() == {"duplicate face"} and r.problems[0].where == {"faces": [0, 1]}
    assert r.closed and r.euler_characteristic == 2        # still a (degenerate) sphere
    two = Mesh(P[:6], [(0, 1, 2), (3, 4, 5)])
    r = validate(two)
    [p] = r.problems
    assert p.kind == "disconnected" and p.where == {"faces": [0, 1]} and r.components == 2


def test_report_lists_every_problem_kind_it_knows():
    assert len(PROBLEM_KINDS) == 7
    r = validate(Mesh(P[:8], [(0, 1, 2), (1, 0, 3), (0, 1, 4), (5, 6, 7)]))
    assert isinstance(r, MeshReport) and not r.ok
    text = r._repr_markdown_()
    for p in r.problems:
        assert p.kind in PROBLEM_KINDS and p.message in text and str(p) in repr(r)


def test_validate_checks_its_argument():
    with pytest.raises(TypeError, match="mesh"):
        validate([[0, 1, 2]])
