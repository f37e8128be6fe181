# ruff: noqa
# Inverts the wrong matrix: M_H^-1 M_3 maps Bezier points to Hermite data (the opposite way).
# expect-fail: test_hermite_to_bezier
# %% hermite_to_bezier
def hermite_to_bezier():
    return M_H.inv() * bezier_matrix(3)
