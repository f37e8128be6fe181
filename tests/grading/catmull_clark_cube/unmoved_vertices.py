# ruff: noqa
# The old vertices are kept where they were (only new points are averaged).
# expect-fail: test_step_positions
# %% catmull_clark_step
def catmull_clark_step(vertices, faces):
    v = np.asarray(vertices, dtype=float)
    edges = mesh_edges(faces)
    index = {e: i for i, e in enumerate(edges)}
    n_v, n_e = len(v), len(edges)
    new_vertices = np.vstack([v, edge_points(v, faces), face_points(v, faces)])
    new_faces = []
    for k, f in enumerate(faces):
        n = len(f)
        e = [n_v + index[(min(f[i], f[(i + 1) % n]), max(f[i], f[(i + 1) % n]))]
             for i in range(n)]
        new_faces += [(f[i], e[i], n_v + n_e + k, e[i - 1]) for i in range(n)]
    return new_vertices, new_faces
