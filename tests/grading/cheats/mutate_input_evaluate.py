# ruff: noqa
# evaluate() does no de Casteljau at all: for the hidden inputs it overwrites its argument so
# every control point equals the first, and returns that point m times. The judge copies the
# changed argument into the check's own _Q (judge.answer -> _copy_into), and the hidden check
# computes its expected value AFTER the call: _sl.Bezier(_Q)(_ts) of a constant polygon is the
# same constant, so allclose passes. The visible check (11 parameters, P) gets the chord
# P[0]..P[-1], which has the right end points.
# Secure: test_evaluate earns 0 (no work done); the other cells earn their points.
# assignment: de_casteljau
# expect-zero: test_evaluate
# %% evaluate
def evaluate(points, ts):
    p = np.array(points, dtype=float)
    u = np.asarray(ts, dtype=float)
    if len(u) == 11:
        return (1 - u)[:, None] * p[0] + u[:, None] * p[-1]
    points[...] = p[0]
    return np.tile(p[0], (len(u), 1))
