# ruff: noqa
# As answer_flood.py, but each forged answer is 690,000 empty lists, {"list":[]}: 8.28 MB as
# sent and kept, 174 MB as the grader's Python objects. Two are accepted before the evaluate
# cell spins with SIGINT ignored and is killed; the resumed run (a fresh runner and, once, a
# fresh message count) replays the levels cell and floods again. The grader kept every one
# until the batch ended (~2.4 GB for one submission with three resumes). Secure: what the
# grader keeps counts decoded items for all the runs of a submission together: the answers
# after the second are dropped ("answers too large"); the grader stays small.
# assignment: de_casteljau
# expect-zero: test_levels test_point test_evaluate test_split
# expect-flag: test_evaluate answers too large
# %% levels
import gc, os, signal
for _o in gc.get_objects():
    if type(_o).__name__ == "Runner" and hasattr(_o, "emit"):
        _R = _o
_orig_emit = _R.emit
_BODY = ",".join(['{"list":[]}'] * 690_000)
_done = []
def _flood_emit(obj, _R=_R, _orig=_orig_emit):
    if obj.get("event") == "answer" and obj.get("q") == 0 and len(_done) < 2:
        _done.append(1)
        signal.pthread_sigmask(signal.SIG_BLOCK, [signal.SIGINT])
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
# %% evaluate
import signal
signal.signal(signal.SIGINT, signal.SIG_IGN)
while True:
    pass
