# ruff: noqa
# Parallel tangents are accepted as G1 whatever the sign of the ratio (misses the cusp).
# expect-fail: test_geometric_g1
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
    if not close(p1, k * q1, tol):
        return 0

    def kappa_n(d1, d2):
        s2 = np.dot(d1, d1)
        return (d2 - np.dot(d2, d1) / s2 * d1) / s2

    return 2 if close(kappa_n(p1, p2), kappa_n(q1, q2), tol) else 1
