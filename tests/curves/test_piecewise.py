"""PiecewiseCurve: parameter concatenation, vectorized evaluation, derivatives, errors."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import splinelab as sl


def _parts():
    arc = sl.analytic.Circle([0.0, 0.0], 1.0, np.pi / 2, np.pi)  # local domain [π/2, π]
    seg = sl.analytic.Line([-1.0, 0.0], [-1.0, -2.0])  # [0, 1]
    her = sl.HermiteSpline([[-1.0, -2.0], [0.0, -3.0], [2.0, -2.0]],
                           [[0.0, -1.0], [1.0, 0.0], [1.0, 1.0]])  # [0, 2]
    return arc, seg, her


def test_domain_and_breaks_concatenate_local_lengths():
    arc, seg, her = _parts()
    pc = sl.PiecewiseCurve([arc, seg, her])
    lengths = [np.pi / 2, 1.0, 2.0]
    np.testing.assert_allclose(pc.breaks, np.pi / 2 + np.concatenate([[0], np.cumsum(lengths)]))
    assert pc.domain == (pytest.approx(np.pi / 2), pytest.approx(np.pi / 2 + sum(lengths)))
    assert pc.segments == (arc, seg, her) and isinstance(pc.segments, tuple)
    assert pc.dim == 2 and pc.n_segments == 3


def test_evaluation_maps_to_each_segment():
    arc, seg, her = _parts()
    pc = sl.PiecewiseCurve([arc, seg, her])
    b = pc.breaks
    # one by one, by hand: global t in segment i is local start_i + (t - b_i)
    for t, expected in [(b[0], arc(np.pi / 2)), (b[0] + 0.3, arc(np.pi / 2 + 0.3)),
                        (b[1] + 0.25, seg(0.25)), (b[2] + 1.5, her(1.5)), (b[3], her(2.0))]:
        np.testing.assert_allclose(pc(t), expected, atol=1e-12)
    # junctions belong to the later segment (the curves meet there anyway)
    np.testing.assert_allclose(pc(b[1]), seg(0.0), atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**31 - 1))
def test_vectorized_equals_scalar_loop_in_any_order(seed):
    arc, seg, her = _parts()
    pc = sl.PiecewiseCurve([arc, seg, her])
    t = np.random.default_rng(seed).uniform(*pc.domain, 40)  # unsorted
    t[:3] = pc.breaks[:3]
    vec = pc(t)
    loop = np.array([pc(float(x)) for x in t])
    np.testing.assert_array_equal(vec, loop)
    assert vec.shape == (40, 2) and pc(float(t[0])).shape == (2,)


def test_derivative_is_piecewise_of_derivatives():
    arc, seg, her = _parts()
    pc = sl.PiecewiseCurve([arc, seg, her])
    d = pc.derivative()
    assert isinstance(d, sl.PiecewiseCurve) and d.domain == pc.domain
    b = pc.breaks
    np.testing.assert_allclose(d(b[0] + 0.3), arc.derivative()(np.pi / 2 + 0.3))
    np.testing.assert_allclose(pc.derivative(2)(b[2] + 0.5), her.derivative(2)(0.5))
    # finite differences of the joined curve inside a segment
    t = b[2] + 0.7
    np.testing.assert_allclose(d(t), (pc(t + 1e-6) - pc(t - 1e-6)) / 2e-6, atol=1e-6)
    # curvature of the arc part is 1, of the line part 0
    np.testing.assert_allclose(pc.curvature(np.array([b[0] + 0.5, b[1] + 0.5])), [1.0, 0.0],
                               atol=1e-12)


def test_domain_errors_and_extrapolation():
    arc, seg, her = _parts()
    pc = sl.PiecewiseCurve([seg, her])
    with pytest.raises(ValueError, match="outside the domain"):
        pc(3.5)
    with pytest.raises(ValueError, match="NaN"):
        pc(np.array([0.5, np.nan]))
    ext = sl.PiecewiseCurve([seg, her], extrapolate=True)
    np.testing.assert_allclose(ext(-1.0), seg._evaluate(np.array([-1.0]))[0])  # the line continued
    np.testing.assert_allclose(ext(-1.0), [-1.0, 2.0])


def test_bad_segments():
    arc, seg, _ = _parts()
    with pytest.raises(ValueError, match="segments"):
        sl.PiecewiseCurve([])
    with pytest.raises(TypeError, match="segments"):
        sl.PiecewiseCurve(arc)
    with pytest.raises(TypeError, match=r"segments\[1\]"):
        sl.PiecewiseCurve([arc, "line"])
    with pytest.raises(TypeError, match="segments"):
        sl.PiecewiseCurve(5)
    with pytest.raises(ValueError, match=r"segments\[1\].*dimension"):
        sl.PiecewiseCurve([seg, sl.analytic.Line([0, 0, 0], [1, 1, 1])])


def test_segments_list_is_copied():
    arc, seg, her = _parts()
    parts = [arc, seg]
    pc = sl.PiecewiseCurve(parts)
    parts.append(her)
    assert pc.n_segments == 2


def test_junctions_classify_every_joint():
    import splinelab as sl

    a = sl.Bezier([[0.0, 0.0], [1.0, 1.0], [2.0, 1.0], [3.0, 0.0]])
    c1 = sl.Bezier([[3.0, 0.0], [4.0, -1.0], [5.0, 0.0], [6.0, 2.0]])  # a'(1) = b'(0) = (3, -3)
    g1 = sl.Bezier([[6.0, 2.0], [6.5, 3.0], [7.0, 3.0], [8.0, 2.0]])  # parallel, half as long
    corner = sl.Bezier([[8.0, 2.0], [8.0, 5.0], [9.0, 5.0], [9.0, 4.0]])
    joints = sl.continuity.junctions(sl.PiecewiseCurve([a, c1, g1, corner]))
    assert [(j.C, j.G) for j in joints] == [(1, 1), (0, 1), (0, 0)]
    assert abs(joints[1].ratio - 2.0) < 1e-12
