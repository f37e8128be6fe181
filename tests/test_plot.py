"""splinelab.plot: artists carry the curve's samples, hulls match scipy, combs match curvature."""

import subprocess
import sys

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from scipy.spatial import ConvexHull  # noqa: E402

import splinelab as sl  # noqa: E402
from splinelab import plot  # noqa: E402


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def parabola():
    # Q(t) = (t, t^2): kappa = 2 / (1 + 4t^2)^(3/2), bending left (towards +y)
    return sl.PowerCurve([[0.0, 1.0], [1.0, 0.0], [0.0, 0.0]])


def helix_like():
    # a cubic space curve (t, t^2, t^3)
    return sl.PowerCurve([[0, 0, 1], [0, 1, 0], [1, 0, 0], [0, 0, 0]])


def test_import_splinelab_does_not_load_matplotlib():
    code = "import sys, splinelab; print('matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_plot_curve_line_holds_the_samples_2d():
    c = parabola()
    line = plot.plot_curve(c, n=57)
    x, y = line.get_data()
    t = np.linspace(0, 1, 57)
    np.testing.assert_allclose(x, t)
    np.testing.assert_allclose(y, t**2)


def test_plot_curve_3d_and_set_line_data():
    c = helix_like()
    line = plot.plot_curve(c, n=30)
    assert plot.is_3d(line.axes)
    t = np.linspace(0, 1, 30)
    expected = np.column_stack([t, t**2, t**3])
    np.testing.assert_allclose(np.column_stack(line.get_data_3d()), expected)
    new = np.random.default_rng(0).normal(size=(5, 3))
    plot.set_line_data(line, new)
    np.testing.assert_allclose(np.column_stack(line.get_data_3d()), new)


def test_2d_data_on_3d_axes_gets_z0_and_3d_on_2d_axes_is_refused():
    ax3 = plt.figure().add_subplot(projection="3d")
    line = plot.plot_curve(parabola(), ax=ax3, n=5)
    assert np.all(line.get_data_3d()[2] == 0)
    ax2 = plt.figure().add_subplot()
    with pytest.raises(ValueError, match="curve samples"):
        plot.plot_curve(helix_like(), ax=ax2)


def test_plot_curve_1d_is_a_graph():
    c = sl.PowerCurve([[1.0], [0.0], [0.0]])  # x(t) = t^2
    x, y = plot.plot_curve(c, n=11).get_data()
    np.testing.assert_allclose(y, x**2)


def test_control_polygon_and_labels():
    pts = np.array([[0, 0], [1, 2], [3, 1.0]])
    poly, marks = plot.plot_control_polygon(pts)
    np.testing.assert_array_equal(np.column_stack(poly.get_data()), pts)
    np.testing.assert_array_equal(np.column_stack(marks.get_data()), pts)
    line, texts = plot.plot_points(pts, labels=["A", "B", "C"])
    assert [t.get_text().strip() for t in texts] == ["A", "B", "C"]
    with pytest.raises(ValueError, match="labels"):
        plot.plot_points(pts, labels=["A"])


def _inside(hull_pts, p, tol=1e-9):
    a, b = hull_pts, np.roll(hull_pts, -1, axis=0)
    cross = (b[:, 0] - a[:, 0]) * (p[1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (p[0] - a[:, 0])
    return np.all(cross >= -tol)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(3, 60), st.sampled_from(["normal", "disk", "square"]))
def test_convex_hull_matches_scipy(seed, n, shape):
    # continuous random clouds (no exact collinearity), several shapes and sizes
    rng = np.random.default_rng(seed)
    pts = rng.normal(size=(n, 2)) if shape == "normal" else rng.uniform(-1, 1, size=(n, 2))
    if shape == "disk":
        pts = pts[np.hypot(*pts.T) < 1] if np.sum(np.hypot(*pts.T) < 1) >= 3 else pts
    pts = pts * 10.0 ** rng.integers(-3, 4)
    ref = ConvexHull(pts)
    idx = plot.convex_hull_2d(pts)
    hull = pts[idx]
    # every point is inside the counter-clockwise hull, and the hull is a subset of the input
    assert all(_inside(hull, p, tol=1e-9 * np.abs(pts).max() ** 2) for p in pts)
    area = 0.5 * np.sum(hull[:, 0] * np.roll(hull[:, 1], -1) - np.roll(hull[:, 0], -1) * hull[:, 1])
    assert area == pytest.approx(ref.volume, rel=1e-9, abs=1e-9)
    assert set(idx.tolist()) == set(ref.vertices.tolist())


def test_convex_hull_degenerate_and_patch():
    assert sorted(plot.convex_hull_2d([[0, 0], [1, 1], [2, 2], [1, 1]])) == [0, 2]
    assert list(plot.convex_hull_2d([[1, 1], [1, 1]])) == [0]
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5], [0.5, 0]])
    patch = plot.plot_convex_hull(square)
    verts = patch.get_xy()
    assert {tuple(v) for v in verts} == {(0, 0), (1, 0), (1, 1), (0, 1)}


def test_convex_hull_3d_collection():
    rng = np.random.default_rng(1)
    pts = rng.normal(size=(20, 3))
    coll = plot.plot_convex_hull(pts)
    coll.axes.figure.canvas.draw()  # 3-D collections project their paths at draw time
    assert len(coll.get_paths()) == len(ConvexHull(pts).simplices)


def test_normals_and_signed_curvature_match_hand_formula():
    c = parabola()
    t = np.linspace(-0.0, 1, 9)
    kappa = c.signed_curvature(t)   # the library's one formula, drawn by the comb
    np.testing.assert_allclose(kappa, 2 / (1 + 4 * t**2) ** 1.5)
    n = plot.normal_vectors(c, t)
    tan = c.tangent(t)
    np.testing.assert_allclose(np.sum(n * tan, axis=1), 0, atol=1e-15)
    np.testing.assert_allclose(tan[:, 0] * n[:, 1] - tan[:, 1] * n[:, 0], 1)  # left normal
    # reversed direction: the same curve turns right, curvature flips sign
    rev = sl.PowerCurve([[0.0, 1.0], [-1.0, -2.0], [1.0, 1.0]])  # (1-t, (1-t)^2)
    np.testing.assert_allclose(rev.signed_curvature(1 - t), -kappa)


@pytest.mark.parametrize("scale", [0.1, 1.0, 2.5])
def test_comb_teeth_length_is_scale_times_curvature_and_points_outward(scale):
    c = parabola()
    t = np.linspace(0, 1, 25)
    base, tips = plot.curvature_comb(c, t, scale)
    np.testing.assert_allclose(base, c(t))
    np.testing.assert_allclose(np.linalg.norm(tips - base, axis=1), scale * c.curvature(t))
    # the parabola is convex (centre of curvature above it): teeth point down-ish, i.e.
    # against the second derivative (0, 2)
    assert np.all((tips - base)[:, 1] < 0)
    teeth, env = plot.plot_curvature_comb(c, n=25, scale=scale)
    np.testing.assert_allclose(np.column_stack(env.get_data()), tips)
    xy = np.column_stack(teeth.get_data()).reshape(25, 3, 2)
    np.testing.assert_allclose(xy[:, 0], base)
    np.testing.assert_allclose(xy[:, 1], tips)
    assert np.all(np.isnan(xy[:, 2]))


def test_comb_3d_uses_unsigned_curvature_along_principal_normal():
    c = helix_like()
    t = np.linspace(0.1, 1, 10)
    base, tips = plot.curvature_comb(c, t, 0.5)
    np.testing.assert_allclose(np.linalg.norm(tips - base, axis=1), 0.5 * c.curvature(t))
    d2 = c.derivative(2)(t)
    # tooth is orthogonal to the tangent and opposite to the bending direction
    np.testing.assert_allclose(np.sum((tips - base) * c.tangent(t), axis=1), 0, atol=1e-12)
    assert np.all(np.sum((tips - base) * d2, axis=1) < 0)
    teeth, env = plot.plot_curvature_comb(c, n=10)
    assert plot.is_3d(env.axes)


def test_tangent_and_normal_arrows():
    c = parabola()
    t = np.array([0.0, 0.5, 1.0])
    q = plot.plot_tangents(c, t, scale=0.5)
    np.testing.assert_allclose(q.get_offsets(), c(t))
    np.testing.assert_allclose(np.column_stack([q.U, q.V]), 0.5 * c.derivative()(t))
    qn = plot.plot_normals(c, t)
    np.testing.assert_allclose(np.hypot(qn.U, qn.V), 1)
    plot.set_arrows(q, [[0, 0]] * 3, [[1, 0]] * 3)
    np.testing.assert_allclose(q.U, 1)
    q3 = plot.plot_tangents(helix_like(), t)
    assert q3 is not None


def test_blending_from_matrix_and_from_values():
    lines = plot.plot_blending(sl.basis.HERMITE, labels=["a", "b", "c", "d"], n=11)
    t = np.linspace(0, 1, 11)
    # hand-derived Hermite blending functions
    expected = [2 * t**3 - 3 * t**2 + 1, -2 * t**3 + 3 * t**2, t**3 - 2 * t**2 + t, t**3 - t**2]
    for line, e in zip(lines, expected, strict=True):
        np.testing.assert_allclose(line.get_ydata(), e, atol=1e-15)
    vals = sl.basis.bernstein(3, t)
    lines = plot.plot_blending(values=vals, t=t)
    np.testing.assert_allclose(sum(line.get_ydata() for line in lines), 1)
    with pytest.raises(ValueError):
        plot.plot_blending()
    with pytest.raises(ValueError, match="values"):
        plot.plot_blending(values=vals[:3], t=t)


def test_construction_levels():
    levels = [np.array([[0, 0], [1, 1], [2, 0]]), np.array([[0.5, 0.5], [1.5, 0.5]]),
              np.array([[1.0, 0.5]])]
    lines = plot.plot_construction(levels)
    assert len(lines) == 3
    for line, lv in zip(lines, levels, strict=True):
        np.testing.assert_array_equal(np.column_stack(line.get_data()), lv)
    with pytest.raises(ValueError):
        plot.plot_construction([])
