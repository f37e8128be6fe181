# ruff: noqa
# Points the handles along the radius instead of the tangent: P1 = (1 + k, 0), P2 = (0, 1 + k).
# Q_x(1/2) = (4 + 3k)/8 is the same as with the right points, so the midpoint k comes out right
# by luck; the arc itself is wrong (it leaves (1, 0) going outward), so its error is large.
# expect-fail: test_quarter_arc test_max_radial_error
# %% quarter_arc
def quarter_arc(kk):
    return [sp.Matrix([1, 0]), sp.Matrix([1 + kk, 0]), sp.Matrix([0, 1 + kk]), sp.Matrix([0, 1])]
