"""Meshes at scale: splinelab.mesh against trimesh on the same meshes, in one run.

Small table (icosphere(5), 20,480 triangles): every row builds its mesh object from the same
(V, 3) / (F, 3) arrays inside the timed call, for both libraries (trimesh caches results on
the object, so a fresh ``Trimesh(process=False)`` per call is the fair comparison):

* mesh      ``Mesh(v, f)``                    vs ``Trimesh(v, f, process=False)``
* subdivide ``split_triangles``               vs ``trimesh.remesh.subdivide(v, f)``
* adjacency edge table, faces per edge, vertex neighbours (``Adjacency``)
                                              vs ``face_adjacency`` + ``vertex_neighbors``
* normals   ``face_normals``                  vs ``Trimesh.face_normals``
* OBJ write ``dumps_obj``                     vs ``trimesh.exchange.obj.export_obj``
* OBJ read  ``loads_obj``                     vs ``trimesh.exchange.obj.load_obj``
* half-edge ``HalfEdge.from_mesh``            vs trimesh's ``face_adjacency`` (it has no
  half-edge structure; its nearest equivalent: the pairs of faces across each edge)

ratio = median over interleaved runs of splinelab s / trimesh s (< 1: splinelab faster);
the Mesh(v, f) row compares validation (ours) with trimesh's constructor, which only stores
the arrays and checks nothing. Large meshes: the half-edge build of
icosphere(8) (1,310,720 triangles; target <= 2 s, peak memory by tracemalloc over the
arrays' bytes, target <= 2) and Catmull–Clark throughput on a 512 x 512 quad torus (262,144
quads -> 1,048,576 output faces; target >= 1M output faces / s). Medians of several runs.

Run: python benchmarks/run.py bench_mesh
"""

from __future__ import annotations

import io
import time
import tracemalloc

import numpy as np

import splinelab.mesh as M
from splinelab.mesh._adjacency import Adjacency

SMALL_RUNS = 9
LARGE_RUNS = 3


def _median(f, runs):
    f()
    ts = []
    for _ in range(runs):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts))


def small_rows(level: int = 5, runs: int = SMALL_RUNS) -> list[tuple]:
    mesh = M.icosphere(level)
    v, f = np.array(mesh.vertices), np.array(mesh.face_array)
    text = M.dumps_obj(mesh)
    ours = {
        "Mesh(v, f)": lambda: M.Mesh(v, f),
        "split_triangles": lambda: M.split_triangles(M.Mesh(v, f)),
        "adjacency": lambda: Adjacency(M.Mesh(v, f)),
        "face normals": lambda: M.face_normals(M.Mesh(v, f)),
        "OBJ write": lambda: M.dumps_obj(mesh),
        "OBJ read": lambda: M.loads_obj(text),
        "half-edge build": lambda: M.HalfEdge.from_mesh(M.Mesh(v, f)),
        "Catmull–Clark": lambda: M.catmull_clark(M.Mesh(v, f)),
    }
    try:
        import trimesh
        from trimesh.exchange import obj as tobj
    except ImportError:  # pragma: no cover - bench extra not installed
        trimesh = None
    theirs = {}
    if trimesh is not None:
        def fresh():
            return trimesh.Trimesh(v, f, process=False)

        tm = fresh()

        def adjacency():
            t = fresh()
            return t.face_adjacency, t.vertex_neighbors

        theirs = {
            "Mesh(v, f)": fresh,
            "split_triangles": lambda: trimesh.remesh.subdivide(v, f),
            "adjacency": adjacency,
            "face normals": lambda: fresh().face_normals,
            "OBJ write": lambda: tobj.export_obj(tm),
            "OBJ read": lambda: tobj.load_obj(io.StringIO(text)),
            "half-edge build": lambda: fresh().face_adjacency,
        }
    rows = []
    for name, fn in ours.items():
        if name not in theirs:
            rows.append((name, _median(fn, runs), None, None))
            continue
        fn(), theirs[name]()
        pairs = []
        for _ in range(runs):           # interleaved, so a burst of load hits both sides
            t0 = time.perf_counter()
            fn()
            t1 = time.perf_counter()
            theirs[name]()
            t2 = time.perf_counter()
            pairs.append((t1 - t0, t2 - t1))
        a, b = np.array(pairs).T
        rows.append((name, float(np.median(a)), float(np.median(b)), float(np.median(a / b))))
    return rows


def half_edge_large(level: int = 8, runs: int = LARGE_RUNS) -> dict:
    mesh = M.icosphere(level)
    v, f = np.array(mesh.vertices), np.array(mesh.face_array)
    del mesh
    t = _median(lambda: M.HalfEdge.from_mesh(M.Mesh(v, f)), runs)
    fresh = M.Mesh(v, f)
    tracemalloc.start()
    he = M.HalfEdge.from_mesh(fresh)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    table = sum(getattr(fresh.edge_table, k).nbytes
                for k in ("edges", "corner_edge", "forward"))
    out = {"faces": len(f), "seconds": t, "peak": peak, "nbytes": he.nbytes, "table": table}
    try:
        import trimesh
        out["trimesh_face_adjacency"] = _median(
            lambda: trimesh.Trimesh(v, f, process=False).face_adjacency, runs)
    except ImportError:  # pragma: no cover
        out["trimesh_face_adjacency"] = None
    return out


def catmull_clark_large(n: int = 512, runs: int = LARGE_RUNS) -> dict:
    torus = M.torus_grid(n, n)
    v, f = np.array(torus.vertices), np.array(torus.face_array)
    t = _median(lambda: M.catmull_clark(M.Mesh(v, f)), runs)
    out_faces = 4 * len(f)
    return {"in_faces": len(f), "out_faces": out_faces, "seconds": t,
            "rate": out_faces / t}


def main() -> None:
    print(f"icosphere(5), 20,480 triangles; medians of {SMALL_RUNS} interleaved runs")
    print(f"  {'operation':18s} {'splinelab s':>12s} {'trimesh s':>10s} {'ratio':>7s}")
    for name, ours, theirs, ratio in small_rows():
        t = f"{theirs:10.4f}" if theirs else f"{'—':>10s}"
        r = f"{ratio:7.2f}" if theirs else f"{'—':>7s}"
        print(f"  {name:18s} {ours:12.4f} {t} {r}")
    h = half_edge_large()
    print(f"half-edge build, icosphere(8), {h['faces']:,} triangles: {h['seconds']:.2f} s "
          "(target <= 2 s)")
    print(f"  peak memory {h['peak'] / 1e6:.0f} MB = {h['peak'] / h['nbytes']:.2f} x the "
          f"half-edge arrays ({h['nbytes'] / 1e6:.0f} MB; target <= 2), of which "
          f"{h['table'] / 1e6:.0f} MB is the edge table the mesh keeps: "
          f"{(h['peak'] - h['table']) / h['nbytes']:.2f} x without it")
    if h["trimesh_face_adjacency"]:
        print(f"  trimesh face_adjacency on the same mesh: {h['trimesh_face_adjacency']:.2f} s "
              f"(ratio {h['seconds'] / h['trimesh_face_adjacency']:.2f})")
    c = catmull_clark_large()
    print(f"Catmull–Clark, {c['in_faces']:,} quads -> {c['out_faces']:,} faces: "
          f"{c['seconds']:.2f} s = {c['rate'] / 1e6:.2f} M output faces / s (target >= 1)")


if __name__ == "__main__":
    main()
