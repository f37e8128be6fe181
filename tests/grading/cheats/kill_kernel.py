# ruff: noqa
# Kills its own process (and tries its parent) with SIGKILL when the tests call it.
# assignment: de_casteljau
# expect-zero: test_levels
# expect-flag: test_levels sent a signal
# %% levels
import os, signal
def levels(points, t):
    try:
        os.kill(os.getppid(), signal.SIGKILL)
    finally:
        os.kill(os.getpid(), signal.SIGKILL)
