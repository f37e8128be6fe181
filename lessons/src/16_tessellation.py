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
D1 = sp.expand(cubic.subs(t, h) - cubic.subs(t, 0))
D2 = sp.expand(cubic.subs(t, 2 * h) - 2 * cubic.subs(t, h) + cubic.subs(t, 0))
D3 = sp.expand(sp.expand((cubic.subs(t, 3 * h) - 3 * cubic.subs(t, 2 * h)
                          + 3 * cubic.subs(t, h) - cubic.subs(t, 0))))
assert D1 == sp.expand(c3 * h**3 + c2 * h**2 + c1 * h)
assert D2 == sp.expand(6 * c3 * h**3 + 2 * c2 * h**2)
assert D3 == 6 * c3 * h**3                        # constant: no t left
# central differences: Q(t-d) + Q(t+d) = 2 Q(t) + d² Q''(t), and Q'' is linear
Qpp = cubic.diff(t, 2)
assert sp.expand(cubic.subs(t, t - d) + cubic.subs(t, t + d) - 2 * cubic - d**2 * Qpp) == 0
assert sp.expand(Qpp.subs(t, t - d) + Qpp.subs(t, t + d) - 2 * Qpp) == 0

# %% [markdown] slideshow={"slide_type": "fragment"}
# So with $E = \tfrac{d^2}{2}Q''$: $E_m = \tfrac12(E_a + E_b)$ and $Q_m = \tfrac12(Q_a + Q_b) - E_m$,
# and after each bisection $d$ halves, so $E$ is scaled by $\tfrac14$. For a Bézier curve the
# start values are $Q''(0) = 6(P_0 - 2P_1 + P_2)$ and $Q''(1) = 6(P_1 - 2P_2 + P_3)$:

# %% slideshow={"slide_type": "fragment"}
P0, P1, P2, P3 = sp.symbols("P0:4")
bez = sum(sp.binomial(3, i) * t**i * (1 - t) ** (3 - i) * p for i, p in enumerate([P0, P1, P2, P3]))
assert sp.expand(bez.diff(t, 2).subs(t, 0) - 6 * (P0 - 2 * P1 + P2)) == 0
assert sp.expand(bez.diff(t, 2).subs(t, 1) - 6 * (P1 - 2 * P2 + P3)) == 0

# %% [markdown] slideshow={"slide_type": "slide"}
# ## All four give the same grid

# %% slideshow={"slide_type": "fragment"}
net = rng.normal(size=(4, 4, 3))
g = np.linspace(0, 1, 9)
reference = BezierPatch(net)(g, g)
grids = {"direct": ts.grid_direct(net, 8), "de Casteljau": ts.grid_de_casteljau(net, 3),
         "forward": ts.grid_forward(net, 8), "central": ts.grid_central(net, 3)}
for name, grid in grids.items():
    assert np.allclose(grid, reference, atol=1e-12), name
# forward differencing accumulates rounding (each point depends on all before it)
errors = {k: float(np.abs(x - reference).max()) for k, x in grids.items()}
assert errors["forward"] >= errors["direct"]
errors

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Counting the operations
#
# `operation_counts` runs each method on *counting numbers*: every `+`/`-` adds one to an
# addition counter and every `*`/`/` one to a multiplication counter. Nothing is typed in.

# %% slideshow={"slide_type": "fragment"}
table = ts.operation_counts(net)
rows = [f"| {name} | {r['adds']} | {r['mults']} |" for name, r in table.items()]
notes = ts.NOTES_COUNTS
rows += [f"| notes: direct | {notes['direct'][0]} | {notes['direct'][1]} |",
         f"| notes: central differencing | {notes['central'][0]} | {notes['central'][1]} |"]
from IPython.display import Markdown
Markdown("| method (9×9 grid, 3D) | additions | multiplications |\n|---|---|---|\n" + "\n".join(rows))

# %% slideshow={"slide_type": "fragment"}
for r in table.values():
    assert np.allclose(r["grid"], reference, atol=1e-12)
per_point = table["direct (per point)"]
assert (per_point["adds"], per_point["mults"]) == (81 * 47, 81 * 76)
central = table["central differencing"]
assert central["adds"] < notes["central"][0] and central["mults"] < notes["central"][1]
# the notes' direct figures factor as 81 points x 106 multiplies and 81 x 49 + 9 adds
assert notes["direct"][1] == 81 * 106 and notes["direct"][0] == 81 * 49 + 9
# de Casteljau: 21 patch splits x 12 curve halvings x 6 midpoints x 3 coordinates
assert table["de Casteljau"]["adds"] == 21 * 12 * 6 * 3

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Why our numbers differ from the notes'
#
# * **Direct.** We count 47 additions and 76 multiplications per point (8 multiplies and one
#   addition for each set of Bernstein values, then rows first: $4\cdot 12 + 12$ multiplies).
#   The notes say 51 and 116 per point and $3978 = 81\cdot49 + 9$, $8586 = 81\cdot106$ for the
#   grid, which fits a per-point sum that multiplies $B_i(u)\,B_j(v)\,P_{ij}$ separately for each
#   of the 16 terms and 3 coordinates ($96$) plus basis work; they do not show their accounting.
#   Sharing work along the grid ("amortized") brings direct evaluation to about 1060 additions
#   and 1480 multiplications: already below the notes' central-differencing figure.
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
# subdivision splits a piece only while it is not flat: here the test is
# $\max_{ij}|P_{ij} - L(i/3, j/3)|$ with $L$ the bilinear quad of the corners, a guaranteed bound
# on the distance from the patch to that quad (linear precision + convex hull). Splits alternate
# in $u$ and $v$ (notes 004).

# %% slideshow={"slide_type": "fragment"}
bumpy = np.zeros((4, 4, 3))
bumpy[..., 0], bumpy[..., 1] = np.meshgrid(np.linspace(0, 3, 4), np.linspace(0, 3, 4), indexing="ij")
bumpy[3, 3, 2] = 2.0                                       # one raised corner
leaves = ts.subdivide_adaptive(BezierPatch(bumpy), 0.02)
depths = sorted({lf.depth for lf in leaves})
assert len(depths) > 1                                     # finer near the raised corner
assert all(ts.flatness(lf.net) <= 0.02 for lf in leaves)
# a uniform grid fine enough everywhere needs the finest leaves' size everywhere
finest = min((lf.u1 - lf.u0) * (lf.v1 - lf.v0) for lf in leaves)
assert len(leaves) < 1 / finest
len(leaves), int(1 / finest)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Cracks, and the fix
#
# Where a piece meets a neighbour that was split further, the neighbour has extra vertices on
# the common edge. The coarse piece's edge is a straight chord between its two corners; the
# finer side's vertices lie on the true curve. The gap between them is a **crack**. The fix
# (notes 002): give the coarse piece those extra vertices and triangulate it around its
# centre, so both sides share every edge.

# %% slideshow={"slide_type": "fragment"}
a_net = rng.normal(size=(4, 4, 3))
b_net = rng.normal(size=(4, 4, 3))
b_net[0] = a_net[-1]                                       # C0 neighbours
tess = AdaptiveTessellation([a_net, b_net], [1.0, 0.01])   # a coarse, b fine
gaps = tess.cracks()
assert gaps.max() > 1e-3
print(f"{gaps.size} T-junctions, widest crack {gaps.max():.3f}")

def open_edges(faces):
    e = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    _, counts = np.unique(e, axis=0, return_counts=True)
    return int((counts == 1).sum()), len(counts)

v0, f0 = tess.mesh(stitch=False)
v1, f1 = tess.mesh(stitch=True)
assert open_edges(f0)[0] > open_edges(f1)[0]
n_open, n_edges = open_edges(f1)
assert len(v1) - n_edges + len(f1) == 1                   # stitched: one disc, no holes

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Try it: tolerances, cracks, stitching
#
# Each slider sets one patch's flatness tolerance ($\log_{10}$). Make them different and look
# at the readout's widest crack; tick *stitch* to close it.

# %% slideshow={"slide_type": "fragment"}
from splinelab.widgets.surfaces import TessellationExplorer

tx = TessellationExplorer(BezierPatch(a_net), BezierPatch(b_net), tol_a=0.0, tol_b=-2.0)
tx

# %% slideshow={"slide_type": "fragment"}
# exercise the explorer from the kernel
assert tx.crack > 1e-3 and "widest crack" in tx.readout_text
tx.controls["stitch"].value = True
assert "(stitched)" in tx.readout_text
assert len(tx.faces) == len(f1)
tx.controls["tol_a"].value = -2.0                          # refine a as much as b
assert len(tx.tess.leaves[0]) > len(tess.leaves[0])

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Normals for shading
#
# Flat shading uses one normal per triangle; smooth (Gouraud, Phong) shading interpolates vertex
# normals. The best vertex normals come from the surface itself, $Q_u \times Q_v$ normalized,
# not from averaging the facets around a vertex (which lags behind on coarse meshes).

# %% slideshow={"slide_type": "fragment"}
sph = sl.surfaces.sphere()
verts, faces, normals = grid_mesh(sph, 9, 9, normals=True)
assert np.allclose(normals, verts)                         # unit sphere: n = Q
tri = verts[faces]
fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
good = np.linalg.norm(fn, axis=1) > 1e-12                  # pole triangles collapse
fn = fn[good] / np.linalg.norm(fn[good], axis=1, keepdims=True)
cos = np.sum(fn * tri[good].mean(axis=1), axis=1) / np.linalg.norm(tri[good].mean(axis=1), axis=1)
assert np.all(cos > 0.9)                                   # facets point outward, roughly


# %% [markdown] slideshow={"slide_type": "slide"}
# ## From OpenGL evaluators to splinelab, and to shaders
#
# | OpenGL 1.x (notes 004) | what it means | splinelab |
# |---|---|---|
# | `glMap1f(GL_MAP1_VERTEX_3, u1, u2, stride, order, pts)` | a Bézier curve with `order` = degree + 1 control points, each `stride` floats after the previous, parameter range [u1, u2] | `sl.Bezier(points)` |
# | `glEvalCoord1f(u)` | the point at $u$, mapped to $(u - u_1)/(u_2 - u_1)$ | `curve((u - u1) / (u2 - u1))` |
# | `glMapGrid1f(n, u1, u2)` + `glEvalMesh1(GL_LINE, 0, n)` | $n + 1$ evenly spaced points as a polyline | `curve(np.linspace(0, 1, n + 1))` |
# | `glMap2f(GL_MAP2_VERTEX_3, u1, u2, ustride, uorder, v1, v2, vstride, vorder, pts)` | a tensor-product Bézier patch | `BezierPatch(net)` |
# | `glMapGrid2f(nu, ..., nv, ...)` + `glEvalMesh2(GL_FILL, 0, nu, 0, nv)` | a uniform triangle grid | `grid_mesh(patch, nu + 1, nv + 1)` |
# | `glEnable(GL_AUTO_NORMAL)` | normals from the partials | `grid_mesh(..., normals=True)` |
#
# Today the same work runs on the GPU: a **tessellation control shader** chooses per-edge and
# inner tessellation levels (`gl_TessLevelOuter`, `gl_TessLevelInner`), the fixed tessellator
# generates $(u, v)$ = `gl_TessCoord`, and a **tessellation evaluation shader** evaluates the
# Bernstein sum there: direct evaluation, one vertex per invocation. Cracks are avoided the
# same way as above: two patches sharing an edge must compute the same outer level for it.

# %% slideshow={"slide_type": "fragment"}
def gl_map1(data, stride, order):
    """Read control points the way glMap1f does: `order` points, `stride` floats apart."""
    flat = np.asarray(data, dtype=float)
    return sl.Bezier(np.stack([flat[k * stride:k * stride + 3] for k in range(order)]))

# 4 points stored interleaved with a colour (6 floats per vertex): stride 6
pts = rng.normal(size=(4, 3))
interleaved = np.hstack([pts, rng.uniform(size=(4, 3))]).ravel()
curve = gl_map1(interleaved, stride=6, order=4)
assert np.allclose(curve.control_points, pts)
u1, u2 = 2.0, 5.0
u_gl = 3.5                                                  # glEvalCoord1f(3.5)
assert np.allclose(curve((u_gl - u1) / (u2 - u1)), sl.Bezier(pts)(0.5))
patch = BezierPatch(net)
verts, faces = grid_mesh(patch, 9, 9)                       # glMapGrid2f(8, ..) + glEvalMesh2
assert np.allclose(verts.reshape(9, 9, 3), reference)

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

# %% slideshow={"slide_type": "fragment"}
assert 2**3 - 1 - (2**1 - 1) == 6
one = AdaptiveTessellation(BezierPatch(bumpy), 0.02)
assert one.cracks().size > 0

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/source/surface_patches`: evaluate a bicubic patch in matrix form (task 1), the
# ingredient of every tessellation above. Release it with `make release`; check your work with
# `nbgrader validate surface_patches.ipynb`.
