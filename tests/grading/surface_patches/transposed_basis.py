# ruff: noqa
# Multiplies by M^T on the left and M on the right (U M^T G M V^T): right for symmetric
# matrices only. Bézier corners survive (M's last column is e0), Hermite corners do not.
# expect-fail: test_bicubic_corners test_bicubic_matrix_form
# %% bicubic_point
def bicubic_point(M, G, u, v):
    U = np.array([u**3, u**2, u, 1.0])
    V = np.array([v**3, v**2, v, 1.0])
    return np.einsum("i,ijd,j->d", U @ M.T, np.asarray(G, dtype=float), V @ M.T)
