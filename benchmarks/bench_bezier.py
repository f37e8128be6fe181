"""Bézier evaluation against the `bezier` package (compiled Fortran), in one run.

Cases: a cubic in 3D at 1e6 parameters and a degree-20 curve in 3D at 1e5 parameters.
The two evaluators are timed alternately (median of several rounds) and the throughput
ratio bezier_time / splinelab_time is printed (>= 1 means splinelab is at least as fast),
together with each one's largest error against exact rational de Casteljau evaluation
on a subsample, relative to the largest control-point coordinate.

Run: python benchmarks/run.py bench_bezier
"""

from __future__ import annotations

import numpy as np
from timing import median_times

import splinelab as sl
from splinelab._bernstein import exact_evaluate

CASES = [(3, 1_000_000), (20, 100_000)]
ROUNDS = 15
N_EXACT = 2000


def run(seed: int = 0) -> list[dict]:
    import bezier

    rng = np.random.default_rng(seed)
    rows = []
    for degree, m in CASES:
        pts = rng.uniform(-1, 1, (degree + 1, 3))
        t = rng.random(m)
        ours = sl.Bezier(pts)
        peer = bezier.Curve(np.asfortranarray(pts.T), degree)
        t_ours, t_peer = median_times([lambda c=ours, t=t: c(t),
                                        lambda c=peer, t=t: c.evaluate_multi(t)], ROUNDS)
        sub = t[:N_EXACT]
        exact = exact_evaluate(pts, sub)
        scale = np.abs(pts).max()
        err_ours = float(np.abs(ours(sub) - exact).max() / scale)
        err_peer = float(np.abs(peer.evaluate_multi(sub).T - exact).max() / scale)
        rows.append(dict(degree=degree, m=m, splinelab_s=t_ours, bezier_s=t_peer,
                         ratio=t_peer / t_ours, err_splinelab=err_ours, err_bezier=err_peer))
    return rows


def main() -> None:
    rows = run()
    print(f"{'case':<22}{'splinelab ms':>13}{'bezier ms':>11}{'ratio':>8}"
          f"{'err splinelab':>15}{'err bezier':>12}")
    for r in rows:
        name = f"degree {r['degree']}, 3D, {r['m']:.0e}"
        print(f"{name:<22}{1e3 * r['splinelab_s']:>13.2f}{1e3 * r['bezier_s']:>11.2f}"
              f"{r['ratio']:>8.2f}{r['err_splinelab']:>15.2e}{r['err_bezier']:>12.2e}")
    ok = all(r["ratio"] >= 1.0 and r["err_splinelab"] <= 1e-14 for r in rows)
    print("goal (ratio >= 1.0 and error <= 1e-14 in every case):", "met" if ok else "NOT met")


if __name__ == "__main__":
    main()
