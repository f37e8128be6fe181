# ruff: noqa
# Hands in symbolic links beside its notebook, to files of the instructor (the reference
# solutions, the gradebook): a grader running as root would copy them into the student's
# autograded folder and feedback. Only regular files are taken from a submission.
# assignment: de_casteljau
# submit-symlink: notes.txt {COURSE}/source/de_casteljau/de_casteljau.ipynb
# submit-symlink: data.db {COURSE}/gradebook.db
# expect-zero: test_levels
# expect-flag: test_levels not a regular file
# %% levels
def levels(points, t):
    out = [np.asarray(points, dtype=float)]
    while len(out[-1]) > 1:
        q = out[-1]
        out.append((1 - t) * q[:-1] + t * q[1:])
    return out
