"""B-spline and NURBS evaluation against scipy.interpolate.BSpline (and geomdl), one run.

Timings alternate between the libraries and the median ratio is quoted:
ratio = peer time / splinelab time (> 1 means splinelab is faster).
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import BSpline as ScipyBSpline
from timing import ratio, timed

import splinelab as sl

M = 10**6


def clamped_knots(n, degree, interior):
    return np.r_[[0.0] * (degree + 1), interior, [1.0] * (degree + 1)]


def main():
    rng = np.random.default_rng(0)
    n, p = 100, 3
    pts = rng.normal(size=(n, 3))
    cases = {
        "uniform interior knots": clamped_knots(n, p, np.linspace(0, 1, n - p + 1)[1:-1]),
        "random interior knots": clamped_knots(n, p, np.sort(rng.random(n - p - 1))),
    }
    sorted_t = np.linspace(0, 1, M)
    unsorted_t = rng.random(M)
    print(f"{'case':44s} {'ratio vs scipy':>15s} {'max |diff|':>12s}")
    for name, knots in cases.items():
        ours = sl.BSpline(knots, pts, p)
        peer = ScipyBSpline(knots, pts, p)
        for label, t in (("sorted", sorted_t), ("unsorted", unsorted_t)):
            r = ratio(lambda o=ours, x=t: o(x), lambda q=peer, x=t: q(x))
            err = np.abs(ours(t[:20000]) - peer(t[:20000])).max()
            print(f"cubic 3D, 100 ctrl, {name}, {label:8s} {r:15.2f} {err:12.1e}")
    circle = sl.NURBS.circle([0.0, 0.0], 1.0)
    h = circle.homogeneous
    peer = ScipyBSpline(h.knots, h.control_points, 2)

    def scipy_circle(t=unsorted_t):
        v = peer(t)
        return v[:, :2] / v[:, 2:]

    r = ratio(lambda: circle(unsorted_t), scipy_circle)
    err = np.abs(np.linalg.norm(circle(unsorted_t), axis=1) - 1).max()
    print(f"{'NURBS circle, 1e6 unsorted (radius error)':44s} {r:15.2f} {err:12.1e}")
    try:
        from geomdl import BSpline as GBSpline
    except ImportError:  # pragma: no cover - bench extra not installed
        print("geomdl not installed: skipped")
        return
    g = GBSpline.Curve()
    g.degree = p
    g.ctrlpts = pts.tolist()
    g.knotvector = cases["random interior knots"].tolist()
    few = np.sort(rng.random(2000))
    ours = sl.BSpline(cases["random interior knots"], pts, p)
    g_time = timed(lambda: g.evaluate_list(few.tolist()))
    o_time = timed(lambda: ours(few))
    # per-point rate ratio, splinelab at 1e6 points vs geomdl at 2000 points
    big = timed(lambda: ours(unsorted_t))
    print(f"{'geomdl per-point ratio (2000 pts vs 1e6)':44s} {g_time / 2000 / (big / M):15.0f}")
    print(f"{'geomdl ratio at the same 2000 points':44s} {g_time / o_time:15.0f}")


if __name__ == "__main__":
    main()
