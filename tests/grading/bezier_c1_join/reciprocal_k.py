# ruff: noqa
# Uses the Hermite slides' convention (Q'(0) = k P'(1)): the ratio is the reciprocal.
# expect-fail: test_g1
# %% g1_join
def g1_join(p, q, k):
    if not k > 0:
        raise ValueError("k must be positive")
    p = np.asarray(p, dtype=float)
    out = np.array(q, dtype=float)
    n, m = len(p) - 1, len(out) - 1
    out[0] = p[-1]
    out[1] = out[0] + n / m * (p[-1] - p[-2]) * k
    return out
