# ruff: noqa
# Unfinished: the two links done, the condition, the collapse and the counts left as released.
# expect-fail: test_link_condition test_collapse test_counts
# %% link_condition: stub
# %% collapse: stub
# %% counts: stub
