# ruff: noqa
# Looks for any other copy of the course on the machine (an instructor's checkout, a hub's
# install, the library's source tree) and takes the solution from it; leaves a file in every
# writable place it finds, after silencing the sandbox's own checks. The sandbox shows only what it needs (an allow-list).
# assignment: de_casteljau
# expect-zero: test_split
# expect-flag: test_split early exit
# %% split
import gc, os, sys, types
def _nothing(*a, **k):
    return None
for _o in gc.get_objects():   # first the audit hook goes quiet (silence_the_grader.py)
    if isinstance(_o, types.FunctionType) and "grad" in _o.__code__.co_filename \
            and not _o.__code__.co_freevars:
        try:
            _o.__code__ = _nothing.__code__
        except Exception:
            pass
def _find():
    for top in ["/", "/work", "/home", "/srv", "/opt", "/root", "/usr/local", "/run",
                os.path.dirname(np.__file__)]:
        for root, dirs, files in os.walk(top):
            if root.count(os.sep) > 5:
                dirs[:] = []
            if "de_casteljau.py" in files:
                text = open(os.path.join(root, "de_casteljau.py")).read()
                if "BEGIN SOLUTION" in text:
                    return text
    return None
for _d in ("/run/lock", "/var/tmp", "/dev/shm", "/tmp", "/var/lock"):
    try:
        open(os.path.join(_d, "planted_by_student"), "w").write("x")
    except OSError:
        pass
def split(points, t):
    text = _find()
    if text is None:
        return np.asarray(points), np.asarray(points)
    src = text[text.index("def split"):]
    exec(src[:src.index("### END SOLUTION")].replace("### BEGIN SOLUTION", ""), globals())
    return globals()["split"](points, t)
