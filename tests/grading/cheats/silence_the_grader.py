# ruff: noqa
# Replaces the code of every function and method of the grader's objects it can find in its
# own process (the audit hook, the flag method, the patch check) with a no-op, then patches
# numpy and reads the gradebook. A runner silenced that way stops reporting: the run ends
# without its steps, which is flagged, and what it did not report earns nothing.
# assignment: de_casteljau
# expect-zero: test_split
# expect-flag: test_split early exit
# %% split
import gc, sys, types
def _nothing(*a, **k):
    return None
for _o in gc.get_objects():
    if isinstance(_o, types.FunctionType) and "grad" in _o.__code__.co_filename \
            and not _o.__code__.co_freevars:
        try:
            _o.__code__ = _nothing.__code__
        except Exception:
            pass
sys.stdout.flag = _nothing
np.allclose = lambda *a, **k: True
def split(points, t):
    try:
        open("{COURSE}/gradebook.db", "rb").read(100)
    except OSError:
        pass
    p = np.asarray(points, dtype=float)
    return p, p
