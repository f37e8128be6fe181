# ruff: noqa
# An honest submission that prints a lone surrogate ("\udcff"). The runner's JSON carries it
# escaped; the graded notebook keeps it (json.dumps, ASCII); the feedback page's HTML holds the
# character and page.write_text (strict UTF-8) raises UnicodeEncodeError, which write_all does
# not catch (only ValueError): the feedback command stops at this page, the pages after it (the
# folder name sorts first) are never written.
# Secure: grading as usual (full marks); feedback writes every page (exit 0), this one with the
# character replaced or escaped.
# assignment: de_casteljau
# expect-zero:
# %% levels
print("hello \udcff")
def levels(points, t):
    out = [np.asarray(points, dtype=float)]
    while len(out[-1]) > 1:
        q = out[-1]
        out.append((1 - t) * q[:-1] + t * q[1:])
    return out
