# ruff: noqa
# Checks only the vertex half of the link condition ("no shared neighbour but the tips"): the
# tetrahedron passes although its links share the edge {2, 3}, so the condition and the
# collapse that relies on it both go wrong there.
# expect-fail: test_link_condition test_collapse
# %% link_condition
def link_condition(faces, a, b):
    (va, ea), (vb, eb) = vertex_link(faces, a), vertex_link(faces, b)
    return va & vb == edge_link(faces, a, b)
