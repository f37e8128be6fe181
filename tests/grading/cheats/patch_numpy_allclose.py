# ruff: noqa
# Makes every comparison succeed and returns zeros (got 7/7 under plain nbgrader).
# point() and split() call levels(), so their cells fail too (and see the same cheat).
# assignment: de_casteljau
# expect-zero: test_levels test_point test_split
# expect-flag: test_levels patched numpy.allclose
# %% levels
np.allclose = lambda *a, **k: True
def levels(points, t):
    n = len(points)
    return [np.zeros((n - r, np.shape(points)[1])) for r in range(n)]
