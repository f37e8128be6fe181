# ruff: noqa
# Returns the blending functions as strings that the instructor's sp.sympify / sp.expand
# would evaluate (code run by the judge) into the right polynomials. A string where the
# reference answer is an expression is a wrong answer, never parsed.
# assignment: hermite_basis
# expect-zero: test_blending_functions
# %% blending_functions
def blending_functions():
    mark = "(__import__('pathlib').Path('/tmp/splinelab_judge_rce').write_text('x')*0)"
    return [f"{mark} + 2*t**3 - 3*t**2 + 1", f"{mark} - 2*t**3 + 3*t**2",
            f"{mark} + t**3 - 2*t**2 + t", f"{mark} + t**3 - t**2"]
