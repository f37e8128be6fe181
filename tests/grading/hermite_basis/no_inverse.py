# ruff: noqa
# Forgets the inverse: uses the constraint matrix itself as the basis matrix.
# expect-fail: test_hermite_matrix_inverse test_hermite_matrix_curve test_hermite_derivative_matrix test_blending_functions
# %% hermite_matrix
def hermite_matrix():
    return constraint_matrix()
