# ruff: noqa
# Single interior knots (uniform, padded to 12 entries): the pieces mix three arcs' points,
# so the curve is smooth but not a circle. The visible structure checks still pass.
# expect-fail: test_circle_exact
# %% circle_data
def circle_data(center, radius):
    c = np.asarray(center, dtype=float)
    square = np.array([[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1],
                       [1, -1], [1, 0]], dtype=float)
    weights = np.ones(9)
    weights[1::2] = np.sqrt(2) / 2
    knots = np.concatenate([[0, 0, 0], np.linspace(0, 1, 8)[1:-1], [1, 1, 1]])
    return knots, c + radius * square, weights
