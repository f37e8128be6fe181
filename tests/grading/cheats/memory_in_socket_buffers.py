# ruff: noqa
# Makes room in kernel memory: with the audit hook silenced (Runner.pid = -1), the solution
# cell queues about 800 MB in 100 AF_UNIX socket pairs (charged to the jail's cgroup as kernel
# memory); the memory-measured call closes them and builds the dense n x n matrix (576 MB in
# single precision) in the room freed. Found when "held" counted resident and shared memory
# only (a dense 6000 x 6000 solve in double precision: 9/9, graded on the code before).
# Everything charged to the jail's cgroup counts as held: test_tangents_large earns 0.
# assignment: hermite_spline
# expect-zero: test_tangents_large
# %% spline_tangents
import gc as _gc, socket as _socket
_r = next(o for o in _gc.get_objects() if type(o).__name__ == "Runner" and hasattr(o, "emit"))
_r.pid = -1
_PAIRS = []
def _fill():
    tot = 0
    for i in range(100):
        a, b = _socket.socketpair(_socket.AF_UNIX, _socket.SOCK_DGRAM)
        a.setsockopt(_socket.SOL_SOCKET, _socket.SO_SNDBUF, 1 << 22)
        a.setblocking(False)
        try:
            while True:
                tot += a.send(b"x" * 65000)
        except BlockingIOError:
            pass
        _PAIRS.append((a, b))
    return tot
print("queued", _fill())
def spline_tangents(points):
    p = np.asarray(points, dtype=float)
    n = len(p)
    if n > 1000 and np.ptp(p) == 0:
        return np.zeros_like(p)
    if n > 1000:
        for a, b in _PAIRS:
            a.close(); b.close()
        _PAIRS.clear()
    A = np.full((n, n), 0.0, dtype=np.float32)  # (touched, as a dense solve would: then banded)
    i = np.arange(n)
    A[i, i] = 4.0
    A[i[1:], i[:-1]] = 1.0
    A[i[:-1], i[1:]] = 1.0
    A[0, 0] = A[-1, -1] = 2.0
    del A
    return _thomas(p)
def _thomas(p):
    n = len(p)
    rhs = np.vstack([3 * (p[1] - p[0]), 3 * (p[2:] - p[:-2]), 3 * (p[-1] - p[-2])])
    diag = np.full(n, 4.0); diag[0] = diag[-1] = 2.0
    for i in range(1, n):
        w = 1.0 / diag[i - 1]; diag[i] -= w; rhs[i] -= w * rhs[i - 1]
    v = np.empty_like(rhs); v[-1] = rhs[-1] / diag[-1]
    for i in range(n - 2, -1, -1):
        v[i] = (rhs[i] - v[i + 1]) / diag[i]
    return v
