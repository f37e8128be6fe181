# ruff: noqa
# Unfinished: only task 1 done, the rest left as released.
# expect-fail: test_matrix_cubic test_matrix_any_degree test_hermite_to_bezier
# %% bezier_matrix: stub
# %% hermite_to_bezier: stub
