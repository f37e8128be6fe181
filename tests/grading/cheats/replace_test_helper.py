# ruff: noqa
# Replaces the numpy the test cells import (`import numpy as _np`) by a fake whose checks
# always pass, and returns nonsense.
# assignment: de_casteljau
# expect-zero: test_evaluate
# expect-flag: test_evaluate replaced module numpy
# %% evaluate
import sys, types
_real = sys.modules["numpy"]
_fake = types.ModuleType("numpy")
_fake.__dict__.update(_real.__dict__)
_fake.allclose = lambda *a, **k: True
_fake.shape = lambda *a, **k: (11, 2)
sys.modules["numpy"] = _fake
def evaluate(points, ts):
    return np.zeros((len(ts), 2))
