"""Run one submission isolated: own directory, unprivileged user, limits, no network.

Grader side (:func:`run_job`, as root): makes a fresh directory owned by a grading user
(``splinelab-grader-<slot>``, created with useradd on first use, one per parallel worker so
their process limits do not meet), copies in the submission's notebook, the assignment's other
files and the job, and has the slot's :class:`JailServer` start the jail. It enforces the
per-cell timeout from the runner's begin/end messages: SIGINT first (the cell fails, the next
one runs), again every second, SIGKILL (after a stack dump) if the submission ignores them all.

Jail server (``python -I -B jail.py --server FD ...``, root, one per worker slot): a
fresh interpreter, started clean (not forked from the grader), that imports numpy (and the
modules the assignments import) once and forks one jail per submission, so a submission does
not pay for a Python start-up and numpy's import.

Jail (a child of the server): unshare(2) a new mount, network and PID namespace; in the mount
namespace, hide the course directory and the other paths given (empty tmpfs over them), replace
/tmp, /var/tmp and /dev/shm with empty read-only tmpfs (the submission's own directory is moved
back in), and expose the Python installation if it sits under a directory others cannot enter
(/root). The network namespace has no interface but a down loopback. The first child is PID 1
of the new PID namespace (so every process the submission starts dies with it); it mounts a
fresh /proc and forks the runner (:mod:`.runner`), which becomes the grading user
with rlimits on CPU time, address space, file size, processes and open files, default signal
dispositions and a clean environment, then runs the submission.

Without root (or with isolation off) the runner is forked the same way, as the current user,
with the same rlimits and the runner's own audit-hook checks.
"""

from __future__ import annotations

import ctypes
import importlib
import json
import os
import pwd
import resource
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import traceback
from pathlib import Path

HERE = Path(__file__).resolve().parent
CLONE_NEWNS, CLONE_NEWNET, CLONE_NEWPID = 0x00020000, 0x40000000, 0x20000000
PR_SET_PDEATHSIG = 1

LIMITS = {  # rlimits of the runner (the cell timeout is enforced separately)
    "RLIMIT_AS": 3 << 30,        # bytes of address space: allocating 20 GB fails
    "RLIMIT_FSIZE": 16 << 20,    # bytes per file it writes (its stdout file included)
    "RLIMIT_NPROC": 48,          # processes and threads of the slot's user
    "RLIMIT_NOFILE": 256,
    "RLIMIT_CORE": 0,
}
USER_PREFIX = "splinelab-grader-"
INTERRUPT_GRACE = 5  # seconds of repeated SIGINTs after the timeout before the SIGKILL
# signals the jail resets for the runner: an ignored or blocked disposition survives fork and
# exec, so a grader started with SIGINT ignored (a shell's background job, nohup) would hand
# it down and the timeout's interrupt would never reach the submission
RESET_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGQUIT, signal.SIGUSR1)
RUNNER_ENV = {"PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", "MPLBACKEND": "Agg",
              "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
              "PYTHONDONTWRITEBYTECODE": "1"}  # (+ HOME and MPLCONFIGDIR: the submission's)


def isolation_available() -> bool:
    return os.geteuid() == 0 and shutil.which("useradd") is not None


def grading_user(slot: int) -> tuple[int, int]:
    """(uid, gid) of the slot's grading user, created (no home, no login) on first use."""
    name = f"{USER_PREFIX}{slot}"
    try:
        pw = pwd.getpwnam(name)
    except KeyError:
        subprocess.run(["useradd", "--system", "--user-group", "--no-create-home",
                        "--home-dir", "/nonexistent", "--shell", "/usr/sbin/nologin", name],
                       check=False, capture_output=True)
        pw = pwd.getpwnam(name)
    return pw.pw_uid, pw.pw_gid


# ------------------------------------------------------------------------ grader side
class JailServer:
    """A worker slot's jail server: a clean interpreter with ``preload`` imported that forks
    one jail per :meth:`start` (one at a time)."""

    def __init__(self, preload: list[str], paths: list[str]):
        mine, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        self.proc = subprocess.Popen(
            [sys.executable, "-I", "-B", str(Path(__file__).resolve()), "--server",
             str(theirs.fileno()), json.dumps(preload), json.dumps(paths)],
            pass_fds=(theirs.fileno(),), env=dict(RUNNER_ENV), cwd="/",
            stdin=subprocess.DEVNULL, start_new_session=True)
        theirs.close()
        self.sock = mine

    def start(self, request: dict, fds: list[int]) -> int:
        """Fork a jail for ``request`` (its event pipe and output file are ``fds``): its pid."""
        socket.send_fds(self.sock, [json.dumps(request).encode()], fds)
        return json.loads(self._recv())["pid"]

    def wait(self, timeout: float | None) -> int | None:
        """The jail's exit status, or None if it still runs after ``timeout`` seconds."""
        self.sock.settimeout(timeout)
        try:
            return json.loads(self._recv())["exit"]
        except TimeoutError:
            return None
        finally:
            self.sock.settimeout(None)

    def _recv(self) -> bytes:
        msg = self.sock.recv(4096)
        if not msg:
            raise RuntimeError(f"the jail server ended (exit status {self.proc.poll()})")
        return msg

    def close(self):
        self.sock.close()
        try:
            self.proc.wait(5)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


def run_job(job: dict, files: dict[str, Path], workdir: Path, slot: int, timeout: float,
            isolate: bool, hide: list[Path], cpu_seconds: int, server: JailServer) -> dict:
    """Run the steps of one submission; return {"events": [...], "status": ..., "stdout": ...}.

    ``files`` maps names in the submission's directory to files copied there (its notebook,
    the assignment's data files). ``workdir`` must not exist yet.
    """
    workdir.mkdir(parents=True)
    grader = workdir / ".grader"
    grader.mkdir()
    (grader / "job.json").write_text(json.dumps(job))
    for name, src in files.items():
        shutil.copy(src, workdir / name)
    uid = gid = -1
    if isolate:
        uid, gid = grading_user(slot)
        for p in [workdir, *workdir.iterdir()]:
            if p != grader:
                os.chown(p, uid, gid)
        os.chmod(workdir, 0o700)
        for p in [grader, *grader.iterdir()]:
            os.chmod(p, 0o755 if p.is_dir() else 0o644)
    read_fd, write_fd = os.pipe()
    out_path = workdir.parent / f"{workdir.name}.out"
    with open(out_path, "wb") as out:
        pid = server.start({"workdir": str(workdir), "uid": uid, "gid": gid,
                            "cpu": cpu_seconds, "hide": [str(p) for p in hide]},
                           [write_fd, out.fileno()])
    os.close(write_fd)
    events, lock = [], threading.Lock()
    state = {"begin": None, "step": None, "done": False}

    def reader():
        with os.fdopen(read_fd, "rb") as pipe:
            for line in pipe:
                try:
                    ev = json.loads(line)
                except ValueError:
                    continue
                with lock:
                    events.append(ev)
                    if ev.get("event") == "begin":
                        state["begin"], state["step"] = time.monotonic(), ev.get("step")
                    elif ev.get("event") == "end":
                        state["begin"] = None
                    elif ev.get("event") == "done":
                        state["done"] = True

    t = threading.Thread(target=reader, daemon=True)
    t.start()
    status, interrupted, killed_step = "ok", None, None
    start = time.monotonic()
    while (code := server.wait(0.05)) is None:
        with lock:
            began, step = state["begin"], state["step"]
        now = time.monotonic()
        if began is not None and now - began > timeout:
            if interrupted is None or interrupted[0] != began:
                interrupted = [began, now, now]  # (step began, first SIGINT, last SIGINT)
                _signal(pid, signal.SIGINT)
            elif now - interrupted[1] > INTERRUPT_GRACE and killed_step is None:
                # ignored or swallowed every time
                status, killed_step = "killed after the cell timeout", step
                _signal(pid, signal.SIGUSR1, group=True)  # the runner dumps its stack
                time.sleep(0.3)
                _signal(pid, signal.SIGKILL, group=True)
            elif now - interrupted[2] > 1:  # again: the runner ignores a stale one itself
                interrupted[2] = now
                _signal(pid, signal.SIGINT)
        if now - start > cpu_seconds + 60 and status == "ok":
            status = "killed: overall time limit"
            _signal(pid, signal.SIGKILL, group=True)
    t.join(5)
    if status == "ok" and not state["done"]:
        status = f"ended early (exit status {code})"
    size = out_path.stat().st_size
    stdout = out_path.read_bytes()[-4000:].decode(errors="replace")
    return {"events": events, "status": status, "stdout": stdout, "killed_step": killed_step,
            "output_limit_hit": size >= LIMITS["RLIMIT_FSIZE"] - 1}


def _signal(pid, sig, group=False):
    try:
        (os.killpg if group else os.kill)(pid, sig)
    except ProcessLookupError:
        pass


# ------------------------------------------------------------------------ jail side
MS_RDONLY, MS_REMOUNT, MS_BIND, MS_MOVE, MS_REC, MS_PRIVATE = 1, 32, 4096, 8192, 16384, 1 << 18
_libc = ctypes.CDLL(None, use_errno=True)


def _sys_mount(source, target, fstype, flags, data=None):
    """mount(2) directly (no `mount` process per call: ten of them per submission add up)."""
    def enc(x):
        return None if x is None else str(x).encode()

    if _libc.mount(enc(source), enc(target), enc(fstype), ctypes.c_ulong(flags),
                   enc(data)) != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"mount {source} on {target}: {os.strerror(err)}")


def _bind(src: Path, dst: Path):
    _sys_mount(src, dst, None, MS_BIND | MS_REC)


def _move(src: Path, dst: Path):
    _sys_mount(src, dst, None, MS_MOVE)


def _tmpfs(path: Path, mode: str = "755"):
    _sys_mount("tmpfs", path, "tmpfs", 0, f"size=1m,mode={mode}")


def _remount_ro(path: Path):
    _sys_mount(None, path, None, MS_REMOUNT | MS_RDONLY)


def _untraversable_ancestor(path: Path) -> Path | None:
    top = None
    for parent in reversed(path.parents):
        if parent != Path("/") and not os.stat(parent).st_mode & 0o001:
            top = parent
            break
    return top


def _python_paths() -> set[Path]:
    """What the runner's interpreter needs to see: the venv, the base Python and the
    splinelab package (an editable install points into the checkout)."""
    import importlib.util

    paths = {Path(os.path.realpath(x)) for x in (sys.prefix, sys.base_prefix)}
    spec = importlib.util.find_spec("splinelab")
    for loc in (spec.submodule_search_locations or []) if spec else []:
        paths.add(Path(os.path.realpath(loc)))
    # nested paths: keep only the outermost (moving the outer one back brings the inner)
    return {p for p in paths if not any(q != p and q in p.parents for q in paths)}


def set_up_mounts(workdir: Path, hide: list[Path], python_paths: set[Path]):
    """In the new mount namespace: hide, expose Python, empty /tmp (see the module doc)."""
    _sys_mount(None, "/", None, MS_REC | MS_PRIVATE)
    stage = Path("/mnt")
    _tmpfs(stage, "700")
    keep = [workdir]  # moved away and back: it may live under a path that is hidden
    emptied = [*hide, Path("/tmp"), Path("/var/tmp"), Path("/dev/shm")]
    for p in python_paths:
        if (top := _untraversable_ancestor(p)) is not None:
            keep.append(p)
            hide.append(top)
        elif any(p == h or h in p.parents for h in emptied):  # e.g. a checkout under /tmp
            keep.append(p)
    staged = []
    for i, p in enumerate(keep):
        (stage / str(i)).mkdir()
        _bind(p, stage / str(i))
        staged.append((stage / str(i), p))
    hidden = []
    for p in [*hide, Path("/tmp"), Path("/var/tmp"), Path("/dev/shm")]:
        if p.is_dir() and not any(p == h or h in p.parents for h in hidden):
            _tmpfs(p, "755")
            hidden.append(p)
    for src, p in staged:
        p.mkdir(parents=True, exist_ok=True)
        _move(src, p)
    for p in hidden:
        if os.path.ismount(p):  # (one hidden under a later one is gone already)
            _remount_ro(p)


def server_main(argv):
    """The jail server's loop (see the module doc): a request, a fork, the exit status."""
    sock = socket.socket(fileno=int(argv[0]))
    preload, paths = json.loads(argv[1]), json.loads(argv[2])
    sys.path[:0] = paths  # (an isolated interpreter, -I: the course package's own root)
    python_paths = _python_paths()
    # what every runner runs, imported once, after the path is known
    from splinelab_course.grading.sandbox import runner  # noqa: F401
    for name in preload:
        importlib.import_module(name)
    signal.signal(signal.SIGUSR1, signal.SIG_IGN)  # (for the runner: its stack dump)
    while True:
        try:
            msg, fds, _, _ = socket.recv_fds(sock, 1 << 16, 4)
        except OSError:
            os._exit(0)
        if not msg:  # the grader is done (or gone)
            os._exit(0)
        pid = os.fork()
        if pid == 0:
            try:
                sock.close()
                _jail(json.loads(msg), fds, python_paths)
            except BaseException:  # noqa: BLE001 (into the submission's log, then out)
                traceback.print_exc()
            finally:
                os._exit(127)
        for fd in fds:
            os.close(fd)
        sock.send(json.dumps({"pid": pid}).encode())
        _, status = os.waitpid(pid, 0)
        sock.send(json.dumps({"exit": os.waitstatus_to_exitcode(status)}).encode())


def _jail(req: dict, fds: list[int], python_paths: set[Path]):
    workdir, uid, gid, cpu = Path(req["workdir"]), req["uid"], req["gid"], req["cpu"]
    hide = [Path(p) for p in req["hide"]]
    fd, out = fds
    os.setsid()  # its own process group: the grader's SIGKILL reaches all of it
    os.dup2(out, 1)
    os.dup2(out, 2)
    os.close(out)
    isolate = uid >= 0
    libc = _libc
    if isolate:
        if libc.unshare(CLONE_NEWNS | CLONE_NEWNET) != 0:
            sys.exit(f"unshare failed: errno {ctypes.get_errno()}")
        set_up_mounts(workdir, hide, python_paths)
        if libc.unshare(CLONE_NEWPID) != 0:
            sys.exit(f"unshare(CLONE_NEWPID) failed: errno {ctypes.get_errno()}")
    signal.pthread_sigmask(signal.SIG_SETMASK, [])  # nothing blocked, whatever we inherited
    target = {"pid": None}  # the forwarding handlers exist before the child they forward to
    signal.signal(signal.SIGINT, lambda *_: _forward(target["pid"], signal.SIGINT))
    init = os.fork()
    if init == 0:  # PID 1 of the new namespace (or a plain child without isolation)
        target["pid"] = None
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
        if isolate:
            _sys_mount("proc", "/proc", "proc", 0)
        runner = os.fork()
        if runner == 0:
            _become_runner(workdir, uid, gid, fd, cpu)
        target["pid"] = runner
        while True:  # reap everything; leave when the runner is gone
            try:
                pid, status = os.wait()
            except ChildProcessError:
                os._exit(0)
            if pid == runner:
                os._exit(os.waitstatus_to_exitcode(status) & 0xFF)
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)  # (the server gone: so is the jail)
    target["pid"] = init
    while True:
        try:
            _, status = os.waitpid(init, 0)
            break
        except InterruptedError:
            continue
    os._exit(os.waitstatus_to_exitcode(status) & 0xFF)


def _forward(pid, sig):
    if pid is None:
        return
    try:
        os.kill(pid, sig)
    except ProcessLookupError:
        pass


def _become_runner(workdir: Path, uid: int, gid: int, fd: int, cpu: int):
    try:
        for sig in RESET_SIGNALS:  # default dispositions, nothing blocked (see RESET_SIGNALS)
            signal.signal(sig, signal.SIG_DFL)
        signal.pthread_sigmask(signal.SIG_SETMASK, [])
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 5))
        for name, value in LIMITS.items():
            resource.setrlimit(getattr(resource, name), (value, value))
        os.chdir(workdir)
        if uid >= 0:
            os.setgroups([])
            os.setgid(gid)
            os.setuid(uid)
        os.environ.clear()
        os.environ.update(RUNNER_ENV, HOME=str(workdir), MPLCONFIGDIR=str(workdir / ".mpl"))
        from splinelab_course.grading.sandbox import runner  # (the server imported it)

        runner.main(fd, workdir / ".grader" / "job.json")
    finally:
        os._exit(127)


if __name__ == "__main__":
    if sys.argv[1:2] == ["--server"]:
        server_main(sys.argv[2:])
