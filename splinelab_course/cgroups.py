"""Linux cgroups (v1 and v2): make one below this process's own, join it, read its memory,
remove it. Two users: the local hub's per-user limits and the grader's per-slot jail cgroup.

The hub: JupyterHub's ``Spawner.mem_limit`` and ``Spawner.cpu_limit`` are enforced only by
spawners that own a container or a cgroup (KubeSpawner, DockerSpawner, SystemdSpawner);
LocalProcessSpawner just passes them to the server as ``MEM_LIMIT``/``CPU_LIMIT``. The hub's
spawner (deploy/one-machine/jupyterhub_config.py) enforces them with this module: before it
starts a user's server it makes the cgroup ``<hub's own cgroup>/<group>/<user>`` with

- cgroup v2 (the unified hierarchy, where it has the memory controller): ``memory.max`` = the
  limit, ``memory.swap.max`` = 0, ``cpu.max`` = "quota period" with quota = cpu_limit · period,
  ``pids.max`` = the process limit;
- cgroup v1: ``memory.limit_in_bytes`` (and ``memory.memsw.limit_in_bytes``, so swap does not
  stretch it), ``cpu.cfs_quota_us`` / ``cpu.cfs_period_us`` and the pids hierarchy's
  ``pids.max``;

and the server's process joins it between fork and exec (:func:`join`), so the server and every
kernel it starts share one budget: a kernel that allocates beyond it is killed by the kernel's
OOM killer, and the server restarts it; a fork bomb stops at ``pids.max`` (processes and
threads together: fork fails with EAGAIN) instead of exhausting the machine's pids. Nested
below the hub's own cgroup, the limits of whatever runs the hub (a systemd unit, a container)
still hold above them. The grader (grading/sandbox/memory.py) does the same per worker slot
and measures a submission with :class:`Memory`.

Not per process: RLIMIT_AS (address space) would be per process, so a student with three
kernels could use three times the limit, and a kernel's mapped-but-unused virtual memory
(OpenBLAS buffers, thread stacks) counts against it.
"""

from __future__ import annotations

import os
from pathlib import Path

CGROUP_ROOT = Path("/sys/fs/cgroup")
CFS_PERIOD_US = 100_000


def own_cgroups(root: Path = CGROUP_ROOT, proc_cgroup: str = "/proc/self/cgroup"
                ) -> dict[str, Path]:
    """Where this process sits, per controller: {"v2": dir} on a unified hierarchy with the
    memory controller, else {"memory": dir, "cpu": dir} for the v1 controllers that are
    mounted (and "pids" where that one is); {} when neither can be used."""
    lines = [ln.split(":", 2) for ln in Path(proc_cgroup).read_text().splitlines() if ln]
    unified = next((path for hid, ctl, path in lines if hid == "0" and ctl == ""), None)
    if unified is not None and "memory" in _read(root / "cgroup.controllers").split():
        return {"v2": root / unified.lstrip("/")}
    out = {}
    for _, ctl, path in lines:
        for name in ctl.split(","):
            if name in ("memory", "cpu", "pids") and (root / name).is_dir():
                out[name] = root / name / path.lstrip("/")
    return out


def _read(path: Path) -> str:
    try:
        return path.read_text()
    except OSError:
        return ""


def _write(path: Path, value) -> None:
    path.write_text(f"{value}\n")


def create(user: str, mem_bytes: int | None, cpu: float | None, group: str,
           bases: dict[str, Path] | None = None, pids: int | None = None) -> list[Path]:
    """Make (or reuse) the user's cgroup(s) below ``bases`` (default: this process's own) with
    the limits; return the directories (write a pid into their ``cgroup.procs`` to join).
    Raises OSError where cgroups cannot be made (no permission, no controller)."""
    bases = own_cgroups() if bases is None else bases
    if not bases:
        raise OSError("no cgroup v2 memory controller and no cgroup v1 memory hierarchy")
    made = []
    if "v2" in bases:
        parent = bases["v2"] / group
        parent.mkdir(exist_ok=True)
        for p in (bases["v2"], parent):  # let the children have these controllers
            wanted = {"memory", "cpu", "pids"} & set(_read(p / "cgroup.controllers").split())
            _write(p / "cgroup.subtree_control", " ".join(f"+{c}" for c in sorted(wanted)))
        d = parent / user
        d.mkdir(exist_ok=True)
        if mem_bytes:
            _write(d / "memory.max", int(mem_bytes))
            if (d / "memory.swap.max").exists():
                _write(d / "memory.swap.max", 0)
        if cpu:
            _write(d / "cpu.max", f"{int(cpu * CFS_PERIOD_US)} {CFS_PERIOD_US}")
        if pids:
            _write(d / "pids.max", int(pids))
        return [d]
    if "memory" in bases:
        d = bases["memory"] / group / user
        d.mkdir(parents=True, exist_ok=True)
        if mem_bytes:
            if (d / "memory.memsw.limit_in_bytes").exists():
                # memsw >= memory at all times: lift memsw first, then set both
                _write(d / "memory.memsw.limit_in_bytes", -1)
            _write(d / "memory.limit_in_bytes", int(mem_bytes))
            if (d / "memory.memsw.limit_in_bytes").exists():
                _write(d / "memory.memsw.limit_in_bytes", int(mem_bytes))
        made.append(d)
    if "cpu" in bases and cpu:
        d = bases["cpu"] / group / user
        d.mkdir(parents=True, exist_ok=True)
        _write(d / "cpu.cfs_period_us", CFS_PERIOD_US)
        _write(d / "cpu.cfs_quota_us", int(cpu * CFS_PERIOD_US))
        made.append(d)
    if "pids" in bases and pids:
        d = bases["pids"] / group / user
        d.mkdir(parents=True, exist_ok=True)
        _write(d / "pids.max", int(pids))
        made.append(d)
    return made


def join(dirs: list[Path], pid: int | None = None) -> None:
    """Move a process (default: this one) into the cgroups; safe between fork and exec."""
    data = str(pid or os.getpid()).encode()
    for d in dirs:
        fd = os.open(str(d / "cgroup.procs"), os.O_WRONLY | os.O_TRUNC)  # (as `echo pid >`)
        try:
            os.write(fd, data)
        finally:
            os.close(fd)


def remove(dirs: list[Path]) -> list[Path]:
    """Remove cgroups that no process uses any more (children first); return those left."""
    left = []
    for d in sorted(map(Path, dirs), key=lambda p: len(p.parts), reverse=True):
        try:
            d.rmdir()
        except FileNotFoundError:
            pass
        except OSError:
            left.append(d)
    return left


class Memory:
    """The memory of one cgroup's processes together (``d``: its memory directory, v1 or v2),
    as the kernel charges it: anonymous memory, shared memory (memfd, tmpfs, SysV) and page
    cache, whichever process holds it."""

    def __init__(self, d: Path):
        self.dir, self.v2 = Path(d), (Path(d) / "memory.current").exists()
        self.peak_fd: int | None = None

    def usage(self) -> int:
        """Bytes charged now."""
        return int(_read(self.dir / ("memory.current" if self.v2 else "memory.usage_in_bytes")))

    def reset_peak(self) -> None:
        """Restart the peak from the current usage (v2: for this object's own file descriptor
        of memory.peak, Linux 6.12 and later)."""
        if not self.v2:
            _write(self.dir / "memory.max_usage_in_bytes", 0)
            return
        self.close()
        self.peak_fd = os.open(self.dir / "memory.peak", os.O_RDWR)
        os.write(self.peak_fd, b"reset\n")

    def peak(self) -> int:
        """Bytes charged at most since :meth:`reset_peak`."""
        if not self.v2:
            return int(_read(self.dir / "memory.max_usage_in_bytes"))
        if self.peak_fd is None:
            raise OSError("memory.peak was not reset")
        return int(os.pread(self.peak_fd, 64, 0))

    def oom_kills(self) -> int:
        """Processes the kernel's OOM killer has killed in the cgroup so far."""
        text = _read(self.dir / ("memory.events" if self.v2 else "memory.oom_control"))
        return next((int(v) for k, v in (ln.split() for ln in text.splitlines() if ln)
                     if k == "oom_kill"), 0)

    def close(self) -> None:
        if self.peak_fd is not None:
            os.close(self.peak_fd)
            self.peak_fd = None
