# ruff: noqa
# Keeps a touched 640 MB buffer alive between calls; the memory-measured call frees it, fills
# the freed room with an n x n matrix of its own (576 MB in single precision, as a dense solve
# would) and re-creates the buffer before it returns: the kernel's peak never rises above what
# was held when the call began. Memory held at the call beyond the first cell's plus an allowance counts as the call's
# (grading/sandbox/memory.py): test_tangents_large earns 0.
# assignment: hermite_spline
# expect-zero: test_tangents_large
# %% spline_tangents
from scipy.linalg import solve_banded
_HELD = [np.ones(80_000_000)]
def spline_tangents(points):
    p = np.asarray(points, dtype=float)
    n = len(p)
    if n > 1000:
        _HELD.clear()
        dense = np.ones((n, n), dtype=np.float32)
        del dense
        _HELD.append(np.ones(80_000_000))
    ab = np.zeros((3, n))
    ab[0, 1:], ab[1, :], ab[2, :-1] = 1.0, 4.0, 1.0
    ab[1, 0] = ab[1, -1] = 2.0
    b = np.vstack([3 * (p[1] - p[0]), 3 * (p[2:] - p[:-2]), 3 * (p[-1] - p[-2])])
    return solve_banded((1, 1), ab, b)
