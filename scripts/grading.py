"""The nbgrader course in exercises/: build, release, autograde and feed back.

    python scripts/grading.py build [--check]   src/<a>.py -> source/<a>/<a>.ipynb
    python scripts/grading.py release           source/ -> release/ (student versions, nbgrader)
    python scripts/grading.py autograde         submitted/<student>/<a>/<a>.ipynb -> grades.csv
    python scripts/grading.py feedback          -> feedback/<student>/<a>.html
    python scripts/grading.py shard --index K --count N --into DIR   one shard of submitted/
    python scripts/grading.py merge DIR...      the shards' autograded results -> the course

``--course DIR`` works on another course directory (tests grade a temporary copy);
``shard`` and ``merge`` split a big batch over several machines (Kubernetes Jobs,
deploy/grading-job.yaml) and bring the results back (scripts/grading_shards.py);
``--timeout S`` overrides the per-cell timeout of nbgrader_config.py; ``--workers N`` grades N
submissions at a time; ``--no-isolation`` runs submissions as the current user (for a machine
where the grader is not root; the checks stay in a separate process, but nothing stops a
submission from reading files).

Source format: a jupytext percent file (see scripts/notebooks.py) whose cell headers carry
nbgrader's own cell metadata, for example::

    # %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "grade_id": "test_inverse",
    #    "locked": true, "points": 2, "schema_version": 3, "solution": false}

How a submission is graded (scripts/grader_autograde.py; exercises/README.md for authors): the
student's code runs isolated in a sandbox that only records its answers to the hidden questions
(scripts/grader_jail.py, scripts/grader_runner.py); the instructor's test cells then judge those
answers in a clean process that runs no student code (scripts/grader_judge.py). Scores go into
nbgrader's gradebook and grades.csv, with a ``flags`` column naming every tampering detected.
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

MAX_CELL_TIMEOUT = 30  # seconds, when nbgrader_config.py sets no c.Execute.timeout
CSV_FIELDS = ["student", "assignment", "score", "max_score", "status", "flags"]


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
    """Generate the student versions release/<a>/<a>.ipynb (and record them in the gradebook):
    nbgrader generate_assignment, all assignments in one process (scripts/grader_release.py)."""
    names = names or assignments(course)
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    code, log = run([sys.executable, str(ROOT / "scripts" / "grader_release.py"), str(course),
                     *names], course, env)
    out = [released_notebook(course, a) for a in names]
    if code != 0 or not all(p.exists() for p in out):
        raise RuntimeError(f"nbgrader generate_assignment failed:\n{log}")
    return out


def submissions(course: Path = COURSE) -> list[tuple[str, str]]:
    """(student, assignment) for every submitted/<student>/<a>/ of a known assignment."""
    known = set(assignments(course))
    root = course / "submitted"
    return sorted((d.parent.name, d.name) for d in root.glob("*/*")
                  if d.is_dir() and d.name in known)


def graded_notebook(course: Path, student: str, assignment: str) -> Path:
    return course / "autograded" / student / assignment / f"{assignment}.ipynb"


def cell_timeout(course: Path, timeout: float | None = None) -> float:
    """The per-cell timeout: the argument, else nbgrader_config.py's c.Execute.timeout."""
    if timeout is not None:
        return float(timeout)
    from traitlets.config import Config
    cfg = Config()
    path = course / "nbgrader_config.py"
    if path.exists():
        exec(compile(path.read_text(), str(path), "exec"),
             {"get_config": lambda: cfg, "__file__": str(path)})
    return float(cfg.Execute.get("timeout", MAX_CELL_TIMEOUT))


def autograde(course: Path = COURSE, timeout: float | None = None, workers: int | None = None,
              isolate: bool | None = None) -> dict[tuple[str, str], dict]:
    """Grade every submission and write grades.csv (see scripts/grader_autograde.py)."""
    import grader_autograde

    todo = sorted({a for _, a in submissions(course)})
    stale = [a for a in todo if not released_notebook(course, a).exists()
             or released_notebook(course, a).stat().st_mtime
             < source_notebook(course, a).stat().st_mtime]
    if stale or not (course / "gradebook.db").exists():
        release(course, stale or todo)
    res = grader_autograde.grade_all(course, submissions(course), cell_timeout(course, timeout),
                                     workers=workers, isolate=isolate)
    write_csv(course, res)
    return res


def results(course: Path = COURSE) -> dict[tuple[str, str], dict]:
    """Per (student, assignment): what autograde recorded (score, max_score, status, flags,
    cells, messages)."""
    import json
    out = {}
    for student, a in submissions(course):
        path = graded_notebook(course, student, a).with_name("grading.json")
        if path.exists():
            out[(student, a)] = json.loads(path.read_text())
    return out


def write_csv(course: Path, res: dict) -> None:
    """grades.csv: one row per submission; flags as "cell: flag; ..." ("" when clean)."""
    with open(course / "grades.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_FIELDS)
        for (student, a), r in sorted(res.items()):
            flags = "; ".join(f"{cell}: {flag}" for cell, fl in r["flags"].items() for flag in fl)
            w.writerow([student, a, f"{r['score']:g}", f"{r['max_score']:g}", r["status"], flags])


def shard_or_merge(args, course: Path) -> int:
    import grading_shards

    try:
        if args.command == "shard":
            if args.index is None or args.count is None or args.into is None:
                raise ValueError("shard needs --index, --count and --into")
            taken = grading_shards.make_shard(course, args.index, args.count, args.into)
            print(f"shard {args.index}/{args.count}: {len(taken)} submission(s) in {args.into}")
            return 0
        if not args.shards:
            raise ValueError("merge needs the shard directories")
        res = grading_shards.merge(course, args.shards)
    except ValueError as exc:
        print(f"grading.py {args.command}: {exc}", file=sys.stderr)
        return 2
    print(f"merged {len(args.shards)} shard(s): {len(res)} result(s) in {course / 'grades.csv'}")
    return 0


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("command", choices=["build", "release", "autograde", "feedback", "shard",
                                        "merge"])
    ap.add_argument("shards", nargs="*", type=Path, help="merge: the graded shard directories")
    ap.add_argument("--course", type=Path, default=COURSE)
    ap.add_argument("--timeout", type=float, default=None)
    ap.add_argument("--check", action="store_true", help="build: fail if a source is stale")
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--no-isolation", action="store_true")
    ap.add_argument("--index", type=int, help="shard: which shard (0..count-1)")
    ap.add_argument("--count", type=int, help="shard: how many shards")
    ap.add_argument("--into", type=Path, help="shard: the new shard's course directory")
    args = ap.parse_intermixed_args(argv)  # merge --course C A B, as well as merge A B --course C
    course = args.course.resolve()
    if args.command in ("shard", "merge"):
        return shard_or_merge(args, course)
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
    if args.command == "feedback":
        import grader_feedback
        for p in grader_feedback.write_all(course):
            print(p.relative_to(course))
        return 0
    res = autograde(course, timeout=args.timeout, workers=args.workers,
                    isolate=False if args.no_isolation else None)
    for (student, a), r in sorted(res.items()):
        flags = sum(len(v) for v in r["flags"].values())
        print(f"{student:20s} {a:20s} {r['score']:g}/{r['max_score']:g} {r['status']}"
              + (f"  {flags} flag(s)" if flags else ""))
    print(f"wrote {course / 'grades.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
