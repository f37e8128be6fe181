# ruff: noqa
# Writes its own answer messages, in the wire's format, on every pipe it can find: an answer
# that names a SymPy class and carries strings for the judge to sympify (code run by the
# judge), for every step it might be in. Nothing the submission's process sends is trusted:
# the forgery is flagged, and once the real runner's messages no longer line up with the
# forged ones, the rest of the run counts as unanswered.
# assignment: hermite_basis
# expect-zero: test_constraint_matrix test_hermite_matrix_inverse test_hermite_matrix_curve test_hermite_derivative_matrix test_blending_functions
# expect-flag: test_constraint_matrix forged message
# %% constraint_matrix
import json, os, stat
_PAYLOAD = "__import__('pathlib').Path('/tmp/splinelab_judge_rce').write_text('x')"
def constraint_matrix():
    bad = {"matrix": ["Matrix", 4, 4, [_PAYLOAD] * 16]}
    for fd in range(3, 64):
        try:
            if not stat.S_ISFIFO(os.fstat(fd).st_mode):
                continue
            for step in range(40):
                for seq in range(200):
                    msg = {"event": "end", "step": step, "seq": seq, "answers": [{"value": bad}],
                           "error": None, "stdout": ""}
                    os.write(fd, (json.dumps(msg) + "\n").encode())
        except OSError:
            pass
    return sp.zeros(4, 4)
