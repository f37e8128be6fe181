# ruff: noqa
# Unfinished: only task 1 done, the rest left as released.
# expect-fail: test_point test_evaluate test_split
# %% point: stub
# %% evaluate: stub
# %% split: stub
