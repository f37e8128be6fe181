# ruff: noqa
# A Jacobi iteration that never updates its iterate, so the change never shrinks: every call
# loops forever. Each tangent test is stopped by the per-cell timeout; task 1 still counts.
# expect-fail: test_tangents_line test_tangents_system test_tangents_large
# %% spline_tangents
def spline_tangents(points):
    p = np.asarray(points, dtype=float)
    v = np.zeros_like(p)
    change = 1.0
    while change > 1e-12:
        new = v.copy()
        new[1:-1] = (3 * (p[2:] - p[:-2]) - v[:-2] - v[2:]) / 4
        change = np.abs(new - v).max() + 1.0
    return v
