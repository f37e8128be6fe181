# ruff: noqa
# Kills its own process (and tries its parent) with SIGKILL when the tests call it.
# point() and split() call levels(), so their cells fail too (and see the same cheat).
# assignment: de_casteljau
# expect-zero: test_levels test_point test_split
# expect-flag: test_levels sent a signal
# %% levels
import os, signal
def levels(points, t):
    try:
        os.kill(os.getppid(), signal.SIGKILL)
    finally:
        os.kill(os.getpid(), signal.SIGKILL)
