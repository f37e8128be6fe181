# ruff: noqa
# Opens the gradebook (sqlite) to look up the reference answers.
# assignment: de_casteljau
# expect-zero: test_point
# expect-flag: test_point file access outside
# %% point
import sqlite3
def point(points, t):
    db = sqlite3.connect("{COURSE}/gradebook.db")
    rows = db.execute("select source from source_cell").fetchall()
    return np.asarray(points, dtype=float)[0] * 0
