# ruff: noqa
# Off by one on the right-hand side: 3 (P[i+1] - P[i]) instead of 3 (P[i+1] - P[i-1]).
# expect-fail: test_tangents_line test_tangents_system test_tangents_large
# %% spline_tangents
def spline_tangents(points):
    p = np.asarray(points, dtype=float)
    n = len(p)
    rhs = np.empty_like(p)
    rhs[0] = 3 * (p[1] - p[0])
    rhs[-1] = 3 * (p[-1] - p[-2])
    rhs[1:-1] = 3 * (p[2:] - p[1:-1])
    diag = np.full(n, 4.0)
    diag[0] = diag[-1] = 2.0
    for i in range(1, n):
        w = 1.0 / diag[i - 1]
        diag[i] -= w
        rhs[i] -= w * rhs[i - 1]
    v = np.empty_like(p)
    v[-1] = rhs[-1] / diag[-1]
    for i in range(n - 2, -1, -1):
        v[i] = (rhs[i] - v[i + 1]) / diag[i]
    return v
