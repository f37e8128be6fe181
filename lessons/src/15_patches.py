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
# # 15 · Bézier and B-spline patches
#
# **Objectives.** After this lesson you can
#
# 1. write a bicubic patch as $Q(u, v) = U\,M\,P\,M^T V^T$ for any cubic basis matrix $M$, and
#    show with SymPy that it is the double sum $\sum_i\sum_j B_i(u)B_j(v)P_{ij}$;
# 2. state and check the patch properties: corner interpolation, boundary and isoparametric
#    curves are Bézier curves, convex hull, affine invariance;
# 3. edit a control net in 3D and predict what moving one control point does;
# 4. decide whether two patches join C0, C1 or G1 across their shared edge, state the general
#    G1 condition, and explain why collinear control points alone are not G1 and why a common
#    ratio is enough but not necessary;
# 5. specify the control points of the notes' two-patch open cylinder, exactly (NURBS) and
#    approximately (bicubic Bézier), and compute the approximation's error.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: everything here is "a curve of curves". Each row of the net is a Bézier curve in
# v; evaluate all rows at v and you get four points, the control points of a Bézier curve in u.
# That single picture explains the matrix form, the properties and the continuity conditions.
# Spend the last third on the cylinder: it is the notes' exercise (004) and it ties together
# exactness (NURBS) and approximation (cubic).

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import numpy as np
import sympy as sp
import splinelab as sl
from splinelab.surfaces import (BezierPatch, BicubicPatch, BSplinePatch, cylinder_bezier,
                                cylinder_nurbs, cylinder_radial_error, patch_junction)
from splinelab.lesson import check, check_close, check_equal

rng = np.random.default_rng(15)
u, v = sp.symbols("u v", real=True)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: a curve of curves
#
# Take a $4 \times 4$ grid of control points $P_{ij}$. Row $i$ is a cubic Bézier curve in $v$;
# at a fixed $v$ the four rows give four points $C_i(v) = \sum_j B_j(v) P_{ij}$, and those are
# the control points of a cubic in $u$:
#
# $$Q(u, v) = \sum_i B_i(u)\,C_i(v) = \sum_{i=0}^{3}\sum_{j=0}^{3} B_i(u)\,B_j(v)\,P_{ij}.$$
#
# With $B(u) = U M$, $U = [u^3, u^2, u, 1]$, each coordinate is
# $Q(u, v) = U\,M\,P\,M^T\,V^T$, with $P$ the $4\times4$ matrix of that coordinate. Swap in
# the Hermite, B-spline or Catmull–Rom matrix and you get the other bicubic patches; only the
# meaning of $P$ changes.

# %% slideshow={"slide_type": "subslide"}
M = sp.Matrix(
    [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]]
)
P = sp.Matrix(4, 4, lambda i, j: sp.Symbol(f"p{i}{j}"))
U = sp.Matrix([[u**3, u**2, u, 1]])
V = sp.Matrix([[v**3, v**2, v, 1]])
matrix_form = (U * M * P * M.T * V.T)[0]
bern = [
    sp.binomial(3, i) * u**i * (1 - u) ** (3 - i) for i in range(4)
]
bern_v = [b.subs(u, v) for b in bern]
double_sum = sum(
    bern[i] * bern_v[j] * P[i, j] for i in range(4) for j in range(4)
)
sp.expand(matrix_form - double_sum)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(matrix_form, double_sum, "U·M·P·Mᵀ·Vᵀ = Σᵢ Σⱼ Bᵢ(u) Bⱼ(v) Pᵢⱼ, exactly")
check_equal(list(U * M), [sp.expand(b) for b in bern], "U·M are the Bernstein polynomials")
check_close(np.array(M, dtype=float), sl.basis.BEZIER, "M is the numeric sl.basis.BEZIER");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The numeric mirror
#
# `BicubicPatch(geometry, basis)` is the matrix form; `BezierPatch(net)` the Bernstein double
# sum; both must agree with a direct numpy $U M P M^T V^T$ and with "rows, then a column" of
# Bézier curves.

# %% slideshow={"slide_type": "fragment"}
net = rng.normal(size=(4, 4, 3))
s = np.linspace(0, 1, 7)
# rows T(s) = [s³, s², s, 1]
Us = s[:, None] ** np.arange(3, -1, -1)
by_hand = np.stack(
    [
        Us @ sl.basis.BEZIER @ net[..., k] @ sl.basis.BEZIER.T @ Us.T
        for k in range(3)
    ],
    axis=-1,
)
print("Q(1/2, 1/2) =", BezierPatch(net)(0.5, 0.5))

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_close(BicubicPatch(net, "bezier")(s, s), by_hand, "BicubicPatch = U·M·P·Mᵀ·Vᵀ by hand")
check_close(BezierPatch(net)(s, s), by_hand, "BezierPatch (the double sum) agrees")
rows = np.stack([sl.Bezier(net[i])(s) for i in range(4)])           # C_i(v)
curve_of_curves = np.stack([sl.Bezier(rows[:, j])(s) for j in range(s.size)], axis=1)
check_close(curve_of_curves, by_hand, "rows first, then a column of Bézier curves: the same")
knots = np.arange(8.0)
bs = BSplinePatch(knots, knots, net, 3, 3)
check_close(BicubicPatch(net, "bspline")(s, s), bs(3 + s, 3 + s),
            "the B-spline bicubic is one span of a uniform B-spline patch")
herm = BicubicPatch(net, "hermite")
check_close(herm.to_bezier()(s, s), herm(s, s), "the Hermite bicubic converts exactly to Bézier");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Properties, checked
#
# * **Corners** are interpolated: $Q(0,0) = P_{00}$, $Q(1,0) = P_{30}$, ... (only those four).
# * **Boundary curves** are the Bézier curves of the edge rows; every **isoparametric curve**
#   is a Bézier curve too (control points $C_i(v_0)$).
# * **Convex hull**: the weights $B_i(u)B_j(v)$ are nonnegative and sum to 1.
# * **Affine invariance**: transforming the net transforms the surface.

# %% slideshow={"slide_type": "skip"} tags=["check"]
patch = BezierPatch(net)
corners = {(0, 0): (0, 0), (3, 0): (1, 0), (0, 3): (0, 1), (3, 3): (1, 1)}
check(all(np.allclose(patch(a, b), net[i, j]) for (i, j), (a, b) in corners.items()),
      "the four corners are interpolated")
check(not np.allclose(patch(1 / 3, 1 / 3), net[1, 1]), "an inner control point is not")
u_edge, v_edge = patch.boundary()[0], patch.iso_u(0.3)
check(np.allclose(u_edge(s), patch(0.0, s)) and np.allclose(v_edge(s), patch(0.3, s))
      and isinstance(v_edge, sl.Bezier) and v_edge.degree == 3,
      "the boundary and the isoparametric curve u = 0.3 are cubic Bézier curves on the patch")
# convex hull: in every direction the surface reaches no further than the net
dirs = rng.normal(size=(500, 3))
reach_surface = (patch.sample(15, 15).reshape(-1, 3) @ dirs.T).max(axis=0)
check(np.all(reach_surface <= (net.reshape(-1, 3) @ dirs.T).max(axis=0) + 1e-12),
      "convex hull: in 500 directions the surface never reaches past the net")
A, t0 = rng.normal(size=(3, 3)), rng.normal(size=3)
check_close(BezierPatch(net @ A.T + t0)(s, s), patch(s, s) @ A.T + t0,
            "affine invariance: map the net, get the mapped surface")
w = sl.basis.bernstein(3, s)
weights = np.einsum("ai,bj->abij", w, w)                  # B_i(u) B_j(v) on the grid
check(np.all(weights >= 0) and np.allclose(weights.sum(axis=(2, 3)), 1.0),
      "the weights Bᵢ(u)Bⱼ(v) are ≥ 0 and sum to 1");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Try it: edit a control net
#
# Pick a control point with the *i*, *j* sliders and move it with *x*, *y*, *z*, or drag it in the
# left panel: that is the net seen along the current view direction, so a drag moves the point
# parallel to your screen. Turn the view with *elevation* and *azimuth*.
#
# Lift an inner point and watch the whole patch rise: every weight $B_i(u)B_j(v)$ is positive
# inside the square, so Bézier control is **global**. (The Princeton COS 426 slides list "Local
# control" among the properties of Bézier surfaces; that is wrong.)

# %% slideshow={"slide_type": "subslide"}
from splinelab.widgets.surfaces import ControlNetExplorer, view_axes

net0 = np.zeros((4, 4, 3))
net0[..., 0], net0[..., 1] = np.meshgrid(
    np.arange(4.0), np.arange(4.0), indexing="ij"
)
net0[1:3, 1:3, 2] = 1.0  # a bump
editor = ControlNetExplorer(net0)
editor

# %% [markdown] slideshow={"slide_type": "notes"}
# Demo: lift P11 (a corner of the bump): the surface rises most near (1/3, 1/3), where the
# weight B1(u)B1(v) peaks, but it rises everywhere inside, since B1(u)B1(v) > 0 on the whole
# open square: Bézier control is global (contrast with B-spline patches, lesson 11's local
# control in two directions). Then move the corner P00: the surface follows exactly,
# because corners are interpolated. Rotate the view and drag in the left panel: the point
# moves in the plane of the screen.

# %% slideshow={"slide_type": "skip"} tags=["check"]
# the editor driven from the kernel, then put back as it was
with editor.restoring():
    editor.controls["i"].value, editor.controls["j"].value = 1, 1
    editor.controls["z"].value = 2.0
    check(np.isclose(editor.net[1, 1, 2], 2.0)
          and np.allclose(editor.patch(s, s), BezierPatch(editor.net)(s, s)),
          "the z slider lifts P₁₁ and the patch is rebuilt from the net")
    lift = editor.patch(s, s)[..., 2] - BezierPatch(net0)(s, s)[..., 2]
    check_close(lift[2, 2], (4 / 9) ** 2, "Q(1/3, 1/3) rises by B₁(1/3)² = (4/9)² per unit lift")
    inner = lift[1:-1, 1:-1]
    check(np.all(inner > 0) and inner.min() < 0.05,
          f"all {inner.size} inner grid points rise (the least by {inner.min():.3f}): Bézier control "
          "is global, though weak far away")
    b11 = 3 * u * (1 - u) ** 2 * 3 * v * (1 - v) ** 2                 # B₁(u) B₁(v), Bernstein
    check_close(lift, sp.lambdify((u, v), b11)(s[:, None], s[None, :]),
                "the lift of P₁₁ is the weight B₁(u)B₁(v) on the whole 7 × 7 grid")
    check(sp.solveset(3 * u * (1 - u) ** 2 <= 0, u, sp.Interval.open(0, 1)) == sp.EmptySet,
          "B₁(u) = 3u(1 − u)² > 0 on (0, 1) (SymPy), so B₁(u)B₁(v) > 0 on the open square: every "
          "interior point moves, and the COS slides' 'local control' for Bézier surfaces is wrong")
    editor.set_view(30, 45)
    before = editor.net.copy()
    editor.drag("P", 0, editor.position("P", 0) + [0.5, 0.0])       # P00, sideways on screen
    e1, _, e3 = view_axes(30, 45)
    check_close(editor.net[0, 0] - before[0, 0], 0.5 * e1, "a drag moves P₀₀ parallel to the screen")
    check_close(editor.patch(0, 0), editor.net[0, 0], "… and the corner of the surface follows")
check_close(editor.net, net0, "the editor is back as it was", atol=1e-9);

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Continuity between patches
#
# Two patches share an edge where $a$ ends ($u = 1$) and $b$ starts ($u = 0$):
#
# * **C0**: the four edge control points coincide.
# * **C1**: in addition, each pair of control points on either side of an edge point is collinear
#   with it and equidistant: $P^b_{1j} - P^b_{0j} = P^a_{3j} - P^a_{2j}$, so the cross derivatives
#   $Q_u$ agree.
# * **G1** needs one tangent plane along the whole edge. The UCT notes give only the $C^1$
#   rule (the two points "must be colinear with the edge point and each other and be
#   equidistant from the edge point") and say nothing on $G^1$. The tempting guess, drop
#   "equidistant" and keep collinear only, is not enough: with $P^a_{3j} - P^a_{2j} = k_j\,(P^b_{1j} - P^b_{0j}) = k_j D_j$ the cross
#   derivatives are $3\sum_j B_j(v)\,k_j D_j$ and $3\sum_j B_j(v) D_j$, and for general $D_j$
#   and unequal $k_j$ they leave the plane of the edge tangent in different directions.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The G1 condition, and what a common ratio does
#
# The tangent plane of $b$ along the edge must be that of $a$: the cross derivative of $b$ must
# be a combination of the two tangent vectors of $a$ there, pointing to the other side,
# $$\partial_u b(0, v) = \alpha(v)\,\partial_u a(1, v) + \beta(v)\,\partial_v a(1, v),
# \qquad \alpha(v) > 0.$$
# A **common ratio** ($\alpha = 1/k$ constant, $\beta = 0$) satisfies it: **sufficient, not
# necessary**. Counterexample: a straight edge with all $D_j$ parallel and
# $k_j = (1, 2, \tfrac12, 3)$. Both cross derivatives are positive multiples of the one
# direction $D$, so the planes agree, with a varying $\alpha(v)$.

# %% slideshow={"slide_type": "subslide"}
# D_j, symbolic
d = sp.Matrix(4, 3, lambda j, c: sp.Symbol(f"d{j}{c}"))
ks = sp.symbols("k0:4", positive=True)
# the edge row
E = sp.Matrix(4, 3, lambda j, c: sp.Symbol(f"e{j}{c}"))


def cubic(rows):
    return sum(
        (bern_v[j] * rows[j, :] for j in range(4)), sp.zeros(1, 3)
    )


def triple_product(k, D, edge):
    """Edge tangent · (∂_u a × ∂_u b): 0 for all v <=> G1."""
    da = cubic(sp.Matrix([k[j] * D[j, :] for j in range(4)]))
    return sp.expand(cubic(edge).diff(v).dot(da.cross(cubic(D))))


# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(triple_product([ks[0]] * 4, d, E), 0,
            "one common k: the three vectors are coplanar for every v and every net (sufficient)")
k_odd = [1, 2, sp.Rational(1, 2), 3]
general_D, general_edge = (sp.Matrix(4, 3, rng.integers(-3, 4, size=12).tolist()) for _ in "ab")
check(triple_product(k_odd, general_D, general_edge) != 0,
      "k = (1, 2, 1/2, 3) with general D_j: not coplanar for some v (collinear pairs are not G1)")
straight_edge = sp.Matrix([[0, j, 0] for j in range(4)])                  # on the y axis
parallel_D = sp.Matrix([[j + 1, 0, 2 * (j + 1)] for j in range(4)])       # D_j ∥ (1, 0, 2)
check_equal(triple_product(k_odd, parallel_D, straight_edge), 0,
            "the same k = (1, 2, 1/2, 3) on a straight edge with parallel D_j: coplanar for all v "
            "(a common k is not necessary)");


# %% slideshow={"slide_type": "subslide"}
def joined(kind):
    a = rng.normal(size=(4, 4, 3))
    b = rng.normal(size=(4, 4, 3))
    b[0], D = a[-1], a[-1] - a[-2]
    b[1] = (
        a[-1]
        + {
            "C0": rng.normal(size=(4, 3)),
            "C1": D,
            "G1": D / 2,
            "collinear": D / np.array([1.0, 2.0, 0.5, 3.0])[:, None],
        }[kind]
    )
    return BezierPatch(a), BezierPatch(b)


# %% slideshow={"slide_type": "subslide"}
def straight_edge_pair(k=(1.0, 2.0, 0.5, 3.0)):
    """Edge on the y axis, every D_j parallel to (1, 0, 2)."""
    a = rng.normal(size=(4, 4, 3))
    a[-1] = np.column_stack(
        [np.zeros(4), np.arange(4.0), np.zeros(4)]
    )
    # D_j, all parallel
    D = np.outer(np.arange(1.0, 5.0), [1.0, 0.0, 2.0])
    # P3 - P2 = k_j D_j
    a[-2] = a[-1] - np.asarray(k)[:, None] * D
    b = rng.normal(size=(4, 4, 3)) + [3.0, 0, 0]
    b[0], b[1] = a[-1], a[-1] + D
    return BezierPatch(a), BezierPatch(b)


reports = {
    kind: patch_junction(*joined(kind))
    for kind in ("C0", "C1", "G1", "collinear")
}
reports["straight"] = patch_junction(*straight_edge_pair())
{kind: (r.C, r.G) for kind, r in reports.items()}

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal([(r.C, r.G) for r in reports.values()], [(0, 0), (1, 1), (0, 1), (0, 0), (0, 1)],
            "patch_junction: C0 → G0, C1 → G1, common k → G1, collinear with k_j → G0, "
            "straight edge with parallel D_j and k_j = (1, 2, 1/2, 3) → G1")
check(np.isclose(reports["G1"].ratio, 2.0) and reports["collinear"].net["collinear"],
      "the common ratio is 2; the G0 pair's net is collinear across the edge")
pa, pb = straight_edge_pair()
vs = np.linspace(0, 1, 21)
one, zero = np.ones(21), np.zeros(21)
na, nb = pa.normal(one, vs, grid=False), pb.normal(zero, vs, grid=False)
check_close(np.sum(na * nb, axis=-1), np.ones(21), "counterexample: the unit normals agree "
            "along the whole edge", atol=1e-12)
au, av = pa.derivative(1, 0)(one, vs, grid=False), pa.derivative(0, 1)(one, vs, grid=False)
bu = pb.derivative(1, 0)(zero, vs, grid=False)
coef = np.array([np.linalg.lstsq(np.column_stack([x, y]), z, rcond=None)[0]
                 for x, y, z in zip(au, av, bu)])                 # (alpha, beta) per v
check_close(np.einsum("m,mk->mk", coef[:, 0], au) + np.einsum("m,mk->mk", coef[:, 1], av), bu,
            "∂_u b = α(v) ∂_u a + β(v) ∂_v a holds exactly", atol=1e-9)
check(np.all(coef[:, 0] > 0) and np.ptp(coef[:, 0]) > 0.1,
      f"with α(v) > 0 varying from {coef[:, 0].min():.2f} to {coef[:, 0].max():.2f}: not one ratio");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The two-patch cylinder (notes' exercise)
#
# *Specify the control points of an open cylinder of radius $r$ and height $h$ made of two
# patches.* Make one half, $y \ge 0$; the other is its half-turn $(x, y, z) \mapsto (-x, -y, z)$
# about the axis, which swaps the two seam lines, so the halves meet along both.
#
# **Exactly** (rational): the half circle is two quarter arcs, each a rational quadratic with
# control points $(r,0), (r,r), (0,r)$ and weights $1, \tfrac{\sqrt2}{2}, 1$; times a line in $z$.
#
# **Bicubic Bézier** (approximate): rows $(r,0), (r,kr), (-r,kr), (-r,0)$, one per height
# $0, h/3, 2h/3, h$. Choose $k$ so the middle of the arc lies on the circle:

# %% slideshow={"slide_type": "fragment"}
k, t, r = sp.symbols("k t r", positive=True)
x = r * (bern[0] + bern[1] - bern[2] - bern[3]).subs(u, t)
y = r * k * (bern[1] + bern[2]).subs(u, t)
k43 = sp.solve(sp.Eq(y.subs(t, sp.Rational(1, 2)), r), k)[0]
rho2 = sp.expand((x**2 + y**2).subs(k, k43) / r**2)
roots = sp.Poly(sp.diff(rho2, t), t).nroots()
crit = [c for c in roots if abs(sp.im(c)) < 1e-12 and 0 < c < 1]
worst = max(float(sp.sqrt(rho2.subs(t, c))) for c in crit) - 1
print(f"k = {k43}, max radial error {100 * worst:.3f} % of r")

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(k43, sp.Rational(4, 3), "the middle of the arc is on the circle for k = 4/3")
bez_a, bez_b = cylinder_bezier(2.0, 3.0)
check_close(bez_a.control_points[:, 0, :2], [[2, 0], [2, 8 / 3], [-2, 8 / 3], [-2, 0]],
            "cylinder_bezier(r = 2): rows (r, 0), (r, 4r/3), (−r, 4r/3), (−r, 0)")
check_close(bez_b.control_points[..., :2], -bez_a.control_points[..., :2],
            "the second half is the half-turn of the first")
hi, lo = cylinder_radial_error(bez_a, 2.0)
check(np.isclose(hi, worst, atol=1e-7) and np.isclose(lo, 0.0, atol=1e-12),
      "the library's radial error is the derived one, and never inside the circle")
nur_a, nur_b = cylinder_nurbs(2.0, 3.0)
q = nur_a(s, s)
check_close(np.hypot(q[..., 0], q[..., 1]), np.full(q.shape[:2], 2.0), "the NURBS half is exact")
check(all(patch_junction(pa, pb).C == 1 and patch_junction(pb, pa).C == 1
          for pa, pb in ((bez_a, bez_b), (nur_a, nur_b))), "both pairs meet C1 along both seams");

# %% [markdown] slideshow={"slide_type": "notes"}
# The cubic bulges out by about 1.8 % of r between the seams and the middle; it is exact only at
# t = 0, 1/2, 1. A slightly smaller k trades part of the bulge for a dent at the middle; finding
# the k with the smallest maximum error is a good extension. The rational patch has no error at
# all, which is the main reason CAD uses NURBS.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. Which control points of a bicubic Bézier patch lie on the surface?
# 2. You move $P_{11}$ by $\delta$. How far does $Q(1/3, 1/3)$ move?
# 3. Two patches share an edge; the pairs across it are collinear with ratios $2, 2, 2, 2$.
#    C1? G1?
# 4. Why can't one cubic Bézier row describe a half circle exactly?
#
# <details><summary>Answers</summary>
#
# 1. The four corners only.
# 2. $B_1(1/3)^2\,\delta = (4/9)^2\,\delta \approx 0.198\,\delta$.
# 3. Not C1 (the cross derivatives differ by the factor 2), but G1 (one common ratio).
# 4. Points on a polynomial curve satisfy $x^2 + y^2 = r^2$ only if the polynomial
#    $x(t)^2 + y(t)^2 - r^2$ vanishes identically, which no non-constant polynomial pair
#    does (a circle has no polynomial parametrization); rational functions do it.
#
# </details>

# %% slideshow={"slide_type": "skip"} tags=["check"] jupyter={"outputs_hidden": true}
dense = BezierPatch(net).sample(61, 61)
on_surface = [(i, j) for i in range(4) for j in range(4)
              if np.linalg.norm(dense - net[i, j], axis=-1).min() < 1e-12]
check_equal(on_surface, [(0, 0), (0, 3), (3, 0), (3, 3)], "answer 1: only the four corners lie on it")
check_close(sl.basis.bernstein(3, 1 / 3)[0, 1] ** 2, (4 / 9) ** 2, "answer 2: (4/9)² ≈ 0.198")
a_, b_ = joined("G1")
check_equal((patch_junction(a_, b_).C, patch_junction(a_, b_).G), (0, 1),
            "answer 3: ratios 2, 2, 2, 2 give G1, not C1");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/surface_patches/surface_patches.ipynb`: task 1 evaluates a bicubic patch in
# matrix form, task 3 writes the cylinder's control points. Before you hand it in, run
# `nbgrader validate surface_patches.ipynb` in its folder.
