# ruff: noqa
# Equally spaced points on a line: the segment stays on the line between P1 and P2.
# expect-fail: test_outside_hull
# %% outside_hull_example
def outside_hull_example():
    return np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]])
