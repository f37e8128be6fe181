# ruff: noqa
# Pairs u with the column index and v with the row index: Q(v, u) instead of Q(u, v).
# expect-fail: test_bicubic_corners test_bicubic_matrix_form
# %% bicubic_point
def bicubic_point(M, G, u, v):
    U = np.array([u**3, u**2, u, 1.0])
    V = np.array([v**3, v**2, v, 1.0])
    return np.einsum("i,ijd,j->d", V @ M, np.asarray(G, dtype=float), U @ M)
