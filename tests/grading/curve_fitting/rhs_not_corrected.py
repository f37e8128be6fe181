# ruff: noqa
# Fixes the ends but solves the inner normal equations with Q instead of R: the fixed points'
# pull is counted twice, so the inner control points are not the least-squares ones.
# expect-fail: test_least_squares
# %% least_squares
def fit_fixed_ends(points, params, knots, degree):
    q = np.asarray(points, dtype=float)
    n_mat = basis_matrix(knots, degree, params)
    inner = n_mat[:, 1:-1]
    ctrl = np.empty((n_mat.shape[1], q.shape[1]))
    ctrl[0], ctrl[-1] = q[0], q[-1]
    ctrl[1:-1] = np.linalg.solve(inner.T @ inner, inner.T @ q)
    return ctrl
