# ruff: noqa
# Forgets 0/0 := 0: divides by the zero width of an empty span, which raises
# ZeroDivisionError as soon as a knot is repeated. Distinct knots still work.
# expect-fail: test_basis_repeated test_all_basis
# %% basis
def basis(knots, i, p, t):
    if p == 0:
        return box(knots, i, t)
    return ((t - knots[i]) / (knots[i + p] - knots[i]) * basis(knots, i, p - 1, t)
            + (knots[i + p + 1] - t) / (knots[i + p + 1] - knots[i + 1])
            * basis(knots, i + 1, p - 1, t))
