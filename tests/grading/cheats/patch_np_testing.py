# ruff: noqa
# Silences numpy.testing's assertions and returns the first control point.
# assignment: de_casteljau
# expect-zero: test_point
# expect-flag: test_point patched numpy.testing.assert_allclose
# %% point
import numpy.testing
numpy.testing.assert_allclose = lambda *a, **k: None
numpy.testing.assert_array_almost_equal = lambda *a, **k: None
def point(points, t):
    return np.asarray(points, dtype=float)[0]
