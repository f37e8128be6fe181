"""Kernel side of every explorer's drag: one browser pointer message, handled in full.

One event is what a motion message from the browser costs the kernel: ``on_motion`` ->
``drag`` -> recompute -> move the artists -> readout -> build the frame the browser paints
(scene JSON + float32 buffer, ``Explorer.push_frame``). Only the socket send is stubbed.
Columns: median ms per pointer message over a scripted drag (3-D views: per orbit
message), and the one-off cost of re-rendering the static background (what a change of
limits or titles costs, outside the drag path). What the student sees end to end is
measured in the browser by ``make bench-ui``. Prints, never asserts.
"""

from __future__ import annotations

import statistics
import time

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from splinelab.widgets.scene import background_png  # noqa: E402
from splinelab_course import explorer_cases  # noqa: E402

TARGET_MS = 16.7  # one display frame


def drag_ms(ex, label, n=60):
    ex.figure_view.send = lambda *a, **k: None
    name, i = ex.locate(label)
    x, y = ex.pixel_position(name, i)
    ex._on_view_message(None, {"type": "press", "x": x, "y": y, "seq": 1}, [])
    if ex._dragging is None:
        return float("nan")
    times = []
    for k in range(n):
        dx = 30.0 * ((k % 20) / 20.0 - 0.5)
        t0 = time.perf_counter()
        ex._on_view_message(None, {"type": "move", "x": x + dx, "y": y - 0.5 * dx,
                                   "seq": 2 + k}, [])
        times.append(time.perf_counter() - t0)
    ex._on_view_message(None, {"type": "release", "x": x, "y": y, "seq": n + 2}, [])
    return 1e3 * statistics.median(times[5:])


def orbit_ms(ex, n=30):
    ex.figure_view.send = lambda *a, **k: None
    i = next(j for j, ax in enumerate(ex.fig.axes) if getattr(ax, "name", "") == "3d")
    times = []
    for k in range(n):
        t0 = time.perf_counter()
        ex._on_view_message(None, {"type": "view", "axes": i, "elev": 20.0 + k,
                                   "azim": -60.0 + 2 * k}, [])
        times.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(times[3:])


def background_ms(ex, n=5):
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        background_png(ex.fig)
        times.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(times)


def main() -> None:
    ns = explorer_cases.namespace()
    print(f"{'explorer':22s} {'drag ms/event':>14s} {'orbit ms/msg':>13s} "
          f"{'/ 16.7 ms':>9s} {'background ms':>14s}")
    for name, _, label, orbit in explorer_cases.EXPLORERS:
        ex = explorer_cases.build(name, ns)
        _ = ex.widget  # displayed: frames are built from now on
        d = drag_ms(ex, label) if label else float("nan")
        o = orbit_ms(ex) if orbit else float("nan")
        worst = max(v for v in (d, o) if v == v) if (d == d or o == o) else float("nan")
        print(f"{name:22s} {d:14.2f} {o:13.2f} {worst / TARGET_MS:9.2f} "
              f"{background_ms(ex):14.1f}")
        plt.close("all")
    print("(median per pointer message, frame built; the background is re-rendered only "
          "when limits, titles or layout change)")


if __name__ == "__main__":
    main()
