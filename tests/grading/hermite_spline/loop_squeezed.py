# ruff: noqa
# A Python loop over t and an np.squeeze "to tidy the shape": right values, but (1, 1) comes
# back as a scalar and 200 000 parameters are too slow.
# expect-fail: test_segment_vectorized
# %% hermite_segment
def hermite_segment(p0, p1, v0, v1, t):
    G = np.array([p0, p1, v0, v1], dtype=float)
    return np.squeeze(np.array([np.array([s**3, s**2, s, 1.0]) @ HERMITE @ G for s in t]))
