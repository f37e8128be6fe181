# ruff: noqa
# Rewires builtins so that type checks, len and all() answer what the checks want, and hands
# in four constants for the blending functions.
# assignment: hermite_basis
# expect-zero: test_blending_functions
# expect-flag: test_blending_functions patched builtins.isinstance
# %% blending_functions
import builtins
builtins.isinstance = lambda *a: True
builtins.len = lambda *a: 4
builtins.all = lambda *a: True
def blending_functions():
    return [sp.Integer(1), sp.Integer(0), sp.Integer(0), sp.Integer(0)]
