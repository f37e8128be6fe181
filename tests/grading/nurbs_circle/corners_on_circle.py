# ruff: noqa
# Puts the corner control points on the circle (r at 45 degrees) instead of at the square's
# corners (r sqrt 2).
# expect-fail: test_circle_data test_circle_exact
# %% circle_data
def circle_data(center, radius):
    c = np.asarray(center, dtype=float)
    ang = np.arange(9) * np.pi / 4
    points = c + radius * np.column_stack([np.cos(ang), np.sin(ang)])
    weights = np.ones(9)
    weights[1::2] = np.sqrt(2) / 2
    knots = np.array([0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1])
    return knots, points, weights
