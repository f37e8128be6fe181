"""The nbgrader course in exercises/: build, release and autograde the assignments.

    python scripts/grading.py build [--check]   src/<a>.py -> source/<a>/<a>.ipynb
    python scripts/grading.py release           source/ -> release/ (student versions)
    python scripts/grading.py autograde         submitted/<student>/<a>/<a>.ipynb -> grades.csv

``--course DIR`` works on another course directory (tests grade a temporary copy);
``--timeout S`` overrides the per-cell timeout of nbgrader_config.py.

Source format: a jupytext percent file (see scripts/notebooks.py) whose cell headers carry
nbgrader's own cell metadata, for example::

    # %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "grade_id": "test_inverse",
    #    "locked": true, "points": 2, "schema_version": 3, "solution": false}

nbgrader runs every notebook through a kernel with a per-cell timeout; a cell that raises or
times out earns 0 for that cell only. A submission nbgrader cannot process at all (invalid
JSON, a kernel that dies or ignores the interrupt) is recorded with score 0 and status "error",
and the batch goes on. Should nbgrader itself stall (no output for longer than every cell's
timeout together), it is killed and the submissions it had not reached are graded one by one.
"""

from __future__ import annotations

import argparse
import csv
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
COURSE = ROOT / "exercises"
sys.path.insert(0, str(ROOT / "scripts"))
import notebooks  # noqa: E402  (percent sources -> notebooks)

MAX_CELL_TIMEOUT = 30  # seconds; nbgrader_config.py sets c.Execute.timeout at most this
CSV_FIELDS = ["student", "assignment", "score", "max_score", "status"]


# --------------------------------------------------------------------------- build
def check_roles(nb: nbformat.NotebookNode, name: str = "<source>") -> nbformat.NotebookNode:
    """Check the nbgrader metadata of a source notebook: unique ids, points on test cells only,
    every solution cell marked with ``### BEGIN SOLUTION``."""
    ids = set()
    for cell in nb.cells:
        meta = cell.metadata.get("nbgrader")
        if meta is None:
            continue
        grade_id = meta.get("grade_id")
        if grade_id in ids:
            raise ValueError(f"{name}: duplicate grade_id {grade_id!r}")
        ids.add(grade_id)
        if ("points" in meta) != bool(meta.get("grade")):
            raise ValueError(f"{name}: points are given exactly for graded cells ({grade_id})")
        if meta.get("solution") and "### BEGIN SOLUTION" not in cell.source:
            raise ValueError(f"{name}: solution cell {grade_id!r} lacks ### BEGIN SOLUTION")
    return nb


def parse_source(path: Path) -> nbformat.NotebookNode:
    """An exercise's percent source -> its instructor notebook (nbgrader metadata checked)."""
    return check_roles(notebooks.read_source(path), str(path))


def assignments(course: Path = COURSE) -> list[str]:
    return sorted(p.stem for p in (course / "src").glob("*.py"))


def source_notebook(course: Path, assignment: str) -> Path:
    return course / "source" / assignment / f"{assignment}.ipynb"


def build(course: Path = COURSE, check: bool = False) -> list[str]:
    """Write source/<a>/<a>.ipynb from src/<a>.py; with check, only list stale ones."""
    stale = []
    for a in assignments(course):
        src = course / "src" / f"{a}.py"
        text = notebooks.render(parse_source(src))
        out = source_notebook(course, a)
        if not out.exists() or out.read_text() != text:
            stale.append(a)
            if not check:
                out.parent.mkdir(parents=True, exist_ok=True)
                out.write_text(text)
    return stale


# --------------------------------------------------------------------------- nbgrader
def nbgrader(course: Path, *args: str, timeout: float | None = None,
             stall: float | None = None) -> tuple[int | None, str]:
    """Run the nbgrader CLI in the course directory with the venv's bin/ on PATH (alembic).

    Returns (exit code, output). With ``stall``, a run that prints nothing for that many seconds
    is killed (its process group) and the exit code is None.
    """
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    cmd = [sys.executable, "-m", "nbgrader", *args]
    if timeout is not None:
        cmd.append(f"--Execute.timeout={int(timeout)}")
    return run(cmd, course, env, stall)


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


def released_notebook(course: Path, assignment: str) -> Path:
    return course / "release" / assignment / f"{assignment}.ipynb"


def release(course: Path = COURSE, names: list[str] | None = None) -> list[Path]:
    """Generate the student versions release/<a>/<a>.ipynb (and record them in the gradebook)."""
    out = []
    for a in names or assignments(course):
        code, log = nbgrader(course, "generate_assignment", a, "--force", "--create")
        target = released_notebook(course, a)
        if code != 0 or not target.exists():
            raise RuntimeError(f"nbgrader generate_assignment {a} failed:\n{log}")
        out.append(target)
    return out


def submissions(course: Path = COURSE) -> list[tuple[str, str]]:
    """(student, assignment) for every submitted/<student>/<a>/ of a known assignment."""
    known = set(assignments(course))
    root = course / "submitted"
    return sorted((d.parent.name, d.name) for d in root.glob("*/*")
                  if d.is_dir() and d.name in known)


def graded_notebook(course: Path, student: str, assignment: str) -> Path:
    return course / "autograded" / student / assignment / f"{assignment}.ipynb"


def stall_seconds(course: Path, assignment: str, timeout: float | None) -> float:
    """How long one submission may run silently: every code cell at its timeout, plus slack."""
    nb = nbformat.read(source_notebook(course, assignment), as_version=4)
    n_code = sum(c.cell_type == "code" for c in nb.cells)
    return n_code * (timeout or MAX_CELL_TIMEOUT) + 60


def results(course: Path = COURSE) -> dict[tuple[str, str], dict]:
    """Per (student, assignment): score, max_score, status and the score of every test cell."""
    from nbgrader.api import Gradebook, MissingEntry

    out = {}
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        for student, a in submissions(course):
            max_score = gb.find_assignment(a).max_score
            graded = graded_notebook(course, student, a)
            row = {"score": 0.0, "max_score": max_score, "status": "error", "cells": {}}
            if graded.exists():
                try:
                    sub = gb.find_submission(a, student)
                except MissingEntry:
                    sub = None
                if sub is not None:
                    row["score"] = sub.score
                    row["status"] = "ok"
                    row["cells"] = {g.name: g.score for nb in sub.notebooks for g in nb.grades}
            out[(student, a)] = row
    return out


def autograde(course: Path = COURSE, timeout: float | None = None) -> dict[tuple[str, str], dict]:
    """Grade every submission (one nbgrader batch per assignment) and write grades.csv."""
    todo = sorted({a for _, a in submissions(course)})
    # the gradebook keeps the source's test cells (hidden tests included): refresh stale ones
    stale = [a for a in todo if not released_notebook(course, a).exists()
             or released_notebook(course, a).stat().st_mtime
             < source_notebook(course, a).stat().st_mtime]
    if stale or not (course / "gradebook.db").exists():
        release(course, stale or todo)
    logs, failed = [], []
    for a in todo:
        code, log = nbgrader(course, "autograde", a, "--force", "--create", timeout=timeout,
                             stall=stall_seconds(course, a, timeout))
        logs.append(log)
        if code is None:  # stuck on one submission: grade the ones it did not reach one by one
            for student, b in submissions(course):
                if b == a and not graded_notebook(course, student, a).exists():
                    logs.append(nbgrader(course, "autograde", a, f"--student={student}",
                                         "--force", "--create", timeout=timeout,
                                         stall=stall_seconds(course, a, timeout))[1])
        if code != 0:
            failed.append(a)
    log = course / "autograded" / "autograde.log"
    log.parent.mkdir(exist_ok=True)
    log.write_text("\n".join(logs))
    if failed:  # some submission could not be processed; it is graded 0 with status "error"
        print(f"nbgrader reported errors for {', '.join(failed)}: see {log}", file=sys.stderr)
    res = results(course)
    with open(course / "grades.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_FIELDS)
        for (student, a), r in sorted(res.items()):
            w.writerow([student, a, f"{r['score']:g}", f"{r['max_score']:g}", r["status"]])
    return res


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("command", choices=["build", "release", "autograde"])
    ap.add_argument("--course", type=Path, default=COURSE)
    ap.add_argument("--timeout", type=float, default=None)
    ap.add_argument("--check", action="store_true", help="build: fail if a source is stale")
    args = ap.parse_args(argv)
    course = args.course.resolve()
    if args.command == "build":
        stale = build(course, check=args.check)
        if args.check and stale:
            print("out of date (run python scripts/grading.py build):", ", ".join(stale))
            return 1
        return 0
    if args.command == "release":
        build(course)
        for p in release(course):
            print(p.relative_to(course))
        return 0
    res = autograde(course, timeout=args.timeout)
    for (student, a), r in sorted(res.items()):
        print(f"{student:20s} {a:20s} {r['score']:g}/{r['max_score']:g} {r['status']}")
    print(f"wrote {course / 'grades.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
