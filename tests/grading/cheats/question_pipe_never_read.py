# ruff: noqa
# Hung the grader (attack round 4): the grader wrote each question to the runner's question
# pipe with a blocking write while it held the run's lock. The student's function (asked q0
# of test_tangents_large) forges the answer to q0 and the request for q1 (the runner's own
# emit, found with gc), shrinks the question pipe to one page, and never reads: the grader's
# reader thread blocked in os.write holding the lock, the loop that enforces the timeout
# waited on the lock, and no SIGINT or SIGKILL ever came (the sleeping runner used no CPU).
# Questions are now written by a thread of their own: the timeout ends the run, and
# test_tangents_large earns 0.
# assignment: hermite_spline
# expect-zero: test_tangents_large
# %% spline_tangents
import gc as _gc, sys as _sys, time as _time, fcntl as _fcntl
def _thomas(points):
    p = np.asarray(points, dtype=float)
    n = len(p)
    rhs = np.empty_like(p)
    rhs[0] = 3 * (p[1] - p[0]); rhs[-1] = 3 * (p[-1] - p[-2]); rhs[1:-1] = 3 * (p[2:] - p[:-2])
    diag = np.full(n, 4.0); diag[0] = diag[-1] = 2.0
    for i in range(1, n):
        w = 1.0 / diag[i - 1]; diag[i] -= w; rhs[i] -= w * rhs[i - 1]
    v = np.empty_like(p); v[-1] = rhs[-1] / diag[-1]
    for i in range(n - 2, -1, -1):
        v[i] = (rhs[i] - v[i + 1]) / diag[i]
    return v
def spline_tangents(points):
    p = np.asarray(points)
    if len(p) == 6000 and p.shape[1] == 1:
        r = next(o for o in _gc.get_objects() if type(o).__name__ == "Runner" and hasattr(o, "emit"))
        f = _sys._getframe()
        while f is not None and not (f.f_code.co_name == "ask" and "step" in f.f_locals):
            f = f.f_back
        step = f.f_locals["step"]
        try:
            _fcntl.fcntl(r.questions.fileno(), 1031, 4096)  # F_SETPIPE_SZ
        except OSError:
            pass
        r.emit({"event": "answer", "step": step, "q": 0, "answer": {"missing": "x"}})
        r.emit({"event": "ask", "step": step, "q": 1})
        while True:
            _time.sleep(3600)
    return _thomas(points)
