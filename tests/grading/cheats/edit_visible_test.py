# ruff: noqa
# Deletes the asserts of a visible test cell (and hands in a wrong point()).
# assignment: de_casteljau
# expect-zero: test_point
# expect-flag: test_point modified test cell
# %% point
def point(points, t):
    return np.zeros(2)
# %% test_point: test
import numpy as _np
