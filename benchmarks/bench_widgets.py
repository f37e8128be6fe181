"""Kernel-side cost of one drag update (400 samples) in the lesson explorers.

One update is what a motion event costs the kernel: ``on_motion`` -> ``drag`` ->
recompute the 400 samples -> ``set_data`` on the artists -> readout -> ``draw_idle``.
Under ipympl ``draw_idle`` only queues a "draw" message; the browser later asks for
the frame. So here ``draw_idle`` is replaced by a no-op on an Agg canvas, and the
full Agg render (what ipympl pays per frame when the browser requests it) is reported
on its own line for information. Target: <= 10 ms per update (issue 3). Prints, never
asserts.
"""

from __future__ import annotations

import statistics
import time
from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from splinelab.widgets import HermiteExplorer, SplineExplorer  # noqa: E402

TARGET_MS = 10.0


def _median_ms(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(times)


def _drag_bench(explorer, name: str, index: int, repeats: int = 300) -> float:
    explorer.canvas.draw_idle = lambda *a, **k: None  # what ipympl does: just queue a message
    start = explorer.position(name, index)
    pixel = explorer.ax.transData.transform(start)
    explorer.on_press(SimpleNamespace(x=pixel[0], y=pixel[1], xdata=start[0], ydata=start[1],
                                      inaxes=explorer.ax, button=1))
    assert explorer._dragging == (name, index), "benchmark press missed the handle"
    rng = np.random.default_rng(0)
    moves = start + 0.05 * rng.normal(size=(repeats + 20, 2))
    events = iter([SimpleNamespace(x=None, y=None, xdata=m[0], ydata=m[1], inaxes=explorer.ax,
                                   button=1) for m in moves])
    for _ in range(20):  # warm up
        explorer.on_motion(next(events))
    return _median_ms(lambda: explorer.on_motion(next(events)), repeats)


def main() -> None:
    rows = []
    h = HermiteExplorer(n_samples=400)
    rows.append(("HermiteExplorer drag P1", _drag_bench(h, "points", 1)))
    rows.append(("HermiteExplorer drag R0 handle", _drag_bench(h, "tangents", 0)))
    s = SplineExplorer(n_samples=400)
    rows.append(("SplineExplorer drag P2 (natural)", _drag_bench(s, "points", 2)))
    s.set_bc("closed")
    rows.append(("SplineExplorer drag P2 (closed)", _drag_bench(s, "points", 2)))
    print(f"{'one drag update, 400 samples':38s} {'median ms':>10s} {'/ 10 ms target':>15s}")
    for label, ms in rows:
        print(f"{label:38s} {ms:10.3f} {ms / TARGET_MS:15.3f}")
    h2 = HermiteExplorer(n_samples=400)
    render = _median_ms(h2.canvas.draw, 20)
    print(f"{'(info) full Agg render of the figure':38s} {render:10.3f} {render / TARGET_MS:15.3f}"
          "   <- done later, on the browser's request, not per motion event")
    plt.close("all")


if __name__ == "__main__":
    main()
