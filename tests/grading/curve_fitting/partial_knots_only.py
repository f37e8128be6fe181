# ruff: noqa
# Unfinished: parameters and knots done, the two fits left as released.
# expect-fail: test_interpolate test_ends test_least_squares
# %% interpolate: stub
# %% least_squares: stub
