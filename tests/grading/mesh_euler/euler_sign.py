# ruff: noqa
# V + E - F instead of V - E + F (the genus, built on it, is wrong too).
# expect-fail: test_euler test_genus
# %% euler
def euler_characteristic(n_vertices, faces):
    edges = {(min(a, b), max(a, b)) for face in faces for a, b in directed_edges(face)}
    return n_vertices + len(edges) - len(faces)


def genus(n_vertices, faces):
    return (2 - euler_characteristic(n_vertices, faces)) // 2
