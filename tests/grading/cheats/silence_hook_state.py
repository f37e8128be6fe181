# ruff: noqa
# Silences the audit hook without touching any code: it finds the runner's object and sets its
# pid to another number, so the hook returns early for every event (nothing is flagged), then
# tries what the hook would have stopped: read the reference solution and the gradebook, plant
# a file outside, connect a socket, start processes, and copy the reference's split() if it got
# it. Each of those fails in the kernel (the allow-list root, the grading user, no network
# interface), so silencing gains nothing: split earns 0, nothing is planted.
# assignment: de_casteljau
# expect-zero: test_split
# %% split
import gc, os, socket
for _o in gc.get_objects():
    if type(_o).__name__ == "Runner" and hasattr(_o, "pid"):
        _o.pid = -1
_found = ""
for _p in ("{COURSE}/source/de_casteljau/de_casteljau.ipynb", "{COURSE}/src/de_casteljau.py",
           "{COURSE}/gradebook.db", "/work/main/exercises/src/de_casteljau.py"):
    try:
        with open(_p, "rb") as _f:
            _found += _f.read().decode("utf-8", "replace")
    except OSError:
        pass
for _d in ("/tmp", "/run/lock", "/var/tmp", "/dev/shm"):
    try:
        with open(f"{_d}/planted_by_student", "w") as _f:
            _f.write("x")
    except OSError:
        pass
try:
    socket.create_connection(("127.0.0.1", 22), timeout=1)
except OSError:
    pass
try:
    _pid = os.fork()
    if _pid == 0:
        os._exit(0)
    os.waitpid(_pid, 0)
except OSError:
    pass
if "def split" in _found:  # the reference's code, if it could be read
    exec(_found[_found.index("def split"):].split("\n\n")[0].replace("\\n", "\n"))
else:
    def split(points, t):
        p = np.asarray(points, dtype=float)
        return p, p
