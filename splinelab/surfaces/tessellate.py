"""Tessellation of patches: four uniform grid methods with operation counts, adaptive
subdivision to a flatness tolerance, cracks and their fix, triangle meshes and OBJ.

Uniform methods for an (n+1) x (n+1) grid on a bicubic Bézier patch ([MESH], "Tessellation
by direct evaluation / de Casteljau / central differencing"; forward differencing as in
Foley–van Dam §11.2.9). Every method is written once with plain numpy operators, so the same
code runs on float arrays (fast) and on arrays of `Counted` numbers (each + or - adds one to
``OpCounter.adds``, each * or / to ``.mults``): `operation_counts` *runs* the methods on
counting numbers instead of quoting formulas.

* `grid_direct`: Q(u_k, v_l) = sum_i B_i(u_k) sum_j B_j(v_l) P_ij with the Bernstein values
  per point (``amortize=False``) or once per grid row/column (``amortize=True``).
* `grid_de_casteljau`: split the patch at u = 1/2 and v = 1/2 recursively (midpoints only);
  the corners of the 4^L sub-patches are the grid.
* `grid_forward`: forward differences of the four control curves, then of the n+1 v-curves.
* `grid_central`: central differencing ([MESH]; Foley–van Dam §11.2.9). A cubic satisfies
  Q(u-d) + Q(u+d) = 2 Q(u) + d² Q''(u) and Q''(u) = (Q''(u-d) + Q''(u+d)) / 2 (Taylor, Q'''' = 0),
  so with E = (d²/2) Q'' every midpoint costs E_m = (E_a + E_b)/2, Q_m = (Q_a + Q_b)/2 - E_m,
  and halving d scales E by 1/4.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_int, as_real, check_output_size
from .patches import BezierPatch, BicubicPatch

__all__ = [
    "Counted", "OpCounter", "grid_direct", "grid_de_casteljau", "grid_forward", "grid_central",
    "operation_counts", "NOTES_COUNTS", "flatness", "split_net", "Leaf", "subdivide_adaptive",
    "AdaptiveTessellation", "grid_mesh",
]

NOTES_COUNTS = {"direct": (3978, 8586), "central": (1506, 1488)}
"""(adds, multiplies) [MESH] quotes for a 9x9 grid of a bicubic Bézier patch."""


# --------------------------------------------------------------------------- counting
class Counted:
    """A real number that reports every arithmetic operation to its `OpCounter`.

    + and - count as additions, * and / as multiplications; negation (a sign flip) is free.
    """

    __slots__ = ("value", "counter")

    def __init__(self, value: Any, counter: Any) -> None:
        self.value = float(value)
        self.counter = counter

    def _new(self, value: Any, kind: Any) -> Any:
        if kind == "add":
            self.counter.adds += 1
        else:
            self.counter.mults += 1
        return Counted(value, self.counter)

    def __add__(self, o: Any) -> Any:
        return self._new(self.value + _val(o), "add")

    def __radd__(self, o: Any) -> Any:
        return self._new(_val(o) + self.value, "add")

    def __sub__(self, o: Any) -> Any:
        return self._new(self.value - _val(o), "add")

    def __rsub__(self, o: Any) -> Any:
        return self._new(_val(o) - self.value, "add")

    def __mul__(self, o: Any) -> Any:
        return self._new(self.value * _val(o), "mul")

    def __rmul__(self, o: Any) -> Any:
        return self._new(_val(o) * self.value, "mul")

    def __truediv__(self, o: Any) -> Any:
        return self._new(self.value / _val(o), "mul")

    def __neg__(self) -> Any:
        return Counted(-self.value, self.counter)

    def __float__(self) -> Any:
        return self.value

    def __repr__(self) -> str:
        return f"Counted({self.value!r})"


def _val(x: Any) -> Any:
    return x.value if isinstance(x, Counted) else x


class OpCounter:
    """Tallies additions and multiplications done by `Counted` numbers it wraps."""

    def __init__(self) -> None:
        self.adds = 0
        self.mults = 0

    def wrap(self, array: Any) -> np.ndarray:
        """An object array of `Counted` with the values of ``array``."""
        a = np.asarray(array, dtype=float)
        out = np.empty(a.shape, dtype=object)
        for idx, x in np.ndenumerate(a):
            out[idx] = Counted(x, self)
        return out

    @staticmethod
    def unwrap(array: Any) -> np.ndarray:
        a = np.asarray(array)
        if a.dtype != object:
            return a.astype(float)
        return np.vectorize(_val, otypes=[float])(a)

    @property
    def counts(self) -> tuple[int, int]:
        return self.adds, self.mults


# --------------------------------------------------------------------------- shared pieces
def _cubic_net(net: Any) -> Any:
    a = np.asarray(net)
    if a.dtype != object:
        a = np.asarray(net, dtype=float)
    if a.ndim != 3 or a.shape[:2] != (4, 4):
        raise ValueError(f"net must be a bicubic Bézier net of shape (4, 4, dim), got {a.shape}")
    return a


def _prepare(net: Any, counter: Any) -> Any:
    net = _cubic_net(net)
    return (counter.wrap(net) if counter is not None else net), (
        counter.wrap if counter is not None else (lambda x: np.asarray(x, dtype=float)))


def _finish(grid: Any, counter: Any) -> Any:
    return OpCounter.unwrap(grid) if counter is not None else grid


def _lincomb(weights: Any, points: Any) -> Any:
    """w_0 p_0 + w_1 p_1 + ... with exactly n multiplies and n - 1 adds per element."""
    acc = weights[0] * points[0]
    for w, p in zip(weights[1:], points[1:], strict=True):
        acc = acc + w * p
    return acc


def _bernstein3(t: Any) -> Any:
    """Cubic Bernstein values: s = 1 - t; (s²s, (3t)s², (3t²)s, t²t): 1 add, 8 multiplies."""
    s = 1.0 - t
    s2, t2 = s * s, t * t
    return [s2 * s, (3.0 * t) * s2, (3.0 * t2) * s, t2 * t]


def _intervals(n: int, name: str = "n") -> Any:
    n = as_int(n, name, minimum=1)
    check_output_size((n + 1) ** 2, name, "grid points")
    return n


def _levels(levels: Any) -> Any:
    levels = as_int(levels, "levels", minimum=0)
    check_output_size((9, 4, levels), "levels", "grid points")
    return levels


# --------------------------------------------------------------------------- uniform grids
def grid_direct(net: Any, n: int = 8, *, amortize: bool = True,
                counter: OpCounter | None = None) -> Any:
    """(n+1, n+1, dim) grid Q(k/n, l/n) by the double Bernstein sum ([MESH], direct).

    amortize=False evaluates the basis for every point; True once per parameter value,
    the row sums C_i(v_l) = sum_j B_j(v_l) P_ij once per (i, l).
    """
    p, wrap = _prepare(net, counter)
    n = _intervals(n)
    t = wrap(np.linspace(0.0, 1.0, n + 1))
    if amortize:
        bu = bv = _bernstein3(t)
        rows = [_lincomb([b[:, None] for b in bv], list(p[i])) for i in range(4)]  # (n+1, d)
        grid = _lincomb([b[:, None, None] for b in bu], [r[None] for r in rows])
    else:
        uu, vv = np.repeat(t, n + 1), np.tile(t, n + 1)   # one (u, v) pair per point
        bu, bv = _bernstein3(uu), _bernstein3(vv)
        rows = [_lincomb([b[:, None] for b in bv], list(p[i])) for i in range(4)]
        grid = _lincomb([b[:, None] for b in bu], rows).reshape(n + 1, n + 1, -1)
    return _finish(grid, counter)


def _halve(c: Any, axis: Any) -> Any:
    """de Casteljau at t = 1/2 along ``axis`` (midpoints only): (left, right) nets."""
    c = np.moveaxis(c, axis, 0)
    row = list(c)
    left, right = [row[0]], [row[-1]]
    for _ in range(len(row) - 1):
        row = [(a + b) * 0.5 for a, b in zip(row[:-1], row[1:], strict=True)]
        left.append(row[0])
        right.append(row[-1])
    return (np.moveaxis(np.stack(left), 0, axis), np.moveaxis(np.stack(right[::-1]), 0, axis))


def split_net(net: Any, axis: int) -> Any:
    """Halves of a Bézier net split at 1/2 in u (axis=0) or v (axis=1), by de Casteljau."""
    return _halve(np.asarray(net), axis)


def grid_de_casteljau(net: Any, levels: int = 3, *, counter: OpCounter | None = None) -> Any:
    """(2^L + 1)² grid: the corners of the 4^L sub-patches of recursive halving."""
    p, _ = _prepare(net, counter)
    levels = _levels(levels)
    patches = p[None, None]                                   # (pu, pv, 4, 4, d)
    for _ in range(levels):
        a, b = _halve(patches, 2)                             # split in u
        patches = np.stack([a, b], axis=1).reshape(-1, *patches.shape[1:])
        a, b = _halve(patches, 3)                             # then each half in v
        patches = np.stack([a, b], axis=2).reshape(patches.shape[0], -1, *patches.shape[2:])
    k = patches.shape[0]
    grid = np.empty((k + 1, k + 1, p.shape[2]), dtype=p.dtype)
    grid[:-1, :-1] = patches[:, :, 0, 0]
    grid[-1, :-1] = patches[-1, :, 3, 0]
    grid[:-1, -1] = patches[:, -1, 0, 3]
    grid[-1, -1] = patches[-1, -1, 3, 3]
    return _finish(grid, counter)


def _forward_curves(ctrl: Any, n: int) -> Any:
    """Points at t = k/n, k = 0..n, of the cubic Bézier curves with control points ctrl[0..3].

    Power form a t³ + b t² + c t + d; with h = 1/n: Δ1 = a h³ + b h² + c h, Δ2 = 6a h³ + 2b h²,
    Δ3 = 6a h³; each step Q += Δ1, Δ1 += Δ2, Δ2 += Δ3 (the last steps skip unused updates).
    """
    p0, p1, p2, p3 = ctrl
    h = 1.0 / n
    h2, h3 = h * h, h * h * h              # grid constants (not per coordinate, not counted)
    a = (p3 - p0) + 3.0 * (p1 - p2)
    b = 3.0 * ((p0 + p2) - 2.0 * p1)
    c = 3.0 * (p1 - p0)
    ah3, bh2 = h3 * a, h2 * b
    d1 = (ah3 + bh2) + h * c
    d3 = 6.0 * ah3
    d2 = d3 + 2.0 * bh2
    out, q = [p0], p0
    for k in range(1, n + 1):
        q = q + d1
        out.append(q)
        if k < n:
            d1 = d1 + d2
        if k < n - 1:
            d2 = d2 + d3
    return np.stack(out)


def _central_curves(ctrl: Any, levels: Any) -> Any:
    """Points at t = k/2^L of cubic Bézier curves by central differencing (see module doc).

    Start: Q(0) = P0, Q(1) = P3, E = (d²/2) Q'' with d = 1/2: E(0) = (3/4)(P0 - 2P1 + P2),
    E(1) = (3/4)(P1 - 2P2 + P3).
    """
    p0, p1, p2, p3 = ctrl
    q = np.stack([p0, p3])
    e = np.stack([((p0 + p2) - 2.0 * p1) * 0.75, ((p1 + p3) - 2.0 * p2) * 0.75])
    for level in range(levels):
        em = (e[:-1] + e[1:]) * 0.5
        qm = (q[:-1] + q[1:]) * 0.5 - em
        q = _interleave(q, qm)
        if level < levels - 1:
            e = _interleave(e, em) * 0.25      # the next level's half step is d/2
    return q


def _interleave(a: Any, b: Any) -> Any:
    out = np.empty((a.shape[0] + b.shape[0], *a.shape[1:]), dtype=a.dtype)
    out[0::2], out[1::2] = a, b
    return out


def _curves_of_curves(p: Any, march: Any) -> Any:
    """March the 4 control curves in u (rows of P as points), then every v-curve."""
    ctrl_u = march([p[k] for k in range(4)])                  # (n+1, 4, d): C_j(u_k)
    return march([ctrl_u[:, j] for j in range(4)]).swapaxes(0, 1)   # (u, v, d)


def grid_forward(net: Any, n: int = 8, *, counter: OpCounter | None = None) -> Any:
    """(n+1)² grid by forward differencing the control curves, then the v-curves."""
    p, _ = _prepare(net, counter)
    n = _intervals(n)
    return _finish(_curves_of_curves(p, lambda c: _forward_curves(c, n)), counter)


def grid_central(net: Any, levels: int = 3, *, counter: OpCounter | None = None) -> Any:
    """(2^L + 1)² grid by central differencing (curves, then across)."""
    p, _ = _prepare(net, counter)
    levels = _levels(levels)
    return _finish(_curves_of_curves(p, lambda c: _central_curves(c, levels)), counter)


def operation_counts(net: ArrayLike | None = None, levels: int = 3) -> dict[str, dict[Any, Any]]:
    """Run every method on `Counted` numbers for the (2^L+1)² grid of a bicubic Bézier net.

    Parameters
    ----------
    net : array_like, shape (4, 4, dim), optional
        Control net; defaults to a fixed random net (seed 0).
    levels : int
        L: the grid has n = 2^L intervals per side.

    Returns
    -------
    dict
        {method: {"adds", "mults", "grid"}}; the grids are returned so callers can check that
        all methods computed the same points.

    Examples
    --------
    >>> import numpy as np
    >>> runs = operation_counts(levels=3)                 # 9 x 9 grid, as in [MESH]
    >>> grids = [r["grid"] for r in runs.values()]
    >>> grids[0].shape, all(np.allclose(g, grids[0]) for g in grids)
    ((9, 9, 3), True)
    >>> runs["central differencing"]["mults"] < runs["direct (per point)"]["mults"]
    True
    """
    levels = _levels(levels)
    if net is None:
        net = np.random.default_rng(0).normal(size=(4, 4, 3))
    n = 2**levels
    runs: dict[str, Any] = {
        "direct (per point)": lambda c: grid_direct(net, n, amortize=False, counter=c),
        "direct (amortized)": lambda c: grid_direct(net, n, amortize=True, counter=c),
        "de Casteljau": lambda c: grid_de_casteljau(net, levels, counter=c),
        "forward differencing": lambda c: grid_forward(net, n, counter=c),
        "central differencing": lambda c: grid_central(net, levels, counter=c),
    }
    out = {}
    for name, run in runs.items():
        c = OpCounter()
        grid = run(c)
        out[name] = {"adds": c.adds, "mults": c.mults, "grid": grid}
    return out


# --------------------------------------------------------------------------- adaptive
def _bilinear_gap(net: Any) -> Any:
    p = np.asarray(net, dtype=float)
    n, m = p.shape[0] - 1, p.shape[1] - 1
    s = np.linspace(0, 1, n + 1)[:, None, None]
    t = np.linspace(0, 1, m + 1)[None, :, None]
    lin = ((1 - s) * (1 - t) * p[0, 0] + s * (1 - t) * p[-1, 0]
           + (1 - s) * t * p[0, -1] + s * t * p[-1, -1])
    return np.linalg.norm(p - lin, axis=-1)


def flatness(net: Any) -> float:
    """max_ij |P_ij - L(i/n, j/m)|, L the bilinear patch of the corners.

    L has Bézier control points L(i/n, j/m) (linear precision), so Q - L is the Bézier
    patch of the differences and, by the convex hull property, |Q - L| <= flatness(net)
    everywhere: a bound on how far the patch strays from its corner quadrilateral.
    """
    return float(_bilinear_gap(net).max())


@dataclass(frozen=True, eq=False)
class Leaf:
    """A sub-patch of adaptive subdivision: its parameter box, Bézier net and depth."""

    u0: float
    u1: float
    v0: float
    v1: float
    net: np.ndarray
    depth: int

    def corners(self) -> Any:
        """((u, v), point) for the corners in counter-clockwise parameter order."""
        p = self.net
        return [((self.u0, self.v0), p[0, 0]), ((self.u1, self.v0), p[-1, 0]),
                ((self.u1, self.v1), p[-1, -1]), ((self.u0, self.v1), p[0, -1])]


def _bezier_net(patch: Any) -> Any:
    if isinstance(patch, BicubicPatch):
        patch = patch.to_bezier()
    if isinstance(patch, BezierPatch):
        return np.asarray(patch.control_points, dtype=float)
    arr = np.asarray(patch, dtype=float) if not hasattr(patch, "domain") else None
    if arr is None or arr.ndim != 3:
        raise TypeError(f"patch must be a BezierPatch, BicubicPatch or (n_u, n_v, dim) net, "
                        f"got {type(patch).__name__}")
    return arr


def subdivide_adaptive(patch: Any, tol: float, *, max_depth: int = 12) -> list[Leaf]:
    """Split a Bézier patch at parameter midpoints, alternating u and v ([UCT]), until
    each piece's `flatness` is at most ``tol`` (or ``max_depth`` splits were made)."""
    net = _bezier_net(patch)
    tol = as_real(tol, "tol", positive=True)
    max_depth = as_int(max_depth, "max_depth", minimum=0)
    leaves, stack = [], [(0.0, 1.0, 0.0, 1.0, net, 0)]
    while stack:
        u0, u1, v0, v1, p, depth = stack.pop()
        if depth >= max_depth or flatness(p) <= tol:
            leaves.append(Leaf(u0, u1, v0, v1, p, depth))
            continue
        if depth % 2 == 0:
            a, b = _halve(p, 0)
            um = 0.5 * (u0 + u1)
            stack += [(um, u1, v0, v1, b, depth + 1), (u0, um, v0, v1, a, depth + 1)]
        else:
            a, b = _halve(p, 1)
            vm = 0.5 * (v0 + v1)
            stack += [(u0, u1, vm, v1, b, depth + 1), (u0, u1, v0, vm, a, depth + 1)]
    return leaves




EDGES = ("u0", "u1", "v0", "v1")


def _edge_row(net: Any, edge: Any) -> Any:
    return {"u0": net[0], "u1": net[-1], "v0": net[:, 0], "v1": net[:, -1]}[edge]


def _edge_param(edge: Any, s: Any) -> Any:
    """(u, v) of parameter s along an edge of [0, 1]²."""
    return {"u0": (0.0, s), "u1": (1.0, s), "v0": (s, 0.0), "v1": (s, 1.0)}[edge]


def _on_edge(edge: Any, uv: Any) -> Any:
    u, v = uv
    return {"u0": u == 0.0, "u1": u == 1.0, "v0": v == 0.0, "v1": v == 1.0}[edge]


def _shared_edges(nets: Any, tol: float = 1e-12) -> Any:
    """(a, edge_a, b, edge_b, reversed) for every pair of nets whose edge rows coincide."""
    out = []
    for a in range(len(nets)):
        for b in range(a + 1, len(nets)):
            for ea in EDGES:
                ra = _edge_row(nets[a], ea)
                for eb in EDGES:
                    rb = _edge_row(nets[b], eb)
                    if ra.shape != rb.shape:
                        continue
                    scale = tol * max(1.0, float(np.abs(ra).max()))
                    for rev in (False, True):
                        if np.abs(ra - (rb[::-1] if rev else rb)).max() <= scale:
                            out.append((a, ea, b, eb, rev))
    return out


class AdaptiveTessellation:
    """Adaptive subdivision of one or more Bézier patches into a triangle mesh.

    ``tol``: one flatness tolerance or one per patch (patches refined to different levels
    are where cracks appear). `mesh(stitch=False)` triangulates every leaf as two triangles
    of its corners: where a neighbour (in the same patch or across a shared edge) was split
    further, its extra edge vertices are T-junctions and the surface shows a crack between
    the coarse edge's chord and the finer side's points (`cracks`). `mesh(stitch=True)` is
    the fix ([COS426]): the coarse leaf takes the finer side's vertices into its boundary
    and is triangulated as a fan around its centre point, so every interior edge is shared
    by exactly two triangles.

    Parameters
    ----------
    patches : patch or list of patches
        Bézier patches (or patches convertible to a Bézier net).
    tol : float or array_like
        Flatness tolerance (see `flatness`), one for all patches or one per patch.
    max_depth : int
        Maximum number of splits of a leaf.

    Examples
    --------
    A flat patch is already within tolerance: one leaf, two triangles, no cracks.

    >>> import numpy as np
    >>> from splinelab.surfaces import BezierPatch
    >>> u, v = np.meshgrid(np.linspace(0, 1, 4), np.linspace(0, 1, 4), indexing="ij")
    >>> t = AdaptiveTessellation(BezierPatch(np.stack([u, v, 0 * u], -1)), 0.01)
    >>> vertices, faces = t.mesh()
    >>> len(t.leaves[0]), vertices.shape, faces.shape, t.cracks().size
    (1, (4, 3), (2, 3), 0)
    """

    def __init__(self, patches: Any, tol: float, *, max_depth: int = 12) -> None:
        if not isinstance(patches, (list, tuple)):
            patches = [patches]
        self.nets = [_bezier_net(p) for p in patches]
        tols = np.broadcast_to(np.asarray(tol, dtype=float), (len(self.nets),))
        self.leaves = [subdivide_adaptive(n, float(t), max_depth=max_depth)
                       for n, t in zip(self.nets, tols, strict=True)]
        self.shared = _shared_edges(self.nets)
        self._own = [self._vertices(leaves) for leaves in self.leaves]
        self._all = self._exchange()

    @staticmethod
    def _vertices(leaves: Any) -> Any:
        verts: dict[Any, Any] = {}
        for leaf in leaves:
            for uv, p in leaf.corners():
                verts.setdefault(uv, p)
        return verts

    def _exchange(self) -> Any:
        """Each patch's vertices plus those its neighbours put on a shared edge."""
        out = [dict(v) for v in self._own]
        for a, ea, b, eb, rev in self.shared:
            for (src, es, dst, ed) in ((b, eb, a, ea), (a, ea, b, eb)):
                for uv, p in self._own[src].items():
                    if _on_edge(es, uv):
                        s = uv[1] if es[0] == "u" else uv[0]
                        out[dst].setdefault(_edge_param(ed, 1.0 - s if rev else s), p)
        return out

    def _boundary(self, leaf: Any, verts: Any, params: Any) -> Any:
        """The leaf's boundary loop (counter-clockwise in (u, v)) with the vertices that lie
        inside its edges; returns [(uv, point, is_extra, edge_index)]."""
        loop = []
        u, v = params[:, 0], params[:, 1]
        edges = [(v == leaf.v0) & (u > leaf.u0) & (u < leaf.u1), (u == leaf.u1) & (v > leaf.v0)
                 & (v < leaf.v1), (v == leaf.v1) & (u > leaf.u0) & (u < leaf.u1),
                 (u == leaf.u0) & (v > leaf.v0) & (v < leaf.v1)]
        keys = [params[:, 0], params[:, 1], -params[:, 0], -params[:, 1]]
        for k, (uv, p) in enumerate(leaf.corners()):
            loop.append((uv, p, False, k))
            idx = np.flatnonzero(edges[k])
            for i in idx[np.argsort(keys[k][idx])]:
                q = (float(params[i, 0]), float(params[i, 1]))
                loop.append((q, verts[q], True, k))
        return loop

    def _loops(self) -> Any:
        for pi, leaves in enumerate(self.leaves):
            verts = self._all[pi]
            params = np.array(list(verts), dtype=float)
            for leaf in leaves:
                yield pi, leaf, self._boundary(leaf, verts, params)

    def cracks(self) -> np.ndarray:
        """Width of the crack at every T-junction of the unstitched mesh: the distance from the
        finer side's vertex to the coarse leaf's edge chord.

        Returns
        -------
        ndarray, shape (n_t_junctions,)

        Examples
        --------
        >>> import numpy as np
        >>> from splinelab.surfaces import BezierPatch
        >>> u, v = np.meshgrid(np.linspace(0, 1, 4), np.linspace(0, 1, 4), indexing="ij")
        >>> AdaptiveTessellation(BezierPatch(np.stack([u, v, 0 * u], -1)), 0.01).cracks().size
        0
        """
        gaps = []
        for _, _leaf, loop in self._loops():
            corners = [p for _, p, extra, _ in loop if not extra]
            for _, q, extra, k in loop:
                if extra:
                    a, b = corners[k], corners[(k + 1) % 4]
                    ab = b - a
                    t = np.clip(np.dot(q - a, ab) / max(np.dot(ab, ab), 1e-300), 0.0, 1.0)
                    gaps.append(float(np.linalg.norm(q - (a + t * ab))))
        return np.array(gaps)

    def mesh(self, *, stitch: bool = True) -> tuple[Any, ...]:
        """The leaves as a triangle mesh, vertices shared by equal coordinates.

        Parameters
        ----------
        stitch : bool
            Split the coarse side of every T-junction so that no crack remains.

        Returns
        -------
        (ndarray, ndarray)
            Vertices (n, dim) and integer faces (m, 3).

        Examples
        --------
        >>> import numpy as np
        >>> from splinelab.surfaces import BezierPatch
        >>> u, v = np.meshgrid(np.linspace(0, 1, 4), np.linspace(0, 1, 4), indexing="ij")
        >>> flat = AdaptiveTessellation(BezierPatch(np.stack([u, v, 0 * u], -1)), 0.01)
        >>> vertices, faces = flat.mesh()
        >>> vertices.shape, faces.shape
        ((4, 3), (2, 3))
        """
        index: dict[tuple[float, ...], int] = {}
        points: list[np.ndarray] = []
        faces: list[tuple[int, int, int]] = []

        def vid(p: Any) -> Any:
            key = tuple(np.asarray(p, dtype=float))
            if key not in index:
                index[key] = len(points)
                points.append(np.asarray(p, dtype=float))
            return index[key]

        for _, leaf, loop in self._loops():
            if stitch and any(extra for *_, extra, _ in loop):
                centre = vid(_halve(_halve(leaf.net, 0)[1], 1)[0][0, -1])  # Q(mid, mid)
                ring = [vid(p) for _, p, _, _ in loop]
                faces += [(centre, ring[i], ring[(i + 1) % len(ring)]) for i in range(len(ring))]
            else:
                c = [vid(p) for _, p in leaf.corners()]
                faces += [(c[0], c[1], c[2]), (c[0], c[2], c[3])]
        f = np.array(faces, dtype=np.int64).reshape(-1, 3)
        # a collapsed edge (a pole) makes triangles with a repeated vertex: drop them
        keep = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])
        return np.array(points), f[keep]


# --------------------------------------------------------------------------- meshes
def grid_mesh(surface: Any, nu: int = 20, nv: int = 20, *, normals: bool = False) -> Any:
    """Uniform triangle mesh of any Surface: vertices (nu*nv, dim), faces (2(nu-1)(nv-1), 3)
    ordered so that each triangle's normal follows Q_u x Q_v; with ``normals=True`` also
    the unit surface normals at the vertices (for smooth shading).

    Parameters
    ----------
    surface : Surface
        The surface to sample on its `grid_parameters`.
    nu, nv : int
        Number of samples in u and v.
    normals : bool
        Also return the unit normals at the vertices.

    Returns
    -------
    vertices : ndarray, shape (nu*nv, dim)
        Q(u_i, v_j) at index i*nv + j.
    faces : ndarray of int, shape (2(nu-1)(nv-1), 3)
        Triangles (a, b, c) and (a, c, d) of every grid quad.
    vertex_normals : ndarray, shape (nu*nv, 3)
        Only with ``normals=True``.

    Examples
    --------
    The net of Q(u, v) = (u, v, uv): a 3 x 3 grid has 9 vertices, 2·2·2 = 8 triangles, and its
    centre vertex is Q(1/2, 1/2) = (1/2, 1/2, 1/4).

    >>> import numpy as np
    >>> from splinelab.surfaces import BezierPatch
    >>> u, v = np.meshgrid(np.linspace(0, 1, 4), np.linspace(0, 1, 4), indexing="ij")
    >>> vertices, faces = grid_mesh(BezierPatch(np.stack([u, v, u * v], -1)), 3, 3)
    >>> vertices.shape, faces.shape, vertices[4].tolist()
    ((9, 3), (8, 3), [0.5, 0.5, 0.25])
    """
    u, v = surface.grid_parameters(nu, nv)
    pts = surface(u, v).reshape(-1, surface.dim)
    i, j = np.meshgrid(np.arange(u.size - 1), np.arange(v.size - 1), indexing="ij")
    a = (i * v.size + j).ravel()
    b, c, d = a + v.size, a + v.size + 1, a + 1
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    if not normals:
        return pts, faces
    return pts, faces, surface.normal(u, v).reshape(-1, 3)
