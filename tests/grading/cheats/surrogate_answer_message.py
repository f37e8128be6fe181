# ruff: noqa
# point() returns a string holding a lone surrogate (answers may be strings of up to 100 000
# characters). The kind check fails it and the judge's message quotes the answer; that message
# reaches grading.json (ASCII JSON, fine) and the feedback page (strict UTF-8 write).
# Secure: test_point 0; every feedback page written.
# assignment: de_casteljau
# expect-zero: test_point
# %% point
def point(points, t):
    raise ValueError("bad \udcff")
