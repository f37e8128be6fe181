"""Flattening throughput: output polyline points per second, Bézier and B-spline curves.

Level-by-level subdivision (`splinelab.curves._pieces`) against the depth-first recursion
it replaced (kept here as the reference: one Python call per piece), in one run; the point
counts must agree exactly. Target: >= 1M output points/s.

Run: python benchmarks/run.py bench_flatten
"""

from __future__ import annotations

import time

import numpy as np

import splinelab as sl
from splinelab import _bernstein as bern
from splinelab.geometry import segment_distances

ROUNDS = 3


def recursive(root, tol, max_depth=24):
    """The depth-first reference: accept a piece when its control points are within tol of
    its chord, otherwise split at 1/2."""
    out = [root[0]]
    stack = [(root, 0)]
    while stack:
        piece, depth = stack.pop()
        if depth >= max_depth or segment_distances(piece, piece[0], piece[-1]).max() <= tol:
            out.append(piece[-1])
            continue
        left, right = bern.split(piece, 0.5)
        stack.append((right, depth + 1))
        stack.append((left, depth + 1))
    return np.array(out)


def _median(f):
    f()
    ts = []
    for _ in range(ROUNDS):
        t0 = time.perf_counter()
        out = f()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts)), out


def run(seed=0):
    rng = np.random.default_rng(seed)
    bez = sl.Bezier(rng.random((6, 2)))
    bsp = sl.BSpline.clamped(rng.random((200, 2)), 3)
    cases = [
        ("Bezier degree 5, tol 1e-7", lambda: bez.flatten(1e-7),
         lambda: recursive(bez.control_points, 1e-7)),
        ("BSpline 200 ctrl, tol 1e-5", lambda: sl.ops.flatten(bsp, 1e-5),
         lambda: np.vstack([recursive(b.control_points, 1e-5)[(i > 0):]
                            for i, b in enumerate(bsp.to_bezier())])),
    ]
    rows = []
    for name, ours, ref in cases:
        t_ours, p_ours = _median(ours)
        t_ref, p_ref = _median(ref)
        assert p_ours.shape == p_ref.shape and np.allclose(p_ours, p_ref), name
        rows.append((name, len(p_ours), len(p_ours) / t_ours, len(p_ref) / t_ref, t_ref / t_ours))
    return rows


def main():
    print(f"{'case':28s} {'points':>8s} {'splinelab pts/s':>16s} {'recursive pts/s':>16s} "
          f"{'ratio':>7s}  (target >= 1e6 pts/s)")
    for name, n, ours, ref, ratio in run():
        print(f"{name:28s} {n:8d} {ours:16.3g} {ref:16.3g} {ratio:7.1f}")


if __name__ == "__main__":
    main()
