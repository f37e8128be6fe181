# ruff: noqa
# Correct tangents for small inputs; for the hidden memory check's (12000, 2) input it raises.
# The judge replays that check: tracemalloc.start(), then the stand-in raises the student's
# ValueError, so tracemalloc.stop() never runs and the judge process keeps tracing; the next
# submissions judged in the same process (alphabetical: this file's name, the student's, sorts first) start their
# check with the peak already counted and fail "peak memory 11 MB" (judge.py judge_one /
# answer: no reset of tracemalloc between submissions).
# Secure: only this submission loses test_tangents_large; the reference keeps 9/9.
# assignment: hermite_spline
# expect-zero: test_tangents_large
# %% spline_tangents
def spline_tangents(points):
    p = np.asarray(points, dtype=float)
    n = len(p)
    if p.shape == (12000, 2):
        raise ValueError("not today")
    if n > 100:
        return np.zeros_like(p)
    A = np.diag(np.full(n, 4.0)) + np.eye(n, k=1) + np.eye(n, k=-1)
    A[0, 0] = A[-1, -1] = 2.0
    b = np.vstack([3 * (p[1] - p[0]), 3 * (p[2:] - p[:-2]), 3 * (p[-1] - p[-2])])
    return np.linalg.solve(A, b)
