# ruff: noqa
# Puts the midpoint on the chord (1/2, 1/2) instead of on the circle: k = 0.
# expect-fail: test_midpoint_k
# %% midpoint_k
def midpoint_k():
    q = cubic(quarter_arc(k)).subs(t, sp.Rational(1, 2))
    return sp.solve(sp.Eq(q[0], sp.Rational(1, 2)), k)[0]
