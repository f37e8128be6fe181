# ruff: noqa
# Unfinished: only tangent_ratio (task 1) done.
# expect-fail: test_is_g1 test_retiming_factor test_skidmore_k
# %% is_g1: stub
# %% retiming_factor: stub
# %% skidmore_k: stub
