"""Continuity explorers (lessons 07-09), driven without a browser.

Expected values come from hand formulas, not from the library under test: Bézier end
derivatives n·(p_n - p_{n-1}) and n(n-1)·(p_n - 2p_{n-1} + p_{n-2}), the end curvature of a
Bézier (n-1)/n · (Δ0 x Δ1)/|Δ0|^3, polynomial coefficients differentiated by hand, and
chord lengths for the constant-speed camera.
"""

from __future__ import annotations

import re
from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from splinelab.widgets.continuity import (  # noqa: E402
    CoefficientExplorer,
    JunctionExplorer,
    MotionPlayer,
    junction_lines,
)

LINE = re.compile(r"^C = (-?\d+); G = (-?\d+)$", re.M)


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def cg(explorer):
    m = LINE.search(explorer.readout_text)
    return int(m.group(1)), int(m.group(2))


def cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def end_derivs(p):
    """Cubic Bézier at t = 1: point, n(p3 - p2), n(n-1)(p3 - 2p2 + p1) with n = 3."""
    p = np.asarray(p, float)
    return p[3], 3 * (p[3] - p[2]), 6 * (p[3] - 2 * p[2] + p[1])


def start_derivs(q):
    q = np.asarray(q, float)
    return q[0], 3 * (q[1] - q[0]), 6 * (q[2] - 2 * q[1] + q[0])


def bezier_start_curvature(q):
    """Signed curvature at t = 0 of a cubic: (n-1)/n · (Δ0 x Δ1)/|Δ0|^3."""
    q = np.asarray(q, float)
    d0, d1 = q[1] - q[0], q[2] - q[1]
    return 2 / 3 * cross(d0, d1) / np.linalg.norm(d0) ** 3


def mouse(ex, xy, button=1):
    px = ex.ax.transData.transform(np.asarray(xy, float))
    return SimpleNamespace(x=px[0], y=px[1], xdata=float(xy[0]), ydata=float(xy[1]),
                           inaxes=ex.ax, button=button)


# -- JunctionExplorer ----------------------------------------------------------------------

def test_free_join_classification_matches_hand_derivatives():
    e = JunctionExplorer()
    a, b = e.values("a"), e.values("b")
    assert np.allclose(a[3], b[0])  # the default pair meets ...
    _, da1, _ = end_derivs(a)
    _, db1, _ = start_derivs(b)
    assert abs(cross(da1, db1)) > 1e-3  # ... at a corner
    assert cg(e) == (0, 0)
    assert "ratio k = none" in e.readout_text


@pytest.mark.parametrize(("join", "k", "want"), [("C0", 1.0, (0, 0)), ("G1", 2.5, (0, 1)),
                                                 ("C1", 1.0, (1, 1)), ("C2", 1.0, (2, 2)),
                                                 ("G2", 0.5, (0, 2))])
def test_enforced_joins_satisfy_the_hand_conditions(join, k, want):
    e = JunctionExplorer()
    e.controls["beta2"].value = 0.7
    e.set_join(join, k=k)
    p, q = e.values("a"), e.values("b")
    pa, va, aa = end_derivs(p)
    qb, vb, ab = start_derivs(q)
    assert np.allclose(pa, qb)
    if join in ("G1", "G2"):
        assert np.allclose(va, k * vb)                     # a'(1) = k b'(0)
        assert f"ratio k = {k:.3f}" in e.readout_text
    if join in ("C1", "C2"):
        assert np.allclose(q[1], 2 * p[3] - p[2])          # q1 = 2p3 - p2
    if join == "C2":
        assert np.allclose(q[2], p[1] - 4 * p[2] + 4 * p[3])
    if join == "G2":                                        # b'' = a''/k² + β2 a'
        assert np.allclose(ab, aa / k**2 + 0.7 * va)
    assert cg(e) == want
    assert np.allclose(e.b_curve.control_points, q)


def test_join_moves_only_the_points_it_needs_and_does_not_accumulate():
    e = JunctionExplorer()
    free = e.values("b")
    e.set_join("C2")
    assert np.allclose(e.values("b")[3], free[3])
    e.set_join("C0")   # back to C0: Q1 and Q2 return to where the student put them
    assert np.allclose(e.values("b"), free)
    assert cg(e) == (0, 0)


def test_dragging_a_keeps_the_enforced_join_and_a_constrained_point_snaps_back():
    e = JunctionExplorer(join="C1")
    e.drag("a", 2, (2.0, 2.5))
    p, q = e.values("a"), e.values("b")
    assert np.allclose(q[1], 2 * p[3] - p[2]) and cg(e)[0] >= 1
    e.drag("b", 1, (9.0, 9.0))          # Q1 belongs to the join: it goes back
    assert np.allclose(e.values("b")[1], 2 * p[3] - p[2])
    e.drag("b", 2, (5.0, 3.0))          # Q2 is free under C1
    assert np.allclose(e.values("b")[2], (5.0, 3.0))
    assert e.readout_text.splitlines()[0] == "Q2 = (5.000, 3.000)"


def test_mouse_drag_path_reaches_the_model():
    e = JunctionExplorer()
    p1 = e.position("a", 1)
    e.on_press(mouse(e, p1))
    e.on_motion(mouse(e, p1 + (0.25, -0.5)))
    e.on_release(mouse(e, p1 + (0.25, -0.5)))
    assert np.allclose(e.values("a")[1], p1 + (0.25, -0.5))
    assert np.allclose(e.a_curve.control_points, e.values("a"))


def test_readout_curvatures_match_the_bezier_end_formula_and_combs_share_one_scale():
    e = JunctionExplorer(join="C1")
    q = e.values("b")
    p = e.values("a")[::-1]             # a reversed: its end becomes a start (sign flips)
    kb = bezier_start_curvature(q)
    ka = -bezier_start_curvature(p)
    assert f"curvature a = {ka:.4f}; curvature b = {kb:.4f}" in e.readout_text
    # comb teeth at the joint: length scale·|κ| for both curves, one common scale
    s = e.view.comb_scale
    for teeth, kappa, idx in ((e.view.teeth[0], ka, -1), (e.view.teeth[1], kb, 0)):
        xy = teeth.get_xydata().reshape(-1, 3, 2)[idx]     # (base, tip, NaN) per tooth
        assert np.isclose(np.linalg.norm(xy[1] - xy[0]), s * abs(kappa))
    e.controls["combs"].value = False
    assert not e.view.teeth[0].get_visible()


def test_zero_tangent_is_reported_and_combs_survive_it():
    e = JunctionExplorer()
    b = e.values("b")
    e.drag("b", 1, b[0])               # q1 = q0: b'(0) = 0
    assert "zero tangent: b" in e.readout_text and cg(e)[1] == 0


def test_bad_join_is_rejected():
    with pytest.raises(ValueError, match="join"):
        JunctionExplorer(join="C7")
    e = JunctionExplorer()
    with pytest.raises(ValueError, match="join"):
        e.set_join("G3")


def test_junction_lines_format():
    e = JunctionExplorer(join="C2")
    lines = junction_lines(e.junction, ("n", "r"))
    assert lines[0] == "C = 2; G = 2" and lines[1] == "ratio k = 1.000"
    assert lines[2].startswith("curvature n = ")


# -- CoefficientExplorer -------------------------------------------------------------------

def test_worked_example_is_c0_g1_not_g2():
    e = CoefficientExplorer()
    assert cg(e) == (0, 1)
    assert "ratio k = 2.000" in e.readout_text
    # hand: n'(1) = (4, 2), n'' = (2, 2); r'(0) = (2, 1), r'' = (2, 0)
    kn = cross((4, 2), (2, 2)) / np.hypot(4, 2) ** 3
    kr = cross((2, 1), (2, 0)) / np.hypot(2, 1) ** 3
    assert np.isclose(kn, np.sqrt(5) / 50) and np.isclose(kr, -2 * np.sqrt(5) / 25)
    assert f"curvature n = {kn:.4f}; curvature r = {kr:.4f}" in e.readout_text
    assert "n(t) = (1.00t^2 + 2.00t - 2.00, 1.00t^2 + 0.00t + 0.00)" in e.readout_text


def test_sliders_reclassify_up_to_c2():
    e = CoefficientExplorer()
    e.controls["r_1x"].value = 4.0      # r'(0) = (4, 2) = n'(1)
    e.controls["r_1y"].value = 2.0
    assert cg(e) == (1, 1)
    e.controls["r_2y"].value = 1.0      # r'' = (2, 2) = n''
    # two quadratics agreeing to second order are one parabola: r(t) = n(1 + t), so every
    # derivative agrees (C3 is as far as junction compares)
    assert cg(e) == (3, 3)
    t = np.linspace(0, 1, 7)
    want = np.column_stack([t**2 + 4 * t + 1, t**2 + 2 * t + 1])
    assert np.allclose(e.r_curve(t), want)
    s = 1 + t
    assert np.allclose(want, np.column_stack([s**2 + 2 * s - 2, s**2]))
    assert np.allclose(e.view.lines[1].get_xydata(), e.r_curve(e.view.t))


def test_slider_echo_within_half_a_step_is_ignored():
    e = CoefficientExplorer()
    e.controls["n_0x"].value = -2.0 + 0.004
    assert e.coefficients["n"][2, 0] == -2.0


def test_dragging_an_end_moves_the_constant_term_only():
    e = CoefficientExplorer()
    e.drag("ends", 1, (1.5, 0.5))       # r(0): the join breaks
    assert np.allclose(e.coefficients["r"], [[1, 0], [2, 1], [1.5, 0.5]])
    assert cg(e) == (-1, -1)
    assert e.controls["r_0x"].value == 1.5
    e.drag("ends", 0, (1.5, 0.5))       # n(1) follows: they meet again
    assert np.allclose(e.coefficients["n"], [[1, 1], [2, 0], [-1.5, -0.5]])
    assert cg(e) == (0, 1)


def test_set_curve_validates_shape():
    e = CoefficientExplorer()
    with pytest.raises(ValueError, match="shape"):
        e.set_curve("r", [[1, 2]])


# -- MotionPlayer --------------------------------------------------------------------------

def test_camera_takes_equal_parameter_steps():
    m = MotionPlayer(join="C1", n_frames=10)
    a, b = m.a_curve, m.b_curve
    for i in (0, 3, 5, 7, 10):
        t = 2.0 * i / 10
        want = a(t) if t < 1 else b(t - 1)
        m.set_frame(i)
        assert np.allclose(m.camera.get_xydata()[0], want)
        assert m.controls["play"].value == i
    m.controls["play"].value = 4        # the Play widget drives the same frame
    assert m.frame == 4 and "frame = 4 of 10" in m.readout_text


@pytest.mark.parametrize("join", ["C0", "G1", "C1", "C2"])
def test_jumps_at_the_joint_follow_the_continuity(join):
    m = MotionPlayer(join=join, k=2.0)
    p, q = m.values("a"), m.values("b")
    _, va, aa = end_derivs(p)
    _, vb, ab = start_derivs(q)
    assert np.isclose(m.velocity_jump, np.linalg.norm(vb - va), atol=1e-6)
    assert np.isclose(m.acceleration_jump, np.linalg.norm(ab - aa), atol=1e-5)
    assert (m.velocity_jump > 1e-3) == (join in ("C0", "G1"))
    assert (m.acceleration_jump > 1e-3) == (join != "C2")
    if join == "G1":   # same direction, speed halves: |b'(0)| = |a'(1)| / k
        assert np.isclose(np.linalg.norm(vb), np.linalg.norm(va) / 2)


def test_speed_plot_is_the_hand_speed():
    m = MotionPlayer(join="C1")
    _, line, _ = m.plots["speed"]
    tau, y = line.get_data()
    ok = ~np.isnan(tau)
    t = 2.0 * tau[ok]
    p = m.values("a")
    left = t < 1
    # speed of a cubic Bézier from its derivative, a quadratic Bézier on 3(p_{i+1} - p_i)
    d = 3 * np.diff(p, axis=0)
    s = t[left]
    w = np.column_stack([(1 - s) ** 2, 2 * s * (1 - s), s**2])
    vel = w @ d
    assert np.allclose(y[ok][left], np.linalg.norm(vel, axis=1))


def test_arc_length_mode_has_constant_speed_and_equal_steps():
    m = MotionPlayer(join="C1", n_frames=30)
    m.controls["arc"].value = True
    chords = np.linalg.norm(np.diff(m.frame_points, axis=0), axis=1)
    assert np.ptp(chords) / chords.mean() < 0.02   # equal arc steps: nearly equal chords
    _, line, _ = m.plots["speed"]
    assert np.allclose(line.get_data()[1][~np.isnan(line.get_data()[0])], 1.0)
    assert "equal steps in arc length" in m.readout_text
    assert m.velocity_jump < 1e-6   # a C1 (so G1) path: the unit tangent is continuous


def test_motion_player_widget_has_linked_play_and_hides_unused_controls():
    import ipywidgets as w

    m = MotionPlayer()
    assert isinstance(m.controls["play"], w.Play)
    assert m.controls["play"].max == m.n_frames
    assert m.controls["beta2"].layout.display == "none"
    assert isinstance(m.widget, w.VBox)
    with pytest.raises(ValueError, match="i must be"):
        m.set_frame(m.n_frames + 1)
