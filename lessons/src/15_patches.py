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
# 4. test two patches for C0, C1 and G1 across their shared edge, and explain why
#    "collinear control points" alone is not G1;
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

# %% slideshow={"slide_type": "fragment"}
M = sp.Matrix([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]])
P = sp.Matrix(4, 4, lambda i, j: sp.Symbol(f"p{i}{j}"))
U = sp.Matrix([[u**3, u**2, u, 1]])
V = sp.Matrix([[v**3, v**2, v, 1]])
matrix_form = (U * M * P * M.T * V.T)[0]
bern = [sp.binomial(3, i) * u**i * (1 - u) ** (3 - i) for i in range(4)]
bern_v = [b.subs(u, v) for b in bern]
double_sum = sum(bern[i] * bern_v[j] * P[i, j] for i in range(4) for j in range(4))
assert sp.expand(matrix_form - double_sum) == 0
# U·M are the Bernstein polynomials: M is the Bézier basis matrix
assert all(sp.expand((U * M)[i] - bern[i]) == 0 for i in range(4))
assert np.allclose(np.array(M, dtype=float), sl.basis.BEZIER)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The numeric mirror
#
# `BicubicPatch(geometry, basis)` is the matrix form; `BezierPatch(net)` the Bernstein double
# sum; both must agree with a direct numpy $U M P M^T V^T$ and with "rows, then a column" of
# Bézier curves.

# %% slideshow={"slide_type": "fragment"}
net = rng.normal(size=(4, 4, 3))
s = np.linspace(0, 1, 7)
Us = s[:, None] ** np.arange(3, -1, -1)                  # rows T(s) = [s³, s², s, 1]
by_hand = np.stack([Us @ sl.basis.BEZIER @ net[..., k] @ sl.basis.BEZIER.T @ Us.T
                    for k in range(3)], axis=-1)
assert np.allclose(BicubicPatch(net, "bezier")(s, s), by_hand)
assert np.allclose(BezierPatch(net)(s, s), by_hand)
rows = np.stack([sl.Bezier(net[i])(s) for i in range(4)])           # C_i(v)
curve_of_curves = np.stack([sl.Bezier(rows[:, j])(s) for j in range(s.size)], axis=1)
assert np.allclose(curve_of_curves, by_hand)
# other bases: a B-spline bicubic is a uniform B-spline patch; a Hermite one converts exactly
knots = np.arange(8.0)
bs = BSplinePatch(knots, knots, net, 3, 3)
assert np.allclose(BicubicPatch(net, "bspline")(s, s), bs(3 + s, 3 + s))
herm = BicubicPatch(net, "hermite")
assert np.allclose(herm.to_bezier()(s, s), herm(s, s))

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Properties, checked
#
# * **Corners** are interpolated: $Q(0,0) = P_{00}$, $Q(1,0) = P_{30}$, ... (only those four).
# * **Boundary curves** are the Bézier curves of the edge rows; every **isoparametric curve**
#   is a Bézier curve too (control points $C_i(v_0)$).
# * **Convex hull**: the weights $B_i(u)B_j(v)$ are nonnegative and sum to 1.
# * **Affine invariance**: transforming the net transforms the surface.

# %% slideshow={"slide_type": "fragment"}
patch = BezierPatch(net)
for (i, j), (a, b) in {(0, 0): (0, 0), (3, 0): (1, 0), (0, 3): (0, 1), (3, 3): (1, 1)}.items():
    assert np.allclose(patch(a, b), net[i, j])
assert not np.allclose(patch(1 / 3, 1 / 3), net[1, 1])    # inner points are not interpolated
u_edge, v_edge = patch.boundary()[0], patch.iso_u(0.3)
assert np.allclose(u_edge(s), patch(0.0, s)) and np.allclose(v_edge(s), patch(0.3, s))
assert isinstance(v_edge, sl.Bezier) and v_edge.degree == 3
from scipy.spatial import Delaunay

hull = Delaunay(net.reshape(-1, 3))
assert np.all(hull.find_simplex(patch.sample(15, 15).reshape(-1, 3)) >= 0)
A, t0 = rng.normal(size=(3, 3)), rng.normal(size=3)
assert np.allclose(BezierPatch(net @ A.T + t0)(s, s), patch(s, s) @ A.T + t0)
w = sl.basis.bernstein(3, s)
weights = np.einsum("ai,bj->abij", w, w)                  # B_i(u) B_j(v) on the grid
assert np.all(weights >= 0) and np.allclose(weights.sum(axis=(2, 3)), 1.0)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Try it: edit a control net
#
# Pick a control point with the *i*, *j* sliders and move it with *x*, *y*, *z*, or drag it in the
# left panel: that is the net seen along the current view direction, so a drag moves the point
# parallel to your screen. Turn the view with *elevation* and *azimuth*.

# %% slideshow={"slide_type": "fragment"}
from splinelab.widgets.surfaces import ControlNetExplorer, view_axes

net0 = np.zeros((4, 4, 3))
net0[..., 0], net0[..., 1] = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
net0[1:3, 1:3, 2] = 1.0                                   # a bump
editor = ControlNetExplorer(net0)
editor

# %% [markdown] slideshow={"slide_type": "notes"}
# Demo: lift P11 (a corner of the bump) and watch only its neighbourhood rise (tensor-product
# Bernstein weights peak at i/3, j/3); then move the corner P00: the surface follows exactly,
# because corners are interpolated. Rotate the view and drag in the left panel: the point
# moves in the plane of the screen.

# %% slideshow={"slide_type": "fragment"}
# exercise the editor from the kernel
editor.controls["i"].value, editor.controls["j"].value = 1, 1
editor.controls["z"].value = 2.0
assert np.isclose(editor.net[1, 1, 2], 2.0)
assert np.allclose(editor.patch(s, s), BezierPatch(editor.net)(s, s))
# a lifted inner point raises the surface most near (1/3, 1/3): weight B1(u)B1(v) = 4/9 there
lift = editor.patch(1 / 3, 1 / 3)[2] - BezierPatch(net0)(1 / 3, 1 / 3)[2]
assert np.isclose(lift, (4 / 9) ** 2 * 1.0)
editor.set_view(30, 45)
before = editor.net.copy()
editor.drag("P", 0, editor.position("P", 0) + [0.5, 0.0])       # P00, sideways on screen
e1, _, e3 = view_axes(30, 45)
assert np.allclose(editor.net[0, 0] - before[0, 0], 0.5 * e1)
assert np.allclose(editor.patch(0, 0), editor.net[0, 0])        # the corner followed

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Continuity between patches
#
# Two patches share an edge where $a$ ends ($u = 1$) and $b$ starts ($u = 0$):
#
# * **C0**: the four edge control points coincide.
# * **C1**: in addition, each pair of control points on either side of an edge point is collinear
#   with it and equidistant: $P^b_{1j} - P^b_{0j} = P^a_{3j} - P^a_{2j}$, so the cross derivatives
#   $Q_u$ agree.
# * **G1** needs one tangent plane along the whole edge. The notes say "collinear only". That is
#   not enough: with $P^a_{3j} - P^a_{2j} = k_j\,(P^b_{1j} - P^b_{0j})$ the cross derivatives are
#   $3\sum_j B_j(v)\,k_j D_j$ and $3\sum_j B_j(v) D_j$, which span different planes unless the
#   $k_j$ are equal. **A common ratio $k$** is the condition.

# %% slideshow={"slide_type": "fragment"}
d = sp.Matrix(4, 3, lambda j, c: sp.Symbol(f"d{j}{c}"))      # D_j, symbolic
ks = sp.symbols("k0:4", positive=True)
E = sp.Matrix(4, 3, lambda j, c: sp.Symbol(f"e{j}{c}"))      # the edge row
def cubic(rows):
    return sum((bern_v[j] * rows[j, :] for j in range(4)), sp.zeros(1, 3))
tangent, da, db = cubic(E).diff(v), cubic(sp.Matrix([ks[j] * d[j, :] for j in range(4)])), cubic(d)
triple = sp.expand(tangent.dot(da.cross(db)))
# with one k the three vectors are coplanar for every v; with varying k_j they are not
assert sp.expand(triple.subs({ks[1]: ks[0], ks[2]: ks[0], ks[3]: ks[0]})) == 0
assert triple != 0


# %% slideshow={"slide_type": "fragment"}
def joined(kind):
    a = rng.normal(size=(4, 4, 3))
    b = rng.normal(size=(4, 4, 3))
    b[0], D = a[-1], a[-1] - a[-2]
    b[1] = a[-1] + {"C0": rng.normal(size=(4, 3)), "C1": D, "G1": D / 2,
                    "collinear": D / np.array([1.0, 2.0, 0.5, 3.0])[:, None]}[kind]
    return BezierPatch(a), BezierPatch(b)


reports = {kind: patch_junction(*joined(kind)) for kind in ("C0", "C1", "G1", "collinear")}
assert [(r.C, r.G) for r in reports.values()] == [(0, 0), (1, 1), (0, 1), (0, 0)]
assert np.isclose(reports["G1"].ratio, 2.0) and reports["collinear"].net["collinear"]
reports["collinear"]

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
assert k43 == sp.Rational(4, 3)
rho2 = sp.expand((x**2 + y**2).subs(k, k43) / r**2)
crit = [c for c in sp.Poly(sp.diff(rho2, t), t).nroots() if abs(sp.im(c)) < 1e-12 and 0 < c < 1]
worst = max(float(sp.sqrt(rho2.subs(t, c))) for c in crit) - 1
print(f"k = {k43}, max radial error {100 * worst:.3f} % of r")

# %% slideshow={"slide_type": "fragment"}
bez_a, bez_b = cylinder_bezier(2.0, 3.0)
assert np.allclose(bez_a.control_points[:, 0, :2], [[2, 0], [2, 8 / 3], [-2, 8 / 3], [-2, 0]])
assert np.allclose(bez_b.control_points[..., :2], -bez_a.control_points[..., :2])
hi, lo = cylinder_radial_error(bez_a, 2.0)
assert np.isclose(hi, worst, atol=1e-7) and np.isclose(lo, 0.0, atol=1e-12)
nur_a, nur_b = cylinder_nurbs(2.0, 3.0)
q = nur_a(s, s)
assert np.allclose(np.hypot(q[..., 0], q[..., 1]), 2.0)          # exact
for pa, pb in ((bez_a, bez_b), (nur_a, nur_b)):
    assert patch_junction(pa, pb).C == 1 and patch_junction(pb, pa).C == 1   # both seams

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

# %% slideshow={"slide_type": "fragment"}
assert np.isclose(sl.basis.bernstein(3, 1 / 3)[0, 1] ** 2, (4 / 9) ** 2)
a_, b_ = joined("G1")
assert (patch_junction(a_, b_).C, patch_junction(a_, b_).G) == (0, 1)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/source/surface_patches`: task 1 evaluates a bicubic patch in matrix form, task 3
# writes the cylinder's control points. Release it with `make release`; check your work with
# `nbgrader validate surface_patches.ipynb`.
