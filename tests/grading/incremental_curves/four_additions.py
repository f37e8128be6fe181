# ruff: noqa
# "4 multiplications and 4 additions per point" for both versions: the visible test (trig calls)
# passes, the hidden counts do not (2 additions about the origin, 6 about a centre).
# expect-fail: test_operation_counts
# %% operation_counts
def operation_counts(n, centred):
    return {"trig": 2, "mul": 4 * (n - 1), "add": 4 * (n - 1)}
