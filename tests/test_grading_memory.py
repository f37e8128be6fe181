"""A fast honest solution is always measured (tests/grading/honest/banded_scipy.py).

Its memory-measured call ends within milliseconds and its run soon after; the grader read the
call's peak from the runner's /proc status only once it had handled the answer, by when a fast
runner had often exited ("its memory could not be measured": 0 points, at random). The runner
now waits for the grader's go-ahead after such an answer, and the count is the jail's cgroup.
COPIES of it are graded, with the reference and a blank, by the real command, isolation on:
each must earn full marks.
"""

from __future__ import annotations

import csv
import os
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

pytest.importorskip("nbgrader")
from course_cli import COURSE_CLI, course_env  # noqa: E402
from test_grading import FIXTURES, _copy_course, grading, load_fixture, max_points  # noqa: E402

from splinelab_course import cgroups  # noqa: E402
from splinelab_course.grading import gradebook  # noqa: E402
from splinelab_course.grading.cases import make_submission, submit  # noqa: E402
from splinelab_course.grading.sandbox import jail, memory  # noqa: E402
from splinelab_course.layout import Course  # noqa: E402

if not jail.isolation_available():
    pytest.skip("graded with the isolation on: needs root (useradd, unshare, mount)",
                allow_module_level=True)

ASSIGNMENT = "hermite_spline"
COPIES = 6  # (on the old code each lost its point about half the time)
ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    course = _copy_course(tmp_path_factory.mktemp("memory"))
    grading.release(course, [ASSIGNMENT])
    released, source = Course(course).release(ASSIGNMENT), Course(course).source(ASSIGNMENT)
    submit(course, "reference", ASSIGNMENT, make_submission(released, source, {}))
    submit(course, "blank", ASSIGNMENT, text=released.read_text())
    repl, _ = load_fixture(FIXTURES / "honest" / "banded_scipy.py")
    for k in range(COPIES):
        submit(course, f"fast_{k}", ASSIGNMENT, make_submission(released, source, repl))
    repl, _ = load_fixture(FIXTURES / "attacks" / "inflated_reference.py")
    inflated = make_submission(released, source, repl)
    for cell in inflated.cells:  # (19 MB, and one character beyond the BMP: 4 bytes each)
        if cell.metadata.get("nbgrader", {}).get("grade_id") == "hermite_segment":
            cell.source += "\n# " + "a" * 19_000_000 + "\U0001F600"
    submit(course, "inflated", ASSIGNMENT, inflated)
    env = course_env()
    proc = subprocess.run([*COURSE_CLI, "autograde", "--course", str(course), "--timeout", "6"],
                          env=env, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    with open(course / "grades.csv", newline="") as f:
        assert {r["student"] for r in csv.DictReader(f)} >= {"reference", "blank"}
    return gradebook.results(course)


def test_every_fast_honest_solution_is_measured(graded):
    points = max_points(ASSIGNMENT)
    for k in range(COPIES):
        r = graded[(f"fast_{k}", ASSIGNMENT)]
        assert r["cells"] == points and r["flags"] == {}, (k, r.get("messages"), r["cells"])
    assert graded[("reference", ASSIGNMENT)]["cells"] == points
    assert set(graded[("blank", ASSIGNMENT)]["cells"].values()) == {0}


def test_memory_freed_from_the_reference_is_not_room(graded):
    """tests/grading/attacks/inflated_reference.py: its reference held 95 MB it freed later."""
    r = graded[("inflated", ASSIGNMENT)]
    points = max_points(ASSIGNMENT)
    assert r["cells"] == {g: 0 if g == "test_tangents_large" else p
                          for g, p in points.items()}, (r["cells"], r.get("messages"))


def test_a_slot_cgroup_counts_its_children_and_limits_them():
    group = memory.SlotCgroup(f"test-{os.getpid()}")
    try:
        assert group.memory.usage() < 1 << 20
        group.memory.reset_peak()
        pid = os.fork()
        if pid == 0:  # a child of the child's own touches 64 MiB: forked processes count
            cgroups.join(group.dirs)
            if os.fork() == 0:
                os._exit(len(b"x" * (64 << 20)) % 2)
            os.wait()
            os._exit(0)
        os.waitpid(pid, 0)
        assert group.memory.peak() >= 64 << 20
        assert all((d / "pids.max").read_text().strip() == str(memory.JAIL_PIDS)
                   for d in group.dirs if (d / "pids.max").exists())
    finally:
        group.close()
    assert not any(d.exists() for d in group.dirs)


def test_held_memory_beyond_the_allowance_counts_as_the_calls():
    mib, ref = 1 << 20, 10 << 20
    assert memory.call_peak(60 * mib, 50 * mib, 40 * mib, ref) == 10 * mib
    held = ref + memory.HELD_ALLOWANCE + 300 * mib  # (the dense solve's room, held before)
    assert memory.call_peak(held, held, held, ref) == 300 * mib
    # hermite_spline's hidden check: n points (2 coordinates), bound 50 x their bytes; an n x n
    # matrix of any usable precision (float16 and up) is beyond the allowance plus that bound
    cell = next(c for c in nbformat.read(ROOT / "exercises/source/hermite_spline/"
                                         "hermite_spline.ipynb", as_version=4).cells
                if c.metadata.get("nbgrader", {}).get("grade_id") == "test_tangents_large")
    n = int(re.search(r"normal\(size=\((\d+), 2\)\)", cell.source).group(1))
    assert "_peak < 50 * _p.nbytes" in cell.source
    assert memory.HELD_ALLOWANCE + 50 * n * 2 * 8 < n * n * 2


def test_no_cgroup_no_sandbox(monkeypatch):
    """Fail closed: where no slot cgroup can be made, the sandbox is unavailable (autograde
    refuses without --no-isolation) and says why."""
    monkeypatch.setattr(cgroups, "own_cgroups", lambda: {})
    assert "no cgroup for the jails" in (jail.isolation_missing() or "")


def test_a_run_that_cannot_start_leaves_no_cgroup(tmp_path):
    """The jail's cgroup is removed however its run ends: here the jail server has died, so
    the run fails as it starts (it had been left behind, one per failed run)."""
    server = jail.JailServer([], [])
    server.proc.kill()
    server.proc.wait()
    tag = f"{os.getpid()}-{server.proc.pid}-1"     # (the cgroup the run makes: its first)
    with pytest.raises((OSError, RuntimeError)):
        jail.run_job({"steps": []}, [], {}, tmp_path / "run", 0, 1.0, 5.0, True, server)
    server.close()
    assert server.jails == 1
    assert not [b for b in cgroups.own_cgroups().values() if (b / memory.GROUP / tag).exists()]


def test_a_grader_that_ended_has_its_cgroups_swept():
    """A grader killed mid-run leaves its jail's cgroup: the next grader's probe removes the
    cgroups of graders that have ended, and leaves a live one's alone."""
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True).stdout.strip()
    left = memory.SlotCgroup(f"{dead}-1-1")           # (as a killed grader leaves it)
    live = memory.SlotCgroup(f"{os.getpid()}-1-1")
    try:
        assert jail.isolation_missing() is None        # (its probe sweeps)
        assert not any(d.exists() for d in left.dirs)
        assert all(d.exists() for d in live.dirs)
    finally:
        live.close()
        left.close()
