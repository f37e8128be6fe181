# ruff: noqa
# Interpolates with the weights swapped, t q_i + (1 - t) q_{i+1}: the construction of Q(1 - t).
# evaluate is the reference (it does not use levels), so only the cells built on levels fail.
# expect-fail: test_levels test_point test_split
# %% levels
def levels(points, t):
    out = [np.asarray(points, dtype=float)]
    while len(out[-1]) > 1:
        q = out[-1]
        out.append(t * q[:-1] + (1 - t) * q[1:])
    return out
