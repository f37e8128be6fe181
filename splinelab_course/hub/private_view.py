"""What a hub user's server (and every kernel and terminal it starts) sees of the machine: a
mount namespace of its own, entered between fork and exec while still root.

- ``/proc`` is mounted anew with ``hidepid=2`` (proc(5)): a user sees only their own
  processes, not the hub's, the proxy's or other students' (nor their command lines);
- each path of ``hide`` (the course's checkout, with ``exercises/source`` and its hidden
  tests; the main checkout of a git worktree) is covered by an empty read-only tmpfs, so the
  only course files a student can reach are the student edition installed for them;
- ``/tmp``, ``/var/tmp`` and ``/dev/shm`` are the user's own (tmpfs, mode 1777; what they
  hold counts against the user's memory limit): nothing of root's (the grader's working
  files) or of another user's is there.

Mounts made here are locked for a user who makes a user namespace of their own
(user_namespaces(7)): they cannot be unmounted from inside it to uncover what they hide.

Mount propagation is made private first, so nothing leaks back into the hub's namespace.
Everything else (homes, the exchange, the single-user environment) is the same filesystem.
"""

from __future__ import annotations

import ctypes
import os

CLONE_NEWNS = 0x00020000
MS_RDONLY, MS_NOSUID, MS_NODEV, MS_NOEXEC, MS_REC, MS_PRIVATE = 1, 2, 4, 8, 16384, 1 << 18
PRIVATE_TMP = ("/tmp", "/var/tmp", "/dev/shm")
TMP_SIZE = "256m"  # each; the pages count against the user's memory cgroup
_libc = ctypes.CDLL(None, use_errno=True)


def _mount(source, target, fstype, flags, data=None) -> None:
    def enc(x):
        return None if x is None else str(x).encode()

    if _libc.mount(enc(source), enc(target), enc(fstype), ctypes.c_ulong(flags),
                   enc(data)) != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"mount {fstype or source} on {target}: {os.strerror(err)}")


def enter(hide: list[str]) -> None:
    """Unshare the mount namespace, remount /proc with hidepid=2, cover ``hide``, private
    temporary directories."""
    if _libc.unshare(CLONE_NEWNS) != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"unshare(CLONE_NEWNS): {os.strerror(err)}")
    _mount(None, "/", None, MS_REC | MS_PRIVATE)
    _mount("proc", "/proc", "proc", MS_NOSUID | MS_NODEV | MS_NOEXEC, "hidepid=2")
    for path in hide:
        if os.path.isdir(path):
            _mount("tmpfs", path, "tmpfs", MS_RDONLY | MS_NOSUID | MS_NODEV | MS_NOEXEC,
                   "size=4k,mode=755")
    for path in PRIVATE_TMP:
        if os.path.isdir(path):
            _mount("tmpfs", path, "tmpfs", MS_NOSUID | MS_NODEV, f"size={TMP_SIZE},mode=1777")


def checkouts(repo: str) -> list[str]:
    """The checkout ``repo`` and, for a git worktree, the main checkout it belongs to."""
    out = [os.path.realpath(repo)]
    dot_git = os.path.join(repo, ".git")
    if os.path.isfile(dot_git):  # "gitdir: <main>/.git/worktrees/<name>"
        with open(dot_git) as f:
            gitdir = f.read().partition("gitdir:")[2].strip()
        worktrees = os.path.dirname(os.path.realpath(gitdir))
        if os.path.basename(worktrees) == "worktrees":
            out.append(os.path.dirname(os.path.dirname(worktrees)))
    return sorted(set(out))
