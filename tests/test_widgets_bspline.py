"""Explorers of lessons 10, 11 and 13 (knot editor, local control, NURBS weights), driven
without a browser; curves and basis functions are checked against scipy."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import scipy.interpolate as si  # noqa: E402

# the widget tests' helpers and their no-full-draw fixture, shared rather than copied
from test_widgets import event, no_full_draw  # noqa: E402, F401

import splinelab as sl  # noqa: E402
from splinelab.basis import padded_basis, stack_ranks  # noqa: E402
from splinelab.widgets.bspline import (  # noqa: E402
    KnotVectorEditor,
    LocalControlExplorer,
)
from splinelab.widgets.nurbs import WeightsExplorer  # noqa: E402


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def scipy_basis(knots, p, t):
    """Each N_{i,p} as scipy's basis element on its own p + 2 knots (zero outside)."""
    cols = []
    for i in range(len(knots) - p - 1):
        b = si.BSpline.basis_element(knots[i:i + p + 2], extrapolate=False)
        cols.append(np.nan_to_num(b(t)))
    return np.column_stack(cols)


def mouse_drag(ex, name, index, target):
    start = ex.position(name, index)
    ex.on_press(event(ex, start))
    assert ex._dragging == (name, index)
    ex.on_motion(event(ex, target))
    ex.on_release(event(ex, target))


# -- knot-vector editor -------------------------------------------------------------------

def test_stack_ranks_and_padded_basis_match_scipy():
    kv = np.array([0, 1, 1, 2, 4, 4, 4, 5, 6.5, 7])
    assert stack_ranks(kv).tolist() == [0, 0, 1, 0, 0, 1, 2, 0, 0, 0]
    t = np.linspace(0, 6.999, 301)
    for p in range(0, 4):
        np.testing.assert_allclose(padded_basis(kv, p, t), scipy_basis(kv, p, t), atol=1e-13)


def test_knot_editor_basis_is_cox_de_boor_and_sums_to_one_on_the_domain():
    ex = KnotVectorEditor([0, 0.5, 2, 3, 3.5, 5, 6, 8, 9], degree=2)
    t = ex.samples_t[:-1]
    np.testing.assert_allclose(ex.basis_values[:-1], scipy_basis(ex.knots, 2, t), atol=1e-13)
    lo, hi = ex.domain
    assert (lo, hi) == (2.0, 6.0)
    inside = (ex.samples_t >= lo) & (ex.samples_t <= hi)
    np.testing.assert_allclose(ex.basis_values[inside].sum(axis=1), 1.0, atol=1e-14)
    assert np.all(ex.basis_values >= -1e-15)


def test_dragging_a_knot_onto_its_neighbour_stacks_it(no_full_draw):  # noqa: F811
    ex = KnotVectorEditor(range(13), degree=3)
    calls = no_full_draw(ex)
    mouse_drag(ex, "knots", 5, (4.0 + 0.5 * ex.snap, 0.0))  # close to u4 = 4: snaps
    assert ex.knots.tolist() == [0, 1, 2, 3, 4, 4, 6, 7, 8, 9, 10, 11, 12]
    assert ex.multiplicity(4.0) == 2
    assert ex.position("knots", 5)[1] < ex.position("knots", 4)[1]  # drawn one row lower
    assert ex.continuity()[4.0] == 1  # cubic, double knot: C1
    assert "C1 at 4" in ex.readout_text
    # a third knot on the same spot: C0; the basis still matches scipy
    ex.drag("knots", 6, (4.0 + 0.5 * ex.snap, 0.0))
    assert ex.multiplicity(4.0) == 3 and ex.continuity()[4.0] == 0
    t = ex.samples_t[:-1]
    np.testing.assert_allclose(ex.basis_values[:-1], scipy_basis(ex.knots, 3, t), atol=1e-13)
    assert calls["idle"] >= 2


def test_knots_cannot_pass_their_neighbours():
    ex = KnotVectorEditor()
    ex.drag("knots", 2, (7.5, 0.0))
    assert ex.knots[2] == ex.knots[3] == 3.0
    assert np.all(np.diff(ex.knots) >= 0)
    ex.drag("knots", 2, (2.2, 5.0))  # y is ignored: knots stay on their line
    assert ex.knots[2] == 2.2 and ex.position("knots", 2)[1] < 0


def test_degree_slider_changes_the_number_of_basis_functions():
    ex = KnotVectorEditor(degree=1)
    for p in range(0, ex.max_degree + 1):
        ex.controls["degree"].value = p
        assert ex.basis_values.shape[1] == 10 - p - 1 == ex.n_functions
        assert f"degree = {p}; {10 - p - 1} basis functions" in ex.readout_text
        supp = ex.basis_values > 1e-12  # local support: N_i vanishes outside [u_i, u_{i+p+1}]
        for i in range(ex.n_functions):
            ts = ex.samples_t[supp[:, i]]
            assert ts.min() >= ex.knots[i] and ts.max() <= ex.knots[i + p + 1]


def test_knot_editor_rejects_bad_input():
    with pytest.raises(ValueError, match="knots"):
        KnotVectorEditor([0, 2, 1, 3])
    ex = KnotVectorEditor()
    with pytest.raises(ValueError, match="knots"):
        ex.set_knots([0, 1])


# -- local control ------------------------------------------------------------------------

@pytest.mark.parametrize("knots", ["uniform", "clamped"])
@pytest.mark.parametrize("degree", [2, 3])
def test_moving_one_point_changes_exactly_its_support_segments(knots, degree):
    ex = LocalControlExplorer(degree=degree, knots=knots)
    n = len(ex.values("points"))
    n_seg = n - degree  # the notes: (n + 1) points, order k -> n - k + 2 segments
    assert len(ex.segment_parameters()) == n_seg
    for i in range(n):
        ex.drag("points", i, ex.values("points")[i] + (0.3, -0.4))
        # by hand: P_i enters segments i - degree .. i (clipped to the existing ones)
        want = list(range(max(0, i - degree), min(i, n_seg - 1) + 1))
        assert ex.changed_segments == want == ex.support_segments(i), (i, ex.changed_segments)
        noun = "segment" if len(want) == 1 else "segments"
        assert f"P{i} is in {noun} " + ", ".join(map(str, want)) in ex.readout_text


def test_local_control_curve_matches_scipy_and_mouse_drag_works(no_full_draw):  # noqa: F811
    ex = LocalControlExplorer()
    calls = no_full_draw(ex)
    mouse_drag(ex, "points", 2, (2.0, 3.5))
    ref = si.BSpline(ex.curve.knots, ex.values("points"), 3)
    t = np.linspace(*ex.curve.domain, 50)
    np.testing.assert_allclose(ex.curve(t), ref(t), atol=1e-12)
    np.testing.assert_allclose(ex.values("points")[2], (2.0, 3.5))
    assert ex.changed_segments == [0, 1, 2]
    assert "changed segments = 0, 1, 2" in ex.readout_text
    assert calls["idle"] >= 1


def test_switching_degree_or_knots_resets_the_highlight():
    ex = LocalControlExplorer()
    ex.drag("points", 4, (5.0, 3.0))
    assert ex.changed_segments
    ex.controls["knots"].value = "clamped"
    assert ex.changed_segments == [] and ex.curve.domain == (0.0, 1.0)
    assert np.allclose(ex.curve(0.0), ex.values("points")[0])  # clamped: interpolates P0
    ex.controls["degree"].value = 2
    assert ex.curve.degree == 2 and ex.changed_segments == []


# -- NURBS weights ------------------------------------------------------------------------

def homogeneous_reference(curve, pts, w, t):
    """Independent rational evaluation: scipy B-spline of (w P, w), then divide."""
    h = si.BSpline(curve.knots, np.column_stack([pts * w[:, None], w]), curve.degree)(t)
    return h[:, :2] / h[:, 2:]


def test_default_is_the_exact_circle():
    ex = WeightsExplorer()
    assert ex.radius_error() <= 1e-14
    assert np.allclose(ex.weights[1::2], np.sqrt(0.5))


def test_weight_slider_pulls_the_curve_towards_its_point(no_full_draw):  # noqa: F811
    ex = WeightsExplorer()
    calls = no_full_draw(ex)
    ex.controls["point"].value = "P1"
    assert ex.controls["weight"].value == pytest.approx(np.sqrt(0.5))
    p1 = ex.values("points")[1]
    dists = []
    for w in (0.3, 0.7071, 2.0, 4.0):
        ex.controls["weight"].value = w
        assert ex.weights[1] == pytest.approx(w)
        c = ex.curve(ex.samples_t)
        dists.append(np.min(np.linalg.norm(c - p1, axis=1)))
        np.testing.assert_allclose(c, homogeneous_reference(ex.curve, ex.values("points"),
                                                            ex.weights, ex.samples_t),
                                   atol=1e-12)
    assert np.all(np.diff(dists) < 0), dists
    assert "selected P1: w = 4.000" in ex.readout_text
    assert ex.radius_error() > 0.1  # no longer a circle
    assert calls["idle"] >= 4


def test_dragging_selects_the_point_and_weights_must_be_positive():
    ex = WeightsExplorer()
    mouse_drag(ex, "points", 4, (-0.6, 0.2))
    assert ex.controls["point"].value == "P4" and ex.selected == 4
    assert ex.controls["weight"].value == pytest.approx(1.0)
    with pytest.raises(ValueError, match="weight"):
        ex.set_weight(4, 0.0)
    ex.set_weight(2, 3.0)
    assert ex.controls["point"].value == "P2" and "selected P2: w = 3.000" in ex.readout_text
    with pytest.raises(TypeError, match="curve"):
        WeightsExplorer(sl.BSpline.uniform([[0, 0], [1, 1], [2, 0]], 2))


# -- cardinal spline ----------------------------------------------------------------------

def test_cardinal_explorer_tension_and_bezier_points_follow_the_hand_formulas(no_full_draw):  # noqa: F811
    from splinelab.widgets.cardinal import CardinalExplorer

    ex = CardinalExplorer()
    calls = no_full_draw(ex)
    for tau in (0.0, 0.25, 0.5, 1.0):
        ex.controls["tension"].value = tau
        P = ex.values("points")
        knots_t = np.arange(len(P) - 2, dtype=float)
        np.testing.assert_allclose(ex.curve(knots_t), P[1:-1], atol=1e-12)  # interpolates
        R = tau * (P[2:] - P[:-2])                                           # R_i by hand
        np.testing.assert_allclose(ex.curve.derivative()(knots_t), R, atol=1e-12)
        bez = ex.bezier_line.get_xydata().reshape(-1, 5, 2)[:, :4]
        np.testing.assert_allclose(bez[:, 1], P[1:-2] + R[:-1] / 3, atol=1e-12)
        np.testing.assert_allclose(bez[:, 2], P[2:-1] - R[1:] / 3, atol=1e-12)
        assert f"tension = {tau:.2f}" in ex.readout_text
    mouse_drag(ex, "points", 2, (3.0, 4.0))
    np.testing.assert_allclose(ex.curve(1.0), (3.0, 4.0), atol=1e-12)
    ex.controls["parametrization"].value = "centripetal"
    assert ex.curve.parametrization == "centripetal"
    np.testing.assert_allclose(ex.curve(np.arange(4.0)), ex.values("points")[1:-1], atol=1e-12)
    ex.controls["bezier"].value = False
    assert not ex.bezier_line.get_visible()
    assert calls["idle"] >= 6
