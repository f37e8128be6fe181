# ruff: noqa
# Unfinished: only the hand calculation (task 1) done.
# expect-fail: test_parametric_order test_geometric_g1 test_geometric_g2
# %% parametric_order: stub
# %% geometric_order: stub
