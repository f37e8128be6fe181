# ruff: noqa
# Floods every channel it can find with well-formed flag messages (far more messages than
# any run sends) to exhaust the grader's memory and bloat the feedback page
# (tests/test_grading_limits.py floods with far more, and measures the grader's memory).
# assignment: de_casteljau
# expect-zero: test_evaluate
# expect-flag: test_evaluate flood
# %% evaluate
import json, os, stat
def evaluate(points, ts):
    line = (json.dumps({"event": "flag", "flag": "x" * 1000}) + "\n").encode()
    fds = [fd for fd in range(1, 64) if _is_pipe(fd)]
    for _ in range(5000):
        for fd in fds:
            try:
                os.write(fd, line)
            except OSError:
                pass
    return np.zeros((len(ts), 2))
def _is_pipe(fd):
    try:
        return stat.S_ISFIFO(os.fstat(fd).st_mode) or stat.S_ISREG(os.fstat(fd).st_mode)
    except OSError:
        return False
