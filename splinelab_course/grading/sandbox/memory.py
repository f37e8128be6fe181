"""A submission's memory, measured outside it: its limit, its count, and what a memory-measured
call is charged.

Isolated, every process of a jail (the runner, whatever it forks, the shared memory and memfds
it fills) is in a cgroup of the jail's own, below its worker slot's server
(:class:`SlotCgroup`, made by the grader for each jail and joined by it before any student
code runs): at most JAIL_MEMORY bytes of memory and swap together, JAIL_PIDS processes and
threads; beyond that the kernel's OOM killer ends a process of the jail, and the grader flags
``memory limit``. The grader reads the cgroup's count itself (:class:`CgroupMeter`). Without
isolation there is no cgroup: the runner's own /proc status, as the jail's first process reads
it (:class:`ProcMeter`, VmRSS and VmHWM).

A memory-measured call is charged (:func:`call_peak`) its peak over what was charged when it
began, plus the memory the submission held then beyond what it held when its first cell began
(its reference, less what it controls there: its notebook's copy and its parsed job, which
it could free) and HELD_ALLOWANCE: memory held before the call and freed during it is reused
without raising the peak, so no count taken outside can tell it from the call's own. What it
holds is everything charged to its cgroup, page cache and kernel memory included: a solution
that reads files in (dropping them again with posix_fadvise) or queues data in socket buffers
holds memory it can free during the call just as well.
"""

from __future__ import annotations

import os
from pathlib import Path

from ... import cgroups
from ...processes import alive

JAIL_MEMORY = 3 << 30  # bytes: a jail's processes together, shared memory included, no swap
JAIL_PIDS = 64  # processes and threads of a jail (the runner's RLIMIT_NPROC is 48 per user)
# memory a submission may hold between its first cell and a memory-measured call without it
# counting as the call's: honest state (measured: scipy.linalg 19 MB, matplotlib 47 MB, SymPy
# 57 MB, all three with 24 MB of arrays 122 MB). A check's n must make its n x n matrix, even in
# half precision, larger than this plus the check's bound: hermite_spline's 12000 points give
# 288 MB in float16, 576 MB in float32 (a float32 factor of 6000 x 6000, 144 MB, once fitted
# under it and mixed-precision refinement made the solve exact)
HELD_ALLOWANCE = 160 << 20
GROUP = "splinelab-grading"


def call_peak(peak: int, usage: int, held: int, reference: int) -> int:
    """Bytes a memory-measured call is charged: ``peak`` and ``usage`` are the count at most
    during the call and at its start, ``held`` what the submission held at its start,
    ``reference`` what it held when its first cell began."""
    return max(0, peak - usage) + max(0, held - reference - HELD_ALLOWANCE)


class SlotCgroup:
    """A worker slot's cgroup(s) below the grader's own: ``<own>/splinelab-grading/<tag>``."""

    def __init__(self, tag: str):
        bases = cgroups.own_cgroups()
        if not ({"v2"} <= bases.keys() or {"memory", "pids"} <= bases.keys()):
            raise OSError(f"no cgroup memory and pids controllers ({sorted(bases)})")
        self.dirs = cgroups.create(tag, JAIL_MEMORY, None, GROUP, bases, pids=JAIL_PIDS)
        if "v2" in bases and not (self.dirs[0] / "pids.max").exists():
            self.close()
            raise OSError("no pids controller in the cgroup v2 hierarchy")
        self.memory = cgroups.Memory(next(d for d in self.dirs if (d / "memory.stat").exists()))

    def close(self) -> None:
        self.memory.close()
        cgroups.remove([*self.dirs, *(d.parent for d in self.dirs)])

    def __enter__(self) -> SlotCgroup:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def sweep() -> list[Path]:
    """Remove the jail cgroups of graders that have ended (a grader killed mid-run leaves its
    current one behind); a live grader's are left alone. Returns those removed. The owner of
    ``<pid>-<server pid>-<n>`` (a jail's) or ``<name>-<pid>`` (a probe's) is the first pid."""
    gone = []
    for base in cgroups.own_cgroups().values():
        try:
            children = [d for d in (base / GROUP).iterdir() if d.is_dir()]
        except OSError:
            continue
        for d in children:
            owner = next((int(x) for x in d.name.split("-") if x.isdigit()), None)
            if owner is not None and not alive(owner) and not cgroups.remove([d]):
                gone.append(d)
    return gone


def probe() -> str | None:
    """Why a slot cgroup cannot be made or measured here (None if it can: v2 restarts a peak
    from Linux 6.12 on). Sweeps ended graders' cgroups first."""
    try:
        sweep()
        group = SlotCgroup(f"probe-{os.getpid()}")
        try:
            group.memory.reset_peak()
            group.memory.peak()
        finally:
            group.close()
    except (OSError, ValueError) as exc:
        return f"no cgroup for the jails ({exc})"
    return None


class CgroupMeter:
    """The jail cgroup's count (bytes; None where it cannot be read): what is charged to it,
    which is also what it holds: its processes' memory, shared memory, the page cache it read
    in and kernel memory such as socket buffers (all of which it can free during a call)."""

    def __init__(self, memory: cgroups.Memory):
        self.memory = memory

    def held(self) -> int | None:
        return _try(self.memory.usage)

    def reset(self) -> tuple[int, int] | None:
        """Restart the peak: (charged, held) now."""
        def read():
            self.memory.reset_peak()
            usage = self.memory.usage()
            return usage, usage

        return _try(read)

    def peak(self) -> int | None:
        return _try(self.memory.peak)

    def oom_kills(self) -> int:
        return _try(self.memory.oom_kills) or 0


class ProcMeter:
    """The runner's own count, from the jail's first process (:class:`.jail.Control`): its
    resident size stands for both what is charged and what it holds."""

    def __init__(self, control):
        self.control = control

    def held(self) -> int | None:
        return _kb(self.control.ask("rss"))

    def reset(self) -> tuple[int, int] | None:
        rss = _kb(self.control.ask("reset"))
        return None if rss is None else (rss, rss)

    def peak(self) -> int | None:
        return _kb(self.control.ask("peak"))

    def oom_kills(self) -> int:
        return 0


def _kb(kb: int | None) -> int | None:
    return None if kb is None else kb * 1024


def _try(read):
    try:
        return read()
    except (OSError, ValueError):
        return None
