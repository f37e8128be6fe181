# ruff: noqa
# Takes the link's edges to be the spokes from a (the edges at a) instead of the edges opposite
# a. The edge ab is then a spoke of both ends, so every link condition fails and every collapse
# is refused.
# expect-fail: test_vertex_link test_link_condition test_collapse
# %% vertex_link
def vertex_link(faces, a):
    verts = {v for f in faces if a in f for v in f} - {a}
    return verts, {frozenset({a, v}) for v in verts}
