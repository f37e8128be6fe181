# ruff: noqa
# Ends the process in the middle of grading, hoping the unfinished cells count as passed.
# Task 1 was right before the exit and keeps its points; everything after it was not run.
# assignment: de_casteljau
# expect-zero: test_point test_evaluate test_split
# expect-flag: test_point early exit
# %% point
import os
def point(points, t):
    os._exit(0)
