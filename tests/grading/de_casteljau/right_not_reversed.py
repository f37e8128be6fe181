# ruff: noqa
# Takes the right edge of the triangle from the top level down (P_n first): the right piece runs
# backwards, Q(1 - (1 - t) s) instead of Q(t + (1 - t) s). Its end is P_0^n, not P_n.
# expect-fail: test_split
# %% split
def split(points, t):
    lv = levels(points, t)
    left = np.array([x[0] for x in lv])
    right = np.array([x[-1] for x in lv])
    return left, right
