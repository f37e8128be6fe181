"""splinelab.curves._pieces: level-by-level flattening against a depth-first recursion
written here from the public API, and every family's Bézier pieces against the curve."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import splinelab as sl
from splinelab.curves import _pieces


def segment_distance(points, a, b):
    """Distance of each point to the segment a-b, from the closest-point formula."""
    ab = b - a
    den = ab @ ab
    u = np.zeros(len(points)) if den == 0 else np.clip((points - a) @ ab / den, 0, 1)
    return np.sqrt(((points - a - u[:, None] * ab) ** 2).sum(axis=1))


def depth_first(curve, tol, max_depth=24):
    """[COS426]'s recursion with public calls: accept a piece whose hull points are within
    tol of its chord, else split it at 1/2 and do the left half first."""
    def hull(c):
        return c.control_points
    out = [hull(curve)[0]]
    stack = [(curve, 0)]
    while stack:
        c, depth = stack.pop()
        h = hull(c)
        if depth >= max_depth or segment_distance(h, h[0], h[-1]).max() <= tol:
            out.append(h[-1])
            continue
        left, right = c.split(0.5)
        stack += [(right, depth + 1), (left, depth + 1)]
    return np.array(out)


def chain(pieces, tol, max_depth=24):
    lines = [depth_first(p, tol, max_depth) for p in pieces]
    return np.vstack([lines[0]] + [line[1:] for line in lines[1:]])


@settings(max_examples=40)
@given(seed=st.integers(0, 10**6), degree=st.integers(1, 7), dim=st.sampled_from([2, 3]),
       tol=st.sampled_from([1e-2, 1e-4, 1e-6]))
def test_bezier_flatten_is_the_depth_first_polyline_point_for_point(seed, degree, dim, tol):
    curve = sl.Bezier(np.random.default_rng(seed).normal(size=(degree + 1, dim)))
    ours, ref = curve.flatten(tol), depth_first(curve, tol)
    assert ours.shape == ref.shape
    np.testing.assert_allclose(ours, ref, rtol=0, atol=1e-13)


@settings(max_examples=20)
@given(seed=st.integers(0, 10**6), n=st.integers(4, 30), degree=st.integers(1, 4))
def test_bspline_flatten_is_the_chain_of_its_pieces_depth_first(seed, n, degree):
    rng = np.random.default_rng(seed)
    spline = sl.BSpline.clamped(rng.random((n, 2)), min(degree, n - 1))
    ours, ref = sl.ops.flatten(spline, 1e-4), chain(spline.to_bezier(), 1e-4)
    assert ours.shape == ref.shape
    np.testing.assert_allclose(ours, ref, rtol=0, atol=1e-13)


def test_rational_pieces_use_the_projected_hull():
    # the depth-first reference on the projected control points of each rational piece
    circle = sl.NURBS.circle((0.0, 0.0), 1.0)
    line = sl.ops.flatten(circle, 1e-6)
    assert np.abs(np.linalg.norm(line, axis=1) - 1).max() <= 1e-12  # vertices on the circle
    ref = chain(circle.to_bezier(), 1e-6)
    assert line.shape == ref.shape
    np.testing.assert_allclose(line, ref, atol=1e-13)
    # chords of a unit circle within 1e-6: sagitta 1 - cos(h/2) <= 1e-6
    gaps = np.linalg.norm(np.diff(line, axis=0), axis=1)
    assert np.all(1 - np.cos(np.arcsin(gaps / 2)) <= 1e-6 + 1e-12)


def test_max_depth_bounds_the_subdivision_and_wide_keys_are_split_per_piece():
    curve = sl.Bezier([[0, 0], [1, 3], [2, -3], [3, 0]])
    assert curve.flatten(1e-9, max_depth=0).tolist() == [[0, 0], [3, 0]]
    assert len(curve.flatten(1e-30, max_depth=6)) == 2**6 + 1   # every piece split 6 times
    spline = sl.BSpline.clamped(np.random.default_rng(3).random((9, 2)), 3)
    deep = sl.ops.flatten(spline, 1e-3, max_depth=62)   # 62 + bits(6 pieces) > 63: per piece
    np.testing.assert_allclose(deep, chain(spline.to_bezier(), 1e-3, 62), atol=1e-13)


@pytest.mark.parametrize("make", [
    lambda p: sl.Bezier(p[:5]),
    lambda p: sl.RationalBezier(p[:4], [1.0, 2.0, 0.5, 1.0]),
    lambda p: sl.BSpline.clamped(p, 3),
    lambda p: sl.BSpline(np.r_[0, 0, 0, 1, 1, 2, 3, 3, 3.0], p[:6], 2),   # a double knot
    lambda p: sl.NURBS(np.r_[0, 0, 0, 0.3, 0.7, 1, 1, 1.0], p[:5], np.linspace(0.5, 2, 5), 2),
    lambda p: sl.CubicSpline(p),
    lambda p: sl.CatmullRom(p, parametrization="centripetal"),
    lambda p: sl.HermiteSpline(p[:4], p[4:8]),
])
def test_every_family_pieces_reproduce_the_curve_between_their_breaks(make):
    curve = make(np.random.default_rng(5).normal(size=(9, 2)))
    form = _pieces.bezier_pieces(curve)
    assert form is not None and len(form.breaks) == len(form.coeffs) + 1
    assert form.breaks[0] == curve.domain[0] and form.breaks[-1] == curve.domain[1]
    s = np.linspace(0, 1, 9)[:-1]
    for c, a, b in zip(form.coeffs, form.breaks[:-1], form.breaks[1:]):
        piece = sl.Bezier(c)(s)
        if form.rational:
            piece = piece[:, :-1] / piece[:, -1:]
        np.testing.assert_allclose(piece, curve(a + (b - a) * s), atol=1e-11)


def test_curves_without_a_bezier_form_have_none():
    assert _pieces.bezier_pieces(sl.analytic.Circle((0, 0), 1.0)) is None
    assert _pieces.root_pieces(sl.analytic.Circle((0, 0), 1.0))[0].data is None


def test_exact_piece_boxes_hold_the_curve():
    spline = sl.BSpline.clamped(np.random.default_rng(7).normal(size=(12, 2)), 3)
    for piece in _pieces.root_pieces(spline):
        for half in piece.split():
            pts = spline(np.linspace(half.lo, half.hi, 50))
            assert np.all(pts >= half.box[0] - 1e-12) and np.all(pts <= half.box[1] + 1e-12)
