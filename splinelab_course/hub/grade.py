"""``splinelab-course hub grade``: collect, autograde in the grader's sandbox, write and
release the feedback pages, and hand the results to the instructor; one step, run by root,
that nobody else can influence (docs/deploy.md, "Grading on the hub").

It fails closed: where the sandbox cannot run (not root, no useradd, no namespaces) or the
grader's code is writable by anyone but root, nothing is run; a result that does not say
``"isolated": true`` is not released.
"""

from __future__ import annotations

import grp
import json
import os
import pwd
import shutil
import subprocess
from pathlib import Path

from ..layout import REPO
from . import exchange
from .roles import COURSE_ID
from .site import Site, run

GRADER_PATH = "/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin"


def grader_command(site: Site, *args: str) -> list[str]:
    """The course's grader, ``python -m splinelab_course`` of the checkout (PYTHONPATH in
    :func:`grader_env`: the checkout's course package, whose feedback pages take MathJax from
    the checkout's node_modules), run by the hub's environment's Python; ``-P``: nothing of
    the working directory is imported."""
    return [f"{site.venv}/bin/python", "-P", "-m", "splinelab_course", *args]


def grader_env(site: Site) -> dict[str, str]:
    """Root's environment for the grader: sbin on PATH (the sandbox creates its users with
    useradd), configuration only from root's places (no instructor file is read)."""
    return {"PATH": f"{site.venv}/bin:{GRADER_PATH}", "HOME": "/root", "LANG": "C.UTF-8",
            "PYTHONPATH": str(REPO), "JUPYTER_CONFIG_PATH": str(site.path("etc", "grader")),
            "JUPYTER_CONFIG_DIR": str(site.path("etc", "grader")),
            "JUPYTER_DATA_DIR": str(site.path("state", "grader-data"))}


def sandbox_problem(env: dict[str, str]) -> str | None:
    """Why the grader's sandbox cannot run here (None: it can): it needs root, useradd and
    new mount, network and PID namespaces."""
    if os.geteuid() != 0:
        return "not root"
    if shutil.which("useradd", path=env["PATH"]) is None:
        return f"no useradd on {env['PATH']}"
    res = subprocess.run(["unshare", "--mount", "--net", "--pid", "--fork", "true"],
                         capture_output=True, text=True, env=env)
    if res.returncode != 0:
        return f"no namespaces: {res.stderr.strip()[-300:]}"
    return None


def untrusted_code(paths: list[Path]) -> list[str]:
    """Which of these (the grader's code) someone other than root could change."""
    bad = []
    for top in paths:
        for p in [top, *top.parents]:
            st = p.lstat()
            if st.st_uid != 0 or st.st_mode & 0o022 and not (p.is_dir() and st.st_mode & 0o1000):
                bad.append(str(p))
                break
    return bad


def grade(site: Site, assignments: list[str] | None = None) -> subprocess.CompletedProcess:
    """Collect, autograde, feed back and release, as root, for the released assignments (or
    those named): :mod:`.exchange` collects into root's copy of the course, the grader grades
    it in its sandbox (refused, nothing run, where the sandbox is unavailable; every result
    must say ``"isolated": true``), the grader's feedback pages are released to the students,
    and the results (grades.csv, gradebook.db, submitted/, autograded/, feedback/,
    collect-report.txt)
    are copied into the instructor's course as the instructor."""
    env = grader_env(site)
    log: list[str] = []

    def done(code: int) -> subprocess.CompletedProcess:
        return subprocess.CompletedProcess(["hub", "grade"], code, "\n".join(log) + "\n",
                                           "")

    why = sandbox_problem(env)
    if why is None:
        bad = untrusted_code([REPO / "splinelab_course", REPO / "splinelab", site.grading_dir,
                              Path(site.venv)])
        why = f"the grader's files are not root's alone: {bad}" if bad else None
    if why is not None:
        log.append(f"hub grade: refused, the grader's sandbox is unavailable ({why}); "
                   "no submission was run")
        return done(3)
    course = site.grading_dir
    students = {name: pwd.getpwnam(name).pw_uid for name in site.students}
    collected, refused = exchange.collect_course(site.exchange / COURSE_ID, students, course,
                                                 assignments)
    log += [f"collected {len(collected)} submission(s)",
            *(f"refused: {r}" for r in refused)]
    if collected:
        res = subprocess.run(grader_command(site, "autograde", "--course", str(course)),
                             cwd=course, env=env, capture_output=True, text=True)
        log.append(res.stdout + res.stderr)
        if res.returncode != 0:
            return done(res.returncode)
        if unisolated(course, list(collected)):
            log.append("hub grade: a result was graded without isolation; not released")
            return done(4)
        res = subprocess.run(grader_command(site, "feedback", "--course", str(course)),
                             cwd=course, env=env, capture_output=True, text=True)
        log.append(res.stdout + res.stderr)
        if res.returncode != 0:
            return done(res.returncode)
        released = release_graded(course, site.exchange / COURSE_ID, list(collected))
        log.append(f"released {len(released)} feedback page(s)")
    hand_to_instructor(site)
    return done(0)


def graded(course: Path) -> list[tuple[str, str]]:
    """The (student, assignment) pairs the grader graded in ``course`` (a grading.json each)."""
    return [(p.parent.parent.name, p.parent.name)
            for p in sorted((course / "autograded").glob("*/*/grading.json"))]


def unisolated(course: Path, submissions: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """Those of ``submissions`` whose grading.json does not say ``"isolated": true``."""
    def isolated(s: str, a: str) -> bool:
        f = course / "autograded" / s / a / "grading.json"
        return f.exists() and json.loads(f.read_text()).get("isolated") is True

    return [k for k in submissions if not isolated(*k)]


def release_graded(course: Path, exchange_course: Path,
                   submissions: list[tuple[str, str]]) -> list[str]:
    """Release the grader's feedback page ``course/feedback/<student>/<a>.html`` of each of
    ``submissions`` into the exchange, under the name nbgrader's Fetch Feedback looks for
    (the submission's secret, as the collector stored it in ``course/submitted``)."""
    pages = {}
    for s, a in submissions:
        page = course / "feedback" / s / f"{a}.html"
        secret = course / "submitted" / s / a / "submission_secret.txt"
        if page.is_file() and secret.is_file() and exchange.SECRET.fullmatch(
                text := secret.read_text().strip()):
            pages[(s, a)] = (text, page)
    return exchange.release_feedback(exchange_course, pages)


def hand_to_instructor(site: Site) -> None:
    """Copy the grading's results into the instructor's course, as the instructor (root never
    writes into a directory the instructor controls)."""
    course, out = site.grading_dir, site.path("results")
    if out.exists():
        shutil.rmtree(out)
    out.mkdir()
    # (submitted/: the formgrader counts an assignment's submissions there)
    for name in ("grades.csv", "gradebook.db", "collect-report.txt", "submitted", "autograded",
                 "feedback"):
        src = course / name
        if src.is_dir():
            shutil.copytree(src, out / name, symlinks=True,
                            ignore=shutil.ignore_patterns("vendor"))
        elif src.exists():
            shutil.copy2(src, out / name)
    gid = grp.getgrnam(site.instructor).gr_gid
    for p in [out, *out.rglob("*")]:
        os.lchown(p, 0, gid)
        if not p.is_symlink():
            os.chmod(p, 0o750 if p.is_dir() else 0o640)
    run("runuser", "-u", site.instructor, "--", "cp", "-r", "--no-preserve=mode,ownership",
        f"{out}/.", str(site.course_dir()))
