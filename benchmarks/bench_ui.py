"""What a student sees: every explorer class dragged (and every 3-D view orbited) in
JupyterLab in headless Debian chromium, measured in the page.

``make bench-ui`` (or ``python benchmarks/bench_ui.py [--runs 3] [--only Hermite,...]
[--seconds 4] [--load N]``; ``make bench-ui LOAD=4`` states the figure at a CPU load of 4,
from 4 busy processes the benchmark starts and stops itself):
one JupyterLab on 127.0.0.1, one generated notebook with one explorer per class at the size
the lessons use; for each, Playwright presses the mouse on a handle and moves it along a loop
for 4 s at 60 pointer events per second (a display-rate mouse), then releases; 3-D views are
orbited the same way. The explorer's browser view (``figure_view.js``) records every canvas
paint and, for every pointer event, the time until the first paint that shows it; the kernel
reports its time per pointer message (frame included). The table (median over runs):

    fps            paints showing a new state per second during the drag
    p50 / p95 ms   handle-under-pointer lag: pointer event -> first paint showing the
                   handle there (during a drag usually the browser's prediction from the
                   drag Jacobian, see figure_view.js)
    exact p50      pointer event -> arrival of the kernel's exact frame for it (or a later one)
    kernel ms      kernel time per pointer message (median)

Goal (issue 11): 2-D >= 30 fps, p50 <= 50 ms, p95 <= 100 ms; 3-D orbit >= 30 fps. Prints,
never asserts. ``SPLINELAB_UI_PORTS=LO-HI`` picks the server port in that range.
"""

from __future__ import annotations

import argparse
import json
import os
import secrets
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

from splinelab_course.browser import (  # noqa: E402
    AXES_JS,
    CHROMIUM,
    CHROMIUM_ARGS,
    FIND_JS,
    STATS_JS,
    JupyterLab,
    drag_loop,
    drag_stats,
    open_notebook,
    percentile,
    run_all,
    wait_until_done,
)
from splinelab_course.explorer_cases import EXPLORERS, notebook  # noqa: E402

ECHO = """\
import anywidget, traitlets

class Echo(anywidget.AnyWidget):
    \"\"\"The transport floor: an empty kernel round trip through the same widget channel.\"\"\"
    _esm = \"\"\"
    export default { render({ model, el }) {
      el.classList.add('bench-echo');
      let resolve = null, t0 = 0;
      model.on('msg:custom', () => {
        const r = resolve; resolve = null; r(performance.now() - t0); });
      const once = (k) => new Promise(r => {
        resolve = r; t0 = performance.now(); model.send({k}); });
      el.ping = async (n) => { const out = [];
        for (let k = 0; k < n; k++) out.push(await once(k));
        return out; };
    } };\"\"\"

    def __init__(self):
        super().__init__()
        self.on_msg(lambda w, content, buffers: self.send(content))

Echo()
"""

PING_JS = "(n) => document.querySelector('.bench-echo').ping(n)"


def settle(page, k, quiet_ms=600, timeout_s=20.0):
    """Wait until explorer k's view stops receiving frames (the kernel has caught up)."""
    deadline = time.monotonic() + timeout_s
    last, since = None, time.monotonic()
    while time.monotonic() < deadline:
        n = page.evaluate(STATS_JS, [k, 0, 0])["frames"]
        if n != last:
            last, since = n, time.monotonic()
        elif time.monotonic() - since > quiet_ms / 1e3:
            return
        page.wait_for_timeout(100)


def measure(page, k, label, orbit, seconds=4.0):
    info = page.evaluate(FIND_JS, k)
    if info is None:
        raise RuntimeError(f"explorer view {k} not found")
    fig = page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .splinelab-figure").nth(k)
    fig.scroll_into_view_if_needed()
    page.wait_for_timeout(300)
    info = page.evaluate(FIND_JS, k)
    left, top, width, _ = info["rect"]
    zoom = width / info["size"][0]
    rows = []
    if label is not None:
        u, v = info["pixels"][label]
        t0, t1 = drag_loop(page, left + u * zoom, top + v * zoom, 35.0, seconds=seconds)
        rows.append(("drag " + label, drag_stats(page, k, t0, t1, local=False)))
        settle(page, k)
    if orbit:
        axes = page.evaluate(AXES_JS, k)
        a3 = [a for a in axes if a["kind"] == "3d"][0]
        x0, y0, x1, y1 = a3["bbox"]
        cx, cy = left + zoom * (x0 + x1) / 2, top + zoom * (y0 + y1) / 2
        t0, t1 = drag_loop(page, cx, cy, 60.0, seconds=seconds)
        rows.append(("orbit", drag_stats(page, k, t0, t1, local=True)))
        settle(page, k)
    return rows


def run_once(browser, lab, name, specs, seconds=4.0):
    context = browser.new_context(viewport={"width": 1400, "height": 1000}, device_scale_factor=1)
    context.set_default_timeout(60_000)
    page = context.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    try:
        open_notebook(page, lab, name)
        page.wait_for_timeout(1500)
        try:
            run_all(page)
        except Exception:
            page.screenshot(path=str(ROOT / "build" / "bench-ui-failed.png"))
            raise
        wait_until_done(page, timeout_s=300)
        page.wait_for_timeout(1000)
        results = {}
        rtt = sorted(page.evaluate(PING_JS, 100))
        results[("(transport floor)", "echo")] = {
            "fps": float("nan"), "p50": percentile(rtt, 50), "p95": percentile(rtt, 95),
            "n": len(rtt), "exact50": float("nan"), "kernel": float("nan")}
        for k, (cls, _, label, orbit) in enumerate(specs):
            settle(page, k)
            for what, r in measure(page, k, label, orbit, seconds):
                results[(cls, what)] = r
        if errors:
            print("page errors:", errors[:5], file=sys.stderr)
        return results
    finally:
        context.close()
        lab.shutdown_kernels()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--only", default="", help="comma-separated explorer classes")
    ap.add_argument("--json", default="", help="also write the raw results here")
    ap.add_argument("--seconds", type=float, default=4.0, help="length of each drag")
    ap.add_argument("--load", type=int, default=0,
                    help="run under a CPU load of N: N busy processes started and stopped here")
    args = ap.parse_args(argv)
    specs = [s for s in EXPLORERS if not args.only or s[0] in args.only.split(",")]
    import nbformat
    from playwright.sync_api import sync_playwright

    work = Path(tempfile.mkdtemp(prefix="bench-ui-"))
    root = work / "root"
    root.mkdir()
    nb = notebook(specs)
    nb["cells"].append(nbformat.v4.new_code_cell(ECHO))
    nbformat.write(nbformat.from_dict(nb), root / "bench_explorers.ipynb")
    lab = JupyterLab(root, work, secrets.token_hex(16))
    runs = []
    busy = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(args.load)]
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS,
                                        headless=True)
            try:
                for i in range(args.runs):
                    runs.append(run_once(browser, lab, "bench_explorers.ipynb", specs,
                                         args.seconds))
                    print(f"run {i + 1}/{args.runs} done", file=sys.stderr, flush=True)
            finally:
                browser.close()
    finally:
        lab.stop()
        for proc in busy:
            proc.kill()
            proc.wait()
    keys = list(runs[0])
    print(f"\n{'explorer':22s} {'interaction':12s} {'fps':>6s} {'p50 ms':>7s} {'p95 ms':>7s} "
          f"{'exact p50':>9s} {'kernel ms':>9s}  goal")
    raw = {}
    for key in keys:
        vals = [r[key] for r in runs if key in r]
        med = {f: statistics.median(v[f] for v in vals)
               for f in ("fps", "p50", "p95", "exact50", "kernel")}
        cls, what = key
        if what == "echo":
            print(f"{cls:22s} {what:12s} {'':>6s} {med['p50']:7.1f} {med['p95']:7.1f} "
                  f"{'':>9s} {'':>9s}"
                  "  (an empty kernel round trip: the floor under every latency)")
            raw[f"{cls} {what}"] = {"median": med, "runs": vals}
            continue
        if what == "orbit":
            ok = med["fps"] >= 30
        else:
            ok = med["fps"] >= 30 and med["p50"] <= 50 and med["p95"] <= 100
        print(f"{cls:22s} {what:12s} {med['fps']:6.1f} {med['p50']:7.1f} {med['p95']:7.1f} "
              f"{med['exact50']:9.1f} {med['kernel']:9.2f}  {'met' if ok else 'MISSED'}")
        raw[f"{cls} {what}"] = {"median": med, "runs": vals}
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"(median of {len(runs)} runs; {args.seconds:g} s drag at 60 events/s; headless "
          f"chromium, {os.cpu_count()} cores, generated load {args.load}, load average "
          f"{load:.1f} at the end)")
    if args.json:
        Path(args.json).write_text(json.dumps(raw, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
