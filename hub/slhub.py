"""Set up, serve and tear down the splinelab JupyterHub on one machine (run as root).

    python hub/slhub.py up     [--root DIR] [--prefix P] [--students N] [--venv DIR]
    python hub/slhub.py serve  [--root DIR]           # up must have run; foreground hub
    python hub/slhub.py down   [--root DIR]           # stop everything, remove users and DIR
    python hub/slhub.py grade  [--root DIR]           # autograde the instructor's course
    python hub/slhub.py config --etc DIR --exchange PATH --course-dir PATH   # role config only
    python hub/slhub.py lessons --out DIR              # the student edition of the lessons

``up`` creates real Unix users ``<prefix>instructor`` and ``<prefix>student1..N`` (home 0700,
own group), gives each a generated password (written once to ``DIR/passwords.txt``, mode 0640,
owner root, group the instructor's, so only root and the instructor read it), copies the
lessons (student edition, splinelab_course.editions) into every home (``~/lessons``, the student's
own writable copy; a read-only master stays in ``DIR/lessons``; fetched assignments land in
``~/exercises/<assignment>/`` beside them, as in the student's ``make lab``), the course
(``exercises/`` without generated files) into ``~instructor/splinelab``, and makes the nbgrader
exchange ``DIR/exchange`` with the mode nbgrader requires (0777; nbgrader itself creates the
course's outbound 0755, inbound 2733 and feedback 0711 below it). The single-user servers run
from ``--venv`` (an environment with ``splinelab[lab,hub]`` installed, not editable, so nothing
of the checkout, in particular not ``exercises/source``, has to be readable by students). Role
configuration lives in ``DIR/etc/student`` and ``DIR/etc/instructor`` (``JUPYTER_CONFIG_PATH``
of the servers), the course's ``etc/<role>`` plus the exchange: students' JupyterLab shows the
assignment list only; the instructor also gets the formgrader, the course list and the
create-assignment tool.

Everything ``up`` made is recorded in ``DIR/site.json``; ``down`` reads it, stops every process
of those users (by pid), deletes the users with their homes and removes ``DIR``.
"""

from __future__ import annotations

import argparse
import grp
import json
import os
import pwd
import secrets
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DEFAULT_ROOT = Path("/srv/splinelab-hub")
DEFAULT_VENV = "/opt/splinelab-hub/venv"  # outside ROOT: down() keeps it for the next up()
COURSE_ID = "splinelab"
COURSE_FILES = ["src", "source", "nbgrader_config.py", "README.md"]
STUDENT_WORK = "exercises"  # ~/exercises/<assignment>/: where students' fetched work lands
# kernels idle this long are shut down; a server with no activity this long exits (its user
# starts it again from the hub); the hub's own culler does the same on Kubernetes
KERNEL_IDLE_S = 3600
SERVER_IDLE_S = 7200


@dataclass
class Site:
    """One hub installation: where it lives, who its users are, which ports it uses."""

    root: str = str(DEFAULT_ROOT)
    prefix: str = "slhub-"
    students: list[str] = field(default_factory=list)
    venv: str = ""                 # single-user environment (jupyterhub-singleuser, nbgrader)
    proxy: str = ""                # configurable-http-proxy executable
    ip: str = "127.0.0.1"
    port: int = 9200               # public (proxy)
    proxy_api_port: int = 9201
    hub_port: int = 9202           # the hub's internal API
    spawn_ports: tuple[int, int] = (9210, 9249)
    mem_limit: str = "1G"          # per user: server and kernels (cgroups, hub/limits.py)
    cpu_limit: float = 1.0

    @property
    def instructor(self) -> str:
        return f"{self.prefix}instructor"

    @property
    def users(self) -> list[str]:
        return [self.instructor, *self.students]

    @property
    def url(self) -> str:
        return f"http://{self.ip}:{self.port}"

    def path(self, *parts: str) -> Path:
        return Path(self.root, *parts)

    @property
    def exchange(self) -> Path:
        return self.path("exchange")

    @property
    def passwords_file(self) -> Path:
        return self.path("passwords.txt")

    def course_dir(self) -> Path:
        return home(self.instructor) / COURSE_ID

    def save(self) -> None:
        self.path("site.json").write_text(json.dumps(asdict(self), indent=1))

    @classmethod
    def load(cls, root: str | Path) -> Site:
        data = json.loads(Path(root, "site.json").read_text())
        data["spawn_ports"] = tuple(data["spawn_ports"])
        return cls(**data)


def home(user: str) -> Path:
    return Path(pwd.getpwnam(user).pw_dir)


def run(*cmd: str, input: str | None = None) -> None:
    subprocess.run(cmd, check=True, input=input, text=True, stdout=subprocess.DEVNULL)


def user_exists(name: str) -> bool:
    try:
        pwd.getpwnam(name)
        return True
    except KeyError:
        return False


def chown_tree(path: Path, user: str) -> None:
    pw = pwd.getpwnam(user)
    for p in [path, *path.rglob("*")]:
        os.lchown(p, pw.pw_uid, pw.pw_gid)


def read_passwords(site: Site) -> dict[str, str]:
    if not site.passwords_file.exists():
        return {}
    pairs = (line.split(":", 1) for line in site.passwords_file.read_text().splitlines()
             if ":" in line and not line.startswith("#"))
    return {u: p for u, p in pairs}


def write_passwords(site: Site, passwords: dict[str, str]) -> None:
    f = site.passwords_file
    f.touch(mode=0o600)
    os.chmod(f, 0o600)  # restrict before the secrets go in
    f.write_text("# user:password (generated by hub/slhub.py up; change with passwd)\n"
                 + "".join(f"{u}:{passwords[u]}\n" for u in site.users))
    os.chown(f, 0, grp.getgrnam(site.instructor).gr_gid)
    os.chmod(f, 0o640)


def create_user(name: str) -> None:
    run("useradd", "--create-home", "--user-group", "--shell", "/bin/bash",
        "--comment", "splinelab hub", name)
    os.chmod(home(name), 0o700)


# ------------------------------------------------------------------------ role configuration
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
    else:  # evaluated by each student's own process: their home
        lines.append(f"c.Exchange.assignment_dir = os.path.expanduser({'~/' + STUDENT_WORK!r})")
    return "\n".join(lines) + "\n"


def write_role_config(etc: Path, role: str, exchange: str, course_dir: str) -> Path:
    """etc/<role> (a JUPYTER_CONFIG_PATH entry): the course's own etc/<role> (which nbgrader
    tools the role sees, no news pop-up; the same as make lab), plus nbgrader's exchange and
    course and idle culling of kernels and servers. The local hub and the container image
    (deploy/Dockerfile) both use it."""
    shared = Path(etc)
    etc = shared / role
    shutil.copytree(REPO / "etc" / role, etc, dirs_exist_ok=True)
    for name in ("jupyter_server_common.py", "terminal.bashrc"):  # what both roles load
        shutil.copy2(REPO / "etc" / name, shared / name)
        os.chmod(shared / name, 0o644)
    instructor = role == "instructor"
    (etc / "nbgrader_config.py").write_text(
        nbgrader_config(exchange, course_dir if instructor else None))
    culling = {"ServerApp": {"shutdown_no_activity_timeout": SERVER_IDLE_S},
               "MappingKernelManager": {"cull_idle_timeout": KERNEL_IDLE_S,
                                        "cull_interval": 300}}
    (etc / "jupyter_server_config.d").mkdir(exist_ok=True)
    (etc / "jupyter_server_config.d" / "splinelab-hub.json").write_text(
        json.dumps(culling, indent=1))
    for p in [etc, *etc.rglob("*")]:
        os.chmod(p, 0o755 if p.is_dir() else 0o644)
    return etc


def write_lessons(out: Path) -> list[Path]:
    """The student edition of every lesson (splinelab_course.editions: no speaker notes, check
    code collapsed) into out, read-only."""
    from splinelab_course import editions  # (the hub's environment has the course package)

    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, text in sorted(editions.student_lessons(REPO / "lessons").items()):
        f = out / name
        if f.exists():
            os.chmod(f, 0o644)
        f.write_text(text)
        os.chmod(f, 0o444)
        written.append(f)
    os.chmod(out, 0o755)
    return written


# ------------------------------------------------------------------------------------ up
def check_runnable(site: Site) -> None:
    """The single-user environment must run as a student (a Python under /root does not)."""
    res = subprocess.run(["runuser", "-u", site.students[0], "--",
                          f"{site.venv}/bin/python", "-c", "import splinelab, nbgrader"],
                         capture_output=True, text=True)
    if res.returncode != 0:
        raise SystemExit(f"{site.venv} does not run as {site.students[0]}: "
                         f"{res.stderr.strip()[-500:]}\n(build it from a Python every user "
                         "may read, e.g. make hub-env HUB_PYTHON=/usr/bin/python3)")


def up(site: Site, n_students: int = 2) -> Site:
    """Create (or complete) the installation described by site; idempotent."""
    if os.geteuid() != 0:
        raise SystemExit("hub/slhub.py up must run as root (it creates Unix users)")
    if not site.students:
        site.students = [f"{site.prefix}student{i}" for i in range(1, n_students + 1)]
    venv = Path(site.venv)
    if not (venv / "bin" / "jupyterhub-singleuser").exists():
        raise SystemExit(f"{venv} has no jupyterhub-singleuser: install splinelab[lab,hub] there")
    root = Path(site.root)
    root.mkdir(parents=True, exist_ok=True)
    os.chmod(root, 0o755)
    site.save()  # first, so that down() can undo a half-finished up()

    passwords = read_passwords(site)
    for name in site.users:
        if not user_exists(name):
            create_user(name)
            passwords.pop(name, None)
        if name not in passwords:
            passwords[name] = secrets.token_urlsafe(12)
            run("chpasswd", input=f"{name}:{passwords[name]}\n")
    write_passwords(site, passwords)

    # the nbgrader exchange: world-writable, exactly 0777 as nbgrader checks
    site.exchange.mkdir(exist_ok=True)
    os.chmod(site.exchange, 0o777)

    # where students' fetched assignments land (nbgrader needs the folder to exist)
    for name in site.students:
        work = home(name) / STUDENT_WORK
        if not work.exists():
            work.mkdir(mode=0o755)
            chown_tree(work, name)

    # lessons: a read-only master and every user's own copy (kept if it exists: their work)
    master = site.path("lessons")
    if master.exists():
        shutil.rmtree(master)
    write_lessons(master)
    for name in site.users:
        mine = home(name) / "lessons"
        if not mine.exists():
            shutil.copytree(master, mine)
            for p in [mine, *mine.rglob("*")]:
                os.chmod(p, 0o755 if p.is_dir() else 0o644)
            chown_tree(mine, name)

    # the course, in the instructor's home only
    course = site.course_dir()
    if not course.exists():
        course.mkdir()
        for item in COURSE_FILES:
            src = REPO / "exercises" / item
            (shutil.copytree if src.is_dir() else shutil.copy2)(src, course / item)
        chown_tree(course, site.instructor)

    for role in ("student", "instructor"):
        write_role_config(site.path("etc"), role, str(site.exchange), str(site.course_dir()))
    check_runnable(site)
    state = site.path("state")
    state.mkdir(exist_ok=True)
    os.chmod(state, 0o700)
    site.save()
    return site


# ------------------------------------------------------------------------------------ down
def pids_of(uids: set[int]) -> list[int]:
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                if d.stat().st_uid in uids:
                    out.append(int(d.name))
            except FileNotFoundError:
                pass
    return out


def stop_processes(users: list[str], grace: float = 5.0) -> None:
    """SIGTERM, then SIGKILL, every process owned by these users (they exist only for the hub)."""
    uids = {pwd.getpwnam(u).pw_uid for u in users if user_exists(u)}
    for sig in (signal.SIGTERM, signal.SIGKILL):
        for pid in pids_of(uids):
            try:
                os.kill(pid, sig)
            except ProcessLookupError:
                pass
        deadline = time.monotonic() + grace
        while pids_of(uids) and time.monotonic() < deadline:
            time.sleep(0.1)
        if not pids_of(uids):
            return


def remove_cgroups(site: Site) -> list[str]:
    """Remove the per-user cgroups the hub made (listed in state/cgroups.txt); those still
    in use are returned."""
    sys.path.insert(0, str(REPO / "hub"))
    import limits

    record = site.path("state", "cgroups.txt")
    made = record.read_text().split() if record.exists() else []
    parents = {str(Path(d).parent) for d in made}
    return [str(d) for d in limits.remove([*made, *parents])]


def down(site: Site) -> list[str]:
    """Undo up(): processes, cgroups, users (with homes and groups), the root directory.
    Returns the cgroups that could not be removed (none, normally)."""
    stop_processes(site.users)
    left = remove_cgroups(site)
    for name in site.users:
        if user_exists(name):
            subprocess.run(["userdel", "--remove", name], check=False,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            grp.getgrnam(name)
            subprocess.run(["groupdel", name], check=False)
        except KeyError:
            pass
    shutil.rmtree(site.root, ignore_errors=True)
    return left


# ----------------------------------------------------------------------------------- grade
def grading_isolates(site: Site) -> bool:
    """Whether the grader runs each submission isolated when started as root."""
    res = subprocess.run([f"{site.venv}/bin/python", "-P", "-m", "splinelab_course", "autograde",
                          "--help"],
                         capture_output=True, text=True)
    return "--no-isolation" in res.stdout


def grade(site: Site) -> subprocess.CompletedProcess:
    """Autograde every collected submission of the instructor's course with
    the course package's grader. With isolation (the grader as root runs each submission as an
    unprivileged grading user in its own namespaces) it runs as root and gives the results
    back to the instructor; a grader without isolation runs as the instructor instead,
    so that student code never runs as root."""
    course = site.course_dir()
    cmd = [f"{site.venv}/bin/python", "-P", "-m", "splinelab_course", "autograde",
           "--course", str(course)]
    env = {"PATH": f"{site.venv}/bin:/usr/bin:/bin", "HOME": str(home(site.instructor)),
           "JUPYTER_CONFIG_PATH": str(site.path("etc", "instructor"))}
    if os.geteuid() == 0 and grading_isolates(site):
        res = subprocess.run(cmd, cwd=course, env={**env, "HOME": "/root"},
                             capture_output=True, text=True)
        chown_tree(course, site.instructor)
    else:
        res = subprocess.run(["runuser", "-u", site.instructor, "--", "env",
                              *[f"{k}={v}" for k, v in env.items()], *cmd],
                             cwd=course, capture_output=True, text=True)
    return res


# ----------------------------------------------------------------------------------- serve
def hub_command(site: Site) -> list[str]:
    """JupyterHub from the single-user environment (it has jupyterhub; one install for both)."""
    return [f"{site.venv}/bin/python", "-m", "jupyterhub",
            "-f", str(REPO / "hub" / "jupyterhub_config.py")]


def hub_env(site: Site) -> dict[str, str]:
    env = dict(os.environ)
    env["SPLINELAB_HUB_ROOT"] = site.root
    env["PATH"] = os.pathsep.join([f"{site.venv}/bin", env.get("PATH", "")])
    return env


def serve(site: Site) -> int:
    print(f"splinelab hub: {site.url}/  (users and passwords: {site.passwords_file})",
          flush=True)
    proc = subprocess.Popen(hub_command(site), env=hub_env(site), cwd=site.path("state"))
    try:
        return proc.wait()
    except KeyboardInterrupt:
        proc.send_signal(signal.SIGINT)
        return proc.wait()


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("command", choices=["up", "serve", "down", "config", "lessons", "grade"])
    ap.add_argument("--root", default=str(DEFAULT_ROOT))
    ap.add_argument("--prefix", default="slhub-")
    ap.add_argument("--students", type=int, default=3)
    ap.add_argument("--venv", default=DEFAULT_VENV, help="single-user environment")
    ap.add_argument("--proxy", default=str(REPO / "hub" / "node_modules" / ".bin"
                                           / "configurable-http-proxy"))
    ap.add_argument("--port", type=int, default=9200,
                    help="the public port; the proxy's API and the hub take the next two")
    ap.add_argument("--spawn-ports", default="9210-9249",
                    help="LO-HI: the ports of the single-user servers")
    ap.add_argument("--etc", help="config: write ETC/student and ETC/instructor")
    ap.add_argument("--exchange", help="config: the nbgrader exchange root")
    ap.add_argument("--course-dir", help="config: the instructor's course directory")
    ap.add_argument("--out", help="lessons: where to write the student edition")
    args = ap.parse_args(argv)
    if args.command == "lessons":
        print(len(write_lessons(Path(args.out))), "lessons in", args.out)
        return 0
    if args.command == "config":
        for role in ("student", "instructor"):
            print(write_role_config(Path(args.etc), role, args.exchange, args.course_dir))
        return 0
    if args.command == "up":
        site = (Site.load(args.root) if Path(args.root, "site.json").exists() else
                Site(root=args.root, prefix=args.prefix,
                     venv=args.venv, proxy=args.proxy,
                     port=args.port, proxy_api_port=args.port + 1, hub_port=args.port + 2,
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
        res = grade(site)
        print(res.stdout, res.stderr, sep="", end="")
        return res.returncode
    return serve(site)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
