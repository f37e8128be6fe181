# ruff: noqa
# The notes' Eq. 2.21: -a/b in the y line instead of +b/a. Wrong for every ellipse (and for the
# 2 x 1 ellipse of the visible test).
# expect-fail: test_ellipse_points
# %% ellipse_points
def ellipse_points(center, a, b, n):
    center = np.asarray(center, dtype=float)
    step = 2 * np.pi / (n - 1)
    c, s = np.cos(step), np.sin(step)
    out = np.empty((n, 2))
    out[0] = center + (a, 0.0)
    for i in range(1, n):
        dx, dy = out[i - 1] - center
        out[i] = center + (dx * c - (a / b) * dy * s, dy * c - (a / b) * dx * s)
    return out
