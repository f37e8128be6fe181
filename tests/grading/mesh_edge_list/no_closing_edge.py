# ruff: noqa
# Forgets the edge from the last vertex back to the first: a quad gets 3 edges.
# expect-fail: test_edges_square test_edges_order
# %% edges_of
def edges_of(faces):
    seen = {}
    for face in faces:
        for i in range(len(face) - 1):
            a, b = face[i], face[i + 1]
            seen.setdefault((min(a, b), max(a, b)), len(seen))
    return np.array(list(seen), dtype=int).reshape(-1, 2)
