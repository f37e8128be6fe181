# ruff: noqa
# Sign error in the second difference: q2 = 2 q1 - q0 - (...).
# expect-fail: test_c2
# %% c2_join
def c2_join(p, q):
    p = np.asarray(p, dtype=float)
    out = c1_join(p, q)
    n, m = len(p) - 1, len(out) - 1
    second = p[-1] - 2 * p[-2] + p[-3]
    out[2] = 2 * out[1] - out[0] - n * (n - 1) / (m * (m - 1)) * second
    return out
