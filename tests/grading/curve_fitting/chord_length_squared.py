# ruff: noqa
# Measures chords as squared distances (forgets the square root): uniform is still right, the
# chordal and centripetal parameters are not, and so the interpolation knots move.
# expect-fail: test_parameters test_interpolate
# %% parameters
def chord_parameters(points, alpha):
    q = np.asarray(points, dtype=float)
    steps = np.sum(np.diff(q, axis=0) ** 2, axis=1) ** alpha
    u = np.concatenate([[0.0], np.cumsum(steps)])
    return u / u[-1]
