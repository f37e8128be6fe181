"""The grading commands (``python -m splinelab_course <command>``; ``make release``,
``make autograde`` and ``make feedback`` call them):

    build [--check]    src/<a>.py -> source/<a>/<a>.ipynb
    release            source/ -> release/ (student versions, nbgrader)
    autograde          submitted/<student>/<a>/<a>.ipynb -> grades.csv
    feedback           -> feedback/<student>/<a>.html
    shard --index K --count N --into DIR   one shard of submitted/
    merge DIR...       the shards' autograded results -> the course

``--course DIR`` works on another course directory (tests grade a temporary copy);
``shard`` and ``merge`` split a big batch over several machines (Kubernetes Jobs,
deploy/grading-job.yaml) and bring the results back (:mod:`.shards`);
``--timeout S`` overrides the per-cell timeout of nbgrader_config.py; ``--workers N`` grades N
submissions at a time; ``--no-isolation`` runs submissions as the current user (for a machine
where the grader is not root; the checks stay in a separate process, but nothing stops a
submission from reading files).

Source format: a jupytext percent file (see :mod:`splinelab_course.notebooks`) whose cell
headers carry nbgrader's own cell metadata, for example::

    # %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "grade_id": "test_inverse",
    #    "locked": true, "points": 2, "schema_version": 3, "solution": false}

How a submission is graded (:mod:`.autograde`; exercises/README.md for authors): the student's
code runs isolated in a sandbox that only records its answers to the hidden questions
(:mod:`.sandbox`); the instructor's test cells then judge those answers in a clean process that
runs no student code (:mod:`.judge`). Scores go into nbgrader's gradebook and grades.csv, with a
``flags`` column naming every tampering detected.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..layout import EXERCISES as COURSE
from ..layout import Course
from . import autograde as autograde_
from . import feedback, gradebook, shards
from .release import release
from .sources import build

MAX_CELL_TIMEOUT = 30  # seconds, when nbgrader_config.py sets no c.Execute.timeout


def submissions(course: Path = COURSE) -> list[tuple[str, str]]:
    """(student, assignment) for every submitted/<student>/<a>/ of a known assignment."""
    known = set(Course(course).assignments())
    root = course / "submitted"
    return sorted((d.parent.name, d.name) for d in root.glob("*/*")
                  if d.is_dir() and d.name in known)


def cell_timeout(course: Path, timeout: float | None = None) -> float:
    """The per-cell timeout: the argument, else nbgrader_config.py's c.Execute.timeout."""
    if timeout is not None:
        return float(timeout)
    cfg = Course(course).nbgrader_config()
    return float(cfg.Execute.get("timeout", MAX_CELL_TIMEOUT))


def autograde(course: Path = COURSE, timeout: float | None = None, workers: int | None = None,
              isolate: bool | None = None,
              hide: tuple[Path, ...] = ()) -> dict[tuple[str, str], dict]:
    """Grade every submission and write grades.csv (see :mod:`.autograde`)."""
    todo = sorted({a for _, a in submissions(course)})
    stale = [a for a in todo if not Course(course).release(a).exists()
             or Course(course).release(a).stat().st_mtime
             < Course(course).source(a).stat().st_mtime]
    if stale or not (course / "gradebook.db").exists():
        release(course, stale or todo)
    res = autograde_.grade_all(course, submissions(course), cell_timeout(course, timeout),
                               workers=workers, isolate=isolate, hide=hide)
    gradebook.write_csv(course, res)
    return res


def shard_or_merge(args, course: Path) -> int:
    try:
        if args.command == "shard":
            if args.index is None or args.count is None or args.into is None:
                raise ValueError("shard needs --index, --count and --into")
            taken = shards.make_shard(course, args.index, args.count, args.into)
            print(f"shard {args.index}/{args.count}: {len(taken)} submission(s) in {args.into}")
            return 0
        if not args.shards:
            raise ValueError("merge needs the shard directories")
        res = shards.merge(course, args.shards)
    except ValueError as exc:
        print(f"splinelab_course {args.command}: {exc}", file=sys.stderr)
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
    ap.add_argument("--hide", type=Path, action="append", default=[],
                    help="autograde: another folder the sandbox must not see (repeatable)")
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
            print("out of date (run python -m splinelab_course build):", ", ".join(stale))
            return 1
        return 0
    if args.command == "release":
        build(course)
        for p in release(course):
            print(p.relative_to(course))
        return 0
    if args.command == "feedback":
        for p in feedback.write_all(course):
            print(p.relative_to(course))
        return 0
    res = autograde(course, timeout=args.timeout, workers=args.workers,
                    isolate=False if args.no_isolation else None, hide=tuple(args.hide))
    for (student, a), r in sorted(res.items()):
        flags = sum(len(v) for v in r["flags"].values())
        print(f"{student:20s} {a:20s} {r['score']:g}/{r['max_score']:g} {r['status']}"
              + (f"  {flags} flag(s)" if flags else ""))
    print(f"wrote {course / 'grades.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
