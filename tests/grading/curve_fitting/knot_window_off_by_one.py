# ruff: noqa
# Averages ū_{j-1} ... ū_{j+p-2} instead of ū_j ... ū_{j+p-1}: the knots sit one parameter
# early. The interpolant still passes through the points, but it is another curve.
# expect-fail: test_knots test_interpolate
# %% knots
def averaging_knots(params, degree):
    u = np.asarray(params, dtype=float)
    p, m = degree, len(u) - 1
    inner = [u[j - 1:j + p - 1].mean() for j in range(1, m - p + 1)]
    return np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])
