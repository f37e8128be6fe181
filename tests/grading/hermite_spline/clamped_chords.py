# ruff: noqa
# Clamped instead of natural ends: fixes V0 and V[n-1] to the end chords and solves only the
# inner rows. Exact on a uniform line, wrong everywhere else.
# expect-fail: test_tangents_system test_tangents_large
# %% spline_tangents
def spline_tangents(points):
    p = np.asarray(points, dtype=float)
    n = len(p)
    v = np.empty_like(p)
    v[0], v[-1] = p[1] - p[0], p[-1] - p[-2]
    if n == 2:
        return v
    rhs = 3 * (p[2:] - p[:-2])
    rhs[0] -= v[0]
    rhs[-1] -= v[-1]
    diag = np.full(n - 2, 4.0)
    for i in range(1, n - 2):
        w = 1.0 / diag[i - 1]
        diag[i] -= w
        rhs[i] -= w * rhs[i - 1]
    inner = np.empty_like(rhs)
    inner[-1] = rhs[-1] / diag[-1]
    for i in range(n - 4, -1, -1):
        inner[i] = (rhs[i] - inner[i + 1]) / diag[i]
    v[1:-1] = inner
    return v
