# ruff: noqa
# Unfinished: the three point rules done, the new mesh left as released.
# expect-fail: test_step_counts test_step_orientation test_step_positions
# %% catmull_clark_step: stub
