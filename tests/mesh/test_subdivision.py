"""Doo–Sabin and Catmull–Clark: counts, hand-computed positions, topology and orientation
preserved, convergence to the biquadratic / bicubic B-spline surface on regular grids."""

from itertools import permutations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from mesh_checks import all_quads, closed, consistently_oriented, outward, volume

from splinelab import mesh as M
from splinelab.surfaces import BSplinePatch


def point_set(points, digits=12):
    return sorted(tuple(np.round(p, digits) + 0.0) for p in np.asarray(points))


def signed_perms(base):
    """Every coordinate permutation of base with every sign choice on its nonzero entries."""
    out = set()
    for p in permutations(base):
        for signs in np.ndindex(2, 2, 2):
            q = tuple(x * (-1) ** s for x, s in zip(p, signs, strict=True))
            out.add(tuple(np.round(q, 12) + 0.0))
    return sorted(out)


# ----------------------------------------------------------------------------- the cube
def test_catmull_clark_cube_counts():
    c = M.catmull_clark(M.cube())
    assert (c.n_vertices, c.n_edges, c.n_faces) == (26, 48, 24)
    assert all_quads(c) and closed(c) and consistently_oriented(c) and outward(c)


def test_catmull_clark_cube_positions_by_hand():
    """Cube [-1, 1]^3, worked by hand:
    face point of x = +1: (1, 0, 0);
    edge point of (1, 1, ±1): ((1,1,1) + (1,1,-1) + (1,0,0) + (0,1,0)) / 4 = (3/4, 3/4, 0);
    corner (1, 1, 1), n = 3: Q = (1/3)(1,1,1), R = (2/3)(1,1,1), (Q + 2R + 0 S)/3 = 5/9 (1,1,1).
    """
    c = M.catmull_clark(M.cube())
    assert point_set(c.vertices[:8]) == signed_perms((5 / 9, 5 / 9, 5 / 9))
    assert point_set(c.vertices[8:20]) == signed_perms((0.75, 0.75, 0.0))
    assert point_set(c.vertices[20:]) == signed_perms((1.0, 0.0, 0.0))
    # the old corners keep their order: vertex i moves straight towards the centre
    assert np.allclose(c.vertices[:8], M.cube().vertices * 5 / 9)


def test_doo_sabin_cube_counts_and_positions():
    """V' = sum of face sizes = 24, F' = F + E + V = 6 + 12 + 8 = 26, E' = 4E = 48.
    Corner (1, 1, 1) in face x = +1 (centroid (1, 0, 0), edge midpoints (1, 1, 0), (1, 0, 1)):
    ((1,1,1) + (1,1,0) + (1,0,1) + (1,0,0)) / 4 = (1, 1/2, 1/2)."""
    for rule in M.subdivision.DOO_SABIN_RULES:    # on a cube all three rules agree
        d = M.doo_sabin(M.cube(), rule=rule)
        assert (d.n_vertices, d.n_edges, d.n_faces) == (24, 48, 26)
        assert point_set(d.vertices) == signed_perms((1.0, 0.5, 0.5))
        assert closed(d) and consistently_oriented(d) and outward(d)
        sizes = [len(f) for f in d.faces]
        assert sizes == [4] * 6 + [4] * 12 + [3] * 8    # F-, E- and V-faces
        assert list(M.extraordinary_faces(d)) == list(range(18, 26))


def test_rules_differ_after_the_first_step_and_on_triangles():
    a, b, n = (M.doo_sabin(M.cube(), 2, rule=r) for r in M.subdivision.DOO_SABIN_RULES)
    assert not np.allclose(a.vertices, n.vertices)
    ico = M.icosphere(0)
    assert not np.allclose(M.doo_sabin(ico, rule="average").vertices,
                           M.doo_sabin(ico, rule="doo-sabin").vertices)


# ----------------------------------------------------------------------------- counts, topology
MESHES = {"cube": M.cube(), "pyramid": M.pyramid(), "cylinder": M.cylinder(5),
          "icosphere": M.icosphere(0), "uv_sphere": M.uv_sphere(6, 4)}


@settings(max_examples=20, deadline=None)
@given(st.sampled_from(sorted(MESHES)), st.integers(1, 2))
def test_catmull_clark_counts_topology_and_shrinking(name, levels):
    m = MESHES[name]
    s = m
    for _ in range(levels):
        V, E, F = s.n_vertices, s.n_edges, s.n_faces
        corners = sum(len(f) for f in s.faces)
        s = M.catmull_clark(s)
        assert (s.n_vertices, s.n_edges, s.n_faces) == (V + E + F, 2 * E + corners, corners)
    assert all_quads(s) and closed(s) and consistently_oriented(s)
    assert s.euler_characteristic() == m.euler_characteristic()
    assert 0 < volume(s) < volume(m)                  # averaging moves points inside the hull
    assert s == M.catmull_clark(m, levels)


@settings(max_examples=20, deadline=None)
@given(st.sampled_from(sorted(MESHES)), st.integers(1, 2),
       st.sampled_from(M.subdivision.DOO_SABIN_RULES))
def test_doo_sabin_counts_topology_and_shrinking(name, levels, rule):
    m = MESHES[name]
    s = m
    for _ in range(levels):
        V, E, F = s.n_vertices, s.n_edges, s.n_faces
        s = M.doo_sabin(s, rule=rule)
        assert (s.n_vertices, s.n_edges, s.n_faces) == (2 * E, 4 * E, F + E + V)
    assert closed(s) and consistently_oriented(s)
    assert s.euler_characteristic() == m.euler_characteristic()
    assert 0 < volume(s) < volume(m)


def test_level_zero_is_the_identity_and_input_is_untouched():
    c = M.cube()
    before = np.array(c.vertices)
    assert M.catmull_clark(c, 0) == c and M.doo_sabin(c, 0) == c
    M.catmull_clark(c, 2)
    assert np.array_equal(c.vertices, before)


# ----------------------------------------------------------------------------- boundaries
def test_catmull_clark_on_a_square_keeps_corners_and_halves_edges():
    s = M.catmull_clark(M.square(2.0))
    assert point_set(s.vertices) == point_set(M.subdivide(M.square(2.0)).vertices)
    assert consistently_oriented(s) and s.euler_characteristic() == 1


def test_catmull_clark_boundary_follows_the_cubic_bspline_curve_rule():
    d = M.disk(6)
    s = M.catmull_clark(d)
    rim = d.vertices[1:]
    # rim vertex i: (rim[i-1] + 6 rim[i] + rim[i+1]) / 8, independent of the interior
    want = (np.roll(rim, 1, axis=0) + 6 * rim + np.roll(rim, -1, axis=0)) / 8
    assert np.allclose(s.vertices[1:7], want)
    assert consistently_oriented(s) and not closed(s) and s.euler_characteristic() == 1


def test_doo_sabin_open_grid_loses_its_boundary_ring():
    g = M.grid(np.random.default_rng(0).normal(size=(4, 5, 3)))
    d = M.doo_sabin(g)
    # 12 faces -> 48 points, a 6 x 8 grid of (5 * 7 = 35) quads: 12 F + 17 inner E + 6 inner V
    assert d.n_vertices == 48 and d.n_faces == 12 + 17 + 6 and all_quads(d)
    assert consistently_oriented(d) and d.euler_characteristic() == 1


def test_non_manifold_and_bad_arguments_are_rejected():
    fan = M.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1.0]],
                 [(0, 1, 2), (1, 0, 3), (0, 1, 4)])
    with pytest.raises(ValueError, match="manifold"):
        M.catmull_clark(fan)
    with pytest.raises(ValueError, match="rule"):
        M.doo_sabin(M.cube(), rule="chaikin")
    with pytest.raises(ValueError, match="levels"):
        M.catmull_clark(M.cube(), -1)
    with pytest.raises(TypeError, match="mesh"):
        M.doo_sabin(np.zeros((3, 3)))


# ----------------------------------------------------------------------------- extraordinary
def test_extraordinary_vertices():
    c = M.cube()
    assert list(M.extraordinary_vertices(c)) == list(range(8))       # valence 3
    assert list(M.extraordinary_vertices(M.catmull_clark(c, 2))) == list(range(8))
    assert list(M.extraordinary_vertices(M.pyramid())) == [0, 1, 2, 3]  # apex has valence 4
    assert len(M.extraordinary_vertices(M.grid(np.zeros((4, 4, 3))))) == 0
    # a triangle's face point becomes a valence-3 vertex
    s = M.catmull_clark(M.pyramid())
    tri_points = [s.n_vertices - 5 + k for k in range(1, 5)]
    assert set(tri_points) <= set(M.extraordinary_vertices(s))
    assert np.array_equal(M.valences(c), [3] * 8)


# ----------------------------------------------------------------------------- convergence
def random_net(n=8, seed=3):
    u, v = np.meshgrid(np.arange(n, dtype=float), np.arange(n, dtype=float), indexing="ij")
    z = np.random.default_rng(seed).normal(size=(n, n))
    return np.stack([u, v, z], axis=-1)


@pytest.mark.parametrize("scheme,degree", [("catmull-clark", 3), ("doo-sabin", 2)])
def test_refined_nets_define_the_same_bspline_surface(scheme, degree):
    """On a regular grid one step is one midpoint knot insertion: the refined net, read as a
    uniform B-spline net on the halved knots, is the same surface (Lane–Riesenfeld)."""
    net = random_net()
    n = net.shape[0]
    knots = M.greville_knots(np.arange(n), degree)
    limit = BSplinePatch(knots, knots, net, degree, degree)
    s = np.linspace(2, n - 3, 13)                     # away from the boundary rules
    for levels in (1, 2, 3):
        r, u, v = M.subdivide_net(net, levels, scheme)
        assert np.allclose(np.diff(u), 0.5**levels) and np.allclose(np.diff(v), 0.5**levels)
        refined = BSplinePatch(M.greville_knots(u, degree), M.greville_knots(v, degree), r,
                               degree, degree)
        assert np.allclose(refined(s, s), limit(s, s), atol=1e-12)


@pytest.mark.parametrize("scheme,degree,rule", [("catmull-clark", 3, "average"),
                                                ("doo-sabin", 2, "average"),
                                                ("doo-sabin", 2, "doo-sabin")])
def test_control_points_converge_to_the_limit_surface_quadratically(scheme, degree, rule):
    net = random_net()
    n = net.shape[0]
    knots = M.greville_knots(np.arange(n), degree)
    limit = BSplinePatch(knots, knots, net, degree, degree)
    gaps = []
    for levels in range(1, 5):
        r, u, v = M.subdivide_net(net, levels, scheme, rule=rule)
        iu, iv = (u >= 2) & (u <= n - 3), (v >= 2) & (v <= n - 3)
        gaps.append(np.abs(limit(u[iu], v[iv]) - r[np.ix_(iu, iv)]).max())
    ratios = np.array(gaps[:-1]) / np.array(gaps[1:])
    assert np.allclose(ratios, 4, rtol=0.1), ratios   # O(h^2), h halves per level


def test_the_notes_doo_sabin_rule_misses_the_quadratic_bspline():
    """(v + centroid)/2 weights a quad's corners (5, 1, 1, 1)/8 instead of (9, 3, 3, 1)/16:
    the gap to the biquadratic B-spline does not shrink."""
    net = random_net()
    n = net.shape[0]
    knots = M.greville_knots(np.arange(n), 2)
    limit = BSplinePatch(knots, knots, net, 2, 2)
    gaps = []
    for levels in (2, 4):
        r, u, v = M.subdivide_net(net, levels, "doo-sabin", rule="notes")
        iu, iv = (u >= 2) & (u <= n - 3), (v >= 2) & (v <= n - 3)
        gaps.append(np.abs(limit(u[iu], v[iv]) - r[np.ix_(iu, iv)]).max())
    assert gaps[1] > 0.5 * gaps[0] > 0.01


def test_greville_knots():
    k = M.greville_knots([0.25, 0.75, 1.25, 1.75], 2)
    assert np.allclose(k, [-0.5, 0, 0.5, 1, 1.5, 2, 2.5])
    assert np.allclose((k[1:-2] + k[2:-1]) / 2, [0.25, 0.75, 1.25, 1.75])
