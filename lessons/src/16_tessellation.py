# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.8
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown] slideshow={"slide_type": "slide"}
# # 16 · Tessellation
#
# **Objectives.** After this lesson you can
#
# 1. turn a bicubic Bézier patch into a grid of points four ways (direct evaluation,
#    de Casteljau subdivision, forward differencing, central differencing) and derive the
#    difference schemes with SymPy;
# 2. count the additions and multiplications each method needs for a 9×9 grid, by running
#    it, and compare with the figures the notes quote;
# 3. refine adaptively to a flatness tolerance, see the cracks this opens between pieces refined
#    to different levels, and close them;
# 4. compute vertex normals for shading;
# 5. map the OpenGL evaluator calls of the notes (`glMap1f`, `glEvalCoord1f`, `glMap2f`,
#    `glEvalMesh2`) to splinelab calls and to today's tessellation shaders.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: the renderer only draws triangles, so every curved surface ends as a mesh.
# The question is how to get the points cheaply and where to put them. The notes (000) quote
# operation counts for a 9x9 grid; we recompute them by running instrumented code, and ours do
# not match theirs: use that to talk about what "cost" means and how to measure it honestly.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import numpy as np
import sympy as sp
import splinelab as sl
from splinelab.surfaces import AdaptiveTessellation, BezierPatch, grid_mesh
from splinelab.surfaces import tessellate as ts
from splinelab.lesson import check, check_close, check_equal

rng = np.random.default_rng(16)
t, d, h = sp.symbols("t d h", real=True)
c0, c1, c2, c3 = sp.symbols("c0:4")
cubic = c3 * t**3 + c2 * t**2 + c1 * t + c0        # one coordinate of any cubic

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Four ways to a grid
#
# * **Direct**: evaluate $\sum_i\sum_j B_i(u)B_j(v)P_{ij}$ at every grid point. Sharing the
#   Bernstein values and the row sums $C_i(v_l)$ along the grid ("amortized") saves most of it.
# * **de Casteljau subdivision**: halve the patch in $u$ and $v$ (midpoints only) three times:
#   64 sub-patches, whose corners are the 81 grid points.
# * **Forward differencing**: a cubic sampled at steps $h$ has constant third differences, so
#   after a start-up every new point costs three additions per coordinate.
# * **Central differencing** (notes): from the Taylor expansion, the midpoint of two known points
#   follows from their second derivatives; bisect three times.
#
# Both difference methods work on curves, so a patch is done as a *curve of curves*: first
# the four control curves (columns of the net) at the 9 values of $u$, then, for each of them,
# the curve in $v$ whose control points those are.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Deriving the difference schemes

# %% slideshow={"slide_type": "fragment"}
# forward differences of a cubic with step h at t = 0
Q = lambda x: cubic.subs(t, x)  # noqa: E731
D1 = sp.expand(Q(h) - Q(0))
D2 = sp.expand(Q(2 * h) - 2 * Q(h) + Q(0))
D3 = sp.expand(Q(3 * h) - 3 * Q(2 * h) + 3 * Q(h) - Q(0))
# central: Q(t-d) + Q(t+d) - 2 Q(t) against d² Q''(t)
Qpp = cubic.diff(t, 2)
central_gap = sp.expand(Q(t - d) + Q(t + d) - 2 * cubic - d**2 * Qpp)
D1, D2, D3, central_gap

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(D1, c3 * h**3 + c2 * h**2 + c1 * h, "Δ₁ = c₃h³ + c₂h² + c₁h")
check_equal(D2, 6 * c3 * h**3 + 2 * c2 * h**2, "Δ₂ = 6c₃h³ + 2c₂h²")
check_equal(D3, 6 * c3 * h**3, "Δ₃ = 6c₃h³: constant, no t left")
check_equal(central_gap, 0, "Q(t − d) + Q(t + d) = 2Q(t) + d²Q″(t) for a cubic")
check_equal(Qpp.subs(t, t - d) + Qpp.subs(t, t + d) - 2 * Qpp, 0,
            "Q″ is linear: its midpoint is the mean of its neighbours");

# %% [markdown] slideshow={"slide_type": "subslide"}
# So with $E = \tfrac{d^2}{2}Q''$: $E_m = \tfrac12(E_a + E_b)$ and $Q_m = \tfrac12(Q_a + Q_b) - E_m$,
# and after each bisection $d$ halves, so $E$ is scaled by $\tfrac14$. For a Bézier curve the
# start values are $Q''(0) = 6(P_0 - 2P_1 + P_2)$ and $Q''(1) = 6(P_1 - 2P_2 + P_3)$:

# %% slideshow={"slide_type": "fragment"}
P0, P1, P2, P3 = sp.symbols("P0:4")
bez = sum(
    sp.binomial(3, i) * t**i * (1 - t) ** (3 - i) * p
    for i, p in enumerate([P0, P1, P2, P3])
)
(
    bez.diff(t, 2).subs(t, 0).factor(),
    bez.diff(t, 2).subs(t, 1).factor(),
)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(bez.diff(t, 2).subs(t, 0), 6 * (P0 - 2 * P1 + P2), "Q″(0) = 6(P₀ − 2P₁ + P₂)")
check_equal(bez.diff(t, 2).subs(t, 1), 6 * (P1 - 2 * P2 + P3), "Q″(1) = 6(P₁ − 2P₂ + P₃)");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## All four give the same grid

# %% slideshow={"slide_type": "fragment"}
net = rng.normal(size=(4, 4, 3))
g = np.linspace(0, 1, 9)
reference = BezierPatch(net)(g, g)
grids = {
    "direct": ts.grid_direct(net, 8),
    "de Casteljau": ts.grid_de_casteljau(net, 3),
    "forward": ts.grid_forward(net, 8),
    "central": ts.grid_central(net, 3),
}
errors = {
    k: float(np.abs(x - reference).max()) for k, x in grids.items()
}
errors

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(all(e < 1e-12 for e in errors.values()), "all four grids equal the patch to 1e-12")
check(errors["forward"] >= errors["direct"],
      "forward differencing rounds at least as much as direct evaluation "
      f"({errors['forward']:.1e} against {errors['direct']:.1e}): each of its points depends on "
      "the ones before");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Counting the operations
#
# `operation_counts` runs each method on *counting numbers*: every `+`/`-` adds one to an
# addition counter and every `*`/`/` one to a multiplication counter. Nothing is typed in.

# %% slideshow={"slide_type": "subslide"} tags=["hide-input"]
from IPython.display import Markdown

table = ts.operation_counts(net)
# 51 / 116 per point, times 81
notes = {
    "direct (per point)": (81 * 51, 81 * 116),
    # their whole-grid figure
    "direct (amortized)": ts.NOTES_COUNTS["direct"],
    "central differencing": ts.NOTES_COUNTS["central"],
}
rows = [
    f"| {name} | {r['adds']} / {r['mults']} | "
    + (" / ".join(map(str, notes[name])) if name in notes else "—")
    + " |"
    for name, r in table.items()
]
Markdown(
    "| 9×9 grid, 3-D | ours: adds / mults | notes |\n|---|---|---|\n"
    + "\n".join(rows)
)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(all(np.allclose(r["grid"], reference, atol=1e-12) for r in table.values()),
      "every counted run produced the right grid")
per_point = table["direct (per point)"]
check_equal((per_point["adds"], per_point["mults"]), (81 * 47, 81 * 76),
            "our per-point direct evaluation: 47 adds and 76 mults per point, × 81")
check(per_point["adds"] < 81 * 51 and per_point["mults"] < 81 * 116,
      "below the notes' per-point 51 / 116 (× 81 = 4131 / 9396)")
check(notes["direct (amortized)"] != (81 * 51, 81 * 116)
      and all(a < b for a, b in zip(notes["direct (amortized)"], (81 * 51, 81 * 116))),
      "the notes' 3978 / 8586 is their amortized figure, below their own 81 × per-point")
amort, central = table["direct (amortized)"], table["central differencing"]
check(amort["adds"] < 3978 and amort["mults"] < 8586,
      "amortized against amortized: ours 1062 / 1476 is below the notes' 3978 / 8586")
check(central["adds"] < 1506 and central["mults"] < 1488,
      "central differencing: ours is below the notes' 1506 / 1488")
check_equal(table["de Casteljau"]["adds"], 21 * 12 * 6 * 3,
            "de Casteljau: 21 patch splits × 12 halvings × 6 midpoints × 3 coordinates");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Why our numbers differ from the notes'
#
# * **Direct, per point.** The notes give 51 additions and 116 multiplications for one point,
#   so $81 \cdot 51 = 4131$ and $81 \cdot 116 = 9396$ for the grid without sharing. We count 47 and
#   76 per point (8 multiplies and one addition for each set of Bernstein values, then rows
#   first: $4\cdot 12 + 12$ multiplies), $3807 / 6156$ for the grid.
# * **Direct, amortized.** Their $3978 / 8586$ is the *whole grid* with work shared along rows
#   and columns, a little below their own $4131 / 9396$. Sharing the Bernstein values and the
#   row sums $C_i(v_l)$ brings ours to $1062 / 1476$: compare that with $3978 / 8586$. Theirs
#   shares far less than it could; they do not show their accounting.
# * **Central differencing.** Our version keeps $E = \tfrac{d^2}{2}Q''$ pre-scaled, so a
#   midpoint costs 3 additions and 2 multiplications per coordinate, and we count 975 / 1014
#   against the notes' 1506 / 1488. The notes do not give their operation-level algorithm;
#   their scheme is at least as expensive as ours, which is enough for their point.
# * **What the counts leave out.** Halving is an exponent change, not a real multiply; memory
#   traffic (the notes' 4 KB limit) and vectorization decide real speed more than these counts.

# %% [markdown] slideshow={"slide_type": "notes"}
# Ask the class where forward differencing's 351 multiplies come from: start-up only. Its weak
# point is accumulated rounding, visible in the error table above; central differencing and
# de Casteljau only average, so they stay accurate.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Uniform vs adaptive subdivision
#
# A uniform grid spends as many triangles on flat parts as on curved ones. **Adaptive**
# subdivision splits a piece only while it is not flat: here the criterion is
# $\max_{ij}|P_{ij} - L(i/3, j/3)|$ with $L$ the bilinear quad of the corners, a guaranteed bound
# on the distance from the patch to that quad (linear precision + convex hull). Splits alternate
# in $u$ and $v$, as in the UCT Advanced Computer Graphics notes.

# %% slideshow={"slide_type": "fragment"}
bumpy = np.zeros((4, 4, 3))
side = np.linspace(0, 3, 4)
bumpy[..., 0], bumpy[..., 1] = np.meshgrid(side, side, indexing="ij")
# one raised corner
bumpy[3, 3, 2] = 2.0
leaves = ts.subdivide_adaptive(BezierPatch(bumpy), 0.02)
finest = min((lf.u1 - lf.u0) * (lf.v1 - lf.v0) for lf in leaves)
print(
    f"{len(leaves)} adaptive pieces; uniform: {int(1 / finest)}"
)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(len({lf.depth for lf in leaves}) > 1, "the pieces have different depths (finer near the corner)")
check(all(ts.flatness(lf.net) <= 0.02 for lf in leaves), "every piece is flat to 0.02")
check(len(leaves) < 1 / finest, "fewer pieces than a uniform grid at the finest size");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Cracks, and the fix
#
# Where a piece meets a neighbour that was split further, the neighbour has extra vertices on
# the common edge. The coarse piece's edge is a straight chord between its two corners; the
# finer side's vertices lie on the true curve. The gap between them is a **crack**. The fix
# (as in the Princeton COS 426 notes): give the coarse piece those extra vertices and triangulate it around its
# centre, so both sides share every edge.

# %% slideshow={"slide_type": "fragment"}
a_net = rng.normal(size=(4, 4, 3))
b_net = rng.normal(size=(4, 4, 3))
# C0 neighbours
b_net[0] = a_net[-1]
# a coarse, b fine
tess = AdaptiveTessellation([a_net, b_net], [1.0, 0.01])
gaps = tess.cracks()
print(f"{gaps.size} T-junctions, widest crack {gaps.max():.3f}")
v0, f0 = tess.mesh(stitch=False)
v1, f1 = tess.mesh(stitch=True)

# %% slideshow={"slide_type": "skip"} tags=["check"]
def open_edges(faces):
    """(edges on one triangle only, all edges) of a triangle list."""
    e = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    _, counts = np.unique(e, axis=0, return_counts=True)
    return int((counts == 1).sum()), len(counts)


check(gaps.max() > 1e-3, "tolerances 1 and 0.01: a crack wider than 10⁻³ opens")
check(open_edges(f0)[0] > open_edges(f1)[0], "stitching closes edges that were open")
n_open, n_edges = open_edges(f1)
check_equal(len(v1) - n_edges + len(f1), 1, "stitched: V − E + F = 1, one disc without holes");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Try it: tolerances, cracks, stitching
#
# Each slider sets one patch's flatness tolerance ($\log_{10}$). Make them different and look
# at the readout's widest crack; tick *stitch* to close it.

# %% slideshow={"slide_type": "subslide"}
from splinelab.widgets.surfaces import TessellationExplorer

tx = TessellationExplorer(
    BezierPatch(a_net), BezierPatch(b_net), tol_a=0.0, tol_b=-2.0
)
tx

# %% slideshow={"slide_type": "skip"} tags=["check"]
# the explorer driven from the kernel, then restored so the crack is there to study
check(tx.crack > 1e-3 and "widest crack" in tx.readout_text, "the explorer opens with a crack")
with tx.restoring():
    tx.controls["stitch"].value = True
    check("(stitched)" in tx.readout_text and len(tx.faces) == len(f1),
          "stitch on: the explorer shows the stitched mesh")
    tx.controls["tol_a"].value = -2.0                          # refine a as much as b
    check(len(tx.tess.leaves[0]) > len(tess.leaves[0]), "equal tolerances refine patch a")
check(not tx.controls["stitch"].value and tx.crack > 1e-3,
      "explorer back as it was: stitching off, the crack open");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Normals for shading
#
# Flat shading uses one normal per triangle; smooth (Gouraud, Phong) shading interpolates vertex
# normals. The best vertex normals come from the surface itself, $Q_u \times Q_v$ normalized,
# not from averaging the facets around a vertex (which lags behind on coarse meshes).

# %% slideshow={"slide_type": "fragment"}
sph = sl.surfaces.sphere()
verts, faces, normals = grid_mesh(sph, 9, 9, normals=True)
print(verts.shape, faces.shape, normals.shape)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_close(normals, verts, "unit sphere: the vertex normals from Q_u × Q_v are the points")
tri = verts[faces]
fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
good = np.linalg.norm(fn, axis=1) > 1e-12                  # pole triangles collapse
fn = fn[good] / np.linalg.norm(fn[good], axis=1, keepdims=True)
mid = tri[good].mean(axis=1)
cos = np.sum(fn * mid, axis=1) / np.linalg.norm(mid, axis=1)
check(np.all(cos > 0.9), "the facet normals point outward, within 26°");


# %% [markdown] slideshow={"slide_type": "slide"}
# ## From OpenGL evaluators to splinelab, and to shaders
#
# | OpenGL 1.x (UCT notes) | what it means | splinelab |
# |---|---|---|
# | `glMap1f(GL_MAP1_VERTEX_3, u1, u2, stride, order, pts)` | a Bézier curve with `order` = degree + 1 control points, each `stride` floats after the previous, parameter range [u1, u2] | `sl.Bezier(points)` |
# | `glEvalCoord1f(u)` | the point at $u$, mapped to $(u - u_1)/(u_2 - u_1)$ | `curve((u - u1) / (u2 - u1))` |
# | `glMapGrid1f(n, u1, u2)` + `glEvalMesh1(GL_LINE, 0, n)` | $n + 1$ evenly spaced points as a polyline | `curve(np.linspace(0, 1, n + 1))` |
# | `glMap2f(GL_MAP2_VERTEX_3, u1, u2, ustride, uorder, v1, v2, vstride, vorder, pts)` | a tensor-product Bézier patch | `BezierPatch(net)` |
# | `glMapGrid2f(nu, ..., nv, ...)` + `glEvalMesh2(GL_FILL, 0, nu, 0, nv)` | a uniform triangle grid | `grid_mesh(patch, nu + 1, nv + 1)` |
# | `glEnable(GL_AUTO_NORMAL)` | normals from the partials | `grid_mesh(..., normals=True)` |

# %% [markdown] slideshow={"slide_type": "subslide"}
# Today the same work runs on the GPU: a **tessellation control shader** chooses per-edge and
# inner tessellation levels (`gl_TessLevelOuter`, `gl_TessLevelInner`), the fixed tessellator
# generates $(u, v)$ = `gl_TessCoord`, and a **tessellation evaluation shader** evaluates the
# Bernstein sum there: direct evaluation, one vertex per invocation. Cracks are avoided the
# same way as above: two patches sharing an edge must compute the same outer level for it.

# %% slideshow={"slide_type": "subslide"}
def gl_map1(data, stride, order):
    """Read `order` points `stride` floats apart, as glMap1f."""
    flat = np.asarray(data, dtype=float)
    return sl.Bezier(
        np.stack(
            [flat[k * stride : k * stride + 3] for k in range(order)]
        )
    )


# 4 points interleaved with a colour: 6 floats per vertex
pts = rng.normal(size=(4, 3))
interleaved = np.hstack([pts, rng.uniform(size=(4, 3))]).ravel()
curve = gl_map1(interleaved, stride=6, order=4)
u1, u2 = 2.0, 5.0
# glEvalCoord1f(3.5)
u_gl = 3.5
curve((u_gl - u1) / (u2 - u1))

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_close(curve.control_points, pts, "glMap1f with stride 6 reads the four points")
check_close(curve((u_gl - u1) / (u2 - u1)), sl.Bezier(pts)(0.5),
            "glEvalCoord1f(3.5) on [2, 5] is the curve at 1/2")
verts, faces = grid_mesh(BezierPatch(net), 9, 9)            # glMapGrid2f(8, ..) + glEvalMesh2
check_close(verts.reshape(9, 9, 3), reference, "glEvalMesh2 on an 8 × 8 grid = grid_mesh(9, 9)");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. After the start-up, what does one more point cost with forward differencing?
# 2. Why does an adaptive tessellation of one patch have cracks even without a neighbour?
# 3. Two patches share an edge; one is split 3 times along it, the other once. How many extra
#    vertices does the coarse side take when stitching?
# 4. In a tessellation control shader, what must two patches agree on to avoid a crack?
#
# <details><summary>Answers</summary>
#
# 1. Three additions per coordinate ($Q \mathrel{+}= \Delta_1$, $\Delta_1 \mathrel{+}= \Delta_2$,
#    $\Delta_2 \mathrel{+}= \Delta_3$), no multiplications.
# 2. Its own leaves meet each other at different depths: the same T-junctions as between patches.
# 3. $2^3 - 2^1 = 6$ (the fine side has 7 interior edge vertices, the coarse side 1).
# 4. The outer tessellation level of the shared edge (and the same edge evaluation).
#
# </details>

# %% slideshow={"slide_type": "skip"} tags=["check"] jupyter={"outputs_hidden": true}
coef = dict(zip((c0, c1, c2, c3), rng.normal(size=4)))
step = 1 / 8
q, d1, d2, d3 = (float(x.subs(coef).subs(h, step)) for x in (c0, D1, D2, D3))
walked = [q]
for _ in range(8):                                         # additions only
    q, d1, d2 = q + d1, d1 + d2, d2 + d3
    walked.append(q)
exact = [float(cubic.subs(coef).subs(t, k * step)) for k in range(9)]
check_close(walked, exact, "answer 1: three additions per point walk the cubic exactly",
            atol=1e-12)
fine_edge = set(np.linspace(0, 1, 2**3 + 1)[1:-1].tolist())        # split 3 times
coarse_edge = set(np.linspace(0, 1, 2**1 + 1)[1:-1].tolist())      # split once
check(len(fine_edge) == 7 and coarse_edge <= fine_edge and len(fine_edge - coarse_edge) == 6,
      "answer 3: the fine side has 7 interior edge vertices, one of them the coarse side's "
      "only one: 6 extra")
one = AdaptiveTessellation(BezierPatch(bumpy), 0.02)
check(one.cracks().size > 0, "answer 2: one adaptively refined patch has cracks of its own");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/surface_patches/surface_patches.ipynb`: evaluate a bicubic patch in matrix form
# (task 1), the ingredient of every tessellation above. Before you hand it in, run
# `nbgrader validate surface_patches.ipynb` in its folder.
