"""PowerCurve and PolynomialSpline against numpy.polynomial and scipy's PPoly."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from numpy.polynomial import polynomial as npoly

import splinelab as sl

coeff = st.floats(-10, 10, allow_nan=False, allow_infinity=False)


@settings(max_examples=60, deadline=None)
@given(arrays(float, st.tuples(st.integers(1, 8), st.integers(1, 3)), elements=coeff))
def test_power_curve_matches_numpy_polynomial(c):
    curve = sl.PowerCurve(c)
    t = np.linspace(0, 1, 17)
    # numpy.polynomial wants lowest power first; ours is highest first
    expected = np.column_stack([npoly.polyval(t, c[::-1, k]) for k in range(c.shape[1])])
    np.testing.assert_allclose(curve(t), expected, rtol=1e-12, atol=1e-10)
    for nu in (1, 2):
        d = np.column_stack([npoly.polyval(t, npoly.polyder(c[::-1, k], nu))
                             for k in range(c.shape[1])])
        np.testing.assert_allclose(curve.derivative(nu)(t), d, rtol=1e-12, atol=1e-9)


def test_single_segment_evaluates_arrays():
    # regression: a single segment's Horner once failed to broadcast over m parameters
    curve = sl.PowerCurve([[1.0, 0.0], [0.0, 1.0], [2.0, 3.0]])  # (t^2 + 2, t + 3)
    t = np.array([0.0, 0.5, 1.0])
    np.testing.assert_allclose(curve(t), np.column_stack([t**2 + 2, t + 3]))
    assert curve(0.5).shape == (2,)


def test_power_derivative_of_constant_is_zero():
    curve = sl.PowerCurve([[3.0, 4.0]])
    np.testing.assert_array_equal(curve.derivative(3)(np.array([0.2, 0.9])), np.zeros((2, 2)))


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 6), st.integers(0, 4), st.integers(1, 3), st.integers(0, 2**31 - 1))
def test_polynomial_spline_matches_scipy_ppoly(n_seg, degree, dim, seed):
    from scipy.interpolate import PPoly

    rng = np.random.default_rng(seed)
    c = rng.normal(size=(n_seg, degree + 1, dim))
    breaks = np.concatenate([[-1.0], -1.0 + np.cumsum(rng.uniform(0.2, 2.0, n_seg))])
    ours = sl.PolynomialSpline(c, breaks)
    ref = PPoly(np.transpose(c, (1, 0, 2)), breaks)  # PPoly: (k, m, dim), highest power first
    t = np.sort(rng.uniform(breaks[0], breaks[-1], 50))
    t = np.concatenate([t, breaks])
    np.testing.assert_allclose(ours(t), ref(t), rtol=1e-11, atol=1e-11)
    np.testing.assert_allclose(ours.derivative()(t), ref(t, 1), rtol=1e-10, atol=1e-10)


def test_power_curve_domain_and_extrapolation():
    c = [[1.0], [0.0], [0.0]]  # t^2
    with pytest.raises(ValueError, match="outside the domain"):
        sl.PowerCurve(c)(1.5)
    assert sl.PowerCurve(c, extrapolate=True)(2.0)[0] == pytest.approx(4.0)
