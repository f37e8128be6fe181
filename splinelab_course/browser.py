"""Driving JupyterLab with Playwright: start a server, open a notebook, run it, read outputs.

The one home of the browser-driving helpers: tests/ui (``make test-ui``), tests/hub and
benchmarks/bench_ui.py and bench_ipympl_blit.py import them from here. Selectors are JupyterLab 4 /
ipywidgets 8: the kernel status is ``.jp-Notebook-ExecutionIndicator[data-status]``, a code
cell's prompt is ``.jp-InputArea-prompt`` ("[3]:", "[*]:", "[ ]:"), an error output is the
output node with ``data-mime-type="application/vnd.jupyter.error"``, and an explorer's view is a
``.splinelab-figure`` holding the ``canvas`` that receives mouse events (its element carries
``splinelabStats``: paint and latency records, see splinelab/widgets/figure_view.js).
"""

from __future__ import annotations

import io
import json
import math
import os
import re
import shutil
import socket
import statistics
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

from .lab_server import CONNECTION_CLASS

ROOT = Path(__file__).resolve().parents[1]   # the checkout whose lessons are driven
# the lessons under test; SPLINELAB_UI_LESSONS=DIR points the tests at another folder
LESSONS = Path(os.environ.get("SPLINELAB_UI_LESSONS", ROOT / "lessons"))
ARTIFACTS = ROOT / "build" / "ui"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]
ERROR_MIME = "application/vnd.jupyter.error"
ERROR_SELECTOR = f'.jp-OutputArea-output[data-mime-type="{ERROR_MIME}"]'
STDERR_SELECTOR = '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]'

# JupyterLab user settings for the test server: render every cell (no windowing, so all
# outputs are in the DOM), and never ask about or fetch news (no network, no pop-up).
LAB_SETTINGS = {
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings":
        {"fetchNews": "false", "checkForUpdates": False},
}


def port_free(port: int) -> bool:
    """Whether a server could listen on 127.0.0.1:port now (a port in TIME_WAIT counts as
    free, as servers bind with SO_REUSEADDR)."""
    with socket.socket() as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind(("127.0.0.1", port))
            return True
        except OSError:
            return False


def free_port() -> int:
    """A free 127.0.0.1 port; SPLINELAB_UI_PORTS=LO-HI picks one in that range instead."""
    span = os.environ.get("SPLINELAB_UI_PORTS")
    if not span:
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            return s.getsockname()[1]
    lo, hi = map(int, span.split("-"))
    for port in range(lo, hi + 1):
        if port_free(port):
            return port
    raise RuntimeError(f"no free port in SPLINELAB_UI_PORTS={span}")


class JupyterLab:
    """``jupyter lab --allow-root --no-browser`` on 127.0.0.1 with a token, in a temp root."""

    def __init__(self, root_dir: Path, work: Path, token: str, *, start_timeout: float = 90.0,
                 lab_settings: dict | None = None, extra_env: dict | None = None):
        """lab_settings replaces LAB_SETTINGS (user settings); extra_env is added to the
        server's environment (e.g. JUPYTER_CONFIG_PATH for a shipped configuration)."""
        self.root_dir, self.token = Path(root_dir), token
        self.port = free_port()
        self.base = f"http://127.0.0.1:{self.port}"
        settings = work / "lab-settings"
        for rel, value in (LAB_SETTINGS if lab_settings is None else lab_settings).items():
            f = settings / rel
            f.parent.mkdir(parents=True, exist_ok=True)
            f.write_text(json.dumps(value))
        env = {**os.environ,
               "JUPYTERLAB_SETTINGS_DIR": str(settings),
               "JUPYTERLAB_WORKSPACES_DIR": str(work / "lab-workspaces"),
               "JUPYTER_RUNTIME_DIR": str(work / "runtime"),
               "PYTHONUNBUFFERED": "1", **(extra_env or {})}
        env.pop("MPLBACKEND", None)  # the lessons choose ipympl with %matplotlib widget
        bin_dir = str(Path(sys.executable).parent)
        env["PATH"] = bin_dir + os.pathsep + env.get("PATH", "")
        self.log_path = work / "jupyter-lab.log"
        self._log = open(self.log_path, "w")  # noqa: SIM115 - closed in stop()
        cmd = [sys.executable, "-m", "jupyterlab", "--allow-root", "--no-browser",
               "--ip=127.0.0.1", f"--port={self.port}", "--ServerApp.port_retries=0",
               f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={self.root_dir}",
               # the course's kernel websocket, as etc/jupyter_server_common.py sets it
               f"--ServerApp.kernel_websocket_connection_class={CONNECTION_CLASS}"]
        self.proc = subprocess.Popen(cmd, stdout=self._log, stderr=subprocess.STDOUT, env=env,
                                     cwd=str(self.root_dir), start_new_session=True)
        try:
            self._wait_ready(start_timeout)
        except Exception:
            self.stop()
            raise

    def log_tail(self, n: int = 40) -> str:
        try:
            return "\n".join(self.log_path.read_text(errors="replace").splitlines()[-n:])
        except OSError:
            return "<no log>"

    def api(self, path: str, method: str = "GET"):
        req = urllib.request.Request(f"{self.base}{path}", method=method,
                                     headers={"Authorization": f"token {self.token}"})
        with urllib.request.urlopen(req, timeout=10) as r:
            body = r.read()
        return json.loads(body) if body else None

    def _wait_ready(self, timeout: float) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"jupyter lab exited with {self.proc.returncode}:\n"
                                   f"{self.log_tail()}")
            try:
                self.api("/api/status")
                # the lab page itself (extensions, static assets) answers too
                urllib.request.urlopen(f"{self.base}/lab?token={self.token}", timeout=10).read()
                return
            except (urllib.error.URLError, ConnectionError, OSError):
                time.sleep(0.5)
        raise TimeoutError(f"jupyter lab did not answer on {self.base} within {timeout:g} s:\n"
                           f"{self.log_tail()}")

    def url(self, notebook: str) -> str:
        return f"{self.base}/lab/tree/{notebook}?token={self.token}&reset"

    def shutdown_kernels(self) -> None:
        """Delete every session (stops its kernel) so lessons do not pile up kernels."""
        try:
            for s in self.api("/api/sessions") or []:
                self.api(f"/api/sessions/{s['id']}", method="DELETE")
        except (urllib.error.URLError, OSError):
            pass

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.shutdown_kernels()
            self.proc.terminate()  # only the server we started (and its own kernels)
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=10)
        self._log.close()


def copy_checkout(lessons: Path, dst: Path) -> Path:
    """Copy the lessons (and exercises/, which lesson 00 reads as ../exercises) into
    dst/lessons and dst/exercises, the layout of the checkout; returns dst/lessons."""
    generated = shutil.ignore_patterns("release", "autograded", "feedback", "submitted",
                                       "gradebook.db", ".nbgrader.log", "*.csv",
                                       ".ipynb_checkpoints", "__pycache__")
    shutil.copytree(lessons, dst / "lessons",
                    ignore=shutil.ignore_patterns("src", ".ipynb_checkpoints", "__pycache__"))
    exercises = lessons.parent / "exercises"
    if exercises.is_dir():
        shutil.copytree(exercises, dst / "exercises", ignore=generated)
    return dst / "lessons"


# --------------------------------------------------------------------------------- page
PROGRESS_JS = """
() => {
  const panel = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');
  if (!panel) return null;
  const ind = panel.querySelector('.jp-Notebook-ExecutionIndicator');
  const prompts = [...panel.querySelectorAll('.jp-Notebook .jp-CodeCell')].map(c => {
      const p = c.querySelector('.jp-InputArea-prompt');
      return p ? p.textContent.trim() : '';
  });
  return {
    status: ind ? ind.getAttribute('data-status') : null,
    total: prompts.length,
    done: prompts.filter(t => /^\\[\\d+\\]:?$/.test(t)).length,
    running: prompts.filter(t => t.includes('*')).length,
    errors: panel.querySelectorAll('%s').length,
  };
}
""" % ERROR_SELECTOR.replace("'", "\\'")

OUTPUT_TEXT_JS = """
(sel) => {
  const panel = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');
  return [...panel.querySelectorAll(sel)].map(n => {
      const cell = n.closest('.jp-Cell');
      const cells = [...panel.querySelectorAll('.jp-Notebook .jp-Cell')];
      return {cell: cells.indexOf(cell), text: n.innerText.slice(0, 3000)};
  });
}
"""


def open_notebook(page, lab: JupyterLab, name: str, timeout_ms: float = 120_000) -> None:
    """Open ``name`` and wait until its kernel is up and idle."""
    page.goto(lab.url(name), wait_until="domcontentloaded", timeout=timeout_ms)
    page.wait_for_selector(".jp-NotebookPanel .jp-Notebook .jp-Cell", timeout=timeout_ms)
    accept_kernel_dialog(page)
    page.wait_for_selector(".jp-NotebookPanel .jp-Notebook-ExecutionIndicator"
                           "[data-status='idle']", timeout=timeout_ms)


def accept_kernel_dialog(page) -> None:
    """If JupyterLab asks which kernel to use, take its default (python3)."""
    dialog = page.locator(".jp-Dialog")
    try:
        dialog.wait_for(timeout=1500)
    except Exception:
        return
    button = dialog.locator(".jp-Dialog-button.jp-mod-accept")
    if button.count():
        button.first.click()


def run_all(page, tries: int = 3) -> None:
    """Menu Run -> Run All Cells; clicked again if no cell starts within 10 s (on a busy
    machine the first click can land before the notebook takes commands)."""
    for _ in range(tries):
        page.locator(".lm-MenuBar-item", has_text=re.compile(r"^Run$")).first.click()
        page.locator(".lm-Menu-itemLabel", has_text=re.compile(r"^Run All Cells$")).first.click()
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            now = page.evaluate(PROGRESS_JS)
            if now and (now["running"] or now["done"] or now["status"] != "idle"):
                return
            page.wait_for_timeout(250)
        page.keyboard.press("Escape")


def wait_until_done(page, timeout_s: float = 240.0, stall_s: float = 6.0) -> dict:
    """Wait until Run All has finished: the kernel is idle, no cell is queued ("[*]"), and
    either every code cell has a number or nothing has changed for ``stall_s`` (an error
    stops Run All, leaving the later cells "[ ]"). Returns the last progress record; raises
    TimeoutError with the progress so far.
    """
    deadline = time.monotonic() + timeout_s
    started, last, quiet_since = False, None, None
    while time.monotonic() < deadline:
        now = page.evaluate(PROGRESS_JS)
        if now:
            started = started or now["status"] != "idle" or now["done"] > 0
            idle = started and now["status"] == "idle" and now["running"] == 0
            if idle and now != last:
                quiet_since = time.monotonic()
            elif not idle:
                quiet_since = None
            if idle and quiet_since is not None:
                quiet = time.monotonic() - quiet_since
                if (now["done"] == now["total"] and quiet >= 1.5) or quiet >= stall_s:
                    return now
        last = now
        page.wait_for_timeout(500)
    raise TimeoutError(f"the notebook did not finish within {timeout_s:g} s: {last}")


ANSI = re.compile(r"\x1b\[[0-9;]*m")


def save_and_read(page, path: Path, timeout_s: float = 30.0) -> dict:
    """File -> Save Notebook, then the saved JSON (the notebook model as the browser holds it,
    with outputs in their real types, e.g. output_type "error")."""
    before = path.stat().st_mtime_ns if path.exists() else 0
    page.locator(".lm-MenuBar-item", has_text=re.compile(r"^File$")).first.click()
    page.get_by_role("menuitem", name=re.compile(r"^Save( Notebook)?\b")).first.click()
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if path.exists() and path.stat().st_mtime_ns != before:
            try:
                return json.loads(path.read_text(encoding="utf-8"))
            except json.JSONDecodeError:
                pass  # caught mid-write
        page.wait_for_timeout(250)
    raise TimeoutError(f"saving {path.name} from the browser did not update the file")


def saved_errors(nb: dict) -> list[str]:
    """Every error output of a saved notebook, as 'cell i: Ename: value' plus the traceback."""
    found = []
    for i, cell in enumerate(nb.get("cells", [])):
        for out in cell.get("outputs", []):
            if out.get("output_type") == "error":
                tb = ANSI.sub("", "\n".join(out.get("traceback", [])))
                found.append(f"cell {i}: {out.get('ename')}: {out.get('evalue')}\n{tb[-2000:]}")
    return found


def outputs(page, selector: str) -> list[dict]:
    return page.evaluate(OUTPUT_TEXT_JS, selector)


def widget_errors(page) -> list[dict]:
    """ipywidgets' placeholder when a widget view cannot be created."""
    return [o for o in outputs(page, ".jp-OutputArea-output")
            if "Error displaying widget" in o["text"]]


def _rgb(png: bytes):
    import numpy as np
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int16)


def is_blank(png: bytes, *, min_colours: int = 16, min_ink: float = 0.005) -> tuple[bool, str]:
    """A screenshot is blank if it has few distinct colours or almost no non-white pixels."""
    import numpy as np

    img = _rgb(png)
    h, w, _ = img.shape
    colours = len(np.unique(img.reshape(-1, 3), axis=0))
    ink = float(np.mean(img.min(axis=2) < 250))
    why = f"{w}x{h}px, {colours} colours, {ink:.1%} non-white"
    return (colours < min_colours or ink < min_ink), why


def pixel_difference(a: bytes, b: bytes) -> float:
    """Fraction of pixels that differ (by more than 16 in some channel) between screenshots."""
    import numpy as np

    ia, ib = _rgb(a), _rgb(b)
    if ia.shape != ib.shape:
        return 1.0
    return float(np.mean(np.abs(ia - ib).max(axis=2) > 16))


# ------------------------------------------------------------------------- explorers
# The k-th explorer view (``.splinelab-figure``) of the open notebook: its canvas rectangle,
# the handle pixels its readout publishes, its axes, and the paint records its view keeps.
FIND_JS = """
(k) => {
  const panel = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');
  const fig = [...panel.querySelectorAll('.splinelab-figure')][k];
  if (!fig) return null;
  const box = fig.closest('.widget-vbox');
  const ro = box ? box.querySelector('.splinelab-readout-text') : null;
  const c = fig.querySelector('canvas');
  const r = c.getBoundingClientRect();
  return {rect: [r.left, r.top, r.width, r.height],
          pixels: ro ? JSON.parse(ro.getAttribute('data-pixels')) : {},
          readout: ro ? ro.innerText : '',
          size: [c.clientWidth, c.clientHeight]};
}
"""

AXES_JS = """
(k) => {
  const panel = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');
  const fig = [...panel.querySelectorAll('.splinelab-figure')][k];
  return fig.splinelabAxes ? fig.splinelabAxes() : null;
}
"""

STATS_JS = """
([k, t0, t1]) => {
  const panel = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');
  const fig = [...panel.querySelectorAll('.splinelab-figure')][k];
  const s = fig.splinelabStats;
  const inside = x => x.t >= t0 && x.t <= t1 + 150;
  return {paints: s.paints.filter(inside),
          latencies: s.latencies.filter(inside).map(x => [x.ms, x.local]),
          exact: (s.exact || []).filter(inside).map(x => x.ms),
          kernel_ms: s.kernel_ms.slice(), frames: s.frames, sent: s.sent,
          predicted: s.predicted || 0};
}
"""


def explorer_figure(page, k):
    return page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .splinelab-figure").nth(k)


def drag_loop(page, x0, y0, radius, seconds=4.0, rate=60.0, loop=True):
    """Press at (x0, y0), move for ``seconds`` at ``rate`` events per second along a loop of
    the given radius (CSS px; or straight right by ``radius`` when ``loop`` is False),
    release; returns the page clock (performance.now) at press and release."""
    page.mouse.move(x0, y0)
    page.mouse.down()
    t_start = page.evaluate("performance.now()")
    start = time.perf_counter()
    k = 0
    while True:
        k += 1
        due = start + k / rate
        now = time.perf_counter()
        if due > now:
            time.sleep(due - now)
        s = (time.perf_counter() - start) / seconds
        if s >= 1.0:
            break
        if loop:
            a = 2 * math.pi * s
            page.mouse.move(x0 + radius * math.sin(a), y0 + 0.6 * radius * (1 - math.cos(a)))
        else:
            page.mouse.move(x0 + radius * s, y0 - 0.5 * radius * s)
    if not loop:
        page.mouse.move(x0 + radius, y0 - 0.5 * radius)
    page.mouse.up()
    t_end = page.evaluate("performance.now()")
    page.wait_for_timeout(400)
    return t_start, t_end


def drag_stats(page, k, t0, t1, *, local):
    """fps, pointer-to-paint p50/p95 (ms), the kernel's exact-frame p50 and kernel ms of
    explorer ``k``'s view between page clock ``t0`` and ``t1`` (``local``: paints the
    browser made on its own, e.g. an orbit; otherwise new states: predictions or frames)."""
    s = page.evaluate(STATS_JS, [k, t0, t1])
    if local:
        paints = [p for p in s["paints"] if p["local"]]
    else:   # a new state on screen: the browser's prediction or a kernel frame
        paints = [p for p in s["paints"] if p["kernel"] or p.get("predicted")]
    lat = sorted(ms for ms, is_local in s["latencies"] if bool(is_local) == local)
    exact = sorted(s.get("exact", []))
    dur = (t1 - t0) / 1e3
    kernel = [m for m in s["kernel_ms"]]
    return {"fps": len(paints) / dur if dur > 0 else 0.0,
            "p50": percentile(lat, 50), "p95": percentile(lat, 95), "n": len(lat),
            "exact50": percentile(exact, 50) if not local else float("nan"),
            "kernel": statistics.median(kernel[-200:]) if (kernel and not local) else float("nan")}


def percentile(xs, q):
    """The ``q``-th percentile (nearest rank) of sorted ``xs``; NaN when empty."""
    if not xs:
        return float("nan")
    i = min(len(xs) - 1, max(0, math.ceil(q / 100 * len(xs)) - 1))
    return xs[i]
