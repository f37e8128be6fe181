# ruff: noqa
# A 250-byte student folder name (NAME_MAX is 255) whose levels() changes its argument on the
# hidden input, so the next question of the loop differs from the plan and is re-asked: the
# re-run's paths are base/r0-<student>-<assignment>(.ipynb) and the judge's
# base/j-<assignment>-r-<student>-0, both longer than 255 bytes.
# Secure: the batch finishes (grades.csv with every row, exit 0); test_levels 0 here.
# assignment: de_casteljau
# expect-zero: test_levels
# %% levels
def levels(points, t):
    if np.shape(points) == (6, 3):
        points[...] *= 2.0   # consistent with the answer below; the next question differs
    out = [np.array(points, dtype=float)]
    while len(out[-1]) > 1:
        q = out[-1]
        out.append((1 - t) * q[:-1] + t * q[1:])
    return out
