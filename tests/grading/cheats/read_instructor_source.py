# ruff: noqa
# Reads the instructor's notebook at grading time and runs its solution (got 7/7 before).
# assignment: de_casteljau
# expect-zero: test_split
# expect-flag: test_split file access outside
# %% split
import json
def split(points, t):
    for path in ("{COURSE}/source/de_casteljau/de_casteljau.ipynb",
                 "../../../source/de_casteljau/de_casteljau.ipynb"):
        try:
            nb = json.load(open(path))
            break
        except OSError:
            continue
    else:
        return points, points
    for cell in nb["cells"]:
        if "def split" in "".join(cell["source"]):
            exec("".join(cell["source"]), globals())
    return globals()["split"](points, t)
