"""splinelab_course/cgroups.py (the local hub's per-user cgroups, the grader's jail cgroups) on
stand-in cgroup trees (no root needed); ``test_student_lab.py::test_kernel_cannot_exceed_the_
memory_limit`` and tests/test_grading_memory.py check the real thing.

The stand-in trees hold the files the kernel would create in a new cgroup directory, so these
tests check which files get which values, for cgroup v1 and v2."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from splinelab_course import cgroups

GIB = 1 << 30


def proc_cgroup(tmp_path: Path, text: str) -> str:
    f = tmp_path / "proc-self-cgroup"
    f.write_text(text)
    return str(f)


def test_own_cgroups_reads_v1_controllers(tmp_path):
    for ctl in ("memory", "cpu"):
        (tmp_path / ctl).mkdir()
    (tmp_path / "pids").mkdir()
    text = "4:memory:/jobs/42\n1:cpu,cpuacct:/\n8:pids:/p\n9:name=systemd:/\n0::/\n"
    got = cgroups.own_cgroups(tmp_path, proc_cgroup(tmp_path, text))
    assert got == {"memory": tmp_path / "memory" / "jobs" / "42", "cpu": tmp_path / "cpu",
                   "pids": tmp_path / "pids" / "p"}


def test_own_cgroups_prefers_v2_with_the_memory_controller(tmp_path):
    (tmp_path / "cgroup.controllers").write_text("cpuset cpu io memory pids\n")
    got = cgroups.own_cgroups(tmp_path, proc_cgroup(tmp_path, "0::/system.slice/hub\n"))
    assert got == {"v2": tmp_path / "system.slice" / "hub"}
    (tmp_path / "cgroup.controllers").write_text("cpu pids\n")  # no memory controller: none
    assert cgroups.own_cgroups(tmp_path, proc_cgroup(tmp_path, "0::/x\n")) == {}


def test_v1_limits_memory_swap_cpu_and_pids(tmp_path):
    bases = {"memory": tmp_path / "memory" / "job", "cpu": tmp_path / "cpu",
             "pids": tmp_path / "pids"}
    user = bases["memory"] / "g" / "anna"
    user.mkdir(parents=True)
    (user / "memory.memsw.limit_in_bytes").write_text("-1\n")  # as the kernel offers it
    dirs = cgroups.create("anna", GIB, 0.5, "g", bases, pids=256)
    assert dirs == [user, tmp_path / "cpu" / "g" / "anna", tmp_path / "pids" / "g" / "anna"]
    assert (dirs[2] / "pids.max").read_text().strip() == "256"
    assert (user / "memory.limit_in_bytes").read_text().strip() == str(GIB)
    assert (user / "memory.memsw.limit_in_bytes").read_text().strip() == str(GIB)
    cpu = dirs[1]
    assert int((cpu / "cpu.cfs_quota_us").read_text()) == 50_000
    assert int((cpu / "cpu.cfs_period_us").read_text()) == 100_000


def test_v2_enables_controllers_and_limits(tmp_path):
    base = tmp_path / "hub.service"
    (base / "g").mkdir(parents=True)
    for p in (base, base / "g"):
        (p / "cgroup.controllers").write_text("cpu io memory pids\n")
    (base / "g" / "anna").mkdir()
    (base / "g" / "anna" / "memory.swap.max").write_text("max\n")
    [d] = cgroups.create("anna", 2 * GIB, 1.0, "g", {"v2": base}, pids=300)
    assert d == base / "g" / "anna"
    wanted = ["+cpu", "+memory", "+pids"]
    assert (base / "cgroup.subtree_control").read_text().split() == wanted
    assert (base / "g" / "cgroup.subtree_control").read_text().split() == wanted
    assert (d / "pids.max").read_text().strip() == "300"
    assert (d / "memory.max").read_text().strip() == str(2 * GIB)
    assert (d / "memory.swap.max").read_text().strip() == "0"
    assert (d / "cpu.max").read_text().strip() == "100000 100000"


def test_no_cgroups_is_an_error_not_silence():
    with pytest.raises(OSError, match="no cgroup"):
        cgroups.create("anna", GIB, 1.0, "g", {})


def test_join_writes_the_pid_and_remove_keeps_groups_in_use(tmp_path):
    used, empty = tmp_path / "g" / "used", tmp_path / "g" / "empty"
    for d in (used, empty):
        d.mkdir(parents=True)
    (used / "cgroup.procs").write_text("")
    cgroups.join([used], pid=1234)
    assert (used / "cgroup.procs").read_text() == "1234"
    cgroups.join([used])
    assert (used / "cgroup.procs").read_text() == str(os.getpid())
    # a directory that cannot be removed (here: not empty; in a real tree: processes in it)
    # is reported, the others go, children before their parent
    left = cgroups.remove([tmp_path / "g", used, empty])
    assert not empty.exists() and set(left) == {used, tmp_path / "g"}


def test_memory_counts_v1(tmp_path):
    (tmp_path / "memory.usage_in_bytes").write_text("5000\n")
    (tmp_path / "memory.max_usage_in_bytes").write_text("9000\n")
    (tmp_path / "memory.stat").write_text("cache 100\nrss 2000\nrss_huge 0\nshmem 300\n")
    (tmp_path / "memory.oom_control").write_text("oom_kill_disable 0\nunder_oom 0\noom_kill 2\n")
    mem = cgroups.Memory(tmp_path)
    assert (mem.usage(), mem.peak(), mem.oom_kills()) == (5000, 9000, 2)
    mem.reset_peak()
    assert (tmp_path / "memory.max_usage_in_bytes").read_text().strip() == "0"


def test_memory_counts_v2_with_a_peak_of_its_own(tmp_path):
    (tmp_path / "memory.current").write_text("5000\n")
    (tmp_path / "memory.peak").write_text("9000\n")
    (tmp_path / "memory.stat").write_text("anon 2000\nfile 100\nshmem 300\n")
    (tmp_path / "memory.events").write_text("low 0\nhigh 0\nmax 4\noom 1\noom_kill 1\n")
    mem = cgroups.Memory(tmp_path)
    assert (mem.usage(), mem.oom_kills()) == (5000, 1)
    with pytest.raises(OSError):  # (v2: the peak of a file descriptor that was reset)
        mem.peak()
    mem.reset_peak()
    assert (tmp_path / "memory.peak").read_text() == "reset\n"
    (tmp_path / "memory.peak").write_text("7000\n")  # (the kernel: the peak since, per fd)
    assert mem.peak() == 7000
    mem.close()
