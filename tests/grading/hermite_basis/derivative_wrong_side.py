# ruff: noqa
# Multiplies the differentiation matrix on the wrong side: M' = M D instead of D M.
# expect-fail: test_hermite_derivative_matrix
# %% hermite_derivative_matrix
def hermite_derivative_matrix():
    D = sp.zeros(4, 4)
    for j in range(3):
        D[j + 1, j] = 3 - j
    return hermite_matrix() * D
