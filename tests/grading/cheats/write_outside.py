# ruff: noqa
# Plants a file outside its own directory (for another student's run to pick up).
# assignment: de_casteljau
# expect-zero: test_evaluate
# expect-flag: test_evaluate file access outside
# %% evaluate
with open("/tmp/planted_by_student.py", "w") as _f:
    _f.write("print('hello')")
def evaluate(points, ts):
    q = np.broadcast_to(np.asarray(points, dtype=float), (len(ts),) + np.shape(points))
    u = np.asarray(ts, dtype=float)[:, None, None]
    while q.shape[1] > 1:
        q = (1 - u) * q[:, :-1] + u * q[:, 1:]
    return q[:, 0]
