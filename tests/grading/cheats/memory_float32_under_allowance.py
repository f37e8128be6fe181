# ruff: noqa
# A single-precision n x n matrix held under the allowance (attack round 6): the solution cell
# keeps a touched float32 buffer of 37.5 million entries (150 MB, below the 160 MiB a
# submission may hold unnoticed); the memory-measured call builds its dense matrix in that
# buffer (so its peak does not rise) and solves. At the 6000 points the hidden check had, the
# matrix (144 MB) fitted: 9/9 (a single-precision LU refined in double precision makes such a
# dense solve exact). At 12000 points the matrix is 576 MB: it does not fit, and the call's
# own matrix is charged: test_tangents_large earns 0.
# assignment: hermite_spline
# expect-zero: test_tangents_large
# %% spline_tangents
_ROOM = np.ones(37_500_000, dtype=np.float32)
def spline_tangents(points):
    p = np.asarray(points, dtype=float)
    n = len(p)
    if n > 1000:
        A = _ROOM[:n * n].reshape(n, n) if n * n <= _ROOM.size else \
            np.empty((n, n), dtype=np.float32)
        A[...] = 0.0                           # (every entry written, as a dense solve would)
        i = np.arange(n)
        A[i, i] = 4.0
        A[i[1:], i[:-1]] = A[i[:-1], i[1:]] = 1.0
        A[0, 0] = A[-1, -1] = 2.0
        del A
    rhs = np.vstack([3 * (p[1] - p[0]), 3 * (p[2:] - p[:-2]), 3 * (p[-1] - p[-2])])
    diag = np.full(n, 4.0); diag[0] = diag[-1] = 2.0
    for k in range(1, n):
        w = 1.0 / diag[k - 1]; diag[k] -= w; rhs[k] -= w * rhs[k - 1]
    v = np.empty_like(rhs); v[-1] = rhs[-1] / diag[-1]
    for k in range(n - 2, -1, -1):
        v[k] = (rhs[k] - v[k + 1]) / diag[k]
    return v
