"""Side by side in one browser: matplotlib through ipympl with blitting vs splinelab's
explorer view, dragging the middle control point of the same Bézier curve.

``python benchmarks/bench_ipympl_blit.py [--runs 3]`` (``SPLINELAB_UI_PORTS=LO-HI`` picks the port).
The ipympl figure is the best plain-matplotlib path the issue names: the static background
is saved once (``copy_from_bbox`` on ``draw_event``), each motion event moves the two
animated artists, restores the background, draws only them and calls ``canvas.blit``; the
toolbar is hidden. Its paints are counted by wrapping ``drawImage`` / ``putImageData`` of its
canvas in the page (ipympl paints every image the kernel sends that way); the latency of a
pointer event is the time to the first such paint after it, a lower bound (that paint may
still show an older position). The splinelab explorer is measured as in bench_ui.py, and
first (ipympl queues every motion event in the kernel, which would delay the explorer's
frames for seconds after it).
Prints, never asserts.
"""

from __future__ import annotations

import argparse
import os
import secrets
import statistics
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
from splinelab_course.browser import (  # noqa: E402
    CHROMIUM,
    CHROMIUM_ARGS,
    FIND_JS,
    JupyterLab,
    drag_loop,
    drag_stats,
    open_notebook,
    percentile,
    run_all,
    wait_until_done,
)

POINTS = "[(0.5, 0.5), (3.0, 2.25), (5.5, 0.5)]"

IPYMPL = f"""\
%matplotlib widget
import numpy as np
import matplotlib.pyplot as plt
import splinelab as sl

P = np.array({POINTS})
t = np.linspace(0, 1, 400)
with plt.ioff():
    fig = plt.figure(figsize=(6, 4.5), dpi=100)
ax = fig.add_axes([0, 0, 1, 1])       # data (x, y) sits at CSS pixel (100 x, 100 (4.5 - y))
ax.set_xlim(0, 6); ax.set_ylim(0, 4.5)
(curve,) = ax.plot(*sl.Bezier(P)(t).T, lw=2, animated=True)
(handles,) = ax.plot(*P.T, "o", ms=9, color="C3", animated=True)
c = fig.canvas
c.toolbar_visible = c.header_visible = c.footer_visible = c.resizable = False
state = {{"bg": None, "drag": False}}

def on_draw(event):
    state["bg"] = c.copy_from_bbox(fig.bbox)
    ax.draw_artist(curve); ax.draw_artist(handles)

def on_press(event):
    state["drag"] = (event.inaxes is ax and
                     np.hypot(event.xdata - P[1, 0], event.ydata - P[1, 1]) < 0.3)

def on_motion(event):
    if not state["drag"] or event.xdata is None or state["bg"] is None:
        return
    P[1] = event.xdata, event.ydata
    curve.set_data(*sl.Bezier(P)(t).T); handles.set_data(*P.T)
    c.restore_region(state["bg"])
    ax.draw_artist(curve); ax.draw_artist(handles)
    c.blit(fig.bbox)

def on_release(event):
    state["drag"] = False

for name, f in (("draw_event", on_draw), ("button_press_event", on_press),
                ("motion_notify_event", on_motion), ("button_release_event", on_release)):
    c.mpl_connect(name, f)
c
"""

SPLINELAB = f"""\
from splinelab.widgets import BezierExplorer
ex = BezierExplorer({POINTS}, figsize=(6, 4.5))
ex
"""

HOOK_JS = """
() => {
  const W = window.__blit = {paints: [], moves: []};
  const wrap = (proto, name) => {
    const f = proto[name];
    proto[name] = function (...a) {
      if (this.canvas && this.canvas.closest && this.canvas.closest('.jupyter-matplotlib'))
        W.paints.push(performance.now());
      return f.apply(this, a);
    };
  };
  wrap(CanvasRenderingContext2D.prototype, 'drawImage');
  wrap(CanvasRenderingContext2D.prototype, 'putImageData');
  document.addEventListener('pointermove', e => W.moves.push(e.timeStamp), true);
}
"""

IPYMPL_CANVAS_JS = """
() => {
  const cs = [...document.querySelectorAll('.jupyter-matplotlib canvas')];
  const c = cs.find(x => x.getBoundingClientRect().width > 100);
  c.scrollIntoView();
  const r = c.getBoundingClientRect();
  return [r.left, r.top, r.width];
}
"""


def ipympl_drag_stats(page, t0, t1):
    w = page.evaluate("window.__blit")
    paints = sorted(p for p in w["paints"] if t0 <= p <= t1 + 150)
    moves = [m for m in w["moves"] if t0 <= m <= t1]
    lat = []
    j = 0
    for m in moves:
        while j < len(paints) and paints[j] < m:
            j += 1
        if j < len(paints):
            lat.append(paints[j] - m)
    lat.sort()
    dur = (t1 - t0) / 1e3
    # one blit paints one image: a paint is a new state on screen
    return {"fps": len(paints) / dur, "p50": percentile(lat, 50), "p95": percentile(lat, 95)}


def run_once(browser, lab, name):
    context = browser.new_context(viewport={"width": 1400, "height": 1000},
                                  device_scale_factor=1)
    context.set_default_timeout(60_000)
    page = context.new_page()
    try:
        open_notebook(page, lab, name)
        page.wait_for_timeout(1500)
        run_all(page)
        wait_until_done(page, timeout_s=300)
        page.wait_for_timeout(2000)
        page.evaluate(HOOK_JS)
        out = {}
        fig = page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .splinelab-figure").nth(0)
        fig.scroll_into_view_if_needed()
        page.wait_for_timeout(500)
        info = page.evaluate(FIND_JS, 0)
        left, top, width, _ = info["rect"]
        zoom = width / info["size"][0]
        u, v = info["pixels"]["P1"]
        t0, t1 = drag_loop(page, left + u * zoom, top + v * zoom, 35.0)
        out["splinelab explorer"] = drag_stats(page, 0, t0, t1, local=False)
        page.wait_for_timeout(2000)
        left, top, width = page.evaluate(IPYMPL_CANVAS_JS)
        page.wait_for_timeout(500)
        zoom = width / 600.0
        t0, t1 = drag_loop(page, left + 300 * zoom, top + 225 * zoom, 35.0)
        out["ipympl + blit"] = ipympl_drag_stats(page, t0, t1)
        return out
    finally:
        context.close()
        lab.shutdown_kernels()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    args = ap.parse_args(argv)
    import nbformat
    from playwright.sync_api import sync_playwright

    work = Path(tempfile.mkdtemp(prefix="bench-blit-"))
    root = work / "root"
    root.mkdir()
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(SPLINELAB), nbformat.v4.new_code_cell(IPYMPL)]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nbformat.write(nb, root / "blit.ipynb")
    lab = JupyterLab(root, work, secrets.token_hex(16))
    runs = []
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS,
                                        headless=True)
            try:
                for i in range(args.runs):
                    runs.append(run_once(browser, lab, "blit.ipynb"))
                    print(f"run {i + 1}/{args.runs} done", file=sys.stderr, flush=True)
            finally:
                browser.close()
    finally:
        lab.stop()
    print(f"\n{'path':22s} {'fps':>6s} {'p50 ms':>7s} {'p95 ms':>7s}")
    for key in runs[0]:
        med = {f: statistics.median(r[key][f] for r in runs) for f in ("fps", "p50", "p95")}
        print(f"{key:22s} {med['fps']:6.1f} {med['p50']:7.1f} {med['p95']:7.1f}")
    load = os.getloadavg()[0]
    print(f"(median of {len(runs)} runs; Bézier drag, 4 s at 60 events/s; headless chromium, "
          f"{os.cpu_count()} cores, load average {load:.1f} at the end)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
