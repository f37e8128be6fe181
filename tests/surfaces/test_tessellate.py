"""Tessellation: the four grid methods against patch evaluation, operation counts (run by
counting numbers) against hand derivations, adaptive subdivision, cracks and stitching."""

import io
from collections import Counter

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import splinelab as sl
from splinelab.surfaces import BezierPatch, BicubicPatch
from splinelab.surfaces import tessellate as ts

NET = np.random.default_rng(5).normal(size=(4, 4, 3))


def reference_grid(net, n):
    t = np.linspace(0, 1, n + 1)
    return BezierPatch(net)(t, t)


# ------------------------------------------------------------------------ counting numbers
def test_counted_numbers_count_each_operation():
    c = ts.OpCounter()
    a, b = c.wrap([2.0, 3.0])
    r = (a + b) * 2.0 - a / b + (-a)          # +, *, -, /, + : negation is free
    assert float(r) == pytest.approx((2 + 3) * 2 - 2 / 3 - 2)
    assert c.counts == (3, 2)
    arr = c.wrap(np.ones((4, 3)))
    _ = 0.5 * (arr + arr)                      # elementwise: 12 adds, 12 multiplies
    assert c.counts == (15, 14)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, 9), dim=st.integers(1, 4))
def test_direct_and_forward_match_patch_evaluation(seed, n, dim):
    net = np.random.default_rng(seed).normal(size=(4, 4, dim))
    ref = reference_grid(net, n)
    np.testing.assert_allclose(ts.grid_direct(net, n), ref, atol=1e-13)
    np.testing.assert_allclose(ts.grid_direct(net, n, amortize=False), ref, atol=1e-13)
    np.testing.assert_allclose(ts.grid_forward(net, n), ref, atol=1e-11)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), levels=st.integers(0, 4))
def test_subdivision_methods_match_patch_evaluation(seed, levels):
    net = np.random.default_rng(seed).normal(size=(4, 4, 3))
    ref = reference_grid(net, 2**levels)
    np.testing.assert_allclose(ts.grid_de_casteljau(net, levels), ref, atol=1e-13)
    np.testing.assert_allclose(ts.grid_central(net, levels), ref, atol=1e-12)


def hand_counts(n, d):
    """(adds, mults) of each method for an (n+1)² grid in dimension d, derived by hand.

    Bernstein values: 1 add (1 - t), 8 multiplies. A linear combination of 4 points:
    4d multiplies, 3d adds. Curves-of-curves methods march 4 control curves and n+1 curves.
    """
    m = n + 1
    lc = (3 * d, 4 * d)
    per_point = (2 * 1 + 5 * lc[0], 2 * 8 + 5 * lc[1])              # 4 rows + 1 column
    direct_pp = (m * m * per_point[0], m * m * per_point[1])
    direct_am = (m * 1 + 4 * m * lc[0] + m * m * lc[0], m * 8 + 4 * m * lc[1] + m * m * lc[1])
    curves = 4 + m
    # forward: a (3 adds, 1 mult), b (2, 2), c (1, 1), Δ1 (2, 3), Δ3 (0, 1), Δ2 (1, 1);
    # marching: n + (n - 1) + (n - 2) adds
    forward = (curves * d * (9 + 3 * n - 3), curves * d * 9)
    out = {"direct (per point)": direct_pp, "direct (amortized)": direct_am,
           "forward differencing": forward}
    levels = int(np.log2(n))
    if 2**levels == n:
        # de Casteljau: (4^L - 1)/3 patch splits, 4 + 8 curve halvings of 6 midpoints each
        halvings = (4**levels - 1) // 3 * 12 * 6 * d
        out["de Casteljau"] = (halvings, halvings)
        # central: 2 setups (2 adds, 2 mults) + 2^L - 1 midpoints (3 adds, 2 mults)
        # + rescaling E at the points of every level but the last
        rescale = sum(2 ** (level + 1) + 1 for level in range(levels - 1))
        out["central differencing"] = (curves * d * (4 + 3 * (n - 1)),
                                       curves * d * (4 + 2 * (n - 1) + rescale))
    return out


@pytest.mark.parametrize("n", [2, 4, 8])
@pytest.mark.parametrize("dim", [1, 3])
def test_counted_operations_agree_with_hand_derivations(n, dim):
    net = np.random.default_rng(n).normal(size=(4, 4, dim))
    levels = int(np.log2(n))
    for name, (adds, mults) in hand_counts(n, dim).items():
        c = ts.OpCounter()
        run = {"direct (per point)": lambda c: ts.grid_direct(net, n, amortize=False, counter=c),
               "direct (amortized)": lambda c: ts.grid_direct(net, n, counter=c),
               "forward differencing": lambda c: ts.grid_forward(net, n, counter=c),
               "de Casteljau": lambda c: ts.grid_de_casteljau(net, levels, counter=c),
               "central differencing": lambda c: ts.grid_central(net, levels, counter=c)}[name]
        grid = run(c)
        np.testing.assert_allclose(grid, reference_grid(net, n), atol=1e-12)
        assert c.counts == (adds, mults), name


def test_operation_counts_table_for_the_notes_grid():
    table = ts.operation_counts(NET)
    ref = reference_grid(NET, 8)
    for row in table.values():
        np.testing.assert_allclose(row["grid"], ref, atol=1e-12)
    # the claim of [MESH]: central differencing is far cheaper than direct evaluation
    direct, central = table["direct (per point)"], table["central differencing"]
    assert central["adds"] < direct["adds"] / 3 and central["mults"] < direct["mults"] / 6
    assert ts.NOTES_COUNTS == {"direct": (3978, 8586), "central": (1506, 1488)}
    # the direct figure of [MESH] is 106 multiplies per grid point and 49 adds + 9
    assert 8586 == 81 * 106 and 3978 == 81 * 49 + 9


def test_uniform_methods_reject_bad_input():
    with pytest.raises(ValueError, match="net"):
        ts.grid_direct(np.zeros((3, 4, 3)))
    with pytest.raises(ValueError, match="levels"):
        ts.grid_central(NET, -1)
    with pytest.raises((ValueError, TypeError), match="n"):
        ts.grid_forward(NET, 0)


# ------------------------------------------------------------------------ adaptive
@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), nu=st.integers(1, 4), nv=st.integers(1, 4))
def test_flatness_bounds_the_distance_to_the_corner_quad(seed, nu, nv):
    net = np.random.default_rng(seed).normal(size=(nu + 1, nv + 1, 3))
    s = np.linspace(0, 1, 41)
    q = BezierPatch(net)(s, s)
    a, b = s[:, None, None], s[None, :, None]
    quad = ((1 - a) * (1 - b) * net[0, 0] + a * (1 - b) * net[-1, 0]
            + (1 - a) * b * net[0, -1] + a * b * net[-1, -1])
    assert np.linalg.norm(q - quad, axis=-1).max() <= ts.flatness(net) + 1e-12


def test_split_net_halves_reproduce_the_patch():
    left, right = ts.split_net(NET, 0)
    s = np.linspace(0, 1, 11)
    np.testing.assert_allclose(BezierPatch(left)(s, s), BezierPatch(NET)(s / 2, s), atol=1e-13)
    np.testing.assert_allclose(BezierPatch(right)(s, s), BezierPatch(NET)(0.5 + s / 2, s),
                               atol=1e-13)


@pytest.mark.parametrize("tol", [0.5, 0.02])
def test_adaptive_leaves_tile_the_domain_and_are_flat(tol):
    patch = BezierPatch(NET)
    leaves = ts.subdivide_adaptive(patch, tol)
    assert sum((lf.u1 - lf.u0) * (lf.v1 - lf.v0) for lf in leaves) == pytest.approx(1.0)
    s = np.linspace(0, 1, 5)
    for lf in leaves:
        assert ts.flatness(lf.net) <= tol
        want = patch(lf.u0 + s * (lf.u1 - lf.u0), lf.v0 + s * (lf.v1 - lf.v0))
        np.testing.assert_allclose(BezierPatch(lf.net)(s, s), want, atol=1e-12)
        # [UCT]: splits alternate u, v, u, ... so widths follow the depth
        assert lf.u1 - lf.u0 == 0.5 ** ((lf.depth + 1) // 2)
        assert lf.v1 - lf.v0 == 0.5 ** (lf.depth // 2)
    assert len(ts.subdivide_adaptive(patch, tol / 10)) > len(leaves)


def test_adaptive_accepts_bicubic_patches_and_rejects_others():
    hermite = BicubicPatch(NET, "hermite")
    leaves = ts.subdivide_adaptive(hermite, 0.1)
    lf = leaves[0]
    np.testing.assert_allclose(lf.net[0, 0], hermite(lf.u0, lf.v0), atol=1e-12)
    with pytest.raises(TypeError, match="patch"):
        ts.subdivide_adaptive(sl.surfaces.sphere(), 0.1)
    with pytest.raises(ValueError, match="tol"):
        ts.subdivide_adaptive(NET, 0.0)


def edge_use(faces):
    use = Counter()
    for f in faces:
        for i in range(3):
            use[tuple(sorted((int(f[i]), int(f[(i + 1) % 3]))))] += 1
    return use


def euler(vertices, faces):
    return len(vertices) - len(edge_use(faces)) + len(faces)


def two_patches():
    rng = np.random.default_rng(2)
    a, b = rng.normal(size=(2, 4, 4, 3))
    b[0] = a[-1]                                  # C0 along a's u = 1 edge
    return a, b


def test_cracks_open_between_patches_refined_to_different_levels():
    a, b = two_patches()
    tess = ts.AdaptiveTessellation([BezierPatch(a), BezierPatch(b)], [1.0, 0.01])
    assert tess.shared == [(0, "u1", 1, "u0", False)]
    gaps = tess.cracks()
    assert gaps.size > 0 and gaps.max() > 1e-3
    v, f = tess.mesh(stitch=False)
    use = edge_use(f)
    # T-junctions: the fine side's edges and the coarse chord are all used only once, so
    # the open boundary is longer than the outer rim of the two-patch surface
    stitched_v, stitched_f = tess.mesh(stitch=True)
    s_use = edge_use(stitched_f)
    assert set(s_use.values()) <= {1, 2} and set(use.values()) <= {1, 2}
    assert sum(c == 1 for c in use.values()) > sum(c == 1 for c in s_use.values())
    # stitched: one disc (V - E + F = 1) whose boundary is the outer rim only
    assert euler(stitched_v, stitched_f) == 1
    rim = [e for e, c in s_use.items() if c == 1]
    ends = Counter(i for e in rim for i in e)
    assert set(ends.values()) == {2}               # a single closed boundary loop...
    # ... and no boundary vertex lies inside the shared edge (the seam is closed)
    seam = BezierPatch(a)(1.0, np.linspace(0, 1, 200))
    inner = [i for i in ends if not np.allclose(stitched_v[i], seam[0])
             and not np.allclose(stitched_v[i], seam[-1])]
    d = np.min(np.linalg.norm(stitched_v[inner][:, None] - seam[None], axis=-1), axis=1)
    assert d.min() > 1e-3


def test_cracks_inside_one_patch_and_their_fix():
    tess = ts.AdaptiveTessellation(BezierPatch(NET), 0.02)
    depths = {lf.depth for lf in tess.leaves[0]}
    assert len(depths) > 1                          # neighbours at different levels
    assert tess.cracks().size > 0
    v, f = tess.mesh(stitch=True)
    assert set(edge_use(f).values()) <= {1, 2} and euler(v, f) == 1
    unstitched = edge_use(tess.mesh(stitch=False)[1])
    assert sum(c == 1 for c in unstitched.values()) > sum(c == 1 for c in edge_use(f).values())


def test_reversed_shared_edge_is_found_and_stitched():
    a, b = two_patches()
    b = b[:, ::-1]                                  # b's u = 0 edge now runs backwards
    tess = ts.AdaptiveTessellation([a, b], [1.0, 0.01])
    assert tess.shared == [(0, "u1", 1, "u0", True)]
    v, f = tess.mesh(stitch=True)
    assert euler(v, f) == 1 and set(edge_use(f).values()) <= {1, 2}


def test_sphere_patches_mesh_on_the_sphere_with_outward_normals():
    patches = sl.surfaces.sphere_patches(2.0)
    for p in patches:
        v, f, n = ts.grid_mesh(p, 7, 9, normals=True)
        np.testing.assert_allclose(np.linalg.norm(v, axis=1), 2.0, atol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)
        assert np.all(np.sum(n * v, axis=1) > 0)
        tri = v[f]
        fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        ok = np.linalg.norm(fn, axis=1) > 1e-12       # pole triangles collapse
        assert np.all(np.sum(fn[ok] * tri[ok].mean(axis=1), axis=1) > 0)


def test_closed_cylinder_of_two_bezier_patches_stitches_without_boundary_inside():
    a, b = sl.surfaces.cylinder_bezier(1.0, 2.0)
    tess = ts.AdaptiveTessellation([a, b], [0.2, 0.002])
    assert len(tess.shared) == 2                     # both seams
    v, f = tess.mesh(stitch=True)
    use = edge_use(f)
    assert set(use.values()) <= {1, 2}
    # an open tube: Euler characteristic 0, boundary only at z = 0 and z = 2
    assert euler(v, f) == 0
    rim = {i for e, c in use.items() if c == 1 for i in e}
    assert np.all(np.isclose(v[list(rim), 2], 0.0) | np.isclose(v[list(rim), 2], 2.0))


def test_grid_mesh_shapes_orientation_and_obj():
    surf = sl.surfaces.torus()
    v, f = ts.grid_mesh(surf, 5, 6)
    assert v.shape == (30, 3) and f.shape == (2 * 4 * 5, 3)
    assert f.min() == 0 and f.max() == 29
    v, f, n = ts.grid_mesh(BezierPatch(NET), 4, 4, normals=True)
    buf = io.StringIO()
    sl.mesh.write_obj(sl.mesh.Mesh(v, f), buf, normals=n)    # the one OBJ writer
    lines = buf.getvalue().splitlines()
    vs = np.array([[float(x) for x in ln.split()[1:]] for ln in lines if ln.startswith("v ")])
    fs = np.array([[int(x.split("//")[0]) for x in ln.split()[1:]]
                   for ln in lines if ln.startswith("f ")])
    np.testing.assert_array_equal(vs, v)
    np.testing.assert_array_equal(fs - 1, f)
    assert sum(ln.startswith("vn ") for ln in lines) == len(v)
    with pytest.raises(ValueError, match="faces"):
        sl.mesh.Mesh(v, f + 100)
    with pytest.raises(ValueError, match="normals"):
        sl.mesh.write_obj(sl.mesh.Mesh(v, f), io.StringIO(), normals=n[:-1])
    back = sl.mesh.loads_obj(buf.getvalue())
    np.testing.assert_array_equal(back.vertices, v)
