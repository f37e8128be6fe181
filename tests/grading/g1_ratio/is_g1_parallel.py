# ruff: noqa
# G1 as "parallel tangents", whatever the sign.
# expect-fail: test_is_g1
# %% is_g1
def is_g1(u, v):
    return tangent_ratio(u, v) is not None
