"""The role configuration of the hub's single-user servers and the lessons they start with,
written the same way for the one-machine hub (:mod:`.site` ``up``) and the container image
(deploy/kubernetes/Dockerfile: ``splinelab-course hub config`` and ``hub lessons``).

A role's folder (a ``JUPYTER_CONFIG_PATH`` entry) is the course's own ``etc/<role>`` (which
nbgrader tools the role sees, no news pop-up; the same as ``make lab``) plus nbgrader's
exchange and course and idle culling of kernels and servers; the instructor's server also
loads :mod:`.formgrader_guard` and :mod:`.formgrader_links`.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

from .. import editions
from ..layout import REPO

COURSE_ID = "splinelab"
# in the instructor's server: the formgrader's grading buttons refused, its links fixed
INSTRUCTOR_EXTENSIONS = ["splinelab_course.hub.formgrader_guard",
                         "splinelab_course.hub.formgrader_links"]
STUDENT_WORK = "exercises"  # ~/exercises/<assignment>/: where students' fetched work lands
# kernels idle this long are shut down; a server with no activity this long exits (its user
# starts it again from the hub); the hub's own culler does the same on Kubernetes
KERNEL_IDLE_S = 3600
SERVER_IDLE_S = 7200


def nbgrader_config(exchange: str, course_dir: str | None) -> str:
    """nbgrader's configuration of a role: the exchange and the course id; the instructor's
    course directory, or for students where fetched assignments go: ``~/exercises/<a>/``,
    beside ``~/lessons/``, the layout of the student's ``make lab`` (build/course), which the
    lessons' pointers ``exercises/<a>/<a>.ipynb`` name."""
    lines = ["import os", "",
             "c = get_config()  # noqa: F821",
             f"c.CourseDirectory.course_id = {COURSE_ID!r}",
             f"c.Exchange.root = {exchange!r}"]
    if course_dir:  # the instructor's formgrader finds the course here
        lines.append(f"c.CourseDirectory.root = {course_dir!r}")
        # the exchange's course folder is root's (exchange.py): nbgrader then accepts it
        lines.append("c.CourseDirectory.groupshared = True")
    else:  # evaluated by each student's own process: their home
        lines.append(f"c.Exchange.assignment_dir = os.path.expanduser({'~/' + STUDENT_WORK!r})")
    return "\n".join(lines) + "\n"


def write_role_config(etc: Path, role: str, exchange: str, course_dir: str,
                      source: Path = REPO) -> Path:
    """``etc/<role>`` from the checkout ``source`` (its ``etc/``), plus nbgrader's exchange
    and course and idle culling (module doc)."""
    shared = Path(etc)
    etc = shared / role
    shutil.copytree(Path(source) / "etc" / role, etc, dirs_exist_ok=True)
    for name in ("jupyter_server_common.py", "terminal.bashrc"):  # what both roles load
        shutil.copy2(Path(source) / "etc" / name, shared / name)
        os.chmod(shared / name, 0o644)
    instructor = role == "instructor"
    (etc / "nbgrader_config.py").write_text(
        nbgrader_config(exchange, course_dir if instructor else None))
    culling = {"ServerApp": {"shutdown_no_activity_timeout": SERVER_IDLE_S},
               "MappingKernelManager": {"cull_idle_timeout": KERNEL_IDLE_S,
                                        "cull_interval": 300}}
    if instructor:  # the formgrader's collect/autograde/feedback go through `hub grade`
        culling["ServerApp"]["jpserver_extensions"] = dict.fromkeys(INSTRUCTOR_EXTENSIONS, True)
    (etc / "jupyter_server_config.d").mkdir(exist_ok=True)
    (etc / "jupyter_server_config.d" / "splinelab-hub.json").write_text(
        json.dumps(culling, indent=1))
    for p in [etc, *etc.rglob("*")]:
        os.chmod(p, 0o755 if p.is_dir() else 0o644)
    return etc


def write_lessons(out: Path, source: Path = REPO) -> list[Path]:
    """The student edition of every lesson of the checkout ``source`` (no speaker notes,
    check code collapsed) into out, read-only."""
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, text in sorted(editions.student_lessons(Path(source) / "lessons").items()):
        f = out / name
        if f.exists():
            os.chmod(f, 0o644)
        f.write_text(text)
        os.chmod(f, 0o444)
        written.append(f)
    os.chmod(out, 0o755)
    return written
