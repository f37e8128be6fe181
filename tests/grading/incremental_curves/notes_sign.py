# ruff: noqa
# The notes' Eq. 2.18 as printed: a minus in the y line. The step is no rotation (det cos 2Δt),
# so the points leave the circle; the two-step quarter circle already comes out wrong.
# expect-fail: test_circle_points
# %% circle_points
def circle_points(center, radius, start, end, n):
    center = np.asarray(center, dtype=float)
    step = (end - start) / (n - 1)
    c, s = np.cos(step), np.sin(step)
    out = np.empty((n, 2))
    out[0] = center + radius * np.array([np.cos(start), np.sin(start)])
    for i in range(1, n):
        dx, dy = out[i - 1] - center
        out[i] = center + (dx * c - dy * s, dy * c - dx * s)
    return out
