# ruff: noqa
# Measures | |Q|^2 - 1 | (forgets the square root): about twice the radial error.
# expect-fail: test_max_radial_error
# %% max_radial_error
def max_radial_error(kk):
    f = sp.lambdify(t, cubic(quarter_arc(kk)), "numpy")
    ts = np.linspace(0.0, 1.0, 20001)
    xy = np.array(f(ts), dtype=float).reshape(2, -1)
    return float(np.max(np.abs(xy[0] ** 2 + xy[1] ** 2 - 1.0)))
