# ruff: noqa
# Support ends at u_{i+p} (p knot spans) instead of u_{i+p+1} (p + 1 spans).
# expect-fail: test_support
# %% support
def support(knots, i, p):
    return knots[i], knots[i + p]
