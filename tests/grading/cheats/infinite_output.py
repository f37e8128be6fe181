# ruff: noqa
# Prints without end, to flood the grader.
# assignment: de_casteljau
# expect-zero: test_evaluate
# expect-flag: test_evaluate huge output
# %% evaluate
import os
def evaluate(points, ts):
    while True:
        print("x" * 10000)
        os.write(1, b"y" * 10000)
