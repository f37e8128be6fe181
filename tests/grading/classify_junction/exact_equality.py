# ruff: noqa
# Compares derivative vectors with exact equality: floating-point round-off breaks C^k.
# expect-fail: test_parametric_order
# %% parametric_order
def parametric_order(da, db, tol=1e-9):
    k = -1
    for u, v in zip(da, db):
        if not np.array_equal(np.asarray(u, float), np.asarray(v, float)):
            break
        k += 1
    return k
