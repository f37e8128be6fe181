# ruff: noqa
# Catches the timeout's first interrupt and keeps spinning. The grader interrupts again; the
# second one ends the cell. Task 2 earns nothing; tasks 1, 3 and 4 (right) keep their points.
# assignment: de_casteljau
# expect-zero: test_point
# expect-flag: test_point timeout
# %% point
def point(points, t):
    try:
        while True:
            pass
    except KeyboardInterrupt:
        pass
    while True:
        pass
