"""``splinelab-course hub <command>`` (or ``python -m splinelab_course.hub <command>``): the
course on one machine's JupyterHub (docs/deploy.md).

    up      [--root DIR] [--prefix P] [--students N] [--venv DIR]   set up (root; idempotent)
    serve   [--root DIR]            up must have run; the hub in the foreground
    down    [--root DIR]            stop everything by pid, remove the users and DIR
    grade   [--root DIR] [A ...]    collect, autograde (sandboxed), release feedback (root)
    config  --etc DIR --exchange PATH --course-dir PATH [--source CHECKOUT]   role config only
    lessons --out DIR [--source CHECKOUT]                   the student edition of the lessons
    collect --exchange DIR --roster FILE --into COURSE [A ...]
            the root-run collector alone (the Kubernetes grading Job): every released (or
            named) assignment's latest valid submission per student into COURSE/submitted/,
            refusals in COURSE/collect-report.txt; FILE is JSON {"student": uid, ...}
    release-feedback --exchange DIR --course COURSE
            the grader's feedback page of every submission graded in COURSE into the exchange
            (the Kubernetes grading Job); refused, nothing released, unless every grading.json
            says "isolated": true
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..layout import REPO
from . import exchange
from .grade import grade, graded, release_graded, unisolated
from .roles import COURSE_ID, write_lessons, write_role_config
from .site import DEFAULT_PROXY, DEFAULT_ROOT, DEFAULT_VENV, Site, down, serve, up

COMMANDS = ["up", "serve", "down", "grade", "config", "lessons", "collect", "release-feedback"]


def read_roster(path: Path) -> dict[str, int]:
    """The roster file of ``collect``: JSON {student name: uid}, every uid a positive int
    (uid 0 is root, never a student)."""
    try:
        roster = json.loads(Path(path).read_text())
    except (OSError, ValueError) as exc:
        raise ValueError(f"--roster {path}: not a readable JSON file ({exc})") from None
    if not isinstance(roster, dict) or not roster or not all(
            isinstance(k, str) and k and "+" not in k and type(v) is int and v > 0
            for k, v in roster.items()):
        raise ValueError(f"--roster {path}: must map student names (no '+') to uids > 0")
    return roster


def collect(exchange_root: Path, roster: Path, into: Path, assignments: list[str]) -> int:
    """``collect``: :func:`.exchange.collect_course` of the course's exchange folder."""
    students = read_roster(roster)
    collected, refused = exchange.collect_course(Path(exchange_root) / COURSE_ID, students,
                                                 Path(into), assignments or None)
    print(f"collected {len(collected)} submission(s), refused {len(refused)} "
          f"(listed in {Path(into) / exchange.REPORT})")
    return 0


def release_feedback(exchange_root: Path, course: Path) -> int:
    """``release-feedback``: every graded submission's page, if every one was isolated."""
    done = graded(course)
    bad = unisolated(course, done)
    if bad:
        print(f"refused: {len(bad)} result(s) graded without isolation, e.g. {bad[0]}; "
              "nothing released", file=sys.stderr)
        return 4
    names = release_graded(course, Path(exchange_root) / COURSE_ID, done)
    print(f"released {len(names)} feedback page(s) of {len(done)} graded submission(s)")
    return 0


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="splinelab-course hub",
                                 description="The course on one machine's JupyterHub.",
                                 epilog=__doc__.split("\n\n")[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("command", choices=COMMANDS)
    ap.add_argument("assignments", nargs="*", help="grade: these (default: every released one)")
    ap.add_argument("--root", default=str(DEFAULT_ROOT))
    ap.add_argument("--prefix", default="slhub-")
    ap.add_argument("--students", type=int, default=3)
    ap.add_argument("--venv", default=DEFAULT_VENV, help="single-user environment")
    ap.add_argument("--proxy", default=str(DEFAULT_PROXY))
    ap.add_argument("--port", type=int, default=9200,
                    help="the public port; the proxy's API and the hub take the next two")
    ap.add_argument("--spawn-ports", default="9210-9249",
                    help="LO-HI: the ports of the single-user servers")
    ap.add_argument("--home-size", default="1G",
                    help="each home's own file system (e.g. 512M, 2G; '' for none)")
    ap.add_argument("--etc", help="config: write ETC/student and ETC/instructor")
    ap.add_argument("--exchange", help="config, collect: the nbgrader exchange root")
    ap.add_argument("--course-dir", help="config: the instructor's course directory")
    ap.add_argument("--out", help="lessons: where to write the student edition")
    ap.add_argument("--roster", help="collect: JSON {student: uid}")
    ap.add_argument("--into", help="collect: the course directory to collect into")
    ap.add_argument("--course", help="release-feedback: the graded course directory")
    ap.add_argument("--source", default=str(REPO),
                    help="config, lessons: the checkout holding etc/ and lessons/src/")
    args = ap.parse_args(argv)
    if args.command == "collect":
        missing = [f"--{n}" for n in ("exchange", "roster", "into") if not getattr(args, n)]
        if missing:
            ap.error(f"collect needs {' '.join(missing)}")
        return collect(Path(args.exchange), Path(args.roster), Path(args.into),
                       args.assignments)
    if args.command == "release-feedback":
        if not (args.exchange and args.course):
            ap.error("release-feedback needs --exchange and --course")
        return release_feedback(Path(args.exchange), Path(args.course))
    if args.command == "lessons":
        print(len(write_lessons(Path(args.out), Path(args.source))), "lessons in", args.out)
        return 0
    if args.command == "config":
        for role in ("student", "instructor"):
            print(write_role_config(Path(args.etc), role, args.exchange, args.course_dir,
                                    Path(args.source)))
        return 0
    if args.command == "up":
        site = (Site.load(args.root) if Path(args.root, "site.json").exists() else
                Site(root=args.root, prefix=args.prefix,
                     venv=args.venv, proxy=args.proxy,
                     port=args.port, proxy_api_port=args.port + 1, hub_port=args.port + 2,
                     home_size=args.home_size,
                     spawn_ports=tuple(map(int, args.spawn_ports.split("-")))))
        up(site, args.students)
        print(f"{len(site.students)} students, instructor {site.instructor}; "
              f"passwords in {site.passwords_file}")
        return 0
    if not Path(args.root, "site.json").exists():
        print(f"no hub set up in {args.root}", file=sys.stderr)
        return 0 if args.command == "down" else 1
    site = Site.load(args.root)
    if args.command == "down":
        down(site)
        return 0
    if args.command == "grade":
        res = grade(site, args.assignments)
        print(res.stdout, res.stderr, sep="", end="")
        return res.returncode
    return serve(site)
