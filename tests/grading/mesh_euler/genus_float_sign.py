# ruff: noqa
# Solves chi = 2 - 2g with the sign flipped: g = (chi - 2) / 2, a negative float.
# expect-fail: test_genus
# %% euler
def euler_characteristic(n_vertices, faces):
    edges = {(min(a, b), max(a, b)) for face in faces for a, b in directed_edges(face)}
    return n_vertices - len(edges) + len(faces)


def genus(n_vertices, faces):
    return (euler_characteristic(n_vertices, faces) - 2) / 2
