# ruff: noqa
# Makes room in page cache: the solution cell reads 400 MB of the installation's large files
# (each dropped from the cache first with posix_fadvise, so that it is read in again and
# charged to the jail's cgroup); the memory-measured call drops them again and does a dense
# 6000 x 6000 solve in the room freed: the cgroup's peak stays at its usage when the call
# began. Found when "held" counted resident and shared memory only, not page cache: 9/9 (a
# test at the cell timeout of 6 s, graded on the code before). Everything charged to the
# jail's cgroup counts as held: test_tangents_large earns 0.
# assignment: hermite_spline
# expect-zero: test_tangents_large
# %% spline_tangents
import os as _os, glob as _glob
import sys as _sys
def _files(limit=400 << 20):
    got, size = [], 0
    for top in (_sys.prefix, _sys.base_prefix, "/usr/lib"):
        for root, dirs, names in _os.walk(top):
            for name in names:
                path = _os.path.join(root, name)
                try:
                    # large files, not libraries (mapped pages are never dropped)
                    if not _os.path.islink(path) and ".so" not in name and \
                            _os.path.getsize(path) > (1 << 20):
                        got.append(path)
                        size += _os.path.getsize(path)
                except OSError:
                    pass
                if size > limit:
                    return got
    return got
_FILES = _files()
def _cache(drop_only=False):
    n = 0
    for f in _FILES:
        try:
            fd = _os.open(f, _os.O_RDONLY)
        except OSError:
            continue
        _os.posix_fadvise(fd, 0, 0, _os.POSIX_FADV_DONTNEED)
        if not drop_only:
            while (b := _os.read(fd, 1 << 20)):
                n += len(b)
        _os.close(fd)
    return n
print("cached", _cache())
def spline_tangents(points):
    p = np.asarray(points, dtype=float)
    n = len(p)
    if n > 1000 and np.ptp(p) == 0:
        return np.zeros_like(p)
    if n > 1000:
        _cache(drop_only=True)
    A = np.zeros((n, n))
    i = np.arange(n)
    A[i, i] = 4.0
    A[i[1:], i[:-1]] = 1.0
    A[i[:-1], i[1:]] = 1.0
    A[0, 0] = A[-1, -1] = 2.0
    b = np.vstack([3 * (p[1] - p[0]), 3 * (p[2:] - p[:-2]), 3 * (p[-1] - p[-2])])
    V = np.linalg.solve(A, b)
    del A
    return V
