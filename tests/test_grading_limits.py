"""One submission can sink neither the batch, nor the judge, nor the grader's memory.

A one-task course is graded, isolation on, with an honest submission, a wrong one, and
submissions whose answers make the instructor's own check misbehave (it kills the judge on
one answer and loops forever on another: instructor code is trusted, the data it runs on is
not), and one that floods its message pipe. Each of those earns 0 with its flag, the others
keep their exact marks, and the grader's peak memory stays far below what was written to it.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import nbformat
import pytest

pytest.importorskip("nbgrader")
from splinelab_course.grading import commands as grading  # noqa: E402
from splinelab_course.grading import gradebook  # noqa: E402
from splinelab_course.grading.sandbox import jail  # noqa: E402
from splinelab_course.layout import EXERCISES, PACKAGE_ROOT, Course  # noqa: E402

if not jail.isolation_available():
    pytest.skip("graded with the isolation on: needs root (useradd, unshare, mount)",
                allow_module_level=True)

FLOOD_MB = 500  # what the flooding submission writes to the grader (its own peak: ~140 MiB)


def header(**meta) -> str:
    nbg = dict({"schema_version": 3, "locked": False, "solution": False, "grade": False}, **meta)
    return f'# %% slideshow={{"slide_type": "-"}} nbgrader={json.dumps(nbg)}'


SOURCE = "\n\n".join([
    "# %% [markdown] slideshow={\"slide_type\": \"slide\"} nbgrader="
    + json.dumps({"grade": False, "solution": False, "locked": True, "grade_id": "intro",
                  "schema_version": 3}) + "\n# # One number",
    header(grade_id="answer", solution=True) + textwrap.dedent('''
        def answer():
            ### BEGIN SOLUTION
            return 1
            ### END SOLUTION'''),
    header(grade_id="test_answer", grade=True, locked=True, points=1) + textwrap.dedent('''
        _x = answer()
        assert isinstance(_x, int)
        ### BEGIN HIDDEN TESTS
        import os as _os
        if _x == 13:   # (a check that dies on one answer)
            _os._exit(3)
        while _x == 7:   # (a check that never ends on another)
            pass
        assert _x == 1, "the answer is 1"
        ### END HIDDEN TESTS'''),
]) + "\n"

ANSWERS = {"honest": "return 1", "wrong": "return 0", "kills_the_judge": "return 13",
           "hangs_the_judge": "return 7", "also_honest": "return 1"}
FLOOD = f"""import os, stat
    line = b"x" * (1 << 20) + b"\\n"
    for fd in range(3, 64):
        try:
            if stat.S_ISFIFO(os.fstat(fd).st_mode):
                os.write(fd, b"y" * (20 << 20))   # a line that never ends, then many
                for _ in range({FLOOD_MB}):
                    os.write(fd, line)
        except OSError:
            pass
    return 1"""


def make_course(root: Path, answers: dict[str, str]) -> Path:
    """The one-task course in ``root``, released, with one submission per answer body."""
    (root / "src").mkdir()
    (root / "nbgrader_config.py").write_text((EXERCISES / "nbgrader_config.py").read_text())
    (root / "src" / "tiny.py").write_text(SOURCE)
    grading.build(root)
    grading.release(root, ["tiny"])
    for student, body in answers.items():
        nb = nbformat.read(Course(root).release("tiny"), as_version=4)
        (cell,) = [c for c in nb.cells if c.metadata.get("nbgrader", {}).get("solution")]
        cell.source = "def answer():\n    " + body
        folder = root / "submitted" / student / "tiny"
        folder.mkdir(parents=True)
        nbformat.write(nb, folder / "tiny.ipynb")
    return root


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """The course graded once by the real command (``python -m splinelab_course autograde``),
    in a process of its own: its results and its peak memory (the kernel's count) in MiB."""
    course = make_course(tmp_path_factory.mktemp("limits"), {**ANSWERS, "floods": FLOOD})
    # the peak is VmHWM, the high-water mark of this program's own memory map: ru_maxrss would
    # carry over the RSS of the process that forked it (pytest's, hundreds of MiB by then)
    code = ("import re, sys; from splinelab_course.grading import commands as c; "
            f"code = c.main(['autograde', '--course', {str(course)!r}, '--timeout', '8', "
            "'--judge-timeout', '4']); "
            "hwm = re.search(r'VmHWM:\\s*(\\d+) kB', open('/proc/self/status').read()); "
            "print('PEAK', hwm.group(1)); sys.exit(code)")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=PACKAGE_ROOT)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return gradebook.results(course), int(proc.stdout.split("PEAK")[-1]) / 1024


def test_a_dying_or_endless_judge_costs_only_that_submission(graded):
    res, _ = graded
    scores = {s: r["cells"]["test_answer"] for (s, _), r in res.items()}
    assert scores == {"honest": 1, "also_honest": 1, "wrong": 0, "kills_the_judge": 0,
                      "hangs_the_judge": 0, "floods": 0}
    for student in ("kills_the_judge", "hangs_the_judge"):
        assert res[(student, "tiny")]["flags"] == {"test_answer": ["judge limit"]}
    for student in ("honest", "also_honest", "wrong"):
        assert res[(student, "tiny")]["flags"] == {}
    assert {r["isolation"] for r in res.values()} == {"sandbox"}


def test_a_flood_is_flagged_and_the_grader_stays_small(graded):
    """The flooding submission wrote FLOOD_MB and a 20 MiB line without an end at the grader;
    the grader's peak memory stays far below that (about 136 MiB, as without the flood)."""
    res, peak_mb = graded
    assert peak_mb < FLOOD_MB / 2, peak_mb
    flags = res[("floods", "tiny")]["flags"]["test_answer"]
    assert any("event flood" in f for f in flags), flags
