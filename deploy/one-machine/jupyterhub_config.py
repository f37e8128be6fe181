"""JupyterHub configuration of the splinelab course on one machine (``make hub``).

Reads the installation that ``splinelab-course hub up`` recorded in
``$SPLINELAB_HUB_ROOT/site.json`` (default /srv/splinelab-hub): the users, the ports, the
single-user environment and the proxy. Production settings and local-demo settings are
marked; docs/deploy.md explains both.
"""

import json
import os
import socket
from pathlib import Path

from jupyterhub.spawner import LocalProcessSpawner
from traitlets import Integer, List, Tuple, Unicode

# per-user cgroups; hidepid and the checkout hidden (both in the course package)
from splinelab_course import cgroups
from splinelab_course.hub import private_view

c = get_config()  # noqa: F821  (provided by traitlets when JupyterHub loads this file)

ROOT = Path(os.environ.get("SPLINELAB_HUB_ROOT", "/srv/splinelab-hub"))
site = json.loads((ROOT / "site.json").read_text())
STATE = ROOT / "state"
VENV = Path(site["venv"])
INSTRUCTOR = site["prefix"] + "instructor"


class PortRangeSpawner(LocalProcessSpawner):
    """LocalProcessSpawner that takes each server's port from a fixed range (a firewall or a
    shared machine can then open exactly that range), skipping ports in use."""

    port_range = Tuple(Integer(), Integer(), default_value=(9210, 9249)).tag(config=True)
    _taken: dict = {}  # port -> user name, shared by every spawner of this hub

    def _pick_port(self) -> int:
        lo, hi = self.port_range
        for port in range(lo, hi + 1):
            if self._taken.get(port, self.user.name) != self.user.name:
                continue
            with socket.socket() as s:
                try:
                    s.bind((self.ip or "127.0.0.1", port))
                except OSError:
                    continue
            self._taken[port] = self.user.name
            return port
        raise RuntimeError(f"no free port for a single-user server in {lo}-{hi}")

    async def start(self):
        for port, name in list(self._taken.items()):
            if name == self.user.name:
                del self._taken[port]
        self.port = self._pick_port()
        return await super().start()

    async def stop(self, now=False):
        await super().stop(now=now)
        self._taken.pop(self.port, None)


class LimitedSpawner(PortRangeSpawner):
    """PortRangeSpawner that enforces mem_limit, cpu_limit and pids_limit: each user's server
    and its kernels run in one cgroup of their own (splinelab_course.cgroups), which the
    server joins between fork and exec. Where no cgroup can be made the server starts
    unlimited, with a warning. Then, still root, the server enters its private view of the
    machine (splinelab_course.hub.private_view: /proc with hidepid=2, the course's checkout
    hidden); a server that cannot have it does not start."""

    cgroup_group = Unicode("splinelab-hub").tag(config=True)
    pids_limit = Integer(0).tag(config=True)
    hide_paths = List(Unicode()).tag(config=True)
    cgroup_record = Unicode("").tag(config=True)  # file listing every cgroup made (for down)
    _cgroups: list = []

    async def start(self):
        self._cgroups = []
        if self.mem_limit or self.cpu_limit:
            try:
                self._cgroups = cgroups.create(self.user.name, self.mem_limit, self.cpu_limit,
                                              self.cgroup_group, pids=self.pids_limit)
            except OSError as exc:
                self.log.warning("no per-user limits for %s (cgroups: %s)", self.user.name, exc)
            if self._cgroups and self.cgroup_record:
                with open(self.cgroup_record, "a") as f:
                    f.writelines(f"{d}\n" for d in self._cgroups)
        return await super().start()

    def make_preexec_fn(self, name):
        drop_privileges = super().make_preexec_fn(name)
        dirs, hide = list(self._cgroups), list(self.hide_paths)

        def preexec():
            cgroups.join(dirs)  # still root here: join the cgroup, see less, become the user
            private_view.enter(hide)
            drop_privileges()

        return preexec

    async def stop(self, now=False):
        await super().stop(now=now)
        cgroups.remove(self._cgroups)


def role_environment(spawner):
    """The role's Jupyter config path (nbgrader exchange and course, which nbgrader tools
    appear) and the single-user environment's bin/ first on PATH (nbgrader, alembic)."""
    role = "instructor" if spawner.user.name == INSTRUCTOR else "student"
    spawner.environment.update({
        "JUPYTER_CONFIG_PATH": str(ROOT / "etc" / role),
        "PATH": f"{VENV / 'bin'}:/usr/local/bin:/usr/bin:/bin",
    })
    if role != "instructor":  # a student's lab opens with the lessons in its file browser
        # (00_course.ipynb first: what the course is, where the exercises land)
        spawner.default_url = STUDENT_LANDING


# --- network: everything on 127.0.0.1 in the project's port range (local demo: put a TLS
# terminating reverse proxy such as nginx or Caddy in front, or set c.JupyterHub.ssl_key /
# ssl_cert, before students log in over a network)
c.JupyterHub.ip = site["ip"]
c.JupyterHub.port = site["port"]
c.JupyterHub.hub_ip = "127.0.0.1"
c.JupyterHub.hub_port = site["hub_port"]
c.ConfigurableHTTPProxy.api_url = f"http://127.0.0.1:{site['proxy_api_port']}"
c.ConfigurableHTTPProxy.command = [site["proxy"]]
c.ConfigurableHTTPProxy.should_start = True

# --- state, kept out of the checkout (root only)
c.JupyterHub.db_url = f"sqlite:///{STATE / 'jupyterhub.sqlite'}"
c.JupyterHub.cookie_secret_file = str(STATE / "jupyterhub_cookie_secret")
c.JupyterHub.pid_file = str(STATE / "jupyterhub.pid")
c.JupyterHub.cleanup_servers = True  # stopping the hub stops every single-user server
# the hub's pages with text colours of 4.5:1 (templates/page.html extends JupyterHub's)
c.JupyterHub.template_paths = [str(Path(__file__).resolve().parent / "templates")]

# --- authentication: PAM against the real Unix accounts (production setting); the accounts
# and their generated passwords come from splinelab-course hub up (local demo)
c.JupyterHub.authenticator_class = "pam"
c.PAMAuthenticator.open_sessions = False  # no systemd-logind sessions for web logins
c.Authenticator.allowed_users = set([INSTRUCTOR, *site["students"]])
c.Authenticator.admin_users = set()  # nobody may enter another user's server

# --- single-user servers: one process per user, running as that Unix user, from the
# single-user environment (splinelab[lab,hub], the same as deploy/kubernetes/Dockerfile)
c.JupyterHub.spawner_class = LimitedSpawner
c.PortRangeSpawner.port_range = tuple(site["spawn_ports"])
c.LimitedSpawner.cgroup_group = f"splinelab-hub-{site['prefix'].rstrip('-')}"
c.LimitedSpawner.cgroup_record = str(STATE / "cgroups.txt")
c.Spawner.cmd = [str(VENV / "bin" / "jupyterhub-singleuser")]
c.Spawner.notebook_dir = "~"
c.Spawner.default_url = "/lab"
STUDENT_LANDING = "/lab/tree/lessons"
c.Spawner.pre_spawn_hook = role_environment
# the hub's PYTHONPATH (a checkout) is not the servers': they import only their environment
c.Spawner.env_keep = ["PATH", "LANG", "LC_ALL", "JUPYTERHUB_SINGLEUSER_APP"]
c.Spawner.start_timeout = 120
c.Spawner.http_timeout = 90
# per user (server and kernels together), enforced by LimitedSpawner's cgroups
# (splinelab_course/cgroups.py)
# here and by Kubernetes in deploy/kubernetes/z2jh-values.yaml (the same numbers)
c.Spawner.mem_limit = site.get("mem_limit", "1G")
c.Spawner.cpu_limit = float(site.get("cpu_limit", 1.0))
c.LimitedSpawner.pids_limit = int(site.get("pids_limit", 256))
# what no user's server sees: the checkout this hub runs from (exercises/source: solutions and
# hidden tests) and, for a git worktree, its main checkout
c.LimitedSpawner.hide_paths = private_view.checkouts(str(Path(__file__).resolve().parents[2]))
