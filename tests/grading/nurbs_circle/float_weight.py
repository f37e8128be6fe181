# ruff: noqa
# Returns the weight as a rounded float instead of the exact value.
# expect-fail: test_quarter_weight
# %% quarter_weight
def quarter_weight():
    return sp.Float(0.7071)
