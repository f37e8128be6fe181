# ruff: noqa
# The cubic-only formula q1 = 2 p_n - p_{n-1}: wrong when the degrees differ.
# expect-fail: test_c1_degrees test_c2
# %% c1_join
def c1_join(p, q):
    p = np.asarray(p, dtype=float)
    out = np.array(q, dtype=float)
    out[0] = p[-1]
    out[1] = 2 * p[-1] - p[-2]
    return out
