# ruff: noqa
# Both knot vectors one knot short (n + k instead of n + k + 1), the open-uniform one by
# dropping one of the repeated end knots.
# expect-fail: test_uniform_knots test_open_uniform_knots
# %% knot_vectors
def uniform_knots(n_points, order):
    return list(range(n_points + order - 1))


def open_uniform_knots(n_points, order):
    n, k = n_points - 1, order
    return [0 if i < k else (i - k + 1 if i <= n else n - k + 2) for i in range(n + k)]
