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
# # 19 · Subdivision surfaces: Chaikin → Doo–Sabin → Catmull–Clark
#
# **Objectives.** After this lesson you can
#
# 1. derive Chaikin's corner cutting as knot insertion for the uniform quadratic B-spline, and
#    the cubic curve rules (1, 6, 1)/8 and (1, 1)/2 the same way (SymPy);
# 2. run Doo–Sabin as the notes describe it (centroids, new points, F-, E- and V-faces) and say
#    where the notes' wording of the new points is wrong, with the correction;
# 3. derive the Catmull–Clark weights on a regular grid as the tensor product of the cubic
#    rules, and do one step on a cube by hand: 26 vertices, 48 edges, 24 faces;
# 4. show numerically that on regular regions the meshes converge to the biquadratic
#    (Doo–Sabin) and bicubic (Catmull–Clark) B-spline surfaces, at the rate $O(h^2)$;
# 5. point out the extraordinary vertices and describe what happens there.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: the notes motivate subdivision surfaces with the sphere that cannot be made
# from non-degenerate patches, then give Doo–Sabin in one slide. The thread of this lesson:
# each scheme is a B-spline knot insertion where the mesh is regular, and a choice of weights
# where it is not. Start from curves (Chaikin, already met in lesson 11), derive everything
# with SymPy, then let the level slider show the limit surfaces.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

import splinelab as sl
import splinelab.symbolic as sls
from splinelab import mesh as M
from splinelab.lesson import check, check_close, check_equal
from splinelab.surfaces import BSplinePatch
from splinelab.widgets.mesh3d import SubdivisionExplorer

t = sp.Symbol("t")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: refine the control net, never evaluate a patch
#
# A B-spline curve or surface does not change when knots are inserted, but its control polygon
# moves closer to it. Insert a knot in the middle of every interval, again and again, and the
# control polygons converge to the curve. A *subdivision scheme* keeps only that refinement
# rule and throws away the patches: it applies the same local averaging to any polygon mesh,
# including ones no single tensor-product patch can cover (a closed sphere-like surface, a
# vertex where three or five faces meet). Where the mesh looks like a grid, the rule *is*
# knot insertion and the limit is the B-spline surface; elsewhere it is a designed weighting.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Chaikin = knot insertion for the quadratic B-spline
#
# A uniform quadratic segment is $Q(t) = T\,M_2\,G$ with $T = [t^2, t, 1]$ and three control
# points. Its left half $Q(t/2)$ is again such a segment, on control points $G' = S\,G$ with
# $S = M_2^{-1}\,\mathrm{diag}(\tfrac14, \tfrac12, 1)\,M_2$:

# %% slideshow={"slide_type": "fragment"}
M2 = sls.bspline_matrix(2)
S2 = M2.inv() * sp.diag(sp.Rational(1, 4), sp.Rational(1, 2), 1) * M2
S2

# %% slideshow={"slide_type": "skip"} tags=["check"]
T2 = sp.Matrix([[t**2, t, 1]])
G = sp.Matrix(sp.symbols("P0:3"))
check_equal((T2.subs(t, t / 2) * M2 * G)[0], (T2 * M2 * S2 * G)[0],
            "Q(t/2) with G is the segment with S·G: the left half, exactly")
q = sp.Rational(1, 4)
check_equal(S2, sp.Matrix([[3 * q, q, 0], [q, 3 * q, 0], [0, 3 * q, q]]),
            "S = [[3/4, 1/4, 0], [1/4, 3/4, 0], [0, 3/4, 1/4]]: Chaikin's cut points");

# %% [markdown] slideshow={"slide_type": "fragment"}
# The rows are the notes' cut points at $\tfrac14$ and $\tfrac34$ of each leg: corner cutting
# *is* midpoint knot insertion, so the polygons converge to the quadratic B-spline. Numerically,
# the distance to the curve shrinks by 4 per step ($O(h^2)$):

# %% slideshow={"slide_type": "subslide"}
rng = np.random.default_rng(19)
pts = rng.normal(size=(8, 2))
curve = sl.BSpline(M.greville_knots(np.arange(8), 2), pts, 2)
gaps = []
for level in range(1, 6):
    cut = sl.chaikin(pts, level)
    h = 0.5**level
    # Greville parameters of the new points
    u = 0.5 - 0.5 * h + np.arange(len(cut)) * h
    inside = (u >= 1.5) & (u <= 5.5)
    gaps.append(np.abs(curve(u[inside]) - cut[inside]).max())
ratios = np.array(gaps[:-1]) / np.array(gaps[1:])
print("gaps:", np.round(gaps, 5), " ratios:", np.round(ratios, 2))

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(np.allclose(ratios, 4, rtol=0.1), "Chaikin: the gap to the curve shrinks 4× per step");

# %% slideshow={"slide_type": "subslide"} tags=["hide-input"]
fig, ax = plt.subplots(figsize=(6.5, 3))
fig.canvas.toolbar_visible = False
ax.plot(*pts.T, "o--", color="0.5", lw=1, label="control polygon")
for level, col in [(1, "C1"), (2, "C2")]:
    ax.plot(
        *sl.chaikin(pts, level).T,
        ".-",
        color=col,
        lw=1,
        ms=3,
        label=f"Chaikin ×{level}",
    )
dense = curve(np.linspace(*curve.domain, 400))
ax.plot(*dense.T, color="C0", lw=2, label="quadratic B-spline")
ax.set_aspect("equal")
ax.set_axis_off()
ax.legend(fontsize="x-small", loc="best")
plt.show()

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The cubic rules the same way
#
# For the uniform cubic ($T = [t^3, t^2, t, 1]$) halving gives $S = M_3^{-1}\,\mathrm{diag}(\tfrac18,
# \tfrac14, \tfrac12, 1)\,M_3$: new *vertex* points $(P_{i-1} + 6P_i + P_{i+1})/8$ and new *edge*
# points $(P_i + P_{i+1})/2$. These are Catmull–Clark's rules along a crease or boundary, and
# their tensor product is its interior rule.

# %% slideshow={"slide_type": "subslide"}
M3 = sls.bspline_matrix(3)
S3 = (
    M3.inv()
    * sp.diag(
        sp.Rational(1, 8), sp.Rational(1, 4), sp.Rational(1, 2), 1
    )
    * M3
)
S3

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(S3, sp.Matrix([[4, 4, 0, 0], [1, 6, 1, 0], [0, 4, 4, 0], [0, 1, 6, 1]]) / 8,
            "cubic halving: edge points (1, 1)/2 and vertex points (1, 6, 1)/8");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Doo–Sabin, as the notes describe it
#
# 1. the centroid of each face; 2. for each face and each of its corners a new point;
# 3. new faces: an **F-face** from the new points of each face, an **E-face** (a quad) from
# the four new points at the two ends of each interior edge, a **V-face** from the new points
# around each interior vertex. Counting for a closed mesh: one new point per corner,
# $V' = \sum|f| = 2E$; $F' = F + E + V$; each new edge borders exactly one F- or V-face, so
# $E' = \sum |f| + \sum \mathrm{valence} = 4E$.

# %% slideshow={"slide_type": "fragment"}
V, E, F = sp.symbols("V E F", integer=True)
Vd, Ed, Fd = 2 * E, 4 * E, F + E + V
ds = M.doo_sabin(M.cube())
print(
    "χ changes by",
    sp.expand(Vd - Ed + Fd - (V - E + F)),
    "| cube after one step:",
    ds,
)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(Vd - Ed + Fd, V - E + F, "Doo–Sabin keeps χ: 2E − 4E + (F + E + V) = V − E + F")
check_equal((ds.n_vertices, ds.n_edges, ds.n_faces),
            tuple(int(x.subs({V: 8, E: 12, F: 6})) for x in (Vd, Ed, Fd)),
            "the cube: 24 vertices, 48 edges, 26 faces, as counted")
check_equal(sorted(map(len, ds.faces)), [3] * 8 + [4] * 18,
            "its 8 V-faces are triangles, the other 18 quads");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Where the new point goes: the notes' wording is wrong
#
# The notes take "the midpoints of all straight lines connecting the centroid to its defining
# vertices", $(v + c)/2$: on a quad $v, a, d, b$ ($d$ opposite) the weights $(5, 1, 1, 1)/8$.
# The biquadratic B-spline needs the tensor product of Chaikin's $(\tfrac34, \tfrac14)$:
# $(9, 3, 3, 1)/16$. **Correction:** the new point is the *average of
# four points*, the vertex, the midpoints of the face's two edges at it, and the centroid
# (Doo & Sabin's weights $\alpha_0 = \frac14 + \frac5{4n}$, $\alpha_k = \frac{3 + 2\cos(2\pi k/n)}{4n}$
# give the same on quads).

# %% slideshow={"slide_type": "fragment"}
v, a, b, d = sp.symbols("v a b d")
c = (v + a + b + d) / 4
notes_rule = sp.expand((v + c) / 2)
average_rule = sp.expand((v + (v + a) / 2 + (v + b) / 2 + c) / 4)
# [[v, a], [b, d]]
w2 = sp.Matrix([[3, 1]]).T * sp.Matrix([[3, 1]]) / 16
tensor = sp.expand(
    w2[0, 0] * v + w2[0, 1] * a + w2[1, 0] * b + w2[1, 1] * d
)
notes_rule, average_rule, tensor

# %% slideshow={"slide_type": "skip"} tags=["check"]
alpha = [sp.Rational(1, 4) + sp.Rational(5, 16)] + [(3 + 2 * sp.cos(2 * sp.pi * k / 4)) / 16
                                                    for k in (1, 2, 3)]
check_equal(average_rule, tensor, "the four-point average is the biquadratic (9, 3, 3, 1)/16")
check_equal(alpha[0] * v + alpha[1] * a + alpha[2] * d + alpha[3] * b, tensor,
            "Doo & Sabin's α weights give the same on a quad")
check(notes_rule == sp.expand((5 * v + a + b + d) / 8) and notes_rule != tensor,
      "the notes' (v + c)/2 is (5, 1, 1, 1)/8: not the B-spline rule");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Convergence to the biquadratic B-spline, measured
#
# A random $8\times 8$ height field as control net. `subdivide_net` runs the scheme on its
# grid mesh and reads the result back as a net, tracking which parameters each new point stands
# for. With the corrected rule the refined net *is* the knot-inserted net (same surface to
# rounding), and its points approach the surface 4 times closer per level. With the notes' rule
# the gap stalls:

# %% slideshow={"slide_type": "fragment"}
u0 = np.arange(8.0)
uu, vv = np.meshgrid(u0, u0, indexing="ij")
net = np.stack([uu, vv, rng.normal(size=(8, 8))], axis=-1)


def gaps_to(degree, scheme, rule="average", levels=range(1, 5)):
    kn = M.greville_knots(u0, degree)
    limit = BSplinePatch(kn, kn, net, degree, degree)
    out = []
    for lev in levels:
        r, pu, pv = M.subdivide_net(net, lev, scheme, rule=rule)
        iu, iv = (pu >= 2) & (pu <= 5), (pv >= 2) & (pv <= 5)
        out.append(
            np.abs(limit(pu[iu], pv[iv]) - r[np.ix_(iu, iv)]).max()
        )
    return np.array(out), limit


# %% slideshow={"slide_type": "subslide"}
ds_gaps, quad_limit = gaps_to(2, "doo-sabin")
notes_gaps, _ = gaps_to(2, "doo-sabin", "notes")
print(
    "corrected:",
    np.round(ds_gaps, 5),
    " notes:",
    np.round(notes_gaps, 5),
)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(np.allclose(ds_gaps[:-1] / ds_gaps[1:], 4, rtol=0.1),
      "corrected Doo–Sabin: 4× closer to the biquadratic surface per level")
check(notes_gaps[-1] > 0.1 and notes_gaps[-2] / notes_gaps[-1] < 1.1,
      f"the notes' rule stalls: at level {len(notes_gaps)} its gap is still "
      f"{notes_gaps[-1]:.2f} and shrank by less than 10 % in the last level")
r1, pu1, pv1 = M.subdivide_net(net, 2, "doo-sabin")
refined = BSplinePatch(M.greville_knots(pu1, 2), M.greville_knots(pv1, 2), r1, 2, 2)
s_ = np.linspace(1, 6, 9)
check_close(refined(s_, s_), quad_limit(s_, s_), "the refined net is the knot-inserted net "
            "(same surface to 1e-12)", atol=1e-12);

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Catmull–Clark
#
# Per step: a **face point** $f$ (the centroid) per face; an **edge point**
# $(a + b + f_1 + f_2)/4$ per edge (the midpoint on a boundary); each vertex moves to
# $$S' = \frac{Q + 2R + (n - 3)\,S}{n},$$
# $Q$ the average of its $n$ face points, $R$ of its $n$ edge midpoints, $n$ its valence
# (boundary: $(a + 6S + b)/8$, corners stay). Each $k$-gon becomes $k$ quads
# $(v_i, e_i, f, e_{i-1})$. On a regular grid ($n = 4$) the face, edge and vertex stencils must be
# the tensor products of the cubic curve rules derived above. SymPy checks all three:

# %% slideshow={"slide_type": "subslide"}
# P11 is the vertex, valence 4
P = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"P{i}{j}"))


def face(i, j):
    return (P[i, j] + P[i + 1, j] + P[i, j + 1] + P[i + 1, j + 1]) / 4


fps = [face(0, 0), face(0, 1), face(1, 0), face(1, 1)]
mids = [(P[1, 1] + P[i, j]) / 2 for i, j in ((0, 1), (2, 1), (1, 0), (1, 2))]
Qv, Rv, n_ = sum(fps) / 4, sum(mids) / 4, 4
cc_vertex = sp.expand((Qv + 2 * Rv + (n_ - 3) * P[1, 1]) / n_)
# edge P11-P12
cc_edge = sp.expand((P[1, 1] + P[1, 2] + face(0, 1) + face(1, 1)) / 4)
w_vertex, w_edge = sp.Matrix([[1, 6, 1]]) / 8, sp.Matrix([[1, 1]]) / 2
w_vertex.T * w_vertex

# %% slideshow={"slide_type": "skip"} tags=["check"]
tensor_vertex = sum((w_vertex.T * w_vertex)[i, j] * P[i, j] for i in range(3) for j in range(3))
check_equal(cc_vertex, tensor_vertex, "valence 4: the vertex rule is (1, 6, 1)/8 ⊗ (1, 6, 1)/8")
tensor_edge = sum((w_vertex.T * w_edge)[i, j] * P[i, j + 1] for i in range(3) for j in range(2))
check_equal(cc_edge, tensor_edge, "the edge rule is (1, 6, 1)/8 ⊗ (1, 1)/2")
check_equal(face(1, 1), sum((w_edge.T * w_edge)[i, j] * P[i + 1, j + 1]
                            for i in range(2) for j in range(2)),
            "the face rule is (1, 1)/2 ⊗ (1, 1)/2");

# %% [markdown] slideshow={"slide_type": "subslide"}
# The valence-4 case is forced by the B-spline; for other $n$ the formula is Catmull and
# Clark's choice, made so the limit stays smooth (tangent-plane continuous) there.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### One step on the cube, by hand
#
# Cube $[-1, 1]^3$: $V, E, F = 8, 12, 6$, so $V' = V + E + F = 26$, $E' = 2E + \sum|f| = 48$,
# $F' = \sum|f| = 24$. Face point of $x = 1$: $(1, 0, 0)$. Edge point of $(1,1,1)$–$(1,1,-1)$:
# $\frac14[(1,1,1) + (1,1,-1) + (1,0,0) + (0,1,0)] = (\tfrac34, \tfrac34, 0)$. Corner
# $(1,1,1)$, $n = 3$: $Q = \tfrac13(1,1,1)$, $R = \tfrac23(1,1,1)$, $S' = (Q + 2R + 0)/3 = \tfrac59(1,1,1)$.

# %% slideshow={"slide_type": "subslide"}
one = sp.Matrix([1, 1, 1])
Qc = (
    sp.Matrix([1, 0, 0])
    + sp.Matrix([0, 1, 0])
    + sp.Matrix([0, 0, 1])
) / 3
Rc = (
    sp.Matrix([1, 1, 0])
    + sp.Matrix([1, 0, 1])
    + sp.Matrix([0, 1, 1])
) / 3
corner = (Qc + 2 * Rc + (3 - 3) * one) / 3
edge_pt = (
    sp.Matrix([1, 1, 1])
    + sp.Matrix([1, 1, -1])
    + sp.Matrix([1, 0, 0])
    + sp.Matrix([0, 1, 0])
) / 4
cc = M.catmull_clark(M.cube())
print(cc, "| corner", list(corner), "| edge point", list(edge_pt))

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal((cc.n_vertices, cc.n_edges, cc.n_faces), (26, 48, 24), "the cube: 26, 48, 24")
check(corner == sp.Rational(5, 9) * one and edge_pt == sp.Matrix([sp.Rational(3, 4)] * 2 + [0]),
      "by hand: the corner moves to 5/9·(1, 1, 1), the edge point is (3/4, 3/4, 0)")
check_close(cc.vertices[:8], M.cube().vertices * 5 / 9, "the library's corners agree")
check(any(np.allclose(p, [0.75, 0.75, 0]) for p in cc.vertices[8:20]), "… and its edge points")
check({tuple(np.abs(p)) for p in cc.vertices[20:]} == {(1, 0, 0), (0, 1, 0), (0, 0, 1)},
      "the face points are the face centres (±1, 0, 0), …");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Convergence to the bicubic B-spline

# %% slideshow={"slide_type": "subslide"} tags=["hide-input"]
cc_gaps, cubic_limit = gaps_to(3, "catmull-clark")
fig, ax = plt.subplots(figsize=(6, 2.8), layout="constrained")
fig.canvas.toolbar_visible = False
runs = {
    "Doo–Sabin, corrected": ds_gaps,
    "Doo–Sabin, notes' rule": notes_gaps,
    "Catmull–Clark": cc_gaps,
}
for label, g_ in runs.items():
    ax.semilogy(range(1, 5), g_, "o-", label=label)
quarter = ds_gaps[0] / 4.0 ** np.arange(4)
ax.semilogy(range(1, 5), quarter, "k:", lw=1, label="÷ 4 per level")
ax.set_xlabel("level")
ax.set_ylabel("gap to the B-spline surface")
ax.set_xticks(range(1, 5))
ax.legend(fontsize="x-small", loc="upper left", bbox_to_anchor=(1.02, 1.0))  # beside the data
plt.show()

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(np.allclose(cc_gaps[:-1] / cc_gaps[1:], 4, rtol=0.1),
      "Catmull–Clark: 4× closer to the bicubic surface per level")
r2, pu2, pv2 = M.subdivide_net(net, 2, "catmull-clark")
refined3 = BSplinePatch(M.greville_knots(pu2, 3), M.greville_knots(pv2, 3), r2, 3, 3)
check_close(refined3(s_, s_), cubic_limit(s_, s_), "the refined net is the knot-inserted "
            "bicubic net", atol=1e-12);

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Extraordinary vertices and the limit
#
# A vertex whose valence is not 4 (the cube's corners, valence 3) is *extraordinary*.
# Catmull–Clark creates only valence-4 vertices, so the extraordinary ones stay isolated, the
# same 8 at every level, surrounded by ever larger regular regions that are bicubic B-spline
# patches. At the extraordinary point the limit is still tangent-continuous, but not $C^2$.
# Its limit position comes from the eigenvectors of the local subdivision matrix (Halstead et
# al.): $v_\infty = \frac{n^2 v + 4\sum e_j + \sum f_j}{n(n + 5)}$ from the level-1 ring ($e_j$
# edge neighbours, $f_j$ diagonal neighbours). For $n = 4$ this is the bicubic $(1, 4, 1)/6$
# tensor; for the cube corner it gives $\tfrac12(1,1,1)$, approached by a factor 6 per level.

# %% slideshow={"slide_type": "subslide"}
ring = [tuple(e) for e in cc.edges.tolist() if 0 in e]
# edge neighbours of corner 0
e_nb = [x for e in ring for x in e if x != 0]
# diagonal neighbours
f_nb = [f[(f.index(0) + 2) % 4] for f in cc.faces if 0 in f]
n0 = len(e_nb)
v_inf = (n0**2 * cc.vertices[0] + 4 * cc.vertices[e_nb].sum(0)
         + cc.vertices[f_nb].sum(0)) / (n0 * (n0 + 5))
track = np.array([M.catmull_clark(M.cube(), k).vertices[0]
                  for k in range(1, 7)])
steps = np.abs(track - v_inf)[:, 0]
radius = np.linalg.norm(M.catmull_clark(M.cube(), 4).vertices, axis=1)
print("limit of corner 0:", v_inf,
      "| ratios:", np.round(steps[:-1] / steps[1:], 2))
print(f"level-4 radius {radius.min():.4f} to {radius.max():.4f}")

# %% slideshow={"slide_type": "skip"} tags=["check"]
vs, es, fs = sp.symbols("v e f")
w6 = sp.Matrix([[1, 4, 1]]) / 6
check_equal((16 * vs + 4 * es * 4 + fs * 4) / 36,
            (w6.T * w6)[1, 1] * vs + 4 * (w6.T * w6)[0, 1] * es + 4 * (w6.T * w6)[0, 0] * fs,
            "n = 4: the limit rule (n²v + 4Σe + Σf)/(n(n + 5)) is the bicubic (1, 4, 1)/6 tensor")
check(n0 == 3 and np.allclose(v_inf, [-0.5, -0.5, -0.5]),
      "the cube corner (valence 3) tends to ½(−1, −1, −1)")
check(np.allclose(steps[:-1] / steps[1:], 6, rtol=0.02), "… approached 6× closer per level")
check_equal(list(M.extraordinary_vertices(M.catmull_clark(M.cube(), 3))), list(range(8)),
            "after 3 steps the extraordinary vertices are still the 8 corners")
check(np.isclose(radius[0], 0.5 * np.sqrt(3), atol=1e-3) and np.ptp(radius) > 0.02,
      "the limit is not a sphere: after the last level its radius still varies by more than 0.02");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Try it: the level slider
#
# The dashed cage is the control mesh; orange dots mark extraordinary vertices. Switch the
# scheme to compare Doo–Sabin (its extraordinary points sit in the middle of the non-quad
# faces instead) and the notes' rule.

# %% slideshow={"slide_type": "subslide"}
explorer = SubdivisionExplorer(M.cube(), max_level=4)
explorer

# %% slideshow={"slide_type": "skip"} tags=["check"]
# the explorer driven from the kernel, then put back as it was
start = (explorer.controls["scheme"].value, explorer.controls["level"].value)
with explorer.restoring():
    explorer.controls["scheme"].value = "Catmull–Clark"
    explorer.controls["level"].value = 2
    check("V = 98, E = 192, F = 96, V - E + F = 2" in explorer.readout_text
          and "extraordinary vertices = 8" in explorer.readout_text,
          "level 2: V = 98, E = 192, F = 96, 8 extraordinary vertices")
    explorer.controls["scheme"].value = "Doo–Sabin"
    check(explorer.mesh == M.doo_sabin(M.cube(), 2) and len(M.extraordinary_faces(explorer.mesh)) == 8,
          "Doo–Sabin level 2: the 8 triangles shrink but stay")
    explorer.controls["level"].value = 0
    check(explorer.mesh == M.cube() and "V = 8, E = 12, F = 6" in explorer.readout_text,
          "level 0 is the cube")
check((explorer.controls["scheme"].value, explorer.controls["level"].value) == start,
      "explorer back as it was");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. How many vertices, edges and faces does a cube have after two Catmull–Clark steps?
# 2. One Doo–Sabin step on a closed mesh of $E$ edges gives how many vertices?
# 3. What are the weights of the notes' Doo–Sabin point on a quad, and the correct ones?
# 4. Which vertices of a Catmull–Clark mesh are extraordinary after many steps?
#
# <details><summary>Answers</summary>
#
# 1. $26 + 48 + 24 = 98$ vertices, $2\cdot 48 + 96 = 192$ edges, $96$ faces.
# 2. $2E$, one per face corner.
# 3. Notes: $(5, 1, 1, 1)/8$ (vertex, two neighbours, opposite). Correct: $(9, 3, 3, 1)/16$, the
#    average of vertex, two edge midpoints and centroid.
# 4. Only the original vertices of valence $\ne 4$ and the face points of non-quad faces
#    (created at step one); every later vertex has valence 4.
#
# </details>

# %% slideshow={"slide_type": "skip"} tags=["check"] jupyter={"outputs_hidden": true}
c2 = M.catmull_clark(M.cube(), 2)
check_equal((c2.n_vertices, c2.n_edges, c2.n_faces), (98, 192, 96), "answer 1: 98, 192, 96")
check_equal(M.doo_sabin(M.icosphere(0)).n_vertices, 2 * 30, "answer 2: 2E = 60 for the icosahedron")
tri = M.catmull_clark(M.pyramid(), 3)
check_equal(len(M.extraordinary_vertices(tri)), 4 + 4,
            "answer 4: on a pyramid, 4 base corners + 4 triangle centres stay extraordinary");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/catmull_clark_cube/catmull_clark_cube.ipynb`: implement one Catmull–Clark step
# on the cube (face points, edge points, moved vertices, the new quads). Grading looks at the
# counts 26 / 48 / 24, the hand-derived positions above, the orientation of the new faces and
# a step on a second mesh. Before you hand it in, run `nbgrader validate catmull_clark_cube.ipynb`
# in its folder.
