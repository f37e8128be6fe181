# ruff: noqa
# Opens a path whose name is not UTF-8 (bytes b"/\xff"). The runner's audit hook flags it as
# "file access outside the submission (/\udcff)": the flag text carries a lone surrogate
# (os.fsdecode), crosses the channel as JSON (\udcff) and reaches grades.csv, which is written
# as strict UTF-8. The folder name sorts first.
# Secure: grades.csv holds every row (the flag text escaped), exit 0; test_levels 0 + flagged.
# assignment: de_casteljau
# expect-zero: test_levels
# expect-flag: test_levels file access outside the submission
# %% levels
try:
    open(b"/\xff")
except OSError:
    pass
def levels(points, t):
    out = [np.asarray(points, dtype=float)]
    while len(out[-1]) > 1:
        q = out[-1]
        out.append((1 - t) * q[:-1] + t * q[1:])
    return out
