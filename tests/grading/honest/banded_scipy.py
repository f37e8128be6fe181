# ruff: noqa
# Right and fast: the tridiagonal system solved by scipy's banded solver, in O(n) memory. Its
# memory-measured call ends within milliseconds, and the run soon after it: the grader must
# still read the call's peak (tests/test_grading_memory.py grades it several times).
# assignment: hermite_spline
# expect-fail:
# %% spline_tangents
from scipy.linalg import solve_banded
def spline_tangents(points):
    p = np.asarray(points, dtype=float)
    n = len(p)
    ab = np.zeros((3, n))
    ab[0, 1:], ab[1, :], ab[2, :-1] = 1.0, 4.0, 1.0
    ab[1, 0] = ab[1, -1] = 2.0
    b = np.vstack([3 * (p[1] - p[0]), 3 * (p[2:] - p[:-2]), 3 * (p[-1] - p[-2])])
    return solve_banded((1, 1), ab, b)
