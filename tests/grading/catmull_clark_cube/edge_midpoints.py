# ruff: noqa
# Edge points as plain midpoints (a + b) / 2, forgetting the two face points.
# expect-fail: test_edge_points test_step_positions
# %% edge_points
def edge_points(vertices, faces):
    v = np.asarray(vertices, dtype=float)
    e = np.array(mesh_edges(faces))
    return (v[e[:, 0]] + v[e[:, 1]]) / 2
