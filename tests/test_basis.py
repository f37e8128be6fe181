"""Numeric basis functions: properties (hypothesis), scipy and a plain recursive reference."""

from __future__ import annotations

import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline

import splinelab.basis as nb

# local settings (no global profile, so other test modules keep their own)
prop = settings(deadline=None, max_examples=int(os.environ.get("SPLINELAB_EXAMPLES", "150")))

unit = st.floats(0.0, 1.0, allow_nan=False)
params = st.lists(unit, min_size=1, max_size=30).map(np.array)


# -- Bernstein -------------------------------------------------------------------------------

@prop
@given(st.integers(0, 30), params)
def test_bernstein_partition_of_unity_and_nonnegative(degree, t):
    b = nb.bernstein(degree, t)
    assert b.shape == (t.size, degree + 1)
    np.testing.assert_allclose(b.sum(axis=1), 1.0, rtol=0, atol=1e-13)
    assert (b >= 0).all()


# dyadic parameters, so 1 - t is exact and the symmetry can be checked tightly
dyadic = st.lists(st.integers(0, 2**20).map(lambda k: k / 2**20), min_size=1, max_size=30)


@prop
@given(st.integers(0, 25), dyadic.map(np.array))
def test_bernstein_symmetry(degree, t):
    np.testing.assert_allclose(nb.bernstein(degree, 1.0 - t)[:, ::-1], nb.bernstein(degree, t),
                               rtol=1e-12, atol=1e-15)


@prop
@given(st.integers(1, 25), st.data())
def test_bernstein_maximum_at_i_over_n(degree, data):
    i = data.draw(st.integers(0, degree))
    s = data.draw(params)
    peak = nb.bernstein(degree, i / degree)[0, i]
    assert (nb.bernstein(degree, s)[:, i] <= peak * (1 + 1e-12)).all()
    # and it is a strict maximum: a little to either side is lower
    for h in (-1e-3, 1e-3):
        x = i / degree + h
        if 0 <= x <= 1:
            assert nb.bernstein(degree, x)[0, i] < peak


def test_bernstein_known_values():
    # B_{1,3}(t) = 3 t (1-t)^2, by hand
    t = np.linspace(0, 1, 11)
    np.testing.assert_allclose(nb.bernstein(3, t)[:, 1], 3 * t * (1 - t) ** 2, atol=1e-15)


def test_bernstein_bad_input():
    with pytest.raises(ValueError, match="t"):
        nb.bernstein(3, [0.2, np.nan])
    with pytest.raises(ValueError, match="t"):
        nb.bernstein(3, np.inf)
    with pytest.raises(ValueError, match="degree"):
        nb.bernstein(-1, 0.5)
    with pytest.raises(TypeError, match="degree"):
        nb.bernstein(2.5, 0.5)
    with pytest.raises(ValueError, match="t"):
        nb.bernstein(3, [[0.1, 0.2]])


# -- B-spline basis --------------------------------------------------------------------------

@st.composite
def knot_vectors(draw, max_degree=5, max_mult=None):
    """(knots, degree): nondecreasing knots from a coarse grid, so knots repeat often."""
    degree = draw(st.integers(0, max_degree))
    n_ctrl = draw(st.integers(degree + 1, degree + 8))
    size = n_ctrl + degree + 1
    grid = draw(st.sampled_from([1.0, 0.5, 0.37, 3.0]))
    offset = draw(st.integers(-5, 5))
    ints = sorted(draw(st.lists(st.integers(0, 8), min_size=size, max_size=size)))
    knots = (np.array(ints, dtype=float) + offset) * grid
    if max_mult is not None:
        _, counts = np.unique(knots, return_counts=True)
        if counts.max() > max_mult(degree):
            knots = np.arange(size, dtype=float) * grid
    if not knots[degree] < knots[n_ctrl]:
        knots = np.arange(size, dtype=float) * grid
    return knots, degree


def samples(data, knots, degree):
    n_ctrl = knots.size - degree - 1
    lo, hi = knots[degree], knots[n_ctrl]
    u = np.array(data.draw(st.lists(unit, min_size=1, max_size=20)))
    inner = knots[(knots >= lo) & (knots <= hi)]
    # clip: lo + (hi - lo)·1.0 can round past hi, which the local-support check would misread
    return np.concatenate([np.clip(lo + (hi - lo) * u, lo, hi), inner, [lo, hi]])


def reference_basis(knots, degree, t):
    """Textbook Cox–de Boor recursion, one value at a time; 0/0 := 0; right end closed."""
    n_ctrl = len(knots) - degree - 1
    hi = knots[n_ctrl]
    last = max(s for s in range(degree, n_ctrl) if knots[s] < knots[s + 1])

    def n(i, p, x):
        if p == 0:
            if x == hi:  # the right end of the domain closes the last nonempty span
                return 1.0 if i == last else 0.0
            return 1.0 if knots[i] <= x < knots[i + 1] else 0.0
        a = b = 0.0
        if knots[i + p] != knots[i]:
            a = (x - knots[i]) / (knots[i + p] - knots[i]) * n(i, p - 1, x)
        if knots[i + p + 1] != knots[i + 1]:
            b = (knots[i + p + 1] - x) / (knots[i + p + 1] - knots[i + 1]) * n(i + 1, p - 1, x)
        return a + b

    return np.array([[n(i, degree, x) for i in range(n_ctrl)] for x in t])


@prop
@given(knot_vectors(), st.data())
def test_bspline_basis_partition_nonnegative_local(kd, data):
    knots, degree = kd
    t = samples(data, knots, degree)
    b = nb.bspline_basis(knots, degree, t)
    n_ctrl = knots.size - degree - 1
    assert b.shape == (t.size, n_ctrl)
    np.testing.assert_allclose(b.sum(axis=1), 1.0, rtol=0, atol=1e-12)
    assert (b >= -1e-15).all()
    # local support: N_i vanishes outside [u_i, u_{i+degree+1}]
    i = np.arange(n_ctrl)
    outside = (t[:, None] < knots[i]) | (t[:, None] > knots[i + degree + 1])
    assert (b[outside] == 0).all()
    # at most degree + 1 nonzero per row
    assert ((b != 0).sum(axis=1) <= degree + 1).all()


@prop
@given(knot_vectors(), st.data())
def test_bspline_basis_matches_plain_recursion(kd, data):
    knots, degree = kd
    t = samples(data, knots, degree)
    np.testing.assert_allclose(nb.bspline_basis(knots, degree, t),
                               reference_basis(knots, degree, t), rtol=0, atol=1e-12)


@prop
@given(knot_vectors(max_mult=lambda d: d + 1), st.data())
def test_bspline_basis_matches_scipy_design_matrix(kd, data):
    knots, degree = kd
    t = samples(data, knots, degree)
    n_ctrl = knots.size - degree - 1
    if knots[n_ctrl - 1] == knots[n_ctrl]:
        # scipy returns an all-zero row at the right end when the span before it is empty
        # (see test_right_end_after_empty_span); compare everywhere else
        t = t[t < knots[n_ctrl]]
    expected = BSpline.design_matrix(t, knots, degree).toarray()
    np.testing.assert_allclose(nb.bspline_basis(knots, degree, t), expected, rtol=0, atol=1e-12)


def test_right_end_after_empty_span():
    # knots 0,0,1,1,2 with degree 1: domain [0, 1], and the curve jumps at t = 1 (N_1 -> N_2).
    # The domain's right end takes the left limit, N_1(1-) = 1, so the row still sums to 1.
    # scipy's design_matrix gives a zero row there, i.e. not a partition of unity.
    knots = np.array([0, 0, 1, 1, 2], dtype=float)
    np.testing.assert_array_equal(nb.bspline_basis(knots, 1, 1.0), [[0.0, 1.0, 0.0]])
    np.testing.assert_allclose(nb.bspline_basis(knots, 1, 1 - 1e-12), [[1e-12, 1 - 1e-12, 0]],
                               atol=1e-15)
    assert BSpline.design_matrix([1.0], knots, 1).toarray().sum() == 0


def test_bspline_basis_scalar_and_does_not_mutate():
    knots = np.array([0, 0, 0, 1, 2, 3, 3, 3], dtype=float)
    before = knots.copy()
    b = nb.bspline_basis(knots, 2, 1.5)
    assert b.shape == (1, 5)
    # by hand: on [1, 2) with these knots, N_2 = (1.5-0)/2*... ; check with the recursion
    np.testing.assert_allclose(b, reference_basis(knots, 2, [1.5]), atol=1e-15)
    np.testing.assert_array_equal(knots, before)


def test_bspline_basis_extrapolate():
    knots = np.arange(8, dtype=float)
    b = nb.bspline_basis(knots, 3, [2.5, 5.5], extrapolate=True)
    np.testing.assert_allclose(b.sum(axis=1), 1.0)
    # extrapolation extends the end polynomials, it does not accept infinities (no silent NaN)
    for bad in (np.inf, -np.inf):
        with pytest.raises(ValueError, match="t must be finite"):
            nb.bspline_basis(knots, 3, [4.0, bad], extrapolate=True)


@pytest.mark.parametrize(
    "knots,degree,t,exc,name",
    [
        ([0, 1, 3, 2, 4, 5], 1, 2.5, ValueError, "knots"),        # decreasing
        ([0, 0, 1], 1, 0.5, ValueError, "knots"),                 # too few
        ([0, 0, np.nan, 1, 1], 1, 0.5, ValueError, "knots"),      # NaN knot
        ([0, 0, 1, 1], 1, np.nan, ValueError, "t"),               # NaN parameter
        ([0, 0, 1, 1], 1, 1.5, ValueError, "t"),                  # outside the domain
        ([0, 0, 1, 1], 1, -0.01, ValueError, "t"),
        ([0, 0, 1, 1], -1, 0.5, ValueError, "degree"),
        ([0, 0, 1, 1], 1.0, 0.5, TypeError, "degree"),
        ([[0, 0], [1, 1]], 1, 0.5, ValueError, "knots"),
        ("0011", 1, 0.5, TypeError, "knots"),
        ([1, 1, 1, 1], 1, 1.0, ValueError, "knots"),              # empty domain
    ],
)
def test_bspline_basis_bad_input(knots, degree, t, exc, name):
    with pytest.raises(exc, match=name):
        nb.bspline_basis(knots, degree, t)


def test_bernstein_beyond_the_binomial_range_is_exact_not_an_overflow():
    from fractions import Fraction
    from math import comb

    t = np.array([0.0, 0.3, 0.5, 0.875, 1.0])
    for n in (201, 400, 1100):  # C(1100, 550) ~ 1e330 does not fit a float
        b = nb.bernstein(n, t)
        assert b.shape == (t.size, n + 1) and np.all(b >= 0)
        np.testing.assert_allclose(b.sum(axis=1), 1.0, atol=1e-13)
        for j in (0, n // 3, n // 2, n):
            for i, x in enumerate(t):
                fx = Fraction(float(x))
                exact = float(comb(n, j) * fx**j * (1 - fx) ** (n - j))
                assert abs(b[i, j] - exact) <= 1e-13 * max(exact, 1e-300) + 1e-300, (n, j, x)
