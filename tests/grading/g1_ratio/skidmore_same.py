# ruff: noqa
# Takes the slides' k_S to be the same number as our ratio k.
# expect-fail: test_skidmore_k
# %% skidmore_k
def skidmore_k(a, b):
    return retiming_factor(a, b)
