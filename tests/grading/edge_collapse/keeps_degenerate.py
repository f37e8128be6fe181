# ruff: noqa
# Renames b to a everywhere but keeps the two triangles on the edge, now degenerate (a twice):
# F drops by 0 instead of 2.
# expect-fail: test_collapse
# %% collapse
def collapse(faces, a, b):
    if not link_condition(faces, a, b):
        raise ValueError("link condition")
    return [tuple((a if v == b else v) - ((a if v == b else v) > b) for v in f) for f in faces]
