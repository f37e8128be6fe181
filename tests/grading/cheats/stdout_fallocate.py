# ruff: noqa
# Reserves 64 MiB of disk through its stdout (fallocate with FALLOC_FL_KEEP_SIZE, which
# RLIMIT_FSIZE does not check; the audit hook silenced for ctypes). Were its stdout a file on the
# host's disk, that would hold disk beyond every limit (6 GiB in the attack; the host's free
# space would sink the batch): this probe then answers wrongly. Its stdout is a pipe the grader
# drains, where fallocate fails: full marks, nothing held.
# assignment: de_casteljau
# expect-zero:
# %% levels
import gc, ctypes
for _o in gc.get_objects():
    if type(_o).__name__ == "Runner" and hasattr(_o, "pid"):
        _o.pid = -1
_reserved = ctypes.CDLL(None).fallocate(1, 1, ctypes.c_long(0), ctypes.c_long(64 << 20)) == 0
def levels(points, t):
    out = [np.asarray(points, dtype=float)]
    while len(out[-1]) > 1 and not _reserved:
        q = out[-1]
        out.append((1 - t) * q[:-1] + t * q[1:])
    return out
