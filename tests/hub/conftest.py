"""Fixtures for the hub tests (``make test-hub``; ``make test`` runs only the file checks).

``hub`` (session): a real JupyterHub set up by splinelab_course.hub (Unix users
``slhubt-instructor``, ``slhubt-student1``, ``slhubt-student2`` with PAM passwords, the
nbgrader exchange) in /srv/splinelab-hub-test, on ports 9250-9299 (proxy 9250, proxy API
9251, hub 9252, single-user servers 9260-9299; SPLINELAB_TEST_HUB_PORTS=LO-HI moves them).
Whatever happens, the finalizer stops the hub and every process of those users, removes their
cgroups, deletes the users with their homes and the directory, and checks that the ports are
free again. The single-user environment is ``$SPLINELAB_HUB_VENV`` (``make hub-env``).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(HERE))

from splinelab_course.browser import port_free  # noqa: E402  (one free-port check for both suites)
from splinelab_course.hub import site as slhub  # noqa: E402

ARTIFACTS = REPO / "build" / "hub"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]
TEST_ROOT = Path("/srv/splinelab-hub-test")
TEST_HOME_SIZE = "160M"  # small, so that filling a home is quick (make hub: 1G)


def hub_ports(span: str | None = None) -> dict:
    """The test hub's ports: proxy 9250, proxy API 9251, hub 9252, single-user servers
    9260-9299; SPLINELAB_TEST_HUB_PORTS=LO-HI moves them into that range (proxy LO, proxy API
    LO+1, hub LO+2, servers LO+3..HI), e.g. for several people on one machine."""
    span = span if span is not None else os.environ.get("SPLINELAB_TEST_HUB_PORTS")
    if not span:
        return dict(port=9250, proxy_api_port=9251, hub_port=9252, spawn_ports=(9260, 9299))
    lo, hi = map(int, span.split("-"))
    if hi - lo < 5:
        raise ValueError(f"SPLINELAB_TEST_HUB_PORTS={span}: need at least 6 ports")
    return dict(port=lo, proxy_api_port=lo + 1, hub_port=lo + 2, spawn_ports=(lo + 3, hi))


PORTS = hub_ports()
# JupyterLab settings written into each test user's home: render every cell (no windowing,
# so every cell is in the DOM) and never ask about news (no network, no pop-up)
LAB_SETTINGS = {
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": '{"windowingMode": "none"}',
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings":
        '{"fetchNews": "false", "checkForUpdates": false}',
}


def pytest_collection_modifyitems(config, items):
    """The tests that start the hub (they need root, chromium and the single-user
    environment) run only under ``make test-hub`` (SPLINELAB_TEST_HUB=1); ``make test`` runs
    the deployment-file tests of this folder and leaves those out."""
    if os.environ.get("SPLINELAB_TEST_HUB") == "1":
        return
    keep, drop = [], []
    for item in items:
        mine = HERE in Path(str(item.fspath)).resolve().parents
        needs_hub = ("hub" in getattr(item, "fixturenames", ())
                     or item.get_closest_marker("hub_only") is not None)
        (drop if mine and needs_hub else keep).append(item)
    if drop:
        config.hook.pytest_deselected(items=drop)
        items[:] = keep


def grader_users() -> set[str]:
    import pwd

    return {u.pw_name for u in pwd.getpwall() if u.pw_name.startswith("splinelab-grader-")}


def all_ports() -> list[int]:
    lo, hi = PORTS["spawn_ports"]
    return [PORTS["port"], PORTS["proxy_api_port"], PORTS["hub_port"], *range(lo, hi + 1)]


class Hub:
    """The running hub: its site (users, ports), passwords and process."""

    def __init__(self, site: slhub.Site, log_path: Path):
        self.site = site
        self.url = site.url
        self.passwords = slhub.read_passwords(site)
        self.log_path = log_path
        self._log = open(log_path, "w")  # noqa: SIM115 - closed in stop()
        self.proc = subprocess.Popen(slhub.hub_command(site), env=slhub.hub_env(site),
                                     cwd=site.path("state"), stdout=self._log,
                                     stderr=subprocess.STDOUT, start_new_session=True)

    def log_tail(self, n: int = 60) -> str:
        try:
            return "\n".join(self.log_path.read_text(errors="replace").splitlines()[-n:])
        except OSError:
            return "<no log>"

    def wait_ready(self, timeout: float = 90.0) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"jupyterhub exited with {self.proc.returncode}:\n"
                                   f"{self.log_tail()}")
            try:
                urllib.request.urlopen(f"{self.url}/hub/health", timeout=5).read()
                urllib.request.urlopen(f"{self.url}/hub/login", timeout=5).read()
                return
            except (urllib.error.URLError, ConnectionError, OSError):
                time.sleep(0.5)
        raise TimeoutError(f"the hub did not answer on {self.url}:\n{self.log_tail()}")

    def as_user(self, user: str, *cmd: str, check: bool = True, **kw):
        """Run cmd as that Unix user (runuser), with the single-user environment on PATH."""
        env = {"PATH": f"{self.site.venv}/bin:/usr/bin:/bin", "HOME": str(slhub.home(user)),
               "USER": user, "JUPYTER_CONFIG_PATH": str(self.site.path(
                   "etc", "instructor" if user == self.site.instructor else "student"))}
        return subprocess.run(["runuser", "-u", user, "--", "env", *[f"{k}={v}" for k, v in
                                                                      env.items()], *cmd],
                              cwd=kw.pop("cwd", "/"), capture_output=True, text=True,
                              check=check, **kw)

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.terminate()  # the hub stops the servers it spawned, then the proxy
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, 9)  # the hub's own process group (and its proxy)
                self.proc.wait(timeout=10)
        self._log.close()


@pytest.fixture(scope="session")
def artifacts() -> Path:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS


@pytest.fixture(scope="session")
def hub(artifacts):
    if os.geteuid() != 0:
        pytest.fail("the hub test creates Unix users: run it as root")
    venv = Path(os.environ.get("SPLINELAB_HUB_VENV", slhub.DEFAULT_VENV))
    proxy = Path(os.environ.get("SPLINELAB_HUB_PROXY", slhub.DEFAULT_PROXY))
    for need in (venv / "bin" / "jupyterhub-singleuser", proxy):
        if not need.exists():
            pytest.fail(f"{need} is missing: run make hub-env")
    busy = [p for p in all_ports() if not port_free(p)]
    if busy:
        pytest.fail(f"ports {busy} are in use")
    if (TEST_ROOT / "site.json").exists():  # left over from a run that was killed
        slhub.down(slhub.Site.load(TEST_ROOT))
    site = slhub.Site(root=str(TEST_ROOT), prefix="slhubt-", venv=str(venv), proxy=str(proxy),
                      home_size=TEST_HOME_SIZE, **PORTS)
    server = None
    graders_before = grader_users()
    t0 = time.monotonic()
    try:
        slhub.up(site, n_students=2)
        for user in site.users:
            settings = slhub.home(user) / ".jupyter" / "lab" / "user-settings"
            for rel, value in LAB_SETTINGS.items():
                f = settings / rel
                f.parent.mkdir(parents=True, exist_ok=True)
                f.write_text(value)
            slhub.chown_tree(slhub.home(user) / ".jupyter", user)
        server = Hub(site, artifacts / "jupyterhub.log")
        server.wait_ready()
        server.startup_s = time.monotonic() - t0
        yield server
    finally:
        if server is not None:
            server.stop()
            shutil.copy2(server.log_path, artifacts / "jupyterhub-final.log")
        cgroups_left = slhub.down(site)
        # the grading users the grader made for this session's isolated grading
        graders = sorted(grader_users() - graders_before)
        slhub.stop_processes(graders)
        for user in graders:
            subprocess.run(["userdel", "--remove", user], check=False, capture_output=True)
        leftovers = [u for u in [*site.users, *graders] if slhub.user_exists(u)]
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and not all(port_free(p) for p in all_ports()):
            time.sleep(0.5)
        busy = [p for p in all_ports() if not port_free(p)]
        assert not leftovers and not busy and not TEST_ROOT.exists() and not cgroups_left, (
            f"left behind: users {leftovers}, ports {busy}, cgroups {cgroups_left}, "
            f"{TEST_ROOT} exists: {TEST_ROOT.exists()}")


@pytest.fixture(scope="session")
def browser():
    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} is missing: apt-get install -y chromium (Debian's build)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        yield b
        b.close()


class Sessions:
    """One logged-in browser page per user, shared by the tests of the session (a login
    starts the user's server once; the pages are closed at the end)."""

    def __init__(self, browser, hub):
        self.browser, self.hub, self.pages = browser, hub, {}

    def __call__(self, user: str):
        import hub_ui

        if user not in self.pages:
            self.pages[user] = hub_ui.login(self.browser, self.hub, user)
        return self.pages[user]

    def close(self, artifacts: Path) -> None:
        for user, page in self.pages.items():
            try:
                page.screenshot(path=str(artifacts / f"{user}-last.png"))
            except Exception:  # noqa: BLE001 - a screenshot must never hide the real failure
                pass
            page.context.close()


@pytest.fixture(scope="session")
def sessions(browser, hub, artifacts):
    s = Sessions(browser, hub)
    yield s
    s.close(artifacts)
