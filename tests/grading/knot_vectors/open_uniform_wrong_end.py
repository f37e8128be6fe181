# ruff: noqa
# Ends the open-uniform vector at n - k + 1, so the last interior knot joins the end
# stack (k + 1 equal knots) and the last segment disappears.
# expect-fail: test_open_uniform_knots
# %% knot_vectors
def uniform_knots(n_points, order):
    return list(range(n_points + order))


def open_uniform_knots(n_points, order):
    n, k = n_points - 1, order
    return [0 if i < k else (i - k + 1 if i <= n else n - k + 1) for i in range(n + k + 1)]
