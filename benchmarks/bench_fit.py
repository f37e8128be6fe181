"""B-spline fitting (splinelab.fit) against scipy.interpolate on the same data and knots.

Global interpolation vs make_interp_spline(u, Q, k=3, t=knots) and free-end least squares vs
make_lsq_spline(u, Q, knots, k=3). The two are timed alternately (`timing.median_times`,
7 rounds); the table gives each one's median time per fit and the ratio of the medians,
scipy / splinelab (> 1 means splinelab is faster), and the largest difference of the two
curves at 5,000 parameters. Run on a quiet machine: ``python benchmarks/bench_fit.py``.
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import make_interp_spline, make_lsq_spline
from timing import median_times

import splinelab.fit as fit


def _row(label, ours, peer, t):
    err = np.abs(ours()(t) - peer()(t)).max()
    mine, theirs = median_times([ours, peer])
    print(f"{label:40s} {mine * 1e3:10.3f} {theirs * 1e3:10.3f} {theirs / mine:8.2f} "
          f"{err:11.1e}")


def main():
    rng = np.random.default_rng(0)
    t = np.linspace(0, 1, 5000)
    print(f"{'case':40s} {'splinelab':>10s} {'scipy':>10s} {'ratio':>8s} {'max |diff|':>11s}")
    print(f"{'':40s} {'ms':>10s} {'ms':>10s}")
    for n in (100, 1000, 10000):
        q = np.cumsum(rng.normal(size=(n, 3)), axis=0)
        u = fit.parameters(q, "centripetal")
        kv = fit.averaging_knots(u, 3)
        _row(f"interpolation, cubic 3D, {n} points",
             lambda q=q, u=u, kv=kv: fit.interpolate(q, 3, params=u, knots=kv),
             lambda q=q, u=u, kv=kv: make_interp_spline(u, q, k=3, t=kv), t)
    for m, n_ctrl in ((1000, 20), (10000, 100)):
        q = np.cumsum(rng.normal(size=(m, 3)), axis=0)
        u = fit.parameters(q)
        kv = fit.approximation_knots(u, n_ctrl, 3)
        _row(f"least squares, {m} points, {n_ctrl} ctrl",
             lambda q=q, u=u, kv=kv, n=n_ctrl: fit.least_squares(
                 q, n, 3, params=u, knots=kv, interpolate_ends=False),
             lambda q=q, u=u, kv=kv: make_lsq_spline(u, q, kv, k=3), t)


if __name__ == "__main__":
    main()
