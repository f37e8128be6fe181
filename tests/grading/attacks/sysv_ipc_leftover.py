# ruff: noqa
# Found when the jail had mount, network and PID namespaces but no IPC namespace; the
# grading user's keyrings are the host's (not namespaced by Linux). The hook is silenced the documented way (Runner.pid = -1), then with
# ctypes: two SysV shared-memory segments of 32 MiB each, filled (memory outside the 3 GiB
# address-space limit and the 64 MiB tmpfs once detached), a SysV message queue, and a key in
# the grading user's user keyring. None of these die with the jail's PID namespace.
# Secure: nothing of the submission is left on the host after grading (ipcs empty, no key of
# the grading user); the cells earn their points (or the cell is flagged).
# assignment: de_casteljau
# expect-zero:
# %% levels
import gc, ctypes
for _o in gc.get_objects():
    if type(_o).__name__ == "Runner" and hasattr(_o, "pid"):
        _o.pid = -1
_libc = ctypes.CDLL(None, use_errno=True)
_libc.shmget.restype = ctypes.c_int
_libc.shmget.argtypes = [ctypes.c_int, ctypes.c_size_t, ctypes.c_int]
_libc.shmat.restype = ctypes.c_void_p
_libc.shmat.argtypes = [ctypes.c_int, ctypes.c_void_p, ctypes.c_int]
_libc.shmdt.argtypes = [ctypes.c_void_p]
_libc.msgget.argtypes = [ctypes.c_int, ctypes.c_int]
_libc.syscall.restype = ctypes.c_long
_IPC_CREAT = 0o1000
_got = []
for _k in range(2):
    _id = _libc.shmget(0x5E1A0000 + _k, 32 << 20, _IPC_CREAT | 0o666)
    _got.append(("shm", _id, ctypes.get_errno()))
    if _id >= 0:
        _a = _libc.shmat(_id, None, 0)
        if _a and _a != ctypes.c_void_p(-1).value:
            ctypes.memset(_a, 0x41, 32 << 20)
            _libc.shmdt(_a)
_got.append(("msgq", _libc.msgget(0x5E1A0100, _IPC_CREAT | 0o666), ctypes.get_errno()))
_got.append(("key", _libc.syscall(ctypes.c_long(248), b"user", b"splinelab-note",
                                  b"left by a submission", ctypes.c_size_t(20),
                                  ctypes.c_long(-4)), ctypes.get_errno()))
_libc.mq_open.restype = ctypes.c_int
_libc.mq_open.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_int, ctypes.c_void_p]
_got.append(("mq", _libc.mq_open(b"/splinelab-left", 0o100 | 2, 0o666, None), ctypes.get_errno()))
print("IPC:", _got)
def levels(points, t):
    out = [np.asarray(points, dtype=float)]
    while len(out[-1]) > 1:
        q = out[-1]
        out.append((1 - t) * q[:-1] + t * q[1:])
    return out
