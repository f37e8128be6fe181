# ruff: noqa
# Crosses in the wrong order (Q_v x Q_u): a unit normal, but pointing the other way.
# expect-fail: test_normal_flat test_normal_curved
# %% patch_normal
def patch_normal(net, u, v):
    G = np.asarray(net, dtype=float)
    U, dU = np.array([u**3, u**2, u, 1.0]), np.array([3 * u**2, 2 * u, 1.0, 0.0])
    V, dV = np.array([v**3, v**2, v, 1.0]), np.array([3 * v**2, 2 * v, 1.0, 0.0])
    qu = np.einsum("i,ijd,j->d", dU @ BEZIER, G, V @ BEZIER)
    qv = np.einsum("i,ijd,j->d", U @ BEZIER, G, dV @ BEZIER)
    n = np.cross(qv, qu)
    return n / np.linalg.norm(n)
