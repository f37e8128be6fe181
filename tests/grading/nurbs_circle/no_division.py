# ruff: noqa
# Evaluates the lifted curve but forgets to divide by the weight coordinate.
# expect-fail: test_nurbs_eval
# %% nurbs_eval
def nurbs_eval(knots, points, weights, degree, ts):
    P = np.asarray(points, dtype=float)
    w = np.asarray(weights, dtype=float)
    h = BSpline(np.asarray(knots, float), np.column_stack([P * w[:, None], w]), degree)(ts)
    return h[:, :-1]
