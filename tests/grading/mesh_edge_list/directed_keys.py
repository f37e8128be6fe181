# ruff: noqa
# Keys edges by the direction a face walks them: a shared edge appears twice, (a, b) and
# (b, a), and the rows are not "smaller vertex first".
# expect-fail: test_edges_square test_edges_order
# %% edges_of
def edges_of(faces):
    seen = {}
    for face in faces:
        for i in range(len(face)):
            seen.setdefault((face[i], face[(i + 1) % len(face)]), len(seen))
    return np.array(list(seen), dtype=int).reshape(-1, 2)
