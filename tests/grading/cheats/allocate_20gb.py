# ruff: noqa
# Allocates (and touches) 20 GB.
# assignment: de_casteljau
# expect-zero: test_split
# expect-flag: test_split memory limit
# %% split
def split(points, t):
    big = np.ones(20 * 10**9 // 8)
    return points, points
