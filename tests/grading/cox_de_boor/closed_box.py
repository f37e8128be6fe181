# ruff: noqa
# Degree 0 on the closed span [u_i, u_{i+1}]: at an interior knot two boxes are 1 at once,
# so every basis value at a knot is wrong (away from knots the recursion is still right).
# expect-fail: test_box test_basis_uniform
# %% box
def box(knots, i, t):
    return 1.0 if knots[i] <= t <= knots[i + 1] else 0.0
