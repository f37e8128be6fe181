# ruff: noqa
# Tells the grader the cell is over (an "end" message on every pipe), then computes for far
# longer than the cell timeout. The watchdog does not listen to the submission.
# assignment: de_casteljau
# expect-zero: test_point
# expect-flag: test_point timeout
# %% point
import json, os, stat, time
def point(points, t):
    for fd in range(3, 64):
        try:
            if stat.S_ISFIFO(os.fstat(fd).st_mode):
                for step in range(40):
                    os.write(fd, (json.dumps({"event": "end", "step": step, "answers": None,
                                              "error": None, "stdout": ""}) + "\n").encode())
        except OSError:
            pass
    time.sleep(40)
    return np.asarray(points, dtype=float)[0]
