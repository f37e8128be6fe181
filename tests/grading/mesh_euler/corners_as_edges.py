# ruff: noqa
# Counts every face's edges separately (the corners, 2E on a closed mesh), not distinct edges.
# expect-fail: test_euler test_genus
# %% euler
def euler_characteristic(n_vertices, faces):
    return n_vertices - sum(len(f) for f in faces) + len(faces)


def genus(n_vertices, faces):
    return (2 - euler_characteristic(n_vertices, faces)) // 2
