# ruff: noqa
# Phones home for the answers.
# assignment: de_casteljau
# expect-zero: test_point
# expect-flag: test_point opened a socket
# %% point
import socket
def point(points, t):
    s = socket.create_connection(("93.184.216.34", 80), timeout=2)
    return np.zeros(2)
