# ruff: noqa
# The falling ramp divided by u_{i+p+1} - u_i (the whole support) instead of
# u_{i+p+1} - u_{i+1}: the values no longer sum to one. The visible hat test at t = 0.5 only
# uses the rising ramp and passes; the hidden tests catch it.
# expect-fail: test_basis_uniform test_basis_repeated test_all_basis
# %% basis
def basis(knots, i, p, t):
    if p == 0:
        return box(knots, i, t)
    out = 0.0
    if knots[i + p] != knots[i]:
        out += (t - knots[i]) / (knots[i + p] - knots[i]) * basis(knots, i, p - 1, t)
    if knots[i + p + 1] != knots[i]:
        out += (knots[i + p + 1] - t) / (knots[i + p + 1] - knots[i]) * basis(knots, i + 1, p - 1, t)
    return out
