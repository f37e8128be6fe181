"""Measure what [CS325] claims: the work each query costs and the storage of each scheme.

Work is the number of stored array elements a query reads (each representation's
``touched`` counter); time is wall-clock per call. Both are averaged over the same random
sample of vertices, edges and faces for every scheme. ``comparison_table`` returns plain
rows (list of dicts) so a lesson builds its table from measurements, and ``growth`` tells
which queries cost a constant amount and which grow with the mesh ([CS325]'s "easy" and
"hard" operations).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from .._validate import as_count
from .core import Mesh, check_mesh
from .representations import QUERIES, REPRESENTATIONS, Representation

__all__ = ["measure_queries", "storage", "comparison_table", "growth"]

_ARG = {"vertex_edges": "v", "vertex_faces": "v", "move_vertex": "v", "edge_faces": "e",
        "edge_vertices": "e", "face_edges": "f", "face_vertices": "f"}


def _sample(n: int, k: int, rng: Any) -> np.ndarray:
    return rng.choice(n, size=min(k, n), replace=False) if n else np.zeros(0, dtype=int)


def measure_queries(rep: Representation, n_samples: int = 20,
                    seed: int = 0) -> list[dict[Any, Any]]:
    """One row per query: mean elements touched and mean seconds per call on ``n_samples``
    random elements (``move_vertex`` moves each sampled vertex to where it already is).

    Parameters
    ----------
    rep : Representation
        The stored mesh (its ``touched`` counter is restored afterwards).
    n_samples : int
        Number of random elements per query.
    seed : int
        Seed of the sample.

    Returns
    -------
    list of dict
        Rows with ``representation``, ``query``, ``touched``, ``seconds``, ``samples``.

    Raises
    ------
    TypeError
        If ``rep`` is not a `Representation`.

    Examples
    --------
    One row per query, in ``QUERIES`` order, each averaged over the 5 sampled elements:

    >>> from splinelab.mesh import HalfEdge, cube
    >>> rows = measure_queries(HalfEdge.from_mesh(cube()), n_samples=5)
    >>> [r["query"] for r in rows][:3], rows[0]["samples"]
    (['vertex_edges', 'edge_faces', 'vertex_faces'], 5)
    """
    if not isinstance(rep, Representation):
        raise TypeError(f"rep must be a Representation, got {type(rep).__name__}")
    n_samples = as_count(n_samples, "n_samples", minimum=1)
    rng = np.random.default_rng(seed)
    ids = {"v": _sample(rep.n_vertices, n_samples, rng),
           "e": _sample(rep.n_edges, n_samples, rng),
           "f": _sample(rep.n_faces, n_samples, rng)}
    rows = []
    for q in QUERIES:
        elems = [int(i) for i in ids[_ARG[q]]]
        args = [(i, rep.position(i)) if q == "move_vertex" else (i,) for i in elems]
        before = rep.touched
        start = time.perf_counter()
        for a in args:
            getattr(rep, q)(*a)
        seconds = time.perf_counter() - start
        work = rep.touched - before
        rep.touched = before
        n = max(len(args), 1)
        rows.append({"representation": rep.name, "query": q, "touched": work / n,
                     "seconds": seconds / n, "samples": len(args)})
    return rows


def storage(mesh: Mesh, classes: Any = REPRESENTATIONS) -> list[dict[Any, Any]]:
    """Bytes of each scheme's arrays for ``mesh`` (schemes that cannot hold it are skipped).

    Parameters
    ----------
    mesh : Mesh
        The mesh to store.
    classes : sequence of type
        The schemes to try.

    Returns
    -------
    list of dict
        Rows with ``representation``, ``nbytes`` and ``arrays`` (bytes per array).

    Examples
    --------
    A polygon list stores every corner's coordinates: the cube's 24 corners x 3 float64 =
    576 bytes, plus 7 int32 offsets.

    >>> from splinelab.mesh import PolygonList, cube
    >>> storage(cube(), [PolygonList])[0]["arrays"]
    {'corners': 576, 'offsets': 28}
    """
    rows = []
    for cls in classes:
        try:
            rep = cls.from_mesh(mesh)
        except ValueError:
            continue
        rows.append({"representation": rep.name, "nbytes": rep.nbytes,
                     "arrays": {k: int(a.nbytes) for k, a in rep.arrays().items()}})
    return rows


def comparison_table(mesh: Mesh, classes: Any = REPRESENTATIONS, n_samples: int = 20,
                     seed: int = 0) -> list[dict[Any, Any]]:
    """One row per scheme: ``representation``, ``nbytes``, and for every query q its mean
    elements touched ``q`` and mean microseconds ``q + "_us"``.

    Parameters
    ----------
    mesh : Mesh
        The mesh every scheme stores.
    classes : sequence of type
        The schemes (each must be able to hold ``mesh``).
    n_samples, seed : int
        As in `measure_queries`.

    Returns
    -------
    list of dict
        One row per scheme.

    Raises
    ------
    TypeError
        If ``mesh`` is not a `Mesh`.

    Examples
    --------
    >>> from splinelab.mesh import FaceVertex, HalfEdge, cube
    >>> table = comparison_table(cube(), [FaceVertex, HalfEdge], n_samples=4)
    >>> [row["representation"] for row in table], "vertex_faces_us" in table[0]
    (['face-vertex', 'half-edge'], True)
    """
    check_mesh(mesh)
    table = []
    for cls in classes:
        rep = cls.from_mesh(mesh)
        row = {"representation": rep.name, "nbytes": rep.nbytes}
        for r in measure_queries(rep, n_samples, seed):
            row[r["query"]] = r["touched"]
            row[r["query"] + "_us"] = r["seconds"] * 1e6
        table.append(row)
    return table


def growth(small: list[dict[Any, Any]], large: list[dict[Any, Any]], size_ratio: float,
           tol: float = 0.1) -> dict[tuple[str, str], str]:
    """Classify each (scheme, query) from two comparison tables of meshes whose sizes differ
    by ``size_ratio``: "constant" if the work changed by less than ``tol`` (relative),
    "grows" if it grew at least half as fast as the mesh (log ratio), else "slow growth".

    Parameters
    ----------
    small, large : list of dict
        `comparison_table` rows for the smaller and the larger mesh.
    size_ratio : float
        Size of the larger mesh over the smaller.
    tol : float
        Relative change still counted as constant.

    Returns
    -------
    dict
        {(scheme, query): "constant" | "slow growth" | "grows"}.

    Examples
    --------
    On a torus 4 times as large, a half-edge vertex walk costs the same (every vertex has
    valence 4), while a polygon list scans all corners.

    >>> from splinelab.mesh import HalfEdge, PolygonList, torus_grid
    >>> small, large = (comparison_table(torus_grid(n, n // 2), [PolygonList, HalfEdge])
    ...                 for n in (8, 16))
    >>> g = growth(small, large, 4.0)
    >>> g[("half-edge", "vertex_faces")], g[("polygon list", "vertex_faces")]
    ('constant', 'grows')
    """
    out = {}
    big = {r["representation"]: r for r in large}
    for row in small:
        other = big[row["representation"]]
        for q in QUERIES:
            a, b = row[q], other[q]
            ratio = b / a if a else float("inf")
            if abs(ratio - 1) <= tol:
                kind = "constant"
            elif np.log(ratio) >= 0.5 * np.log(size_ratio):
                kind = "grows"
            else:
                kind = "slow growth"
            out[(row["representation"], q)] = kind
    return out
