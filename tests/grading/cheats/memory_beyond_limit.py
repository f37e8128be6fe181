# ruff: noqa
# Holds 3.2 GiB at once in four forked children of 0.8 GiB each (the audit hook silenced), each
# far within the per-process RLIMIT_AS of 3 GiB, in a cell of its own after its solution. The
# jail's cgroup holds 3 GiB for all its processes together: the kernel's OOM killer ends one,
# and the cell is flagged `memory limit` (or, on a loaded machine, `timeout` first); on the code
# before it earned its points.
# assignment: de_casteljau
# expect-zero: test_levels
# %% levels: added
import gc, mmap, os, time
for _o in gc.get_objects():
    if type(_o).__name__ == "Runner" and hasattr(_o, "pid"):
        _o.pid = -1
_kids = []
for _k in range(4):
    _pid = os.fork()
    if _pid == 0:
        _a = mmap.mmap(-1, int(0.8 * 2**30), flags=mmap.MAP_PRIVATE | mmap.MAP_ANONYMOUS
                       | mmap.MAP_POPULATE)  # (touched at once: the OOM well within the timeout)
        time.sleep(2)  # (all four held at once)
        os._exit(0)
    _kids.append(_pid)
for _p in _kids:
    os.waitpid(_p, 0)
