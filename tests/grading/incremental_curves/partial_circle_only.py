# ruff: noqa
# Unfinished: only task 1 done, the rest left as released.
# expect-fail: test_ellipse_points test_operation_counts test_conic_through test_conic_kind
# %% ellipse_points: stub
# %% operation_counts: stub
# %% conic_through: stub
# %% conic_kind: stub
