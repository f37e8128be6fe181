"""Bicubic Bézier patch on a 1000 x 1000 grid: against writing its output array once, and
against geomdl's per-point evaluation rate, in one run.

* memory ratio = patch grid time / time to write an array of the output's shape once
  (allocate it and fill it by ``np.multiply(src, 1.0, out=out)``, one streaming pass, as the
  patch's own last product does); target <= 3. The patch evaluation writes its output in
  row blocks that stay in cache (`TensorPatch._evaluate_grid`).
* geomdl ratio = splinelab points per second / geomdl points per second, geomdl evaluating a
  sample of its own evaluation grid (``BSpline.Surface`` with ``evaluate`` on a
  ``sample_size``); target >= 1000.

Run: python benchmarks/run.py bench_surfaces
"""

from __future__ import annotations

import time

import numpy as np

from splinelab.surfaces import BezierPatch

N = 1000
ROUNDS = 9
GEOMDL_SIZE = 60            # geomdl evaluates 60 x 60 = 3600 points (pure Python)


def _median(f, rounds=ROUNDS):
    f()
    ts = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts))


def run(seed: int = 0) -> dict:
    rng = np.random.default_rng(seed)
    net = rng.normal(size=(4, 4, 3))
    patch = BezierPatch(net)
    u = np.linspace(0.0, 1.0, N)
    t_patch = _median(lambda: patch(u, u))
    src = np.ones((N, N, 3))

    def write_once():
        out = np.empty((N, N, 3))
        np.multiply(src, 1.0, out=out)
        return out

    def fill_once():  # the strictest baseline: allocate and write, nothing read
        out = np.empty((N, N, 3))
        out.fill(0.5)
        return out

    t_write = _median(write_once)
    t_fill = _median(fill_once)
    out = {"grid": f"{N}x{N}", "patch_s": t_patch, "write_s": t_write,
           "memory_ratio": t_patch / t_write, "fill_s": t_fill, "fill_ratio": t_patch / t_fill}
    try:
        from geomdl import BSpline
    except ImportError:  # pragma: no cover - bench extra not installed
        out["geomdl_ratio"] = None
        return out
    surf = BSpline.Surface()
    surf.degree_u = surf.degree_v = 3
    surf.ctrlpts2d = net.tolist()
    surf.knotvector_u = surf.knotvector_v = [0, 0, 0, 0, 1, 1, 1, 1]
    surf.sample_size = GEOMDL_SIZE

    def geomdl_eval():
        surf.reset(evalpts=True)
        return surf.evalpts

    t_geomdl = _median(geomdl_eval, rounds=3)
    pts = np.array(geomdl_eval())
    g = np.linspace(0.0, 1.0, GEOMDL_SIZE)
    out["geomdl_max_diff"] = float(np.abs(pts - patch(g, g).reshape(-1, 3)).max())
    rate_ours = N * N / t_patch
    rate_geomdl = GEOMDL_SIZE**2 / t_geomdl
    out.update(geomdl_s=t_geomdl, geomdl_points=GEOMDL_SIZE**2,
               geomdl_ratio=rate_ours / rate_geomdl)
    return out


def main() -> None:
    r = run()
    print(f"bicubic Bézier patch, {r['grid']} grid: {r['patch_s'] * 1e3:.1f} ms; "
          f"writing the output once: {r['write_s'] * 1e3:.1f} ms")
    print(f"  memory ratio (patch / copy into the output once) = {r['memory_ratio']:.2f}"
          "  (target <= 3)")
    print(f"  strict ratio (patch / allocate and fill the output, {r['fill_s'] * 1e3:.1f} ms)"
          f" = {r['fill_ratio']:.2f}  (target <= 3)")
    if r.get("geomdl_ratio") is None:
        print("  geomdl not installed: per-point ratio skipped")
        return
    print(f"  geomdl: {r['geomdl_points']} points in {r['geomdl_s'] * 1e3:.0f} ms "
          f"(max diff {r['geomdl_max_diff']:.1e}); rate ratio = {r['geomdl_ratio']:.0f}x "
          f"(target >= 1000)")


if __name__ == "__main__":
    main()
