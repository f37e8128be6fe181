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
``--timeout S`` overrides the per-cell timeout of nbgrader_config.py (``--judge-timeout S``
the judge's 60 s per submission); ``--workers N`` grades N
submissions at a time. Without the sandbox (not root, no ``/usr/sbin/useradd``, no
namespaces) ``autograde`` refuses to grade unless ``--no-isolation`` is given: then submissions
run as the current user, the checks stay in a separate process, but nothing stops a
submission from reading or writing files (every grading.json says which it was). autograde
names every folder under submitted/ it skips, and why; with nothing to grade (or feedback with
nothing graded) it says so and exits with status 1.

Source format: a jupytext percent file (see :mod:`splinelab_course.notebooks`) whose cell
headers carry nbgrader's own cell metadata, for example::

    # %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "grade_id": "test_inverse",
    #    "locked": true, "points": 2, "schema_version": 3, "solution": false}

How a submission is graded (:mod:`.autograde`; exercises/README.md for authors): the student's
code runs isolated in a sandbox that only records its answers to the hidden questions
(:mod:`.sandbox`); the instructor's test cells then judge those answers, as strict data, in a
sandbox of their own that runs no student code (:mod:`.judge`). Scores go into nbgrader's
gradebook and grades.csv, with a ``flags`` column naming every tampering detected and a
``reason`` column for a submission that could not be graded.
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
                  if d.is_dir() and d.name in known and is_text_name(d.parent.name))


def is_text_name(name: str) -> bool:
    """Whether a file name is UTF-8 text (a name of other bytes decodes to surrogates, which
    the gradebook and grades.csv cannot hold)."""
    try:
        name.encode("utf-8")
    except UnicodeEncodeError:
        return False
    return True


def skipped(course: Path = COURSE) -> list[tuple[str, str]]:
    """(path under submitted/, why) for everything there that is not graded: a file or a
    folder outside submitted/<student>/<assignment>/<assignment>.ipynb, a folder that names no
    assignment (with the closest name), a folder without its notebook (with what it holds)."""
    import difflib

    known = set(Course(course).assignments())
    root, out = course / "submitted", []
    for student in sorted(root.iterdir()) if root.is_dir() else []:
        if not is_text_name(student.name):
            out.append((autograde_.printable(student.name),
                        "the student's folder name is not UTF-8 text"))
            continue
        if not student.is_dir():
            out.append((student.name, "not a folder submitted/<student>/"))
            continue
        for d in sorted(student.iterdir()):
            rel = f"{student.name}/{d.name}"
            if not d.is_dir():
                out.append((rel, "a file where submitted/<student>/<assignment>/ is expected"))
            elif d.name not in known:
                near = difflib.get_close_matches(d.name, known, n=1)
                out.append((rel, "no assignment of that name" +
                            (f" (did you mean {near[0]}?)" if near else "")))
            elif not (d / f"{d.name}.ipynb").exists():
                held = ", ".join(sorted(p.name for p in d.glob("*.ipynb"))) or "no notebook"
                out.append((rel, f"no {d.name}.ipynb in it ({held})"))
    return out


def cell_timeout(course: Path, timeout: float | None = None) -> float:
    """The per-cell timeout: the argument, else nbgrader_config.py's c.Execute.timeout."""
    if timeout is not None:
        return float(timeout)
    cfg = Course(course).nbgrader_config()
    return float(cfg.Execute.get("timeout", MAX_CELL_TIMEOUT))


def autograde(course: Path = COURSE, timeout: float | None = None, workers: int | None = None,
              isolate: bool | None = None,
              judge_timeout: float | None = None) -> dict[tuple[str, str], dict]:
    """Grade every submission and write grades.csv (see :mod:`.autograde`)."""
    todo = sorted({a for _, a in submissions(course)})
    stale = [a for a in todo if not Course(course).release(a).exists()
             or Course(course).release(a).stat().st_mtime
             < Course(course).source(a).stat().st_mtime]
    if stale or not (course / "gradebook.db").exists():
        print(f"releasing first (not released, or older than the source): "
              f"{', '.join(stale or todo)}", file=sys.stderr)
        release(course, stale or todo)
    res = autograde_.grade_all(course, submissions(course), cell_timeout(course, timeout),
                               workers=workers, isolate=isolate,
                               judge_timeout=judge_timeout or autograde_.JUDGE_TIMEOUT)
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
    ap.add_argument("--judge-timeout", type=float, default=None,
                    help="autograde: seconds the judge may spend on one submission")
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
        pages, refused = feedback.write_all(course)
        for p in pages:
            print(p.relative_to(course))
        for why in refused:
            print(f"not written: {why}", file=sys.stderr)
        if refused:
            return 1
        if not pages:
            print(f"nothing to feed back: no graded submissions in {course / 'autograded'} "
                  "(run autograde first)", file=sys.stderr)
            return 1
        return 0
    for rel, why in skipped(course):
        print(f"skipped submitted/{rel}: {why}", file=sys.stderr)
    if not submissions(course):
        print(f"no submissions to grade in {course / 'submitted'} (expected "
              "submitted/<student>/<assignment>/<assignment>.ipynb)", file=sys.stderr)
        return 1
    try:
        res = autograde(course, timeout=args.timeout, workers=args.workers,
                        isolate=False if args.no_isolation else None,
                        judge_timeout=args.judge_timeout)
    except autograde_.IsolationUnavailable as exc:
        print(f"splinelab_course autograde: {exc}", file=sys.stderr)
        return 2
    for (student, a), r in sorted(res.items()):
        flags = sum(len(v) for v in r["flags"].values())
        print(f"{student:20s} {a:20s} {r['score']:g}/{r['max_score']:g} {r['status']}"
              + (f"  {flags} flag(s)" if flags else "")
              + "".join(f"  ({note})" for note in r.get("notes", [])))
    print(f"wrote {course / 'grades.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
