# ruff: noqa
# Unfinished: tasks 1 and 2 done, the rest left as released.
# expect-fail: test_k_for_angle test_max_radial_error
# %% k_for_angle: stub
# %% max_radial_error: stub
