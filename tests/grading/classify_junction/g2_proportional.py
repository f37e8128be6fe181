# ruff: noqa
# The notes' G2 test: calls the joint G2 when the second derivatives are proportional (k > 0).
# expect-fail: test_geometric_g2
# %% geometric_order
def geometric_order(da, db, tol=1e-9):
    p0, p1, p2 = (np.asarray(x, dtype=float) for x in da[:3])
    q0, q1, q2 = (np.asarray(x, dtype=float) for x in db[:3])
    if not close(p0, q0, tol):
        return -1
    scale = max(1.0, np.linalg.norm(p1), np.linalg.norm(q1))
    if np.linalg.norm(p1) <= tol * scale or np.linalg.norm(q1) <= tol * scale:
        return 0
    k = np.dot(p1, q1) / np.dot(q1, q1)
    if k <= 0 or not close(p1, k * q1, tol):
        return 0
    if np.dot(q2, q2) == 0:
        return 1
    c = np.dot(p2, q2) / np.dot(q2, q2)
    return 2 if c > 0 and close(p2, c * q2, tol) else 1
