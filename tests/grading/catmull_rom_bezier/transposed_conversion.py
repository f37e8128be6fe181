# ruff: noqa
# Multiplies in the wrong order, M M_B^-1 instead of M_B^-1 M.
# expect-fail: test_cr_to_bezier
# %% cr_to_bezier
def cr_to_bezier(tension):
    return (cardinal_matrix(tension) * M_B.inv()).applyfunc(sp.expand)
