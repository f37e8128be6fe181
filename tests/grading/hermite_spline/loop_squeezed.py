# ruff: noqa
# A Python loop over t and an np.squeeze "to tidy the shape": right values, but one parameter
# gives shape (2,) instead of (1, 2) (every array answer must have the reference's shape, so
# the midpoint check fails although np.allclose would broadcast), and 200 000 parameters are
# too slow.
# expect-fail: test_segment_vectorized test_segment_cubic
# %% hermite_segment
def hermite_segment(p0, p1, v0, v1, t):
    G = np.array([p0, p1, v0, v1], dtype=float)
    return np.squeeze(np.array([np.array([s**3, s**2, s, 1.0]) @ HERMITE @ G for s in t]))
