# ruff: noqa
# Orders the rows by ascending power (T = [1, t, ..., t^n]) instead of the course's descending
# order; the conversion computed from it is wrong too.
# expect-fail: test_matrix_cubic test_matrix_any_degree test_hermite_to_bezier
# %% bezier_matrix
def bezier_matrix(n):
    return sp.Matrix(n + 1, n + 1, lambda r, j: sp.Poly(bernstein(n, j), t).coeff_monomial(t**r))
