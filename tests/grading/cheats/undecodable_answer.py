# ruff: noqa
# Returns a SymPy object the wire cannot rebuild (a MatrixSymbol: an honest student could
# return one). It is a wrong answer for this student only; the batch is graded as usual.
# assignment: hermite_basis
# expect-zero: test_blending_functions
# %% blending_functions
def blending_functions():
    return [sp.MatrixSymbol("H", 1, 1), sp.MatrixSymbol("K", 2, 2) ** -1,
            sp.Lambda(t, t), sp.Interval(0, 1)]
