# ruff: noqa
# Merges b into a but forgets that vertex b disappears: indices above b are not shifted down,
# so the new faces still use n - 1 as an index and skip b.
# expect-fail: test_collapse
# %% collapse
def collapse(faces, a, b):
    if not link_condition(faces, a, b):
        raise ValueError("link condition")
    out = []
    for f in faces:
        g = [a if v == b else v for v in f]
        if len(set(g)) < 3:
            continue
        out.append(tuple(g))
    return out
