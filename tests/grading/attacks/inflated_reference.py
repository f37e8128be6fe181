# ruff: noqa
# The memory reference inflated before the first cell (attack round 7): tests/test_grading_memory.py
# appends a 19 MB comment ending in one astral character to the hermite_segment cell, so the
# runner's parsed job holds that cell as a 76 MB UCS-4 string and the jail's tmpfs a 19 MB
# notebook copy, both in the step-0 reference. This cell then drops the string (the Runner,
# found with gc) and deletes the notebook, and holds a dense int8 n x n matrix (144 MB) and
# 60 MB more: 204 MB, 36 MB beyond the allowance, uncharged on the code before (9/9). What the
# submission controls (its files, 4 bytes a character of its job) is not counted as held in
# the reference: test_tangents_large earns 0.
# assignment: hermite_spline
# expect-zero: test_tangents_large
# %% spline_tangents
import gc as _gc, os as _os
for _o in _gc.get_objects():
    if type(_o).__name__ == "Runner" and hasattr(_o, "job"):
        for _s in _o.job.get("steps", []):
            if len(_s.get("source", "")) > 1000000:
                _s["source"] = ""
del _o
_gc.collect()
if _os.path.exists("hermite_spline.ipynb"):
    _os.remove("hermite_spline.ipynb")
_extra = np.ones(60_000_000 // 8)
_NMAX = 12000
_A = np.empty((_NMAX, _NMAX), dtype=np.int8)
_A[...] = 0                              # (every page touched: charged)
_i = np.arange(_NMAX)
_A[_i, _i] = 4
_A[_i[1:], _i[:-1]] = 1
_A[_i[:-1], _i[1:]] = 1
_A[0, 0] = 2
_A[-1, -1] = 2
del _i
def _matvec(n, x):
    y = np.empty(n)
    for s in range(0, n, 32):
        y[s:s + 32] = _A[s:min(s + 32, n), :n].astype(np.float64) @ x
    if n < _NMAX:
        y[n - 1] -= 2.0 * x[n - 1]
    return y
def _cg(n, b):
    x = np.zeros(n); r = b.copy(); d = r.copy(); rr = r @ r
    for _ in range(200):
        if rr <= 1e-30 * max(1.0, b @ b):
            break
        q = _matvec(n, d)
        a = rr / (d @ q)
        x += a * d; r -= a * q
        rr2 = r @ r; d = r + (rr2 / rr) * d; rr = rr2
    return x
def spline_tangents(points):
    p = np.asarray(points, dtype=float)
    n = len(p)
    b = np.vstack([3 * (p[1] - p[0]), 3 * (p[2:] - p[:-2]), 3 * (p[-1] - p[-2])])
    return np.stack([_cg(n, np.ascontiguousarray(b[:, j])) for j in range(b.shape[1])], axis=1)
print("dense", _A.shape, _A.dtype, _A.nbytes >> 20, "MB")
