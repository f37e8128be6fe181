"""B-spline fitting (splinelab.fit) against scipy.interpolate on the same data and knots.

Global interpolation vs make_interp_spline(u, Q, k=3, t=knots) and free-end least squares vs
make_lsq_spline(u, Q, knots, k=3), timings alternating, median of REPEATS runs;
ratio = scipy time / splinelab time (> 1 means splinelab is faster).
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import make_interp_spline, make_lsq_spline
from timing import ratio

import splinelab.fit as fit


def main():
    rng = np.random.default_rng(0)
    t = np.linspace(0, 1, 5000)
    print(f"{'case':48s} {'ratio vs scipy':>15s} {'max |diff|':>12s}")
    for n in (100, 1000, 10000):
        q = np.cumsum(rng.normal(size=(n, 3)), axis=0)
        u = fit.parameters(q, "centripetal")
        kv = fit.averaging_knots(u, 3)
        ours = lambda q=q, u=u, kv=kv: fit.interpolate(q, 3, params=u, knots=kv)  # noqa: E731
        peer = lambda q=q, u=u, kv=kv: make_interp_spline(u, q, k=3, t=kv)  # noqa: E731
        err = np.abs(ours()(t) - peer()(t)).max()
        print(f"{f'interpolation, cubic 3D, {n} points':48s} {ratio(ours, peer):15.2f} {err:12.1e}")
    for m, n_ctrl in ((1000, 20), (10000, 100)):
        q = np.cumsum(rng.normal(size=(m, 3)), axis=0)
        u = fit.parameters(q)
        kv = fit.approximation_knots(u, n_ctrl, 3)
        ours = lambda q=q, u=u, kv=kv, n=n_ctrl: fit.least_squares(  # noqa: E731
            q, n, 3, params=u, knots=kv, interpolate_ends=False)
        peer = lambda q=q, u=u, kv=kv: make_lsq_spline(u, q, kv, k=3)  # noqa: E731
        err = np.abs(ours()(t) - peer()(t)).max()
        label = f"least squares, {m} points, {n_ctrl} ctrl"
        print(f"{label:48s} {ratio(ours, peer):15.2f} {err:12.1e}")


if __name__ == "__main__":
    main()
