# ruff: noqa
# Remembers the formula wrongly as 4/3 tan(theta/2) instead of deriving it.
# expect-fail: test_k_for_angle
# %% k_for_angle
def k_for_angle():
    return sp.Rational(4, 3) * sp.tan(theta / 2)
