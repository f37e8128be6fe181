"""Patch continuity across a shared edge: constructed C0 / C1 / G1 pairs are classified
exactly; the verdicts agree with the surfaces' own normals; the slides' ([UCT]) "G1 = collinear"
is shown insufficient."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import splinelab as sl
from splinelab.surfaces import BezierPatch, BSplinePatch, patch_junction

S = np.linspace(0, 1, 13)


def pair(seed, kind, k=2.0, deg_b=3):
    """Nets a (4x4) and b (deg_b+1 x 4) joined along a's u=1 / b's u=0 edge."""
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(4, 4, 3))
    b = rng.normal(size=(deg_b + 1, 4, 3))
    edge, d = a[-1], 3 * (a[-1] - a[-2])               # a's cross derivative at u = 1
    b[0] = edge
    if kind == "C1":
        b[1] = edge + d / deg_b
    elif kind == "G1":                                  # d_a = k d_b, k constant
        b[1] = edge + d / (k * deg_b)
    elif kind == "collinear":                           # ratios vary along the edge
        b[1] = edge + d / (deg_b * np.array([1.0, 2.0, 0.5, 3.0])[:, None])
    elif kind == "none":
        b[0] = edge + 1.0
    return a, b


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), deg_b=st.integers(2, 4))
def test_constructed_pairs_are_classified_exactly(seed, deg_b):
    expect = {"C0": (0, 0), "C1": (1, 1), "G1": (0, 1), "collinear": (0, 0), "none": (-1, -1)}
    for kind, (c, g) in expect.items():
        a, b = pair(seed, kind, deg_b=deg_b)
        j = patch_junction(BezierPatch(a), BezierPatch(b))
        assert (j.C, j.G) == (c, g), (kind, j)
        if kind == "G1":
            assert j.ratio == pytest.approx(2.0)
        if kind == "C1":
            assert j.ratio == pytest.approx(1.0) and j.net["C1"]
        if kind in ("G1", "collinear"):
            assert j.net["collinear"] and not j.net["C1"]


def test_verdicts_agree_with_the_surfaces_own_normals():
    for kind, same in (("C1", True), ("G1", True), ("C0", False), ("collinear", False)):
        a, b = (BezierPatch(x) for x in pair(3, kind))
        na, nb = a.normal(1.0, S), b.normal(0.0, S)
        assert np.allclose(na, nb, atol=1e-9) == same, kind
        assert (patch_junction(a, b).G == 1) == same


def test_notes_collinear_condition_is_not_sufficient_for_g1():
    a, b = pair(11, "collinear")
    j = patch_junction(BezierPatch(a), BezierPatch(b))
    assert j.C == 0 and j.G == 0 and j.net["collinear"]
    np.testing.assert_allclose(j.net["ratios"], [1.0, 2.0, 0.5, 3.0])
    assert "not enough" in j.explanation
    # independent check: the cross derivatives are not coplanar with the edge tangent
    pa, pb = BezierPatch(a), BezierPatch(b)
    t = pa.derivative(0, 1)(1.0, S)
    triple = np.einsum("ij,ij->i", np.cross(t, pa.derivative(1, 0)(1.0, S)),
                       pb.derivative(1, 0)(0.0, S))
    assert np.abs(triple).max() > 1e-3


def test_edges_in_any_orientation_and_direction():
    a, b = pair(4, "C1")
    pa = BezierPatch(a)
    # b's u=0 edge reversed
    j = patch_junction(pa, BezierPatch(b[:, ::-1]))
    assert j.reversed and (j.C, j.G) == (1, 1)
    # b with u and v swapped: the shared edge is its v = 0 edge
    j = patch_junction(pa, BezierPatch(b.swapaxes(0, 1)), "u1", "v0")
    assert (j.C, j.G) == (1, 1)
    # a flipped in u: the shared edge is a's u = 0 edge
    j = patch_junction(BezierPatch(a[::-1]), BezierPatch(b), "u0", "u0")
    assert (j.C, j.G) == (1, 1)


def test_bspline_patches_and_report():
    a, b = pair(6, "G1", k=3.0)
    knots = [0, 0, 0, 0, 1, 1, 1, 1]
    ja = BSplinePatch(knots, knots, a, 3, 3)
    jb = BSplinePatch(knots, knots, b, 3, 3)
    j = patch_junction(ja, jb)
    assert (j.C, j.G) == (0, 1) and j.ratio == pytest.approx(3.0) and j.net is None
    assert "C0, G1" in repr(j) and "|" in j._repr_markdown_()


def test_bad_input():
    a = BezierPatch(pair(0, "C1")[0])
    with pytest.raises(TypeError, match="b"):
        patch_junction(a, sl.Bezier([[0, 0], [1, 1]]))
    with pytest.raises(ValueError, match="edge_a"):
        patch_junction(a, a, "left", "u0")
    with pytest.raises(ValueError, match="dim"):
        patch_junction(a, BezierPatch(np.zeros((2, 2, 2))))
