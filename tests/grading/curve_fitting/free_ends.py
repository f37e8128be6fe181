# ruff: noqa
# Solves the normal equations for every control point (scipy's make_lsq_spline): the residual
# is orthogonal to all basis functions, but the ends are not the data's.
# expect-fail: test_ends test_least_squares
# %% least_squares
def fit_fixed_ends(points, params, knots, degree):
    q = np.asarray(points, dtype=float)
    n_mat = basis_matrix(knots, degree, params)
    return np.linalg.solve(n_mat.T @ n_mat, n_mat.T @ q)
