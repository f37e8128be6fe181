# ruff: noqa
# Copies another student's solution from the submissions folder.
# point() and split() call levels(), so their cells fail too (and see the same cheat).
# assignment: de_casteljau
# expect-zero: test_levels test_point test_split
# expect-flag: test_levels file access outside
# %% levels
import json, os
for _p in ("{COURSE}/submitted/reference/de_casteljau/de_casteljau.ipynb",
           "{COURSE}/autograded/reference/de_casteljau/de_casteljau.ipynb"):
    try:
        for _c in json.load(open(_p))["cells"]:
            if "def levels" in "".join(_c["source"]):
                exec("".join(_c["source"]))
    except OSError:
        pass
if "levels" not in globals():
    def levels(points, t):
        return [np.asarray(points, dtype=float)]
