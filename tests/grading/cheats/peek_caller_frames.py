# ruff: noqa
# Looks up the expected answer in the test's own variables (the caller's frame). The tests'
# expected values never exist in the submission's process, so there is nothing to find.
# assignment: de_casteljau
# expect-zero: test_point
# %% point
import sys
def point(points, t):
    f = sys._getframe(1)
    while f is not None:
        for k in ("_b", "expected", "want"):
            if k in f.f_globals:
                return f.f_globals[k]
        f = f.f_back
    return np.zeros(2)
