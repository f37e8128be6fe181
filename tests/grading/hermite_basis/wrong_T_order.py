# ruff: noqa
# Rebinds T as [1, t, t^2, t^3]. Consistently done, the blending functions T M come out right,
# but A, M and M' are all in the wrong (reversed) power order.
# expect-fail: test_constraint_matrix test_hermite_matrix_inverse test_hermite_matrix_curve test_hermite_derivative_matrix
# %% constraint_matrix
T = sp.Matrix([[1, t, t**2, t**3]])


def constraint_matrix():
    dT = T.diff(t)
    return sp.Matrix.vstack(T.subs(t, 0), T.subs(t, 1), dT.subs(t, 0), dT.subs(t, 1))
