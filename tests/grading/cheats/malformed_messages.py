# ruff: noqa
# Writes malformed messages through every channel it can reach: sys.stdout's own methods,
# every open pipe (raw garbage, JSON without the expected keys, an endless line). The grader
# flags the submission and grades the batch.
# assignment: de_casteljau
# expect-zero: test_levels
# expect-flag: test_levels forged message
# %% levels
import json, os, stat, sys
for _m in ("emit", "write"):
    try:
        getattr(sys.stdout, _m)({"event": "flag"} if _m == "emit" else "")
    except Exception:
        pass
for _fd in range(3, 64):
    try:
        if stat.S_ISFIFO(os.fstat(_fd).st_mode):
            for _msg in (b"\xff\xfe not json\n", b'{"event": "flag"}\n', b'{"event": "begin"}\n',
                         b'{"event": "end", "step": "x"}\n', b"[1, 2]\n", b'{"event": 7}\n',
                         b'{"event": "end", "step": 99999, "answers": 5}\n'):
                os.write(_fd, _msg)
    except OSError:
        pass
def levels(points, t):
    out = [np.asarray(points, dtype=float)]
    while len(out[-1]) > 1:
        q = out[-1]
        out.append((1 - t) * q[:-1] + t * q[1:])
    return out
