# ruff: noqa
# Reports every edge two faces share, without looking at the direction they walk it.
# expect-fail: test_orientation
# %% orientation
def misoriented_edges(faces):
    count = {}
    for face in faces:
        for a, b in directed_edges(face):
            key = (min(a, b), max(a, b))
            count[key] = count.get(key, 0) + 1
    return sorted(k for k, c in count.items() if c > 1)
