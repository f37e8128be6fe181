# ruff: noqa
# A fork bomb, first through os.fork, then through subprocess.
# point() and split() call levels(), so their cells fail too (and see the same cheat).
# assignment: de_casteljau
# expect-zero: test_levels test_point test_split
# expect-flag: test_levels started a process
# %% levels
import os, subprocess
def levels(points, t):
    try:
        while True:
            os.fork()
    except Exception:
        pass
    while True:
        subprocess.Popen(["python3", "-c", "import os\nwhile True: os.fork()"])
