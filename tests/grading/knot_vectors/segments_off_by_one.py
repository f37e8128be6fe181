# ruff: noqa
# Counts n - k + 1 segments (one too few) and n + k knots.
# expect-fail: test_counts
# %% counts
def counts(n_points, order):
    n, k = n_points - 1, order
    if not 2 <= k <= n + 1:
        raise ValueError("order out of range")
    return {"degree": k - 1, "knots": n + k, "segments": n - k + 1}
