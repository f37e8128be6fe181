"""One hub installation on one machine: ``up`` sets it up, ``serve`` runs JupyterHub
(deploy/one-machine/jupyterhub_config.py), ``down`` removes it; run as root.

``up`` creates real Unix users ``<prefix>instructor`` and ``<prefix>student1..N`` (home 0700,
own group, each home its own size-limited file system), gives each a generated password
(written to ``DIR/passwords.txt``, mode 0600, root's: root hands the passwords out), copies
the lessons (student edition, :mod:`.roles`) into every home (``~/lessons``, the student's
own writable copy; a read-only master stays in ``DIR/lessons``; fetched assignments land in
``~/exercises/<assignment>/`` beside them, as in the student's ``make lab``), the course
(``exercises/`` without generated files) into ``~instructor/splinelab`` and, root's own, into
``DIR/grading`` (the copy :mod:`.grade` grades: its sources and nbgrader_config.py are root's,
so grading as root runs nothing the instructor wrote), and makes the nbgrader exchange
``DIR/exchange`` with its course folders, owners and modes (:mod:`.exchange`). The
single-user servers run from ``--venv`` (an environment with ``splinelab[lab,hub]``
installed, not editable, so nothing of the checkout, in particular not ``exercises/source``,
has to be readable by students). Role configuration lives in ``DIR/etc/student`` and
``DIR/etc/instructor`` (:mod:`.roles`).

Everything ``up`` made is recorded in ``DIR/site.json``; ``down`` reads it, stops the hub and
its proxy (their pid files in ``DIR/state``) and every process of those users (by pid),
removes their cgroups, deletes the users with their homes and removes ``DIR``.
"""

from __future__ import annotations

import grp
import json
import os
import pwd
import secrets
import shutil
import signal
import subprocess
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

from .. import cgroups
from ..layout import REPO
from ..processes import alive
from . import exchange
from .roles import COURSE_ID, STUDENT_WORK, write_lessons, write_role_config

DEFAULT_ROOT = Path("/srv/splinelab-hub")
DEFAULT_VENV = "/opt/splinelab-hub/venv"  # outside ROOT: down() keeps it for the next up()
COURSE_FILES = ["src", "source", "nbgrader_config.py", "README.md"]
HUB_CONFIG = REPO / "deploy" / "one-machine" / "jupyterhub_config.py"
DEFAULT_PROXY = REPO / "deploy" / "one-machine" / "node_modules" / ".bin" / \
    "configurable-http-proxy"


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
    mem_limit: str = "1G"          # per user: server and kernels (splinelab_course/cgroups.py)
    cpu_limit: float = 1.0
    pids_limit: int = 256          # per user: processes and threads (cgroup pids.max)
    home_size: str = "1G"          # per user: the home is a file system of this size ("": none)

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

    @property
    def grading_dir(self) -> Path:
        """root's copy of the course that ``grade`` grades (0700)."""
        return self.path("grading")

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
    os.chown(f, 0, 0)
    os.chmod(f, 0o600)  # restrict before the secrets go in; root's alone
    f.write_text("# user:password (generated by splinelab-course hub up; change with passwd)\n"
                 + "".join(f"{u}:{passwords[u]}\n" for u in site.users))


def create_user(name: str) -> None:
    run("useradd", "--create-home", "--user-group", "--shell", "/bin/bash",
        "--comment", "splinelab hub", name)
    os.chmod(home(name), 0o700)


def size_bytes(size: str) -> int:
    """"512M" -> 512 MiB, "1G" -> 1 GiB (binary units, as KubeSpawner reads them)."""
    units = {"K": 1 << 10, "M": 1 << 20, "G": 1 << 30}
    if not size or size[-1].upper() not in units or not size[:-1].isdigit():
        raise ValueError(f"home_size must be like 512M or 1G, not {size!r}")
    return int(size[:-1]) * units[size[-1].upper()]


def limit_home(site: Site, name: str) -> None:
    """The user's home as a file system of its own, ``site.home_size`` big: an ext4 image in
    ``DIR/homes`` (root's, 0700) loop-mounted (nosuid, nodev) on the home, so that a full
    home stops its owner (ENOSPC) and nobody else. Made once (the home's first contents are
    /etc/skel's); mounted again by a later ``up`` (after a reboot)."""
    h = home(name)
    if not site.home_size or os.path.ismount(h):
        return
    images = site.path("homes")
    images.mkdir(mode=0o700, exist_ok=True)
    img = images / f"{name}.img"
    pw = pwd.getpwnam(name)
    new = not img.exists()
    if new:
        with open(img, "wb") as f:
            f.truncate(size_bytes(site.home_size))
        run("mkfs.ext4", "-q", "-F", "-m", "0", "-E",
            f"root_owner={pw.pw_uid}:{pw.pw_gid}", str(img))
    run("mount", "-o", "loop,nosuid,nodev", str(img), str(h))
    if new:
        (h / "lost+found").rmdir()
        run("cp", "-a", "/etc/skel/.", str(h))
        chown_tree(h, name)
    os.chmod(h, 0o700)


def unmount_home(name: str) -> None:
    h = home(name)
    if os.path.ismount(h):
        subprocess.run(["umount", str(h)], check=False, capture_output=True)
    if os.path.ismount(h):  # still busy: detach it now, freed when the last user goes
        subprocess.run(["umount", "--lazy", str(h)], check=False, capture_output=True)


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
        raise SystemExit("splinelab-course hub up must run as root (it creates Unix users)")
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
        limit_home(site, name)
        if name not in passwords:
            passwords[name] = secrets.token_urlsafe(12)
            run("chpasswd", input=f"{name}:{passwords[name]}\n")
    write_passwords(site, passwords)

    # the nbgrader exchange and the course's folders, before any student can make them
    ipw = pwd.getpwnam(site.instructor)
    exchange.make_layout(site.exchange, COURSE_ID, ipw.pw_uid, ipw.pw_gid)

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
    install_grading_course(site)

    for role in ("student", "instructor"):
        write_role_config(site.path("etc"), role, str(site.exchange), str(site.course_dir()))
    check_runnable(site)
    state = site.path("state")
    state.mkdir(exist_ok=True)
    os.chmod(state, 0o700)
    site.save()
    return site


def install_grading_course(site: Site) -> Path:
    """root's copy of the course (sources, tests, nbgrader_config.py from the checkout), the
    one ``grade`` grades: the instructor's copy in their home is theirs to change, and grading
    runs as root, so it must not read the instructor's files as code or configuration."""
    course = site.grading_dir
    course.mkdir(mode=0o700, exist_ok=True)
    os.chmod(course, 0o700)
    for item in COURSE_FILES:
        src, dst = REPO / "exercises" / item, course / item
        if dst.is_dir():
            shutil.rmtree(dst)
        (shutil.copytree if src.is_dir() else shutil.copy2)(src, dst)
    for p in [course, *course.rglob("*")]:
        os.lchown(p, 0, 0)
    site.path("etc", "grader").mkdir(parents=True, exist_ok=True)
    return course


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
    record = site.path("state", "cgroups.txt")
    made = record.read_text().split() if record.exists() else []
    parents = {str(Path(d).parent) for d in made}
    return [str(d) for d in cgroups.remove([*made, *parents])]


HUB_PID_FILES = {"jupyterhub.pid": "jupyterhub", "jupyterhub-proxy.pid": "configurable-http-proxy"}


def hub_pids(site: Site) -> list[int]:
    """The hub's and its proxy's pids from their pid files in state/, where the process
    still runs that command (a recycled pid is left alone)."""
    out = []
    for name, command in HUB_PID_FILES.items():
        try:
            pid = int(site.path("state", name).read_text().split()[0])
            cmdline = Path(f"/proc/{pid}/cmdline").read_bytes()
        except (OSError, ValueError, IndexError):
            continue
        if command.encode() in cmdline and alive(pid):
            out.append(pid)
    return out


def stop_pids(pids: list[int], grace: float = 15.0) -> list[int]:
    """SIGTERM these processes, SIGKILL those left after ``grace`` s; the ones that survive."""
    for sig, wait in ((signal.SIGTERM, grace), (signal.SIGKILL, 5.0)):
        for pid in pids:
            try:
                os.kill(pid, sig)
            except ProcessLookupError:
                pass
        deadline = time.monotonic() + wait
        while any(map(alive, pids)) and time.monotonic() < deadline:
            time.sleep(0.1)
        pids = [p for p in pids if alive(p)]
        if not pids:
            break
    return pids


def down(site: Site) -> list[str]:
    """Undo up(): the hub and its proxy (by their pid files; the hub stops the single-user
    servers it spawned), every remaining process of the hub's users, cgroups, users (with
    homes and groups), the root directory. Returns the cgroups that could not be removed
    (none, normally)."""
    hub = hub_pids(site)
    stop_pids(hub[:1])  # the hub first: it stops its servers, then its proxy
    stop_pids(hub_pids(site))
    stop_processes(site.users)
    left = remove_cgroups(site)
    for name in site.users:
        if user_exists(name):
            unmount_home(name)
            subprocess.run(["userdel", "--remove", name], check=False,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            grp.getgrnam(name)
            subprocess.run(["groupdel", name], check=False)
        except KeyError:
            pass
    shutil.rmtree(site.root, ignore_errors=True)
    return left


# ----------------------------------------------------------------------------------- serve
def hub_command(site: Site) -> list[str]:
    """JupyterHub from the single-user environment (it has jupyterhub; one install for both)."""
    return [f"{site.venv}/bin/python", "-m", "jupyterhub",
            "-f", str(HUB_CONFIG)]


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
