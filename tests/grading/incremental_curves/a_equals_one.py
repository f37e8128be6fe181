# ruff: noqa
# The notes' shortcut: fix A = 1 and solve the 5 x 5 system for B..F. Passes the circle of the
# visible test, fails on x = y^2 (A = 0), where the 5 x 5 system has no solution.
# expect-fail: test_conic_through
# %% conic_through
def conic_through(points):
    p = np.asarray(points, dtype=float)
    x, y = p[:, 0], p[:, 1]
    system = np.column_stack([x * y, y**2, x, y, np.ones_like(x)])
    rest = np.linalg.lstsq(system, -x**2, rcond=None)[0]
    c = np.concatenate([[1.0], rest])
    return c / np.linalg.norm(c)
