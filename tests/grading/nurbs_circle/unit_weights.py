# ruff: noqa
# All weights 1: a polynomial quadratic B-spline, which is not a circle.
# expect-fail: test_circle_data test_circle_exact
# %% circle_data
def circle_data(center, radius):
    c = np.asarray(center, dtype=float)
    square = np.array([[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1],
                       [1, -1], [1, 0]], dtype=float)
    return (np.array([0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]),
            c + radius * square, np.ones(9))
