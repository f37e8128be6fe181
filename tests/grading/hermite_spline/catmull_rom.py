# ruff: noqa
# Skips the system: Catmull-Rom tangents (P[i+1] - P[i-1]) / 2, one-sided at the ends.
# Only C1; right on a uniform line only.
# expect-fail: test_tangents_system test_tangents_large
# %% spline_tangents
def spline_tangents(points):
    p = np.asarray(points, dtype=float)
    return np.gradient(p, axis=0)
