# ruff: noqa
# Unfinished: task 1 done, task 2 left as released.
# expect-fail: test_tangents_line test_tangents_system test_tangents_large
# %% spline_tangents: stub
