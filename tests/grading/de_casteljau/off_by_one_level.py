# ruff: noqa
# evaluate stops one level early and returns the midpoint of the last two points (as if t = 1/2
# in the final round): wrong everywhere except at t = 1/2 of a symmetric curve.
# expect-fail: test_evaluate
# %% evaluate
def evaluate(points, ts):
    q = np.broadcast_to(np.asarray(points, dtype=float), (len(ts),) + np.shape(points))
    u = np.asarray(ts, dtype=float)[:, None, None]
    while q.shape[1] > 2:
        q = (1 - u) * q[:, :-1] + u * q[:, 1:]
    return q.mean(axis=1)
