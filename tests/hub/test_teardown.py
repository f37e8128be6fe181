"""``make hub-down`` on the running hub (the last test of ``make test-hub``): it stops the hub,
its proxy and every single-user server by process id, and leaves no user, group, home,
cgroup, process or port behind. (An earlier hub-down removed users and homes but left the hub
and the proxy serving on their ports.)"""

from __future__ import annotations

import grp
import subprocess
import time
from pathlib import Path

from conftest import REPO, all_ports

from splinelab_course.browser import port_free
from splinelab_course.hub import site as slhub


def test_make_hub_down_stops_everything_it_started(hub, sessions):
    site = hub.site
    sessions(site.students[0])  # at least one single-user server runs
    uids = {slhub.pwd.getpwnam(u).pw_uid for u in site.users}
    homes = [slhub.home(u) for u in site.users]
    servers = slhub.pids_of(uids)
    started = [hub.proc.pid, *slhub.hub_pids(site)[1:], *servers]
    cgroups = site.path("state", "cgroups.txt").read_text().split()
    assert len(slhub.hub_pids(site)) == 2 and servers and cgroups, (slhub.hub_pids(site),
                                                                    servers, cgroups)
    assert all(slhub.os.path.ismount(h) for h in homes), "the homes are not their own mounts"
    assert not port_free(site.port)
    t0 = time.monotonic()
    res = subprocess.run(["make", "-s", "hub-down", f"HUB_ROOT={site.root}"], cwd=REPO,
                         capture_output=True, text=True, timeout=180)
    assert res.returncode == 0, res.stdout + res.stderr
    hub.proc.wait(timeout=10)  # (the test started the hub: reap it)
    left = {
        "processes": [p for p in started if slhub.alive(p)] + slhub.pids_of(uids),
        "users": [u for u in site.users if slhub.user_exists(u)],
        "groups": [u for u in site.users if u in {g.gr_name for g in grp.getgrall()}],
        "homes": [str(h) for h in homes if h.exists()],
        "cgroups": [d for d in cgroups if Path(d).exists()],
        "ports": [p for p in all_ports() if not port_free(p)],
        "root": [site.root] if Path(site.root).exists() else [],
        "loop devices": [ln for ln in subprocess.run(["losetup", "-a"], capture_output=True,
                                                     text=True).stdout.splitlines()
                         if site.root in ln],
    }
    assert not any(left.values()), left
    print(f"\nmake hub-down: {time.monotonic() - t0:.1f} s")
