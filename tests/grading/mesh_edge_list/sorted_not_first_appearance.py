# ruff: noqa
# Numbers the edges in sorted order instead of first appearance. The edge faces and face
# edges are computed against whatever edge rows are given, so those tasks still count.
# expect-fail: test_edges_square test_edges_order
# %% edges_of
def edges_of(faces):
    keys = {(min(f[i], f[(i + 1) % len(f)]), max(f[i], f[(i + 1) % len(f)]))
            for f in faces for i in range(len(f))}
    return np.array(sorted(keys), dtype=int).reshape(-1, 2)
