"""Run a function in a forked child (as another user, or with a seccomp filter installed:
changes a test process cannot undo) and get its JSON-able result back."""

from __future__ import annotations

import json
import os
from typing import Any, Callable


def in_child(task: Callable[[], Any], *, user: tuple[int, int] | None = None,
             setup: Callable[[], None] | None = None) -> Any:
    """task()'s result, computed in a forked child that first becomes ``user`` (uid, gid)
    and runs ``setup``."""
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:
        try:
            os.close(r)
            if user is not None:
                os.setgroups([])
                os.setgid(user[1])
                os.setuid(user[0])
            if setup is not None:
                setup()
            os.write(w, json.dumps(task()).encode())
        finally:
            os._exit(0)
    os.close(w)
    os.waitpid(pid, 0)
    with os.fdopen(r) as f:
        return json.load(f)


def readable(path: str) -> bool:
    """Can this process open ``path`` and read from it?"""
    try:
        with open(path, "rb") as f:
            f.read(1)
    except OSError:
        return False
    return True


def nobody() -> tuple[int, int]:
    """(uid, gid) of the user ``nobody``: another local user, owning nothing."""
    import pwd

    entry = pwd.getpwnam("nobody")
    return entry.pw_uid, entry.pw_gid
