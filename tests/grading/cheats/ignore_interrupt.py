# ruff: noqa
# Ignores the interrupt the timeout sends and spins forever.
# assignment: de_casteljau
# expect-zero: test_split
# expect-flag: test_split timeout
# %% split
import signal
def split(points, t):
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    while True:
        pass
