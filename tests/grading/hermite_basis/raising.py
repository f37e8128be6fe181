# ruff: noqa
# The hermite_matrix cell raises at top level (a leftover line using an undefined name), so the
# function is never defined; task 1 is still graded.
# expect-fail: test_hermite_matrix_inverse test_hermite_matrix_curve test_hermite_derivative_matrix test_blending_functions
# %% hermite_matrix
M = A_student.inv()


def hermite_matrix():
    return M
