# ruff: noqa
# R taken as the average of the neighbouring vertices instead of the edge midpoints.
# expect-fail: test_vertex_points test_step_positions
# %% vertex_points
def vertex_points(vertices, faces):
    v = np.asarray(vertices, dtype=float)
    fp = face_points(v, faces)
    q = np.zeros_like(v)
    n_faces = np.zeros(len(v))
    for k, f in enumerate(faces):
        for i in f:
            q[i] += fp[k]
            n_faces[i] += 1
    r = np.zeros_like(v)
    valence = np.zeros(len(v))
    for a, b in mesh_edges(faces):
        r[a] += v[b]
        r[b] += v[a]
        valence[a] += 1
        valence[b] += 1
    q /= n_faces[:, None]
    r /= valence[:, None]
    n = valence[:, None]
    return (q + 2 * r + (n - 3) * v) / n
