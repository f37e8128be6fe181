"""A seccomp filter that refuses the system calls a submission has no use for and that reach
past the jail's namespaces (standard library only: it is installed in the runner).

The kernel keeps keys per user, in no namespace (keyctl(2), add_key(2), request_key(2)): a
submission could leave a key for the next submission of its slot, or one that outlives the
batch. The rest reach into other processes or widen the kernel surface the jail exposes:
ptrace(2) and process_vm_readv/writev(2), perf_event_open(2), bpf(2), userfaultfd(2) and
io_uring_setup(2). Each fails with EPERM. A system call of another ABI (the i386 ``int
0x80`` or x32 calls on x86-64, whose numbers differ) fails the same way, so the list cannot
be bypassed by numbering.

The filter is a classic BPF program (Linux's Documentation/userspace-api/seccomp_filter.rst):
check the architecture, load the call's number, compare it with each refused one.
"""

from __future__ import annotations

import ctypes
import errno
import functools
import os
import struct

PR_SET_NO_NEW_PRIVS, PR_SET_SECCOMP, SECCOMP_MODE_FILTER = 38, 22, 2
SECCOMP_RET_ALLOW, SECCOMP_RET_ERRNO = 0x7FFF0000, 0x00050000
BPF_LD_W_ABS, BPF_JEQ_K, BPF_JGE_K, BPF_RET_K = 0x20, 0x15, 0x35, 0x06
X32_BIT = 0x40000000
# (AUDIT_ARCH_*, {name: number}) of the native ABI
ABIS = {
    "x86_64": (0xC000003E, {"add_key": 248, "request_key": 249, "keyctl": 250, "ptrace": 101,
                            "process_vm_readv": 310, "process_vm_writev": 311,
                            "perf_event_open": 298, "bpf": 321, "userfaultfd": 323,
                            "io_uring_setup": 425}),
    "aarch64": (0xC00000B7, {"add_key": 217, "request_key": 218, "keyctl": 219, "ptrace": 117,
                             "process_vm_readv": 270, "process_vm_writev": 271,
                             "perf_event_open": 241, "bpf": 280, "userfaultfd": 282,
                             "io_uring_setup": 425}),
}
REFUSED = ("add_key", "request_key", "keyctl", "ptrace", "process_vm_readv",
           "process_vm_writev", "perf_event_open", "bpf", "userfaultfd", "io_uring_setup")


@functools.cache
def available() -> str | None:
    """Why the filter cannot be installed here (None if it can): tried once, in a child."""
    if os.uname().machine not in ABIS:
        return f"no seccomp filter for {os.uname().machine}"
    pid = os.fork()
    if pid == 0:
        try:
            install()
            os._exit(0)
        finally:
            os._exit(1)
    _, status = os.waitpid(pid, 0)
    return None if os.waitstatus_to_exitcode(status) == 0 else "the kernel refused the filter"


def program(machine: str | None = None) -> list[tuple[int, int, int, int]]:
    """The filter as (code, jt, jf, k) instructions: refuse REFUSED and other ABIs' calls."""
    arch, numbers = ABIS[machine or os.uname().machine]
    refuse = SECCOMP_RET_ERRNO | errno.EPERM
    calls = [numbers[name] for name in REFUSED]
    n = len(calls)
    # 0: arch; 1: native? (else to the refusal); 2: number; 3: x32 (>= X32_BIT) refused;
    # 4 .. 3 + n: each refused number; then allow, refuse
    prog = [(BPF_LD_W_ABS, 0, 0, 4), (BPF_JEQ_K, 0, n + 3, arch), (BPF_LD_W_ABS, 0, 0, 0),
            (BPF_JGE_K, n + 1, 0, X32_BIT)]
    prog += [(BPF_JEQ_K, n - i, 0, nr) for i, nr in enumerate(calls)]
    prog += [(BPF_RET_K, 0, 0, SECCOMP_RET_ALLOW), (BPF_RET_K, 0, 0, refuse)]
    return prog


def install() -> None:
    """Install the filter on the calling thread and its future children (irrevocably), with
    no_new_privs set (what lets an unprivileged process install one). Raises OSError if the
    kernel refuses."""
    libc = ctypes.CDLL(None, use_errno=True)
    code = b"".join(struct.pack("HBBI", *ins) for ins in program())
    filters = ctypes.create_string_buffer(code, len(code))

    class SockFprog(ctypes.Structure):
        _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.c_void_p)]

    prog = SockFprog(len(code) // 8, ctypes.addressof(filters))
    for args in ((PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0),
                 (PR_SET_SECCOMP, SECCOMP_MODE_FILTER, ctypes.addressof(prog), 0, 0)):
        if libc.prctl(*(ctypes.c_ulong(a) for a in args)) != 0:
            e = ctypes.get_errno()
            raise OSError(e, f"prctl{args[:2]}: {os.strerror(e)}")
