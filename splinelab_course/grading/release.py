"""Release: the student versions ``release/<a>/<a>.ipynb`` of the assignments, made by
nbgrader's generate_assignment (recorded in the gradebook), all assignments in one process.

    python -m splinelab_course.grading.release COURSE ASSIGNMENT...

is that process (:func:`main`: nbgrader imported once instead of once per assignment);
:func:`release` runs it from the grader.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ..layout import EXERCISES, PACKAGE_ROOT, Course


def run(cmd: list[str], cwd: Path, env: dict | None = None,
        stall: float | None = None) -> tuple[int | None, str]:
    """Run cmd, output to a file; kill its process group after ``stall`` silent seconds."""
    with tempfile.TemporaryFile("w+") as out:
        proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT,
                                text=True, start_new_session=True)
        size, last, code = 0, time.monotonic(), None
        while (code := proc.poll()) is None:
            time.sleep(0.25)
            if (now := os.fstat(out.fileno()).st_size) != size:
                size, last = now, time.monotonic()
            elif stall is not None and time.monotonic() - last > stall:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
                break
        out.seek(0)
        return code, out.read()


def release(course: Path = EXERCISES, names: list[str] | None = None) -> list[Path]:
    """Generate the student versions release/<a>/<a>.ipynb (and record them in the gradebook):
    nbgrader generate_assignment, all assignments in one process (:func:`main`)."""
    names = names or Course(course).assignments()
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    env["PYTHONPATH"] = os.pathsep.join([str(PACKAGE_ROOT), env.get("PYTHONPATH", "")]).rstrip(
        os.pathsep)
    code, log = run([sys.executable, "-m", "splinelab_course.grading.release", str(course),
                     *names], course, env)
    out = [Course(course).release(a) for a in names]
    if code != 0 or not all(p.exists() for p in out):
        raise RuntimeError(f"nbgrader generate_assignment failed:\n{log}")
    return out


def main(course: str, names: list[str]) -> int:
    from nbgrader.apps import NbGraderAPI  # (only in the release process)
    from nbgrader.coursedir import CourseDirectory

    cfg = Course(course).nbgrader_config()
    api = NbGraderAPI(coursedir=CourseDirectory(config=cfg), config=cfg)
    for a in names:
        result = api.generate_assignment(a, force=True, create=True)
        if not result["success"]:
            print(f"generate_assignment {a} failed:\n{result.get('error')}\n{result.get('log')}")
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))
