# ruff: noqa
# Builds T as [1, t, t^2, t^3] while M expects [t^3, t^2, t, 1]; shapes and speed are fine.
# expect-fail: test_segment_endpoints test_segment_cubic
# %% hermite_segment
def hermite_segment(p0, p1, v0, v1, t):
    G = np.array([p0, p1, v0, v1], dtype=float)
    T = np.asarray(t, dtype=float)[:, None] ** np.arange(4)
    return T @ HERMITE @ G
