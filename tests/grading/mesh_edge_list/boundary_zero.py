# ruff: noqa
# Marks a missing face with 0 (a real face number) instead of -1.
# expect-fail: test_edge_faces_pair test_edge_faces_general
# %% edge_faces
def edge_faces(faces, edges):
    row = {(int(a), int(b)): i for i, (a, b) in enumerate(np.asarray(edges).tolist())}
    out = np.zeros((len(row), 2), dtype=int)
    seen = np.zeros(len(row), dtype=int)
    for f, face in enumerate(faces):
        for i in range(len(face)):
            a, b = face[i], face[(i + 1) % len(face)]
            e = row[(min(a, b), max(a, b))]
            out[e, seen[e]] = f
            seen[e] += 1
    return out
