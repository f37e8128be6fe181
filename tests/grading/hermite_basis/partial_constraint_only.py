# ruff: noqa
# Unfinished: only task 1 done, the rest left as released.
# expect-fail: test_hermite_matrix_inverse test_hermite_matrix_curve test_hermite_derivative_matrix test_blending_functions
# %% hermite_matrix: stub
# %% hermite_derivative_matrix: stub
# %% blending_functions: stub
