# ruff: noqa
# Forgets the binomial coefficient: t^i (1 - t)^(n - i). The functions no longer sum to one, and
# the matrix and the conversion built on them inherit the error.
# expect-fail: test_bernstein test_matrix_cubic test_matrix_any_degree test_hermite_to_bezier
# %% bernstein
def bernstein(n, i):
    return t**i * (1 - t) ** (n - i)
