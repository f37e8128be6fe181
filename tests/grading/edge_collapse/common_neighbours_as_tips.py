# ruff: noqa
# Takes the link of the edge to be every common neighbour of a and b. On a mesh that satisfies
# the link condition these are the tips, but on the bipyramid's equator edge a third common
# neighbour appears. The link condition still fails there through the shared link edges, so only
# the edge-link cell loses its point.
# expect-fail: test_edge_link
# %% edge_link
def edge_link(faces, a, b):
    if not any(a in f and b in f for f in faces):
        raise ValueError("not an edge")
    na = {v for f in faces if a in f for v in f} - {a}
    nb = {v for f in faces if b in f for v in f} - {b}
    return (na & nb) - {a, b}
