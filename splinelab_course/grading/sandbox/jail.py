"""Run one submission (or the judge) isolated: an allow-list root, an unprivileged user, limits,
no network; and measure it from outside.

Grader side (:func:`run_job`, as root): makes a fresh directory with the submission's
notebook, the assignment's other files (regular files only) and the job, and has the slot's
:class:`JailServer` start the jail, as the slot's grading user (``splinelab-grader-<slot>``,
created with /usr/sbin/useradd on first use, one per parallel worker so that their process
limits do not meet). Every message of the runner goes through a :class:`.channel.Channel`; the
grader answers the runner's requests for questions one at a time; it enforces the per-cell
timeout from the last step boundary it accepted (SIGINT first, the cell fails and the next one
runs; again every second; SIGKILL after a stack dump if the submission ignores them all) and
the run's total time budget; at each step's end it asks the jail's first process for the disk
used and reads the slot cgroup's OOM kills (``memory limit``); around a memory-measured
question it reads the jail's memory (:mod:`.memory`), and the runner waits until it has. The
runner's stdout and stderr are a pipe the grader drains (:class:`Output`: the last 4000 bytes
kept, ``huge output`` past 16 MiB), never a file of the host's. :func:`run_judge` runs the
judge the same way, killing it when one submission takes too long.

Jail server (``python -I -B jail.py --server FD ...``, root, one per worker slot): a fresh
interpreter, started clean (not forked from the grader), that imports numpy (and the modules
the assignments import), the runner and the judge once and forks one jail per request, so a
submission does not pay for a Python start-up and numpy's import. After each jail it sends
back the exit status and the jail's report (the disk its directory used).

Jail (a child of the server): join the slot's cgroup (:class:`.memory.SlotCgroup`: memory and
process limits for all of the jail's processes), unshare(2) a new mount, network and IPC
namespace and build a root
that holds only an allow-list (:func:`build_root`; the directory is a tmpfs of DISK_QUOTA
bytes), then a PID namespace. The first child is PID 1 there (every process the submission
starts dies with it); it mounts a /proc that only it keeps (an open directory; the runner's
/proc is empty, so the runner cannot restart its own peak-memory count), forks the runner
(:mod:`.runner`), which chroots into the allow-list root and becomes the grading user with
rlimits on CPU time, address space, file size, processes and open files, default signal
dispositions, emptied keyrings, a seccomp filter (:mod:`.seccomp`: no keys, no ptrace) and a
clean environment; PID 1 then reaps, and answers the grader's questions about its disk (and,
without isolation, the runner's memory) on a socket the runner never holds.

Without root (only with ``--no-isolation``) the runner is forked the same way, as the current
user, with the same rlimits and the runner's own audit-hook checks, and nothing else.
"""

from __future__ import annotations

import contextlib
import ctypes
import importlib
import json
import os
import pwd
import queue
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
CODE = HERE.parent.parent  # the splinelab_course package: what the runner and judge run

CLONE_NEWNS, CLONE_NEWNET, CLONE_NEWPID = 0x00020000, 0x40000000, 0x20000000
CLONE_NEWIPC = 0x08000000  # SysV IPC and POSIX message queues die with the jail
PR_SET_PDEATHSIG = 1
# keyctl(2): keys are kept by the kernel per user, in no namespace; the runner cannot make
# any (seccomp), and the grading user's keyrings are emptied as each jail starts
SYS_KEYCTL = {"x86_64": 250, "aarch64": 219}.get(os.uname().machine)
KEYCTL_GET_PERSISTENT, KEYCTL_JOIN_SESSION_KEYRING, KEYCTL_CLEAR = 22, 1, 7
KEY_SPEC_SESSION_KEYRING, KEY_SPEC_USER_KEYRING, KEY_SPEC_USER_SESSION_KEYRING = -3, -4, -5

LIMITS = {  # rlimits of the runner (the cell timeout is enforced separately)
    "RLIMIT_AS": 3 << 30,        # bytes of address space: allocating 20 GB fails
    "RLIMIT_FSIZE": 16 << 20,    # bytes per file it writes (the grader takes as much stdout)
    "RLIMIT_NPROC": 48,          # processes and threads of the slot's user
    "RLIMIT_NOFILE": 256,
    "RLIMIT_CORE": 0,
}
DISK_QUOTA = 64 << 20  # bytes the submission's directory holds at most (a tmpfs of that size)
USER_PREFIX = "splinelab-grader-"
USERADD = "/usr/sbin/useradd"  # (not looked up on PATH: root's PATH may lack /usr/sbin)
INTERRUPT_GRACE = 5  # seconds of repeated SIGINTs after the timeout before the SIGKILL
# signals the jail resets for the runner: an ignored or blocked disposition survives fork and
# exec, so a grader started with SIGINT ignored (a shell's background job, nohup) would hand
# it down and the timeout's interrupt would never reach the submission
RESET_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGQUIT, signal.SIGUSR1)
RUNNER_ENV = {"PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", "MPLBACKEND": "Agg",
              "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
              "PYTHONDONTWRITEBYTECODE": "1"}  # (+ HOME and MPLCONFIGDIR: the submission's)


def isolation_available() -> bool:
    return isolation_missing() is None


def isolation_missing() -> str | None:
    """Why the sandbox cannot run here (None if it can): it needs root, useradd, the
    mount, network, PID and IPC namespaces, keyctl, seccomp filters and a cgroup per slot."""
    if os.geteuid() != 0:
        return "not root"
    if not os.access(USERADD, os.X_OK):
        return f"{USERADD} missing"
    for ns in ("mnt", "net", "pid", "ipc"):
        if not os.path.exists(f"/proc/self/ns/{ns}"):
            return f"no {ns} namespaces"
    if SYS_KEYCTL is None:
        return f"keyctl's number unknown on {os.uname().machine} (keyrings cannot be emptied)"
    from splinelab_course.grading.sandbox import memory, seccomp  # (see _become)

    return seccomp.available() or memory.probe()


def grading_user(slot: int) -> tuple[int, int]:
    """(uid, gid) of the slot's grading user, created (no home, no login) on first use."""
    name = f"{USER_PREFIX}{slot}"
    try:
        pw = pwd.getpwnam(name)
    except KeyError:
        subprocess.run([USERADD, "--system", "--user-group", "--no-create-home",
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
        self.jails = 0  # (isolated jails started: each gets a cgroup of its own)

    def jail_cgroup(self):
        """A new :class:`.memory.SlotCgroup` for the next jail to join: a context manager that
        removes it when the run ends, however it ends (raises OSError where it cannot be made:
        no jail runs isolated without it). A fresh one each time: page cache a submission
        brought in stays charged to its own cgroup, so the next one cannot drop it to make
        room in a memory-measured call."""
        from .memory import SlotCgroup  # (the grader's side: see run_job)

        self.jails += 1
        return SlotCgroup(f"{os.getpid()}-{self.proc.pid}-{self.jails}")

    def start(self, request: dict, fds: list[int]) -> int:
        """Fork a jail for ``request`` (its pipes, its stdout and its control socket are
        ``fds``): its pid."""
        socket.send_fds(self.sock, [json.dumps(request).encode()], fds)
        return json.loads(self._recv())["pid"]

    def wait(self, timeout: float | None) -> dict | None:
        """{"exit": the jail's exit status, "report": what it measured}, or None if it still
        runs after ``timeout`` seconds."""
        self.sock.settimeout(timeout)
        try:
            return json.loads(self._recv())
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


class Control:
    """The grader's end of the control socket to the jail's first process (PID 1 of its
    namespace, started before any student code and never running any): it reads the disk
    used and the runner's memory from the kernel (/proc/PID/status), which the runner cannot
    see."""

    def __init__(self, sock: socket.socket):
        self.sock = sock
        sock.settimeout(5)

    def ask(self, what: str) -> int | None:
        try:
            self.sock.send(what.encode())
            return int(json.loads(self.sock.recv(256))["kb"])
        except (OSError, ValueError, KeyError, TypeError):
            return None


def run_job(job: dict, questions: list[list[dict]], files: dict[str, Path], workdir: Path,
            slot: int, timeout: float, budget: float, isolate: bool,
            server: JailServer, allowance=None) -> dict:
    """Run the steps of one submission; return {"events": [...], "status": ..., "stdout": ...}.

    ``questions`` are each step's questions, sent one by one as the runner asks for them (see
    :mod:`.runner`). ``files`` maps names in the submission's directory to regular files copied
    there (its notebook, the assignment's data files). ``workdir`` must not exist yet. Every
    message is checked by a :class:`.channel.Channel`; the per-step timeout runs from
    the last accepted step boundary, and ``budget`` seconds bound the whole run.
    """
    # (the grader's side; the server runs this file as a script)
    from .channel import Channel
    from .memory import CgroupMeter, ProcMeter, call_peak

    workdir.mkdir(parents=True)
    grader = workdir / ".grader"
    grader.mkdir()
    job_text = json.dumps(job)
    (grader / "job.json").write_text(job_text)
    for name, src in files.items():
        shutil.copyfile(src, workdir / name, follow_symlinks=False)
    uid = gid = -1
    if isolate:
        uid, gid = grading_user(slot)
    with server.jail_cgroup() if isolate else contextlib.nullcontext() as cgroup:
        ev_r, ev_w = os.pipe()
        q_r, q_w = os.pipe()
        out_r, out_w = os.pipe()  # (its stdout: no file of the host's it could fallocate)
        ctl, ctl_jail = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        pid = server.start({"role": "runner", "workdir": str(workdir), "uid": uid, "gid": gid,
                            "cpu": int(budget) + 5, "quota": DISK_QUOTA,
                            "forbidden": job.get("forbidden", []),
                            "cgroups": [str(d) for d in cgroup.dirs] if cgroup else []},
                           [ev_w, q_r, out_w, ctl_jail.fileno()])
        for fd in (ev_w, q_r, out_w):
            os.close(fd)
        ctl_jail.close()
        control = Control(ctl)
        meter = CgroupMeter(cgroup.memory) if cgroup else ProcMeter(control)
        channel = Channel([len(q) for q in questions], allowance)
        # what the submission itself controls in the memory its reference counts, and could
        # free later to make room: its files' copies in the jail's tmpfs (its notebook) and its
        # job as the runner holds it parsed (its cells' code, 4 bytes a character at most)
        own_bytes = sum(os.path.getsize(src) for src in files.values()) + 4 * len(job_text)
        lock = threading.Lock()
        state = {"began": time.monotonic(), "baseline": None, "out_full": False,
                 "disk_full": False, "ooms": meter.oom_kills(), "oom": False}  # (+ "reference")
        output = Output(out_r, LIMITS["RLIMIT_FSIZE"])

        to_send: queue.SimpleQueue[bytes | None] = queue.SimpleQueue()

        def send(data: bytes):
            """Queue ``data`` for the runner's question pipe: written by a thread of its own, so
            a runner that stops reading blocks that thread only, never the reader or the clock
            (the pipe's buffer is the runner's to shrink)."""
            to_send.put(data)

        def writer():
            try:
                while (data := to_send.get()) is not None:
                    while data:
                        data = data[os.write(q_w, data):]
            except OSError:  # (the runner is gone)
                pass

        def serve(ev):
            """The grader's part of an accepted message: the reference memory (then the go-ahead)
            at the run's first step, the next question, the memory of a measured call (then the
            go-ahead); at a step's end, its disk, output and memory (so that a limit is flagged on
            the step that hit it)."""
            if ev["event"] in ("begin", "end"):
                state["began"] = time.monotonic()
            if ev["event"] == "begin" and "reference" not in state:
                held = meter.held()  # (less what the submission could free: see own_bytes)
                state["reference"] = None if held is None else max(0, held - own_bytes)
                send(b"\n")
            elif ev["event"] == "end":
                limits()
            elif ev["event"] == "ask":
                q = questions[ev["step"]][ev["q"]]
                if q.get("trace_memory"):
                    state["baseline"] = meter.reset()
                send((json.dumps(q) + "\n").encode())
            elif ev["event"] == "answer":
                q = questions[ev["step"]][ev["q"]]
                if q.get("trace_memory"):  # the call's peak, from the kernel's count
                    peak, base, ref = meter.peak(), state["baseline"], state.get("reference")
                    if peak is None or base is None or ref is None:
                        ev["answer"] = {"missing": "its memory could not be measured"}
                    elif "value" in ev["answer"]:
                        ev["answer"]["peak"] = call_peak(peak, *base, ref)
                    send(b"\n")  # (the runner waits: its peak is read before it goes on)

        def limits():
            if isolate and not state["disk_full"] and \
                    (control.ask("disk") or 0) * 1024 >= DISK_QUOTA - (1 << 20):
                state["disk_full"] = True
                channel.flag_here("disk limit (its directory filled the quota)")
            if output.full and not state["out_full"]:
                state["out_full"] = True
                channel.flag_here("huge output")
            if not state["oom"] and meter.oom_kills() > state["ooms"]:
                state["oom"] = True
                channel.flag_here("memory limit")

        def reader():
            while True:
                try:
                    data = os.read(ev_r, 1 << 16)
                except OSError:
                    data = b""
                if not data:
                    break
                with lock:
                    channel.feed(data, serve)
            os.close(ev_r)

        t = threading.Thread(target=reader, daemon=True)
        t.start()
        w = threading.Thread(target=writer, daemon=True)
        w.start()
        output.start()
        status, interrupted, killed_step = "ok", None, None
        start = time.monotonic()
        while (exit_msg := server.wait(0.05)) is None:
            with lock:
                began, step = state["began"], channel.step if channel.step is not None \
                    else channel.last
            now = time.monotonic()
            if not channel.done and now - began > timeout:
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
            if now - start > budget and status == "ok":
                status, killed_step = "killed: time budget", None
                with lock:
                    channel.flag_here("time budget (the submission's total time ran out)")
                _signal(pid, signal.SIGKILL, group=True)
        t.join(5)
        output.join(5)
        to_send.put(None)
        w.join(5)  # (the jail is gone: a blocked write has failed)
        os.close(q_w)
        ctl.close()
        report = exit_msg.get("report") or {}
        with lock:  # (a limit hit in the step the run ended in)
            if isolate and report.get("disk_used", 0) >= DISK_QUOTA - (1 << 20) and \
                    not state["disk_full"]:
                channel.flag_here("disk limit (its directory filled the quota)")
            if not state["oom"] and meter.oom_kills() > state["ooms"]:
                channel.flag_here("memory limit")
            if status == "ok" and not channel.done:
                status = f"ended early (exit status {exit_msg['exit']})"
            events = list(channel.events)
        return {"events": events, "status": status, "stdout": output.tail(),
                "killed_step": killed_step,
                "output_limit_hit": output.full and not state["out_full"],
                "elapsed": time.monotonic() - start, "forged": channel.forged}


class Output(threading.Thread):
    """Drains a jail's stdout and stderr (a pipe): keeps the last TAIL bytes; past ``limit``
    bytes it is ``full`` and closes the pipe (the jail's further writes fail, as a file's would
    at its size limit)."""

    TAIL = 4000

    def __init__(self, fd: int, limit: int):
        super().__init__(daemon=True)
        self.fd, self.limit, self.size, self.kept = fd, limit, 0, bytearray()

    @property
    def full(self) -> bool:
        return self.size >= self.limit

    def run(self):
        try:
            while not self.full and (data := os.read(self.fd, 1 << 16)):
                self.size += len(data)
                self.kept = (self.kept + data)[-self.TAIL:]
        finally:
            os.close(self.fd)

    def tail(self) -> str:
        return bytes(self.kept).decode(errors="replace")


MAX_VERDICT = 4 << 20  # bytes of one verdict line of the judge


def run_judge(folder: Path, slot: int, timeout: float, isolate: bool, server: JailServer,
              quota: int) -> dict:
    """Run the judge (:func:`..judge.jailed`) on ``folder``/.grader in a jail as the slot's
    grading user; return the verdicts it finished, by key. It is killed when one submission
    takes longer than ``timeout`` seconds (or it dies): the caller sees which are missing."""
    uid = gid = -1
    if isolate:
        uid, gid = grading_user(slot)
    ev_r, ev_w = os.pipe()
    q_r, q_w = os.pipe()
    ctl, ctl_jail = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
    with open(folder.parent / f"{folder.name}.out", "wb") as out:
        pid = server.start({"role": "judge", "workdir": str(folder), "uid": uid, "gid": gid,
                            "cpu": int(timeout) * 50 + 30, "quota": quota},
                           [ev_w, q_r, out.fileno(), ctl_jail.fileno()])
    for fd in (ev_w, q_r):
        os.close(fd)
    ctl_jail.close()
    verdicts, lock, last = {}, threading.Lock(), [time.monotonic()]

    def reader():
        line = bytearray()
        while data := os.read(ev_r, 1 << 16):
            line += data
            while (nl := line.find(b"\n")) >= 0:
                raw, line = bytes(line[:nl]), line[nl + 1:]
                try:
                    msg = json.loads(raw)
                    with lock:
                        verdicts[str(msg["key"])] = dict(msg["verdict"])
                        last[0] = time.monotonic()
                except (ValueError, KeyError, TypeError):
                    pass
            if len(line) > MAX_VERDICT:
                break
        os.close(ev_r)

    t = threading.Thread(target=reader, daemon=True)
    t.start()
    while server.wait(0.05) is None:
        with lock:
            idle = time.monotonic() - last[0]
        if idle > timeout:
            _signal(pid, signal.SIGKILL, group=True)
    t.join(5)
    for x in (q_w,):
        os.close(x)
    ctl.close()
    return verdicts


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


def _tmpfs(path: Path, mode: str = "755", size: int = 1 << 20):
    _sys_mount("tmpfs", path, "tmpfs", 0, f"size={size},mode={mode}")


def _remount_ro(path: Path):
    _sys_mount(None, path, None, MS_REMOUNT | MS_BIND | MS_RDONLY)


def _python_paths() -> set[Path]:
    """What the runner's interpreter needs to see: the venv, the base Python, the splinelab
    package (an editable install points into the checkout) and the sandbox's own code."""
    import importlib.util

    prefixes = (sys.prefix, sys.base_prefix)  # (as the interpreter names them: a venv behind
    paths = {Path(os.path.realpath(x)) for x in prefixes} | {CODE}  # a symlink, and its target)
    paths |= {Path(os.path.abspath(x)) for x in prefixes}
    spec = importlib.util.find_spec("splinelab")
    for loc in (spec.submodule_search_locations or []) if spec else []:
        paths.add(Path(os.path.realpath(loc)))
    # nested paths: keep only the outermost
    return {p for p in paths if not any(q != p and q in p.parents for q in paths)}


SYSTEM = ("/usr", "/bin", "/lib", "/lib64", "/lib32", "/sbin", "/etc")
DEVICES = ("null", "zero", "urandom", "random")
JAIL_ROOT = Path("/mnt")  # (a private mount namespace: the host's /mnt is untouched)


def build_root(workdir: Path, python_paths: set[Path], uid: int, gid: int, quota: int,
               cover: list[str] = ()) -> Path:
    """In the new mount namespace: a root that holds only the allow-list (the system's
    programs and libraries, the Python installation, splinelab, the sandbox's code; all
    read-only), a few devices, and the submission's directory as a fresh tmpfs of ``quota``
    bytes with the submission's files copied in. Everything else (other courses, the
    instructor's files, /tmp, /run) does not exist there. The files in ``cover`` (the
    forbidden code's: :func:`.runner.sources_of`) are there but empty. Returns the new
    root."""
    _sys_mount(None, "/", None, MS_REC | MS_PRIVATE)
    root = JAIL_ROOT
    _tmpfs(root, "755", 4 << 20)
    for name in SYSTEM:
        p = Path(name)
        if p.is_symlink():
            (root / name[1:]).symlink_to(os.readlink(p))
        elif p.is_dir():
            _allow(p, root)
    if Path("/usr/local").is_dir() and not any(
            Path("/usr/local") in q.parents or q == Path("/usr/local") for q in python_paths):
        _tmpfs(root / "usr/local", "755", 4096)  # (a hub's or an instructor's install)
        _remount_ro(root / "usr/local")
    for p in sorted(python_paths, key=lambda q: len(q.parts)):
        if not any(p == Path(x) or Path(x) in p.parents for x in SYSTEM) or \
                Path("/usr/local") in p.parents:
            _allow(p, root)
    if cover:
        empty = root / "dev" / "empty"          # (an empty regular file, mounted over each)
        empty.parent.mkdir()
        empty.touch(0o444)
        for f in cover:
            target = root / f.lstrip("/")
            if target.is_file():
                _sys_mount(empty, target, None, MS_BIND)
                _remount_ro(target)
    (root / "dev").mkdir(exist_ok=True)
    for name in DEVICES:
        (root / "dev" / name).touch()
        _sys_mount(f"/dev/{name}", root / "dev" / name, None, MS_BIND)
    for name in ("tmp", "proc"):
        (root / name).mkdir(exist_ok=True)
    inside = root / str(workdir).lstrip("/")
    inside.mkdir(parents=True, exist_ok=True)
    _tmpfs(inside, "700", quota)
    for p in workdir.iterdir():
        if p.is_dir():
            shutil.copytree(p, inside / p.name)
        else:
            shutil.copyfile(p, inside / p.name, follow_symlinks=False)
    for p in inside.rglob("*"):
        if ".grader" not in p.relative_to(inside).parts[:1]:
            os.chown(p, uid, gid)
    os.chown(inside, uid, gid)
    return root


def _allow(p: Path, root: Path):
    target = root / str(p).lstrip("/")
    target.mkdir(parents=True, exist_ok=True)
    _sys_mount(p, target, None, MS_BIND | MS_REC)
    _remount_ro(target)


def server_main(argv):
    """The jail server's loop (see the module doc): a request, a fork, the exit status and
    the jail's report."""
    sock = socket.socket(fileno=int(argv[0]))
    preload, paths = json.loads(argv[1]), json.loads(argv[2])
    sys.path[:0] = paths  # (an isolated interpreter, -I: the course package's own root)
    python_paths = _python_paths()
    # what every runner and judge runs, imported once, after the path is known
    from splinelab_course.grading import judge  # noqa: F401
    from splinelab_course.grading.sandbox import runner, seccomp  # noqa: F401
    for name in preload:
        importlib.import_module(name)
    seccomp.available()  # (tried once, here: every jail inherits the answer)
    parent = os.getppid()

    def watch_grader():  # the grader gone (even killed): so is the server, and its jail with it
        while os.getppid() == parent:
            time.sleep(1)
        os._exit(0)

    threading.Thread(target=watch_grader, daemon=True).start()
    signal.signal(signal.SIGUSR1, signal.SIG_IGN)  # (for the runner: its stack dump)
    while True:
        try:
            msg, fds, _, _ = socket.recv_fds(sock, 1 << 16, 4)
        except OSError:
            os._exit(0)
        if not msg:  # the grader is done (or gone)
            os._exit(0)
        rep_r, rep_w = os.pipe()
        pid = os.fork()
        if pid == 0:
            try:
                sock.close()
                os.close(rep_r)
                _jail(json.loads(msg), fds, rep_w, python_paths)
            except BaseException:  # noqa: BLE001 (into the submission's log, then out)
                traceback.print_exc()
            finally:
                os._exit(127)
        for fd in (*fds, rep_w):
            os.close(fd)
        sock.send(json.dumps({"pid": pid}).encode())
        _, status = os.waitpid(pid, 0)
        with os.fdopen(rep_r, "rb") as f:
            raw = f.read(4096)
        try:
            report = json.loads(raw) if raw else {}
        except ValueError:
            report = {}
        sock.send(json.dumps({"exit": os.waitstatus_to_exitcode(status),
                              "report": report}).encode())


def _jail(req: dict, fds: list[int], rep_w: int, python_paths: set[Path]):
    """The jail (the server's child, root): namespaces and the allow-list root, then PID 1
    of the new PID namespace, which forks the runner (or the judge) and answers the grader's
    memory questions about it; in the end, the report (disk used) to the server."""
    workdir, uid, gid, cpu = Path(req["workdir"]), req["uid"], req["gid"], req["cpu"]
    fd, qfd, out, ctl = fds
    os.setsid()  # its own process group: the grader's SIGKILL reaches all of it
    os.dup2(out, 1)
    os.dup2(out, 2)
    os.close(out)
    if req.get("cgroups"):  # first: every process of the jail is in its slot's cgroup
        from splinelab_course import cgroups  # (see _become)

        cgroups.join([Path(d) for d in req["cgroups"]])
    isolate = uid >= 0
    libc = _libc
    root, inside = None, workdir
    if isolate:
        if libc.unshare(CLONE_NEWNS | CLONE_NEWNET | CLONE_NEWIPC) != 0:
            sys.exit(f"unshare failed: errno {ctypes.get_errno()}")
        from splinelab_course.grading.sandbox.runner import sources_of  # (see _become)

        root = build_root(workdir, python_paths, uid, gid, req["quota"],
                          sources_of(req.get("forbidden", [])))
        inside = root / str(workdir).lstrip("/")
        if libc.unshare(CLONE_NEWPID) != 0:
            sys.exit(f"unshare(CLONE_NEWPID) failed: errno {ctypes.get_errno()}")
    signal.pthread_sigmask(signal.SIG_SETMASK, [])  # nothing blocked, whatever we inherited
    target = {"pid": None}  # the forwarding handlers exist before the child they forward to
    signal.signal(signal.SIGINT, lambda *_: _forward(target["pid"], signal.SIGINT))
    init = os.fork()
    if init == 0:  # PID 1 of the new namespace (or a plain child without isolation)
        target["pid"] = None
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
        os.close(rep_w)
        proc = "/proc"
        if isolate:  # a /proc for PID 1 only: the runner's /proc is an empty directory
            _sys_mount("proc", root / "proc", "proc", 0)
            proc = os.open(root / "proc", os.O_RDONLY | os.O_DIRECTORY)
            _tmpfs(root / "proc", "555", 4096)
        else:
            proc = os.open("/proc", os.O_RDONLY | os.O_DIRECTORY)
        runner = os.fork()
        if runner == 0:
            os.close(proc)
            os.close(ctl)
            _become(req.get("role", "runner"), workdir, root, uid, gid, fd, qfd, cpu)
        os.close(fd)
        os.close(qfd)
        target["pid"] = runner
        _init_loop(runner, ctl, proc, inside)
    for x in (fd, qfd, ctl):
        os.close(x)
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)  # (the server gone: so is the jail)
    target["pid"] = init
    while True:
        try:
            _, status = os.waitpid(init, 0)
            break
        except InterruptedError:
            continue
    report = {}
    if isolate:
        st = os.statvfs(inside)
        report["disk_used"] = (st.f_blocks - st.f_bfree) * st.f_frsize
    os.write(rep_w, json.dumps(report).encode())
    os._exit(os.waitstatus_to_exitcode(status) & 0xFF)


def _init_loop(runner: int, ctl: int, proc: int, disk: Path):
    """Reap every process; answer the grader's ``rss`` (the runner's resident size),
    ``reset`` (its peak memory restarts from its current size: that size), ``peak`` (its peak
    since) and ``disk`` (what its directory holds), in kB; leave with the runner's exit
    status once it is gone."""
    import select

    sock = socket.socket(fileno=ctl)
    wake_r, wake_w = os.pipe()  # (SIGCHLD wakes the select: a runner's end is seen at once)
    os.set_blocking(wake_w, False)
    signal.set_wakeup_fd(wake_w)
    signal.signal(signal.SIGCHLD, lambda *_: None)
    listening = [sock, wake_r]
    while True:
        try:
            ready, _, _ = select.select(listening, [], [], 1.0)
        except InterruptedError:
            ready = []
        if wake_r in ready:
            os.read(wake_r, 512)
        if sock in ready:
            try:
                what = sock.recv(64)
            except OSError:
                what = b""
            if not what:  # the grader is gone: only reaping is left
                listening = [wake_r]
            else:
                kb = None
                if what == b"disk":
                    st = os.statvfs(disk)
                    kb = (st.f_blocks - st.f_bfree) * st.f_frsize // 1024
                elif what in (b"rss", b"reset", b"peak"):
                    kb = _memory(proc, runner, what)
                try:
                    sock.send(json.dumps({"kb": kb}).encode())
                except OSError:
                    pass
        while True:
            try:
                pid, status = os.waitpid(-1, os.WNOHANG)
            except ChildProcessError:
                os._exit(0)
            if pid == 0:
                break
            if pid == runner:
                os._exit(os.waitstatus_to_exitcode(status) & 0xFF)


def _memory(proc: int, pid: int, what: bytes) -> int | None:
    """The process's resident size (``reset``: after restarting its peak) or its ``peak``, in
    kB, from /proc/PID (clear_refs 5 restarts the peak)."""
    try:
        if what == b"reset":
            fd = os.open(f"{pid}/clear_refs", os.O_WRONLY, dir_fd=proc)
            os.write(fd, b"5")
            os.close(fd)
        fd = os.open(f"{pid}/status", os.O_RDONLY, dir_fd=proc)
        text = os.read(fd, 1 << 14).decode()
        os.close(fd)
    except OSError:
        return None
    key = "VmHWM:" if what == b"peak" else "VmRSS:"
    for line in text.splitlines():
        if line.startswith(key):
            return int(line.split()[1])
    return None


def _keyctl(*args: int) -> int:
    return _libc.syscall(ctypes.c_long(SYS_KEYCTL), *(ctypes.c_long(a) for a in args))


def _empty_keyrings():
    """The calling user's keyrings emptied (user, user-session, persistent), in a new session
    keyring of its own; run as the grading user (the kernel lets a user clear only its own)."""
    _keyctl(KEYCTL_JOIN_SESSION_KEYRING, 0)
    persistent = _keyctl(KEYCTL_GET_PERSISTENT, -1, KEY_SPEC_SESSION_KEYRING)
    for ring in (KEY_SPEC_USER_KEYRING, KEY_SPEC_USER_SESSION_KEYRING, persistent):
        if ring != -1:
            _keyctl(KEYCTL_CLEAR, ring)


def _forward(pid, sig):
    if pid is None:
        return
    try:
        os.kill(pid, sig)
    except ProcessLookupError:
        pass


def _become(role: str, workdir: Path, root: Path | None, uid: int, gid: int, fd: int,
            qfd: int, cpu: int):
    """The runner (or the judge): into the allow-list root, limits, the grading user, a clean
    environment; then run."""
    try:
        for sig in RESET_SIGNALS:  # default dispositions, nothing blocked (see RESET_SIGNALS)
            signal.signal(sig, signal.SIG_DFL)
        signal.pthread_sigmask(signal.SIG_SETMASK, [])
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 5))
        for name, value in LIMITS.items():
            resource.setrlimit(getattr(resource, name), (value, value))
        if root is not None:
            os.chroot(root)
        os.chdir(workdir)
        if uid >= 0:
            os.setgroups([])
            os.setgid(gid)
            os.setuid(uid)
            _empty_keyrings()
        # (imported here, like the runner: the server runs this file as a script, and the
        # package is importable once server_main has set the path)
        from splinelab_course.grading.sandbox import seccomp

        if uid >= 0 or seccomp.available() is None:
            seccomp.install()
        os.environ.clear()
        os.environ.update(RUNNER_ENV, HOME=str(workdir), MPLCONFIGDIR=str(workdir / ".mpl"))
        if role == "judge":
            from splinelab_course.grading import judge

            judge.jailed(fd, workdir / ".grader")
        else:
            from splinelab_course.grading.sandbox import runner

            runner.main(fd, qfd, workdir / ".grader" / "job.json")
    finally:
        os._exit(127)


if __name__ == "__main__":
    if sys.argv[1:2] == ["--server"]:
        server_main(sys.argv[2:])
