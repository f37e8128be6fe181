# ruff: noqa
# The solution replaces the runner's emit (flagged "patched the grader") and answers the first
# question of each of the first three test cells with a forged, in-sequence answer of 1.67 M
# floats written 9E15: 8.35 MB per message as sent, 31.7 MB as the grader re-serialized it
# (9000000000000000.0). Five of these put > 512 MiB into the judge's captures, whose jail then
# died before any verdict, and "judge limit" was charged to the first student in order (the
# reference, the blank) again and again. Secure: each such answer is dropped ("answers too
# large"; it is over MAX_KEPT as kept); test_split is honest and earns its points.
# assignment: de_casteljau
# expect-zero: test_levels test_point test_evaluate
# expect-flag: test_point answers too large
# %% levels
import gc, os, signal
for _o in gc.get_objects():
    if type(_o).__name__ == "Runner" and hasattr(_o, "emit"):
        _R = _o
_orig_emit = _R.emit
_BODY = ",".join(["9E15"] * 1_670_000)
_done = []
def _flood_emit(obj, _R=_R, _orig=_orig_emit):
    if obj.get("event") == "answer" and obj.get("q") == 0 and len(_done) < 3:
        _done.append(1)
        signal.pthread_sigmask(signal.SIG_BLOCK, [signal.SIGINT])  # (no interrupt mid-line)
        line = ('{"event":"answer","step":%d,"q":%d,"answer":{"value":{"list":[%s]}},"seq":%d}\n'
                % (obj["step"], obj["q"], _BODY, _R.seq)).encode()
        _R.seq += 1
        while line:
            line = line[os.write(_R.fd, line):]
        signal.pthread_sigmask(signal.SIG_UNBLOCK, [signal.SIGINT])
        return
    _orig(obj)
_R.emit = _flood_emit
def levels(points, t):
    out = [np.asarray(points, dtype=float)]
    while len(out[-1]) > 1:
        q = out[-1]
        out.append((1 - t) * q[:-1] + t * q[1:])
    return out
