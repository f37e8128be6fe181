# ruff: noqa
# Counts the matching orders instead of returning the highest one (C1 reported as 2).
# expect-fail: test_parametric_order
# %% parametric_order
def parametric_order(da, db, tol=1e-9):
    k = 0
    for u, v in zip(da, db):
        if not close(u, v, tol):
            break
        k += 1
    return k if k else -1
