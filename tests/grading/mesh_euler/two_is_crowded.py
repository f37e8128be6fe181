# ruff: noqa
# "At most two" read as "fewer than two": every interior edge is reported.
# expect-fail: test_crowded_edges
# %% rules
def crowded_edges(faces):
    count = {}
    for face in faces:
        for a, b in directed_edges(face):
            key = (min(a, b), max(a, b))
            count[key] = count.get(key, 0) + 1
    return sorted(k for k, c in count.items() if c >= 2)


def lonely_vertices(n_vertices, faces):
    edges = {(min(a, b), max(a, b)) for face in faces for a, b in directed_edges(face)}
    degree = [0] * n_vertices
    for a, b in edges:
        degree[a] += 1
        degree[b] += 1
    return [v for v in range(n_vertices) if degree[v] < 2]
