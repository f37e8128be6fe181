"""Flattening throughput: output polyline points per second, Bézier and B-spline curves.

Level-by-level subdivision (`splinelab.curves._pieces`) against the depth-first recursion
it replaced (kept here as the reference: one Python call per piece), in one run; the point
counts must agree exactly. Target: >= 1M output points/s.

Neither peer library flattens adaptively, so the peer column is what it costs a peer to
produce a polyline of the same number of points by evaluating a uniform parameter grid:
`bezier.Curve.evaluate_multi` (compiled) for the Bézier curve, geomdl's `evaluate_list`
for the B-spline. ratio = peer time / splinelab time, medians of ROUNDS alternating runs.

Run: python benchmarks/run.py bench_flatten
"""

from __future__ import annotations

import numpy as np
from timing import median_times

import splinelab as sl
from splinelab import _bernstein as bern
from splinelab.geometry import segment_distances

ROUNDS = 5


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


def _bezier_peer(points, n):
    import bezier

    curve = bezier.Curve(np.asfortranarray(points.T), points.shape[0] - 1)
    t = np.linspace(0.0, 1.0, n)
    return lambda: curve.evaluate_multi(t)


def _geomdl_peer(spline, n):
    from geomdl import BSpline as GBSpline

    g = GBSpline.Curve()
    g.degree = spline.degree
    g.ctrlpts = spline.control_points.tolist()
    g.knotvector = spline.knots.tolist()
    t = np.linspace(0.0, 1.0, n).tolist()
    return lambda: g.evaluate_list(t)


def run(seed=0):
    rng = np.random.default_rng(seed)
    bez = sl.Bezier(rng.random((6, 2)))
    bsp = sl.BSpline.clamped(rng.random((200, 2)), 3)
    cases = [
        ("Bezier degree 5, tol 1e-7", lambda: bez.flatten(1e-7),
         lambda: recursive(bez.control_points, 1e-7),
         lambda n: ("bezier", _bezier_peer(bez.control_points, n))),
        ("BSpline 200 ctrl, tol 1e-5", lambda: sl.ops.flatten(bsp, 1e-5),
         lambda: np.vstack([recursive(b.control_points, 1e-5)[(i > 0):]
                            for i, b in enumerate(bsp.to_bezier())]),
         lambda n: ("geomdl", _geomdl_peer(bsp, n))),
    ]
    rows = []
    for name, ours, ref, make_peer in cases:
        p_ours, p_ref = ours(), ref()
        assert p_ours.shape == p_ref.shape and np.allclose(p_ours, p_ref), name
        n = len(p_ours)
        peer_name, peer = make_peer(n)
        t_ours, t_ref, t_peer = median_times([ours, ref, peer], ROUNDS)
        rows.append(dict(case=name, points=n, ours=n / t_ours, recursive=n / t_ref,
                         peer=peer_name, peer_rate=n / t_peer, ratio=t_peer / t_ours))
    return rows


def main():
    print(f"{'case':28s} {'points':>7s} {'splinelab pts/s':>16s} {'recursive pts/s':>16s} "
          f"{'peer (uniform grid)':>21s} {'ratio':>7s}")
    rows = run()
    for r in rows:
        peer = f"{r['peer']} {r['peer_rate']:.3g}"
        print(f"{r['case']:28s} {r['points']:7d} {r['ours']:16.3g} {r['recursive']:16.3g} "
              f"{peer:>21s} {r['ratio']:7.2f}")
    ok = all(r["ours"] >= 1e6 for r in rows)
    print("goal (>= 1e6 output points/s in every case):", "met" if ok else "NOT met")


if __name__ == "__main__":
    main()
