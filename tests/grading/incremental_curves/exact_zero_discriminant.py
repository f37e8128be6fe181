# ruff: noqa
# Compares B^2 - 4AC with 0 exactly: fine on the visible integer examples, wrong on a computed
# parabola whose discriminant is off by rounding.
# expect-fail: test_conic_kind
# %% conic_kind
def conic_kind(coefficients):
    A, B, C = (float(v) for v in coefficients[:3])
    disc = B * B - 4 * A * C
    return "parabola" if disc == 0 else "ellipse" if disc < 0 else "hyperbola"
