"""The runner's seccomp filter: each refused call fails with EPERM, by its native number and
by another ABI's, and everything else still runs (each check in a child process, since a
filter cannot be removed)."""

from __future__ import annotations

import ctypes
import errno
import os

import child_process
import pytest

from splinelab_course.grading.sandbox import seccomp

if seccomp.available() is not None:
    pytest.skip(seccomp.available(), allow_module_level=True)
NUMBERS = seccomp.ABIS[os.uname().machine][1]


def in_child(task, filtered: bool = True):
    """task()'s result, run in a forked child (with the filter installed first)."""
    return child_process.in_child(task, setup=seccomp.install if filtered else None)


def raw_call(number: int, *args: int):
    libc = ctypes.CDLL(None, use_errno=True)
    libc.syscall.restype = ctypes.c_long
    result = libc.syscall(ctypes.c_long(number), *(ctypes.c_long(a) for a in args))
    return [result, ctypes.get_errno() if result == -1 else 0]


@pytest.mark.parametrize("name", seccomp.REFUSED)
def test_every_refused_call_fails_with_eperm(name):
    # arguments that the call would refuse in another way (EINVAL, EFAULT, ESRCH) if it ran
    assert in_child(lambda: raw_call(NUMBERS[name], -1, 0, 0, 0)) == [-1, errno.EPERM]
    assert in_child(lambda: raw_call(NUMBERS[name], -1, 0, 0, 0), filtered=False)[1] \
        != errno.EPERM


@pytest.mark.skipif(os.uname().machine != "x86_64", reason="x32 numbering is x86-64's")
def test_an_x32_number_is_refused_too():
    assert in_child(lambda: raw_call(NUMBERS["keyctl"] | seccomp.X32_BIT, 0, 0)) \
        == [-1, errno.EPERM]


def test_everything_else_still_runs():
    def work():
        import numpy as np
        os.listdir("/")
        return [os.getpid() > 0, float(np.linalg.solve(np.eye(3) * 2, np.ones(3)).sum())]
    assert in_child(work) == [True, 1.5]


def test_every_jump_of_each_abis_program_leads_to_the_refusal_or_on():
    # (the native ABI is run above; the others' programs are checked by their jumps: each
    # match jumps to the refusal, each miss falls through, the wrong arch is refused)
    for machine in seccomp.ABIS:
        prog = seccomp.program(machine)
        refuse = len(prog) - 1
        assert prog[refuse][3] == seccomp.SECCOMP_RET_ERRNO | errno.EPERM
        assert prog[refuse - 1][3] == seccomp.SECCOMP_RET_ALLOW
        jumps = [(i, jt, jf) for i, (code, jt, jf, _) in enumerate(prog)
                 if code in (seccomp.BPF_JEQ_K, seccomp.BPF_JGE_K)]
        arch, *calls = jumps
        assert (arch[1], arch[0] + 1 + arch[2]) == (0, refuse)
        assert all(i + 1 + jt == refuse and jf == 0 for i, jt, jf in calls)
        assert len(calls) == len(seccomp.REFUSED) + 1      # (+ the x32 range)
