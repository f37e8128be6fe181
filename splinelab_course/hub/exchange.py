"""The hub's nbgrader exchange, made to hold against students: its layout, a collector and a
feedback release, both run by root and trusting nothing that a student put into the exchange.

Layout (made by :func:`make_layout` at ``splinelab-course hub up``, before the first release)::

    exchange/                 root        1777  every user may create (nbgrader checks that
                                                it is writable); sticky: nobody renames or
                                                deletes an entry of another user
    exchange/<course>/        root:instr  0755  made before any student can make it
      outbound/               instructor  0755  nbgrader release_assignment (instructor)
      inbound/                root        3733  students create their submission folders
                                                (nbgrader submit) but cannot list others';
                                                setgid as nbgrader makes it; sticky
      feedback/               root        0711  pages named by their secret hash; written
                                                by :func:`release_feedback` only

The instructor's nbgrader runs with ``groupshared`` so that it accepts a course folder it does
not own. nbgrader's own collect (as the instructor) follows symbolic links and only logs a
submission made in another student's name; :func:`collect` replaces it:

- a folder ``<student>+<assignment>+<timestamp>[+<random>]`` of ``inbound/`` is taken only if
  it is a real directory owned by the Unix user it names; any other entry is refused and
  reported to the instructor (``refused`` of the report), never collected;
- inside it only regular files owned by that student with one link are read (symbolic links,
  devices, fifos, sockets and hard links are refused), opened with ``O_NOFOLLOW`` relative to
  directory descriptors opened the same way, so that no path is resolved twice;
- ``.ipynb_checkpoints``, ``__pycache__`` and ``feedback`` folders are skipped, and a
  submission without nbgrader's ``timestamp.txt`` and ``submission_secret.txt`` is refused;
- of a student's submissions the latest valid one (by nbgrader's timestamp) is taken, of
  the latest 20 at most.

:func:`release_feedback` publishes only the page the grader wrote for each collected
notebook, as ``feedback/<md5(secret + notebook)>.html`` (nbgrader's naming, so the student's
"Fetch Feedback" finds it), written with ``O_NOFOLLOW|O_EXCL`` and renamed into place.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import stat
from dataclasses import dataclass, field
from pathlib import Path

SKIP_DIRS = {".ipynb_checkpoints", "__pycache__", "feedback"}
MAX_FILES = 200
MAX_BYTES = 64 << 20          # per submission
MAX_DEPTH = 4
MAX_CANDIDATES = 20           # a student's submissions read, latest first, for a valid one
REPORT = "collect-report.txt"  # in the course directory collected into, for the instructor
REPORT_HEAD = "# refused by the collector (not collected; splinelab_course/hub/exchange.py)"
SECRET = re.compile(r"[0-9a-f]{16,256}")
TIMESTAMP = re.compile(r"[0-9][0-9 :.\-]{9,40}[A-Z]{0,5}")
DIR_FLAGS = os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW
FILE_FLAGS = os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK  # a fifo must not block the reader


@dataclass
class Submission:
    student: str
    assignment: str
    timestamp: str
    entry: str                                   # its folder's name in inbound/
    files: dict[str, bytes] = field(default_factory=dict)
    skipped: list[str] = field(default_factory=list)


def make_layout(exchange: Path, course_id: str, instructor_uid: int, instructor_gid: int
                ) -> Path:
    """Create (or repair) the exchange root and the course's folders with their owners and
    modes (module doc); returns the course's folder."""
    course = exchange / course_id
    spec = [(exchange, 0, 0, 0o755), (course, 0, instructor_gid, 0o755),
            (course / "outbound", instructor_uid, instructor_gid, 0o755),
            (course / "inbound", 0, 0, 0o3733), (course / "feedback", 0, 0, 0o711)]
    # (the root opens to everyone only at the end, once the course folder is root's)
    for path, uid, gid, mode in spec:
        try:
            os.mkdir(path, 0o700)
        except FileExistsError:
            pass
        fd = open_dir(path)  # refuses a symbolic link anywhere on the way
        try:
            os.fchown(fd, uid, gid)
            os.fchmod(fd, mode)
        finally:
            os.close(fd)
    os.chmod(exchange, 0o1777)
    return course


def open_dir(path: Path) -> int:
    """A descriptor of the directory ``path``, no component of which may be a symbolic link."""
    fd = os.open("/", DIR_FLAGS)
    try:
        for part in Path(os.path.abspath(path)).parts[1:]:
            nxt = os.open(part, DIR_FLAGS, dir_fd=fd)
            os.close(fd)
            fd = nxt
    except BaseException:
        os.close(fd)
        raise
    return fd


def _read_tree(dir_fd: int, uid: int, sub: Submission, prefix: str = "", depth: int = 0,
               budget: list[int] | None = None) -> None:
    budget = budget if budget is not None else [MAX_FILES, MAX_BYTES]
    for name in sorted(os.listdir(dir_fd)):
        rel = f"{prefix}{name}"
        st = os.stat(name, dir_fd=dir_fd, follow_symlinks=False)
        if stat.S_ISDIR(st.st_mode):
            if name in SKIP_DIRS:
                continue
            if depth >= MAX_DEPTH or st.st_uid != uid:
                sub.skipped.append(f"{rel}/: " + ("too deep" if st.st_uid == uid
                                                  else "not the student's"))
                continue
            fd = os.open(name, DIR_FLAGS, dir_fd=dir_fd)
            try:
                _read_tree(fd, uid, sub, f"{rel}/", depth + 1, budget)
            finally:
                os.close(fd)
            continue
        why = _refusal(st, uid)
        if why is None:
            fd = os.open(name, FILE_FLAGS, dir_fd=dir_fd)
            try:
                again = os.fstat(fd)
                why = _refusal(again, uid) or (
                    "changed while read" if (again.st_ino, again.st_dev) != (st.st_ino, st.st_dev)
                    else None)
                if why is None and (budget[0] <= 0 or again.st_size > budget[1]):
                    why = "over the submission's size or file count"
                if why is None:
                    with os.fdopen(os.dup(fd), "rb") as f:
                        data = f.read(budget[1] + 1)
                    budget[0] -= 1
                    budget[1] -= len(data)
                    sub.files[rel] = data
            finally:
                os.close(fd)
        if why is not None:
            sub.skipped.append(f"{rel}: {why}")


def _refusal(st: os.stat_result, uid: int) -> str | None:
    if stat.S_ISLNK(st.st_mode):
        return "symbolic link"
    if not stat.S_ISREG(st.st_mode):
        return "not a regular file (device, fifo or socket)"
    if st.st_nlink != 1:
        return "hard link"
    if st.st_uid != uid:
        return "not the student's"
    return None


def collect(course: Path, assignment: str, students: dict[str, int],
            required: tuple[str, ...] = ()) -> tuple[dict[str, Submission], list[str]]:
    """The latest valid submission of ``assignment`` per student from ``course/inbound``
    (``students``: name -> uid; a valid one holds the ``required`` files as regular files),
    and the refusals (one line each, for the instructor)."""
    refused, candidates = [], {}
    fd = open_dir(course / "inbound")
    try:
        for entry in sorted(os.listdir(fd)):
            parts = entry.split("+")
            if len(parts) not in (3, 4) or parts[1] != assignment:
                if len(parts) < 3:
                    refused.append(f"{entry}: not a submission's name")
                continue
            student, _, timestamp = parts[:3]
            st = os.stat(entry, dir_fd=fd, follow_symlinks=False)
            owner = _user_name(st.st_uid)
            if not stat.S_ISDIR(st.st_mode):
                refused.append(f"{entry}: not a directory (owner {owner})")
            elif student not in students:
                refused.append(f"{entry}: no such student (owner {owner})")
            elif st.st_uid != students[student]:
                refused.append(f"{entry}: names {student} but is owned by {owner}")
            else:
                candidates.setdefault(student, []).append((timestamp, entry))
        out = {}
        for student, entries in sorted(candidates.items()):
            entries = sorted(entries, reverse=True)
            if len(entries) > MAX_CANDIDATES:
                refused.append(f"{student}: {len(entries) - MAX_CANDIDATES} older "
                               "submission(s) not read")
            for timestamp, entry in entries[:MAX_CANDIDATES]:  # the latest valid one
                sub = Submission(student, assignment, timestamp, entry)
                sfd = os.open(entry, DIR_FLAGS, dir_fd=fd)
                try:
                    _read_tree(sfd, students[student], sub)
                finally:
                    os.close(sfd)
                refused += [f"{entry}/{s}" for s in sub.skipped]
                secret = sub.files.pop("submission_secret.txt", b"").decode(errors="replace")
                stamp = sub.files.pop("timestamp.txt", b"").decode(errors="replace")
                missing = [r for r in required if r not in sub.files]
                if not SECRET.fullmatch(secret.strip()) or not TIMESTAMP.fullmatch(stamp.strip()):
                    refused.append(f"{entry}: no valid timestamp.txt and submission_secret.txt")
                elif missing:
                    refused.append(f"{entry}: no regular file {', '.join(missing)}")
                else:
                    sub.files["submission_secret.txt"] = secret.strip().encode()
                    sub.files["timestamp.txt"] = stamp.strip().encode()
                    out[student] = sub
                    break
        return out, refused
    finally:
        os.close(fd)


def _user_name(uid: int) -> str:
    import pwd

    try:
        return pwd.getpwuid(uid).pw_name
    except KeyError:
        return str(uid)


def store(subs: dict[str, Submission], submitted: Path) -> list[Path]:
    """Write the collected submissions to ``submitted/<student>/<assignment>/`` (a directory
    only root can write: the grader's copy of the course), replacing earlier ones."""
    written = []
    for sub in subs.values():
        dest = submitted / sub.student / sub.assignment
        if dest.exists():
            shutil.rmtree(dest)
        for rel, data in sub.files.items():
            f = dest / rel
            f.parent.mkdir(parents=True, exist_ok=True)
            f.write_bytes(data)
            written.append(f)
    return written


def released(course: Path) -> list[str]:
    """The assignments released into ``course/outbound`` (the instructor's folder there)."""
    out = course / "outbound"
    return sorted(p.name for p in out.iterdir() if p.is_dir()) if out.is_dir() else []


def collect_course(course: Path, students: dict[str, int], into: Path,
                   assignments: list[str] | None = None
                   ) -> tuple[dict[tuple[str, str], Submission], list[str]]:
    """Collect ``assignments`` (default: every released one) of the exchange's ``course``
    folder into the course directory ``into``: each student's latest valid submission in
    ``into/submitted/<student>/<assignment>/`` (the notebook ``<assignment>.ipynb`` required),
    the refusals in ``into/collect-report.txt``. Returns ((student, assignment) -> the
    submission, the refusals). The one-machine hub's ``grade`` and the Kubernetes grading
    Job (``splinelab-course hub collect``) both collect with this."""
    collected, refused = {}, []
    for a in assignments or released(course):
        subs, bad = collect(course, a, students, (f"{a}.ipynb",))
        store(subs, into / "submitted")
        collected.update({(s, a): sub for s, sub in subs.items()})
        refused += bad
    into.mkdir(parents=True, exist_ok=True)
    (into / REPORT).write_text("\n".join([REPORT_HEAD, *refused]) + "\n")
    return collected, refused


def feedback_name(secret: str, notebook_id: str) -> str:
    """nbgrader's name of a feedback page (nbgrader.utils.notebook_hash with a secret)."""
    return hashlib.md5(secret.encode() + notebook_id.encode()).hexdigest() + ".html"


def release_feedback(course: Path, pages: dict[tuple[str, str], tuple[str, Path]]
                     ) -> list[str]:
    """Publish ``pages`` ((student, notebook id) -> (submission secret, the grader's page))
    into ``course/feedback``; returns the names written."""
    fd = open_dir(course / "feedback")
    names = []
    try:
        for (_, notebook_id), (secret, page) in sorted(pages.items()):
            name = feedback_name(secret, notebook_id)
            tmp = f".{name}.tmp"
            try:
                os.unlink(tmp, dir_fd=fd)
            except FileNotFoundError:
                pass
            out = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o644,
                          dir_fd=fd)
            with os.fdopen(out, "wb") as f:
                f.write(page.read_bytes())
            os.chmod(tmp, 0o644, dir_fd=fd)
            os.rename(tmp, name, src_dir_fd=fd, dst_dir_fd=fd)
            names.append(name)
    finally:
        os.close(fd)
    return names
