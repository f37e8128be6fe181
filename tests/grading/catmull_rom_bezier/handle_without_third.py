# ruff: noqa
# Puts the Bezier handles a whole tangent away (P_i + tau (P_{i+1} - P_{i-1})) instead of a
# third of it.
# expect-fail: test_bezier_points
# %% bezier_points
def bezier_points(points, tension=0.5):
    p = np.asarray(points, dtype=float)
    p0, p1, p2, p3 = p[:-3], p[1:-2], p[2:-1], p[3:]
    return np.stack([p1, p1 + tension * (p2 - p0), p2 - tension * (p3 - p1), p2], axis=1)
