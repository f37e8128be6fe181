# ruff: noqa
# Follows the notes' misprint p3 - p2 = q1 - q3 (q1 tied to the far end of q).
# expect-fail: test_c1_cubic test_c1_degrees test_c2
# %% c1_join
def c1_join(p, q):
    p = np.asarray(p, dtype=float)
    out = np.array(q, dtype=float)
    out[0] = p[-1]
    out[1] = out[-1] + (p[-1] - p[-2])
    return out
