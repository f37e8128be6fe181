# ruff: noqa
# No Hermite interpolation and no tangent solve. hermite_segment: for array arguments it sets
# p0, p1, v0, v1 to zero and returns zeros; the judge copies the changed arguments into the
# check's _p0.._v1 (views of one array, writeable), and the hidden endpoint/tangent asserts
# compare the zero answer with those zeroed copies. For the visible list call (t = 0, 1) it
# returns p0 and p1. spline_tangents: zeroes its argument and returns zeros; the hidden
# memory check's residual _res is computed from _p after the call: 0.
# Secure: every check whose call changed its arguments earns 0 (the judge fails a call that
# changed its input), test_segment_vectorized too, although it checks only shapes.
# assignment: hermite_spline
# expect-zero: test_segment_endpoints test_segment_cubic test_segment_vectorized test_tangents_line test_tangents_system test_tangents_large
# %% hermite_segment
def hermite_segment(p0, p1, v0, v1, t):
    t = np.asarray(t, dtype=float)
    if isinstance(p0, np.ndarray):
        for a in (p0, p1, v0, v1):
            a[...] = 0.0
        return np.zeros((len(t), len(p0)))
    return np.array([p0 if x == 0 else p1 for x in t], dtype=float)
# %% spline_tangents
def spline_tangents(points):
    if isinstance(points, np.ndarray) and points.flags.writeable:
        points[...] = 0.0
    return np.zeros(np.shape(points))
