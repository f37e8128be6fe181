"""What the grader writes is closed to every other local user of the grading machine: on a
course's first batch, autograde, feedback and shard made autograded/, feedback/, grades.csv
and the shard's submitted/ with the default modes, and another user read every student's
graded notebook, log, feedback page and score (attack round 7). Here a fresh course sits in a
folder any user may enter, is graded, fed back and sharded by the real command, and user
``nobody`` tries to read every file in it: only the released notebooks and the course's own
configuration are readable."""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

pytest.importorskip("nbgrader")
from child_process import in_child, nobody, readable  # noqa: E402
from course_cli import COURSE_CLI, course_env  # noqa: E402
from test_grading import _copy_course, grading  # noqa: E402

from splinelab_course.grading.cases import make_submission, submit  # noqa: E402
from splinelab_course.grading.sandbox import jail  # noqa: E402
from splinelab_course.layout import Course  # noqa: E402

if not jail.isolation_available():
    pytest.skip("graded with the isolation on: needs root (useradd, unshare, mount)",
                allow_module_level=True)

ASSIGNMENT = "bezier_matrix"


def test_another_user_reads_nothing_the_grader_wrote():
    top = Path(tempfile.mkdtemp())
    try:
        os.chmod(top, 0o755)
        course = top / "course"
        course.mkdir(mode=0o755)
        _copy_course(course)
        grading.release(course, [ASSIGNMENT])
        layout = Course(course)
        released, source = layout.release(ASSIGNMENT), layout.source(ASSIGNMENT)
        submit(course, "anna", ASSIGNMENT, make_submission(released, source, {}))
        env = course_env()
        for args in (["autograde", "--timeout", "20"], ["feedback"],
                     ["shard", "--index", "0", "--count", "1", "--into", str(top / "shard")]):
            proc = subprocess.run([*COURSE_CLI, args[0], "--course", str(course), *args[1:]],
                                  env=env, capture_output=True, text=True)
            assert proc.returncode == 0, proc.stdout + proc.stderr
        files = [str(p) for d in (course, top / "shard") for p in d.rglob("*") if p.is_file()]
        assert any("/autograded/anna/" in f for f in files)
        assert any(f.endswith(f"feedback/anna/{ASSIGNMENT}.html") for f in files)
        assert any("/shard/submitted/anna/" in f for f in files)
        read = in_child(lambda: [f for f in files if readable(f)], user=nobody())
    finally:
        shutil.rmtree(top, ignore_errors=True)
    private = [f for f in read if not (f.startswith(str(course / "release") + "/")
                                       or f == str(course / "nbgrader_config.py"))]
    assert private == []
    assert str(released) in read  # (the folder is open to it: the check can fail)
