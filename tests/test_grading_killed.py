"""A grader killed mid-run leaves nothing running (as root or as a grading user): its jail
server sees its parent change and exits, and the jail and the runner end with it (each gets
SIGKILL when its parent dies). Its grading directory (plans, the source notebooks with their
hidden tests, every submission and its answers) is root's alone while it runs and after: in a
/tmp any local user can list, another user reads none of it (attack round 6 read them all);
the next grader removes it.
The grader is the real command, isolation on, killed with SIGKILL while a submission sleeps in
a cell."""

from __future__ import annotations

import os
import pwd
import shutil
import signal
import subprocess
import tempfile
import time
from pathlib import Path

import pytest
from child_process import in_child, nobody, readable

pytest.importorskip("nbgrader")
from course_cli import COURSE_CLI, course_env  # noqa: E402
from test_grading import _copy_course, grading  # noqa: E402

from splinelab_course.grading import autograde  # noqa: E402
from splinelab_course.grading.cases import make_submission, submit  # noqa: E402
from splinelab_course.grading.sandbox import jail  # noqa: E402
from splinelab_course.layout import Course  # noqa: E402

if not jail.isolation_available():
    pytest.skip("graded with the isolation on: needs root (useradd, unshare, mount)",
                allow_module_level=True)



def _descendants(pid: int) -> dict[int, str]:
    """{pid: "user: command line"} of every live process below ``pid`` (a jail and its
    runner are forks of the server: the same command line, run as a grading user)."""
    parents, names = {}, {}
    for d in Path("/proc").iterdir():
        try:
            stat = (d / "stat").read_text()
            cmd = (d / "cmdline").read_bytes().replace(b"\0", b" ").decode()
            names[int(d.name)] = f"{pwd.getpwuid(d.stat().st_uid).pw_name}: {cmd}"
        except (OSError, ValueError, KeyError):
            continue
        fields = stat.rsplit(")", 1)[1].split()
        if fields[0] != "Z":
            parents[int(d.name)] = int(fields[1])
    found, todo = {}, [pid]
    while todo:
        p = todo.pop()
        for child, parent in parents.items():
            if parent == p and child not in found:
                found[child] = names.get(child, "")
                todo.append(child)
    return found


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def test_a_killed_grader_leaves_no_jail_running_and_its_files_to_root(tmp_path,
                                                                       monkeypatch):
    course = _copy_course(tmp_path)
    grading.release(course, ["hermite_spline"])
    layout = Course(course)
    released, source = layout.release("hermite_spline"), layout.source("hermite_spline")
    submit(course, "sleeper", "hermite_spline", make_submission(
        released, source, {"spline_tangents": "import time\ntime.sleep(300)\n"}))
    tmp = Path(tempfile.mkdtemp())  # the grader's TMPDIR, as open as /tmp
    os.chmod(tmp, 0o1777)
    env = course_env(TMPDIR=str(tmp))
    grader = subprocess.Popen([*COURSE_CLI, "autograde", "--course", str(course),
                               "--timeout", "200"], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    try:
        below: dict[int, str] = {}
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:  # until the sleeper's runner runs
            below = _descendants(grader.pid)
            if any(cmd.startswith(jail.USER_PREFIX) for cmd in below.values()):
                break
            time.sleep(0.2)
        else:
            pytest.fail(f"no runner started: {below}")
        time.sleep(1)
        below = _descendants(grader.pid)
        # another local user (a student's account on the grading host) reads nothing of it
        base = next(tmp.iterdir())
        files = [str(p) for p in base.rglob("*") if p.is_file()]
        assert any(f.endswith(".plan.json") for f in files) and \
            any(f.endswith("hermite_spline.ipynb") for f in files)
        read = in_child(lambda: [f for f in files if readable(f)], user=nobody())
    finally:
        grader.send_signal(signal.SIGKILL)
        grader.wait()
    try:
        assert read == []
        # the next grader removes what this one left, and leaves a live grader's alone
        live = tmp / f"{autograde.GRADING_DIR}live"
        live.mkdir()
        (live / autograde.GRADER_PID).write_text(str(os.getppid()))
        monkeypatch.setattr(tempfile, "tempdir", str(tmp))
        fresh = autograde._grading_dir()
        assert base.exists() is False and live.is_dir() and fresh.is_dir()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and any(map(_alive, below)):
        time.sleep(0.2)
    left = [cmd for pid, cmd in below.items() if _alive(pid)]
    for pid in below:  # (on a failure: nothing left for the next test)
        if _alive(pid):
            os.kill(pid, signal.SIGKILL)
    assert not left
