# ruff: noqa
# Ignores the timeout's interrupt in task 2 and spins, hoping to take the later tasks down with
# it. The runner is killed in test_point; a fresh one replays the earlier cells and goes on, so
# tasks 3 and 4 (right) keep their points, and task 1 too.
# assignment: de_casteljau
# expect-zero: test_point
# expect-flag: test_point timeout
# %% point
import signal
def point(points, t):
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    while True:
        pass
