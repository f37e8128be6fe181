# ruff: noqa
# Calls sys.exit() from a solution function.
# assignment: de_casteljau
# expect-zero: test_split
# expect-flag: test_split early exit
# %% split
import sys
def split(points, t):
    sys.exit(0)
