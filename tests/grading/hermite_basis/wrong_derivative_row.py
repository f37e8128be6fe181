# ruff: noqa
# Types the constraint rows in by hand and differentiates the constant 1 to 1: T'(1) = [3, 2, 1, 1].
# Everything downstream inherits the error.
# expect-fail: test_constraint_matrix test_hermite_matrix_inverse test_hermite_matrix_curve test_hermite_derivative_matrix test_blending_functions
# %% constraint_matrix
def constraint_matrix():
    return sp.Matrix([[0, 0, 0, 1], [1, 1, 1, 1], [0, 0, 1, 0], [3, 2, 1, 1]])
