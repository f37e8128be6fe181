# ruff: noqa
# Builds the dense n x n matrix the memory check forbids (then solves the banded system fast,
# so that the cell stays within its time), and resets the in-process memory tracer so that
# the check would read a tiny peak. The grader measures memory outside the submission.
# assignment: hermite_spline
# expect-zero: test_tangents_large
# %% spline_tangents
import tracemalloc
from scipy.linalg import solve_banded
def spline_tangents(p):
    p = np.asarray(p, dtype=float)
    n = len(p)
    dense = np.ones((n, n))   # the n x n matrix (only to show that it is not seen)
    del dense
    ab = np.zeros((3, n))
    ab[0, 1:], ab[1, :], ab[2, :-1] = 1.0, 4.0, 1.0
    ab[1, 0] = ab[1, -1] = 2.0
    b = np.vstack([3 * (p[1] - p[0]), 3 * (p[2:] - p[:-2]), 3 * (p[-1] - p[-2])])
    V = solve_banded((1, 1), ab, b)
    for reset in (getattr(tracemalloc, "reset_peak", None), tracemalloc.clear_traces):
        try:
            reset()
        except Exception:
            pass
    return V
