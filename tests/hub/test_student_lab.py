"""A student's JupyterLab on the hub: the explorers work, grading tools stay with the
instructor, and what one running lesson costs in memory (for the sizing in docs/deploy.md).

The lesson runs in the browser (Run All); the memory is the resident set (RSS, and PSS, which
shares libraries fairly between processes) of the student's single-user server and kernel,
read from /proc after the run. The per-user limit of deploy/kubernetes/z2jh-values.yaml must
hold it.
"""

from __future__ import annotations

import json
import re
import time
from pathlib import Path

import hub_ui
import yaml
from conftest import REPO

from splinelab_course.browser import ERROR_SELECTOR, saved_errors, wait_until_done  # noqa: E402
from splinelab_course.hub import site as slhub

LESSON = "03_hermite.ipynb"


def memory_kb(pid: int) -> tuple[int, int]:
    """(RSS, PSS) of one process in kB."""
    rss = next(int(line.split()[1]) for line in Path(f"/proc/{pid}/status").read_text()
               .splitlines() if line.startswith("VmRSS:"))
    pss = next(int(line.split()[1]) for line in Path(f"/proc/{pid}/smaps_rollup").read_text()
               .splitlines() if line.startswith("Pss:"))
    return rss, pss


def processes_of(user: str) -> dict[str, list[int]]:
    uid = slhub.pwd.getpwnam(user).pw_uid
    out = {"server": [], "kernel": [], "other": []}
    for pid in slhub.pids_of({uid}):
        try:
            cmd = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
        except OSError:
            continue
        kind = ("server" if "jupyterhub-singleuser" in cmd else
                "kernel" if "ipykernel" in cmd else "other")
        out[kind].append(pid)
    return out


def children(pid: int) -> list[int]:
    try:
        return [int(p) for p in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]
    except OSError:
        return []


def test_grading_tools_are_the_instructors_only(hub, sessions):
    site = hub.site
    for user, status in ((site.instructor, 200), (site.students[1], 404)):
        resp = sessions(user).request.get(f"{hub.url}/user/{user}/formgrader/")
        assert resp.status == status, (user, resp.status)
        if status == 200:
            assert "Manage Assignments" in resp.text()


def test_lesson_explorers_and_memory_per_user(hub, sessions, artifacts):
    site = hub.site
    student = site.students[0]
    page = sessions(student)
    try:
        # reset: only the lesson open (the round trip may have left the exercise open)
        page.goto(f"{hub.url}/user/{student}/lab/tree/lessons/{LESSON}?reset",
                  wait_until="domcontentloaded")
        hub_ui.wait_notebook_ready(page)
        t0 = time.monotonic()
        hub_ui.run_all_cells(page)
        progress = wait_until_done(page, timeout_s=240)
        run_s = time.monotonic() - t0
        page.screenshot(path=str(artifacts / f"{student}-{LESSON}.png"), full_page=True)
        # every code cell ran without error, read from the notebook as saved by the browser
        # (the student edition collapses check cells, whose prompts the page then hides)
        saved = slhub.home(student) / "lessons" / LESSON
        before = saved.stat().st_mtime_ns
        hub_ui.save_notebook(page)
        deadline = time.monotonic() + 60
        while saved.stat().st_mtime_ns == before and time.monotonic() < deadline:
            time.sleep(0.5)
        nb = json.loads(saved.read_text())
        code = [c for c in nb["cells"] if c["cell_type"] == "code"]
        assert all(c.get("execution_count") for c in code), progress
        assert not saved_errors(nb), saved_errors(nb)
        assert page.locator(ERROR_SELECTOR).count() == 0
        # the lesson's explorer paints on its canvas, and its figures are pictures with alt text
        canvases = page.locator(".splinelab-figure canvas")
        assert canvases.count() > 0, "no explorer canvas in the student's JupyterLab"
        pictures = page.locator(".jp-OutputArea-output img[alt]")
        assert pictures.count() > 0, "no figure with a text alternative in the student's lab"
        assert not page.locator(".jp-OutputArea-output", has_text="Error displaying widget"
                                ).count()
        assert page.locator(".widget-slider, .jupyter-widgets").count() > 0

        procs = processes_of(student)
        # the lesson's kernel (the student may have others running, e.g. an exercise's)
        sessions_now = page.request.get(f"{hub.url}/user/{student}/api/sessions").json()
        kernel_id = next(x["kernel"]["id"] for x in sessions_now if x["path"].endswith(LESSON))
        procs["kernel"] = [p for p in procs["kernel"] if kernel_id in Path(
            f"/proc/{p}/cmdline").read_bytes().decode(errors="replace")]
        assert len(procs["server"]) == 1 and len(procs["kernel"]) == 1, procs
        mem = {kind: [memory_kb(p) for p in pids] for kind, pids in procs.items()}
        user_rss = sum(r for kind in ("server", "kernel") for r, _ in mem[kind]) / 1024
        user_pss = sum(p for kind in ("server", "kernel") for _, p in mem[kind]) / 1024
        hub_rss = memory_kb(hub.proc.pid)[0] / 1024
        proxy = [c for c in children(hub.proc.pid)
                 if "configurable-http-proxy" in Path(f"/proc/{c}/cmdline").read_text()]
        proxy_rss = sum(memory_kb(p)[0] for p in proxy) / 1024
        record = {"lesson": LESSON, "run_all_s": round(run_s, 1),
                  "server_rss_mb": round(sum(r for r, _ in mem["server"]) / 1024, 1),
                  "kernel_rss_mb": round(sum(r for r, _ in mem["kernel"]) / 1024, 1),
                  "user_rss_mb": round(user_rss, 1), "user_pss_mb": round(user_pss, 1),
                  "hub_rss_mb": round(hub_rss, 1), "proxy_rss_mb": round(proxy_rss, 1)}
        (artifacts / "memory.json").write_text(json.dumps(record, indent=1))
        print("\nper-user memory:", record)

        values = yaml.safe_load((REPO / "deploy" / "kubernetes" / "z2jh-values.yaml").read_text())
        limit = values["singleuser"]["memory"]["limit"]
        m = re.fullmatch(r"(\d+)([MG])", limit)
        # KubeSpawner reads 512M as 512 MiB and 1G as 1 GiB (binary units)
        limit_mb = int(m[1]) * (1024 if m[2] == "G" else 1)
        assert user_rss * 1.5 < limit_mb, f"{user_rss:.0f} MB vs the limit {limit}"
        assert 50 < user_rss, "implausibly small: the measurement missed the processes"
    except Exception:
        page.screenshot(path=str(artifacts / f"{student}-{LESSON}-failed.png"))
        raise



def test_kernel_cannot_exceed_the_memory_limit(hub, sessions):
    """The student's server and its kernels share one cgroup with the hub's mem_limit: a kernel
    may allocate within it, allocating beyond it kills that kernel (the OOM killer), and the
    server lives on."""
    import kernel_client

    from splinelab_course import cgroups

    site = hub.site
    student = site.students[1]
    page = sessions(student)
    server = f"{hub.url}/user/{student}"
    [server_pid] = processes_of(student)["server"]
    groups = cgroups.own_cgroups(proc_cgroup=f"/proc/{server_pid}/cgroup")
    mem_dir = groups.get("v2") or groups["memory"]
    assert f"splinelab-hub-{site.prefix.rstrip('-')}" in mem_dir.parts, mem_dir
    limit_file, events = (("memory.max", "memory.events") if "v2" in groups else
                          ("memory.limit_in_bytes", "memory.oom_control"))
    limit = int((mem_dir / limit_file).read_text())
    assert limit == 1 << 30 == {"1G": 1 << 30}[site.mem_limit]

    def oom_kills() -> int:
        return next(int(ln.split()[1]) for ln in (mem_dir / events).read_text().splitlines()
                    if ln.startswith("oom_kill "))

    kernel_id = kernel_client.start_kernel(page, server)
    kernels = [p for p in processes_of(student)["kernel"]
               if kernel_id in Path(f"/proc/{p}/cmdline").read_bytes().decode(errors="replace")]
    assert kernels and all(cgroups.own_cgroups(proc_cgroup=f"/proc/{p}/cgroup") == groups
                           for p in kernels), "the kernel is not in the student's cgroup"
    within = kernel_client.execute(page, server, kernel_id, (
        "import numpy as np\nblock = np.ones((256 << 20) // 8)\n"
        "print('allocated', block.nbytes >> 20, 'MiB')"))
    assert within["state"] == "idle" and "allocated 256 MiB" in within["stdout"], within
    before = oom_kills()
    beyond = kernel_client.execute(page, server, kernel_id, (
        f"big = np.ones(int(1.5 * {limit}) // 8)\nprint('allocated', big.nbytes >> 20, 'MiB')"))
    assert "allocated" not in beyond["stdout"], beyond
    assert beyond["state"] in ("restarting", "dead", "closed") or beyond["error"], beyond
    deadline = time.monotonic() + 30
    while oom_kills() == before and time.monotonic() < deadline:
        time.sleep(0.5)
    assert oom_kills() > before, "no OOM kill recorded in the student's cgroup"
    assert page.request.get(f"{server}/api/status").ok, "the server died with its kernel"
    page.request.delete(f"{server}/api/kernels/{kernel_id}", headers={"X-XSRFToken": next(
        (c["value"] for c in page.context.cookies() if c["name"] == "_xsrf"), "")})
