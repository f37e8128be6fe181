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
# # 04 · Bézier curves
#
# **Objectives.** After this lesson you can
#
# 1. derive the cubic Bézier basis matrix from the Hermite one by a change of geometry, and say
#    why the inner control points sit a third of a tangent away from the ends;
# 2. write the Bernstein polynomials of any degree and explain their link to Pascal's triangle;
# 3. build the Bézier basis matrix $M_n$ of any degree, by expansion and in closed form;
# 4. state and check every property of a Bézier curve: end points and end tangents, convex hull,
#    variation diminishing, symmetry, affine invariance (and why a perspective map breaks it),
#    where each basis function peaks, linear precision, closed curves, repeated control points,
#    and global control.

# %% [markdown] slideshow={"slide_type": "notes"}
# Lesson 03 gave us a curve shaped by end points and end velocities. Its handles (at P + R/3)
# already *were* Bézier control points; this lesson makes that exact, then lets Bernstein
# polynomials take over for any degree. Every property comes with a check: they are theorems
# we verify, not slogans.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
from math import comb

import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

import splinelab as sl
import splinelab.symbolic as sls
from splinelab import plot as slp
from splinelab.lesson import check, check_close, check_equal
from splinelab.widgets.bezier import BezierExplorer

t = sp.Symbol("t")
ts = np.linspace(0.0, 1.0, 401)


def quiet(fig):
    """Static figures: no ipympl toolbar/header (they are pictures, not tools)."""
    for attr in ("toolbar_visible", "header_visible", "footer_visible", "resizable"):
        if hasattr(fig.canvas, attr):
            setattr(fig.canvas, attr, False)
    return fig


def sym_points(n, name="P"):
    """Control points P_0..P_n as symbolic 2-D rows."""
    return [sp.Matrix([sp.symbols(f"{name}{j}x {name}{j}y")]) for j in range(n + 1)]


def bezier_sym(P, n):
    """The symbolic Bernstein sum Σ B_{i,n}(t) P_i of 2-D rows."""
    return sum((sls.bernstein(n, i, t) * P[i] for i in range(n + 1)), sp.zeros(1, 2))


def cross2(u, v):
    """z-component of the 2-D cross product, row by row."""
    u, v = np.asarray(u), np.asarray(v)
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: control points instead of tangents
#
# A Hermite segment is steered by two points and two velocity vectors. Vectors are awkward to
# drag and they are not in the same units as points. Bézier replaces each end velocity by a
# **point** placed along it: $P_1$ after $P_0$, $P_2$ before $P_3$. Then all four pieces of
# geometry are points, the curve lives inside their polygon, and every operation on the curve
# (move, rotate, cut in two) is an operation on the points.
#
# We do not *define* the cubic Bézier curve by a new formula here. We ask: which Hermite data
# belongs to the curve $\sum_j P_j\,B_{j,3}(t)$, and read the change of basis off that.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## From Hermite to Bézier, derived
#
# The Bernstein cubic $Q(t) = (1-t)^3P_0 + 3t(1-t)^2P_1 + 3t^2(1-t)P_2 + t^3P_3$ has Hermite
# data $Q(0), Q(1), Q'(0), Q'(1)$: a matrix $K$ with $G_H = K\,G_B$. Since
# $Q = T\,M_H\,G_H = T\,(M_H K)\,G_B$, the Bézier basis matrix is $M_B = M_H\,K$; back again,
# $P_1 = P_0 + R_0/3$, $P_2 = P_3 - R_1/3$. The 3 is the degree: $Q'(0) = 3(P_1 - P_0)$.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### $M_B = M_H K$ by SymPy

# %% slideshow={"slide_type": "-"}
P0, P1, P2, P3 = sp.symbols("P0:4")
T = sp.Matrix([[t**3, t**2, t, 1]])
Qb = (1-t)**3*P0 + 3*t*(1-t)**2*P1 + 3*t**2*(1-t)*P2 + t**3*P3
dQb = Qb.diff(t)
data = [Qb.subs(t, 0), Qb.subs(t, 1), dQb.subs(t, 0), dQb.subs(t, 1)]
K = sp.Matrix([[sp.expand(h).coeff(p) for p in (P0, P1, P2, P3)] for h in data])
M_B = sls.hermite_matrix() * K
M_B

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(K, sp.Matrix([[1, 0, 0, 0], [0, 0, 0, 1], [-3, 3, 0, 0], [0, 0, -3, 3]]),
            "K: Q(0) = P₀, Q(1) = P₃, Q'(0) = 3(P₁ − P₀), Q'(1) = 3(P₃ − P₂)")
check_equal(M_B, sp.Matrix([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]]),
            "M_B = M_H·K = [[−1,3,−3,1], [3,−6,3,0], [−3,3,0,0], [1,0,0,0]]")
check_equal((T * M_B * sp.Matrix([P0, P1, P2, P3]))[0], sp.expand(Qb),
            "T·M_B·G_B is the Bernstein cubic")
check_equal(M_B, sls.bezier_matrix(3), "splinelab.symbolic derives the same M_B")
check_equal(sl.basis.BEZIER, np.array(M_B, dtype=float), "sl.basis.BEZIER is its float mirror")
check_equal(K.inv(), sls.conversion("hermite", "bezier"), "K⁻¹ is the library's Hermite → Bézier map")
check_close(sl.basis.conversion("hermite", "bezier"), np.array(K.inv(), dtype=float),
            "and its numeric mirror")
h = sl.Hermite((0, 0), (3, 0), (3, 3), (3, -3))
b = sl.Bezier.from_hermite((0, 0), (3, 0), (3, 3), (3, -3))
check_close(b.control_points, [(0, 0), (1, 1), (2, 1), (3, 0)],
            "Hermite (0,0), (3,0), R = (3,3), (3,−3) has Bézier points (0,0), (1,1), (2,1), (3,0)")
check_close(h(ts), b(ts), "and both are the same curve")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### A sign error in the Skidmore notes
#
# The Skidmore slides print the second row of $M_B$ as $[\,3\ \ 6\ \ 3\ \ 0\,]$ and the matching
# blending function as $3t^3 + 6t^2 + 3t$. The derivation above gives $[\,3\ -6\ \ 3\ \ 0\,]$: the
# $t^2$ coefficient of $B_{1,3} = 3t(1-t)^2 = 3t - 6t^2 + 3t^3$ is $-6$. With the printed row the
# blending functions sum to $1 + 12t^2$, not 1, and at $t = 1$ the weights of the notes' $P_1,
# P_2, P_3, P_4$ are $0, 12, 0, 1$: the curve would end at $12P_2 + P_4$ instead of $P_4$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
M_notes = M_B.copy()
M_notes[1, 1] = 6
blend_notes = sp.expand(T * M_notes)
check_equal(sp.expand(3 * t * (1 - t) ** 2), 3 * t**3 - 6 * t**2 + 3 * t, "B₁,₃ = 3t³ − 6t² + 3t")
check_equal(sum(blend_notes), 1 + 12 * t**2, "the notes' row 3 6 3 0 makes the weights sum to 1 + 12t²")
check_equal(list(blend_notes.subs(t, 1)), [0, 12, 0, 1],
            "so the notes' curve ends at 12P₂ + P₄ (their names), not at P₄")
check(M_notes != sls.bezier_matrix(3), "the printed matrix is not the derived one")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Bernstein polynomials and Pascal's triangle
#
# Expand $1 = \big((1-t) + t\big)^n$ with the binomial theorem: the $n+1$ terms are the
# **Bernstein polynomials** $B_{i,n}(t) = \binom{n}{i}\,t^i (1-t)^{n-i}$, $i = 0, \dots, n$, and a
# degree-$n$ Bézier curve is $Q(t) = \sum_{i=0}^{n} P_i\,B_{i,n}(t)$. Their coefficients are
# the rows of Pascal's triangle, and Pascal's rule becomes the recursion
# $$B_{i,n}(t) = (1-t)\,B_{i,n-1}(t) + t\,B_{i-1,n-1}(t),$$
# one step of de Casteljau's algorithm (lesson 05).
#
# **Correction to the CAD notes:** their Eq. 2.46 sums from $i = 1$; with $n+1$ points
# $P_0, \dots, P_n$ the sum runs from $i = 0$ (otherwise $P_0$ would be ignored).

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Pascal’s triangle

# %% slideshow={"slide_type": "-"}
pascal = [[comb(n, i) for i in range(n + 1)] for n in range(7)]
print("\n".join(" ".join(f"{c:3d}" for c in row).center(40) for row in pascal))

# %% slideshow={"slide_type": "skip"} tags=["check"]
half = sp.Rational(1, 2)
ok_pascal = ok_sum = ok_rec = ok_num = True
for n in range(1, 8):
    B = [sls.bernstein(n, i, t) for i in range(n + 1)]
    ok_pascal &= [B[i].subs(t, half) * 2**n for i in range(n + 1)] == \
        [comb(n, i) for i in range(n + 1)]
    ok_sum &= sp.expand(sum(B)) == 1
    for i in range(n + 1):
        prev = [sls.bernstein(n - 1, j, t) if 0 <= j <= n - 1 else 0 for j in (i, i - 1)]
        ok_rec &= sp.expand(B[i] - ((1 - t) * prev[0] + t * prev[1])) == 0
    B_num = sp.lambdify(t, B, "numpy")
    ok_num &= np.allclose(np.column_stack([np.broadcast_to(v, ts.shape) for v in B_num(ts)]),
                          sl.basis.bernstein(n, ts))
check(ok_pascal, "2ⁿ·B_{i,n}(½) is row n of Pascal's triangle (n = 1 … 7)")
check(ok_sum, "the Bernstein polynomials of degree n sum to 1 (n = 1 … 7, exactly; the binomial "
      "theorem gives every n)")
check(ok_rec, "B_{i,n} = (1−t)B_{i,n−1} + tB_{i−1,n−1}")
check(ok_num, "sl.basis.bernstein matches the exact polynomials")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The matrix form of any degree
#
# With $T = [t^n, \dots, t, 1]$, column $j$ of $M_n$ holds the power coefficients of
# $B_{j,n}$. Expanding $(1-t)^{n-j}$ with the binomial theorem gives the closed form
# $$ (M_n)_{r,j} = (-1)^{k-j}\binom{n}{k}\binom{k}{j}, \quad k = n - r,
# \qquad \text{zero when } j > k,$$
# so $M_n$ is "upper-left triangular": the highest power $t^n$ involves every point, the constant
# term only $P_0$.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The closed form in code

# %% slideshow={"slide_type": "-"}
def closed_form(n):
    def entry(r, j):
        k = n - r                          # the power of row r
        return (-1)**(k - j) * comb(n, k) * comb(k, j) if j <= k else 0
    return sp.Matrix(n + 1, n + 1, entry)


closed_form(4)

# %% slideshow={"slide_type": "skip"} tags=["check"]
ok = True
for n in range(1, 9):
    Tn = sp.Matrix([[t**(n - r) for r in range(n + 1)]])
    by_expansion = sp.Matrix([[sp.Poly(sls.bernstein(n, j, t), t).coeff_monomial(t**(n - r))
                               for j in range(n + 1)] for r in range(n + 1)])
    ok &= by_expansion == closed_form(n) == sls.bezier_matrix(n)
    ok &= sp.expand((Tn * by_expansion)[0, :] - sp.Matrix(
        [[sls.bernstein(n, j, t) for j in range(n + 1)]])) == sp.zeros(1, n + 1)
    ok &= np.array_equal(sl.basis.bezier_matrix(n), np.array(closed_form(n), dtype=float))
check(ok, "for n = 1 … 8 the closed form equals the expansion, the library and its float mirror")
check_equal(closed_form(2), sp.Matrix([[1, -2, 1], [-2, 2, 0], [1, 0, 0]]),
            "M₂ = [[1,−2,1], [−2,2,0], [1,0,0]]")
check_equal(closed_form(3), M_B, "the closed form at n = 3 is the M_B derived from Hermite")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Drag it: the properties live here
#
# Red dots: control points $P_0 \dots P_4$ (degree 4). Dashed grey: the control polygon; the
# shaded region is its convex hull. The coloured polylines are de Casteljau's construction at
# the `t` slider (lesson 05), ending in the black dot $Q(t)$. On the right: the five Bernstein
# functions, their peaks (black triangles at $t = i/n$) and a cursor at $t$. The two triangles
# $A$, $B$ define a line; the readout counts how often it crosses the curve and the polygon.

# %% slideshow={"slide_type": "subslide"}
pts = [(0.0, 0.0), (1.0, 3.0), (2.5, -1.0), (4.0, 2.5), (5.0, 0.0)]
explorer = BezierExplorer(pts, hull=True, show_basis=True, figsize=(7.0, 3.2),
                          line=[(0.0, 1.2), (5.0, 0.6)], title="degree 4")
explorer

# %% [markdown] slideshow={"slide_type": "notes"}
# Demo order: drag P1 high (the curve follows but never reaches it: it stays in the hull);
# slide t and watch the cursor on the right; the point whose basis function is largest at that t
# pulls hardest. Drag A and B so the line crosses the polygon often: the curve never crosses more
# often. Then drag P4 onto P0 for a closed curve.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## End points and end tangents
#
# At $t = 0$ every $B_{i,n}$ but $B_{0,n}$ vanishes (they contain the factor $t^i$), so
# $Q(0) = P_0$; likewise $Q(1) = P_n$. Differentiating the Bernstein sum,
# $$Q'(t) = n\sum_{i=0}^{n-1} (P_{i+1} - P_i)\,B_{i,n-1}(t),$$
# so $Q'(0) = n(P_1 - P_0)$ and $Q'(1) = n(P_n - P_{n-1})$: the curve leaves along the first leg
# of the polygon with $n$ times its length. (The notes say "tangent to $P_1 - P_0$": right in
# direction; the factor $n$ is the length.)
#
# Only the two end points are interpolated. The Skidmore slides say "Hermite and Bezier curves
# interpolate the points (that is, the curves go through the points)": right for Hermite
# curves, wrong for Bézier curves, whose inner control points are in general off the curve.
# (History, while we are at the notes: the UCT slides date the curves to "the early 70's".
# De Casteljau found his algorithm at Citroën in 1959, Bézier published his at Renault in
# the early 1960s.)

# %% slideshow={"slide_type": "skip"} tags=["check"]
ok_ends = ok_hodo = True
for n in (2, 3, 5):
    P = sym_points(n)
    Q = bezier_sym(P, n)
    dQ = Q.diff(t)
    ok_ends &= Q.subs(t, 0) == P[0] and Q.subs(t, 1) == P[n]
    ok_ends &= sp.expand(dQ.subs(t, 0) - n * (P[1] - P[0])) == sp.zeros(1, 2)
    ok_ends &= sp.expand(dQ.subs(t, 1) - n * (P[n] - P[n - 1])) == sp.zeros(1, 2)
    hodo = sum((n * (P[i + 1] - P[i]) * sls.bernstein(n - 1, i, t) for i in range(n)),
               sp.zeros(1, 2))
    ok_hodo &= sp.expand(dQ - hodo) == sp.zeros(1, 2)
check(ok_ends, "Q(0) = P₀, Q(1) = P_n, Q'(0) = n(P₁ − P₀), Q'(1) = n(P_n − P_{n−1}) (n = 2, 3, 5)")
check(ok_hodo, "Q'(t) = n Σ (P_{i+1} − P_i) B_{i,n−1}(t)")
e = explorer
c = e.curve
check_close([c(0.0), c(1.0)], [pts[0], pts[-1]], "the explorer's curve starts at P₀ and ends at P₄")
check_close([c.derivative()(0.0), c.derivative()(1.0)],
            [4 * np.subtract(pts[1], pts[0]), 4 * np.subtract(pts[4], pts[3])],
            "its end tangents are 4(P₁ − P₀) and 4(P₄ − P₃)")
gap_inner = np.linalg.norm(c(np.linspace(0, 1, 4001))[:, None] - np.asarray(pts)[None, 1:-1],
                           axis=2).min(axis=0)
check(np.all(gap_inner > 0.05), "none of its 3 inner control points is on the curve (nearest "
      "distances " + ", ".join(f"{g:.2f}" for g in gap_inner) + "): a Bézier curve does not "
      "interpolate its points")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Convex hull and partition of unity
#
# Every $B_{i,n}(t) \ge 0$ on $[0, 1]$ and $\sum_i B_{i,n}(t) = 1$ (the binomial theorem above).
# So each $Q(t)$ is a weighted average of the control points with nonnegative weights: a convex
# combination, which lies in their convex hull. Drag a point outward: the hull grows first, the
# curve follows inside it. The right panel shows the partition of unity: at every $t$ the five
# heights add up to 1.

# %% slideshow={"slide_type": "skip"} tags=["check"]
def inside_hull(points, q, eps=1e-12):
    """q (m, 2) inside the convex hull of points: left of every counter-clockwise edge."""
    h = np.asarray(points)[slp.convex_hull_2d(points)]
    a, b = h, np.roll(h, -1, axis=0)
    cross = ((b - a)[None, :, 0] * (q[:, None, 1] - a[None, :, 1])
             - (b - a)[None, :, 1] * (q[:, None, 0] - a[None, :, 0]))
    return bool(np.all(cross >= -eps))


with e.restoring():
    e.drag("points", 1, (1.0, 4.0))
    check("P1 = (1.000, 4.000)" in e.readout_text, "after dragging P1 to (1, 4) the readout shows it")
    check(inside_hull(e.values("points"), e.curve(ts)), "the curve stays inside the hull")
    check(inside_hull(e.values("points"), e.hull_patch.get_xy()), "the shaded region is that hull")
    values = np.column_stack([line.get_ydata() for line in e.basis_lines])
    check(np.allclose(values.sum(axis=1), 1.0) and values.min() >= 0,
          "the drawn Bernstein functions are ≥ 0 and sum to 1 at every drawn t")
    rng = np.random.default_rng(4)
    polys = [rng.normal(size=(rng.integers(3, 9), 2)) for _ in range(20)]
    check(all(inside_hull(p, sl.Bezier(p)(ts)) for p in polys),
          "20 random control polygons: every curve stays in its hull")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Variation diminishing
#
# In the plane, **no line crosses the curve more often than it crosses the control polygon**.
# The curve is a smoothed version of its polygon: it cannot wiggle more. (Why: the signed distance
# of $Q(t)$ from the line is a Bernstein polynomial whose coefficients are the signed distances
# of the control points, and a Bernstein polynomial has no more roots in $(0,1)$ than its
# coefficient sequence has sign changes, by Descartes' rule of signs in $t/(1-t)$.) Drag $A$ and
# $B$ to try to beat it.

# %% slideshow={"slide_type": "skip"} tags=["check"]
with e.restoring():
    check(e.crossings[0] <= e.crossings[1], "the starting line crosses the curve no more often than the polygon")
    e.drag("line", 0, (0.0, 0.5))
    e.drag("line", 1, (5.0, 0.5))
    check_equal(e.crossings, (2, 4), "the line y = 0.5 crosses the curve twice, the polygon 4 times")
    check("line crosses curve 2 times, polygon 4 times" in e.readout_text, "the readout says so")
    side = np.asarray(pts)[:, 1] - 0.5
    check_equal(int(np.count_nonzero(np.diff(np.sign(side)))), 4,
                "the control points' signed distances change sign 4 times (Descartes' bound)")
    rng = np.random.default_rng(5)
    ok = True
    for _ in range(40):
        p, a, d = rng.normal(size=(6, 2)), rng.normal(size=2), rng.normal(size=2)
        q = sl.Bezier(p)(ts)
        ok &= np.count_nonzero(np.diff(np.sign(cross2(d, q - a)))) <= \
            np.count_nonzero(np.diff(np.sign(cross2(d, p - a))))
    check(ok, "40 random quintics and lines: never more curve crossings than polygon crossings")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Symmetry: reversing the points
#
# $B_{i,n}(1-t) = B_{n-i,n}(t)$ (swap the roles of $t$ and $1-t$), so the points in reverse
# order give the same curve run backwards: $\sum_i P_{n-i}B_{i,n}(t) = Q(1-t)$.
#
# **Correction to the CAD notes:** their property 3 says "B i,n(t) and B i-1,n(t) are symmetry
# with respect to t" ($B_{i,n}$ and $B_{i-1,n}$). The symmetric pair is $B_{i,n}$ and $B_{n-i,n}$ (for $n = 3$: $B_{0,3}$ with
# $B_{3,3}$, $B_{1,3}$ with $B_{2,3}$), mirrored about $t = 1/2$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(all(sp.expand(sls.bernstein(n, i, t).subs(t, 1 - t) - sls.bernstein(n, n - i, t)) == 0
          for n in range(1, 7) for i in range(n + 1)), "B_{i,n}(1−t) = B_{n−i,n}(t) for n ≤ 6")
check(sp.expand(sls.bernstein(3, 1, t).subs(t, 1 - t) - sls.bernstein(3, 0, t)) != 0,
      "the notes' pair is not symmetric: B₁,₃(1−t) ≠ B₀,₃(t)")
rev = e.curve.reverse()
check_close(rev.control_points, np.asarray(pts)[::-1], "reverse() reverses the control points")
check_close(rev(ts), e.curve(1 - ts), "and runs the same curve backwards")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Affine invariance, and its failure under perspective
#
# An affine map $x \mapsto A x + b$ commutes with weighted averages whose weights add to 1:
# $A\big(\sum_i B_i P_i\big) + b = \sum_i B_i (A P_i + b)$. So to move, rotate, scale or shear a
# Bézier curve, map its few control points, not its many samples. A **perspective** map
# $x \mapsto (Hx)/(h\cdot x)$ divides by a denominator that differs from point to point; the
# mapped control points give a *different* curve. The fix is a **rational** Bézier curve: keep
# the homogeneous coordinate as a weight $w_i$, map $(w_iP_i, w_i)$ linearly, divide at the end
# (lesson 13).

# %% slideshow={"slide_type": "skip"}
Hp = np.array([[1.0, 0, 0], [0, 1.0, 0], [0.25, 0, 1.0]])   # (x, y) -> (x, y) / (1 + x/4)
bz = sl.Bezier(pts)
wrong = sl.ops.transform(bz, Hp)                          # mapped control points, polynomial
truth = sl.ops.transform_samples(bz, Hp, ts)              # mapped samples
rational = sl.ops.transform(sl.RationalBezier(pts, np.ones(len(pts))), Hp)
gap = np.max(np.linalg.norm(wrong(ts) - truth, axis=1))


def plot_perspective():
    fig, ax = plt.subplots(figsize=(6.5, 2.6))
    quiet(fig)
    ax.plot(*truth.T, lw=4, color="0.8", label="perspective of the samples")
    slp.plot_curve(wrong, ax, lw=1.5, color="C3", label="polynomial on mapped points")
    slp.plot_curve(rational, ax, lw=1.5, ls="--", color="C0", label="rational, mapped")
    slp.plot_control_polygon(wrong.control_points, ax)
    ax.set_aspect("equal")
    ax.legend(fontsize="small", loc="upper right")
    ax.set_title(f"perspective: polynomial misses by up to {gap:.2f}")

# %% slideshow={"slide_type": "subslide"}
plot_perspective()

# %% slideshow={"slide_type": "skip"} tags=["check"]
A, bvec = sp.Matrix([[2, 1], [-1, 3]]), sp.Matrix([[5, -2]])
P = sym_points(3)
mapped = [p * A.T + bvec for p in P]
check_equal(bezier_sym(P, 3) * A.T + bvec, bezier_sym(mapped, 3),
            "affine: the image of the curve is the curve of the mapped points (exact)")
aff = np.array([[2.0, 1.0], [-1.0, 3.0]])
check_close(sl.ops.transform(bz, aff, (5, -2))(ts), sl.ops.transform_samples(bz, aff, ts, (5, -2)),
            "numerically, transform() of the points equals the mapped samples")
check(gap > 0.05, f"under perspective the polynomial on mapped points misses by {gap:.2f}")
check_close(rational(ts), truth, "the rational curve on the mapped homogeneous points is exact",
            atol=1e-12)
check_close(rational.weights, 1 + np.asarray(pts)[:, 0] / 4, "its weights are the denominators 1 + x/4")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Where each point pulls hardest: $B_{i,n}$ peaks at $t = i/n$
#
# $\frac{d}{dt}B_{i,n} = \binom{n}{i} t^{i-1}(1-t)^{n-i-1}\big(i(1-t) - (n-i)t\big)$ vanishes at
# $t = i/n$: control point $P_i$ has most influence there. The notes' example, degree 5:
# $P_0, P_3, P_5$ dominate at $t = 0, 3/5, 1$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
ok = True
for n in range(1, 8):
    for i in range(1, n):
        crit = sp.solve(sp.diff(sls.bernstein(n, i, t), t), t)
        ok &= sp.Rational(i, n) in crit and set(crit) <= {0, 1, sp.Rational(i, n)}
check(ok, "B_{i,n} has its only interior critical point at t = i/n (n ≤ 7)")
B5 = sl.basis.bernstein(5, ts)
check_close(ts[np.argmax(B5[:, 3])], 3 / 5, "degree 5: B₃,₅ peaks at t = 3/5", atol=1 / 400)
check_equal(int(np.argmax(sl.basis.bernstein(5, np.array([0.6]))[0])), 3,
            "and at t = 0.6 P₃ has the largest weight")
with e.restoring():
    e.controls["t"].value = 0.25
    check_equal(int(np.argmax([line.get_ydata()[100] for line in e.basis_lines])), 1,
                "in the explorer (n = 4) B₁,₄ is the largest at t = 1/4")
    check_close(e.basis_cursor.get_xdata()[0], 0.25, "the cursor sits at t = 1/4")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Linear precision, and when collinear points give the segment
#
# Points on a line, evenly spaced, $P_i = P_0 + \frac{i}{n}(P_n - P_0)$: since
# $\sum_i \frac{i}{n}B_{i,n}(t) = t$, the curve is $P_0 + t\,(P_n - P_0)$, the segment at
# constant speed. Collinear *uneven* points, with coordinate $x_i$ along the line: the curve
# stays on the line and its coordinate is $x(t) = \sum_i x_i B_{i,n}(t)$, so it is **exactly the
# segment $P_0P_n$ if and only if $x(t)$ stays between $x_0$ and $x_n$** for $t \in [0, 1]$
# (traced once, without turning back, when $x(t)$ is monotone). Inner points between $P_0$ and
# $P_n$ are a *sufficient* condition (the hull is then the segment), not a necessary one:
# $x = (0, 1.2, 0.5, 1)$ has $P_1$ beyond the end and still traces the segment, monotonically.
# Otherwise the curve leaves it: for $x = (0, 3, 3, 1)$ the cubic reaches $x = 2.375$ at
# $t = ½$, beyond the end $x = 1$, and comes back.

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(all(sp.expand(sum(sp.Rational(i, n) * sls.bernstein(n, i, t) for i in range(n + 1))) == t
          for n in range(1, 9)), "Σ (i/n) B_{i,n}(t) = t for n ≤ 8")
line_pts = np.linspace((0.0, 1.0), (4.0, 3.0), 6)
check_close(sl.Bezier(line_pts)(ts), (0, 1) + ts[:, None] * (4, 2),
            "evenly spaced collinear points: the segment at constant speed")
uneven = line_pts.copy()
uneven[1:-1] = (0.0, 1.0) + np.array([0.05, 0.1, 0.8, 0.95])[:, None] * (4, 2)
q = sl.Bezier(uneven)(ts)
check_close(cross2(q - (0, 1), (4, 2)), np.zeros(len(ts)), "uneven but between the ends: on the line",
            atol=1e-12)
s_par = (q - (0, 1)) @ np.array([4, 2]) / 20
check(np.all((s_par >= -1e-12) & (s_par <= 1 + 1e-12)) and not np.allclose(q, (0, 1) + ts[:, None] * (4, 2)),
      "… within the segment, at varying speed")
x_out = sl.Bezier([[0.0], [3.0], [3.0], [1.0]])
check_close(x_out(0.5), [2.375], "x = (0, 3, 3, 1): the curve is at x = 2.375 at t = ½")
check(np.max(x_out(ts)) > 1 and np.isclose(x_out(1.0)[0], 1.0),
      "beyond the end x = 1, then back to it: collinear points alone do not give the segment")
xs_mono = [0, sp.Rational(6, 5), sp.Rational(1, 2), 1]
x_mono = sum(xi * sls.bernstein(3, i, t) for i, xi in enumerate(xs_mono))
speed_x = sp.expand(x_mono.diff(t))
check(not 0 <= xs_mono[1] <= 1 and sp.degree(speed_x, t) == 2 and sp.discriminant(speed_x, t) < 0
      and speed_x.subs(t, 0) > 0, "x = (0, 1.2, 0.5, 1): P₁ lies beyond the end, yet x′(t) is a "
      "quadratic with negative discriminant and x′(0) > 0, so x′ > 0 for every t (SymPy): the "
      "curve runs from x = 0 to x = 1 once, the segment")
x_lib = sl.Bezier([[float(v)] for v in xs_mono])(ts)[:, 0]
check(np.all(np.diff(x_lib) > 0) and x_lib.min() == 0 and np.isclose(x_lib.max(), 1),
      "the library's curve agrees: increasing, from 0 to 1; 'inner points between the ends' is "
      "sufficient, not necessary")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Closed curves and repeated points
#
# * Make $P_n = P_0$ and the curve closes: $Q(1) = Q(0)$. The ends then meet with a corner unless
#   $P_1 - P_0$ and $P_n - P_{n-1}$ point the same way (lesson 06 asks what a *smooth* closed
#   cubic can be).
# * Put the same point in the list twice (or more): its weight becomes
#   $B_{i,n} + B_{i+1,n} + \dots$, and the curve is pulled towards it; the more copies, the closer.

# %% slideshow={"slide_type": "fragment"}
target = np.array([2.0, 3.0])
gaps = []
for m in range(1, 6):              # m copies of the target between the two ends
    p = np.vstack([[0.0, 0.0], np.repeat(target[None], m, axis=0), [4.0, 0.0]])
    gaps.append(np.min(np.linalg.norm(sl.Bezier(p)(ts) - target, axis=1)))
print("closest approach to the target:", [f"{g:.3f}" for g in gaps])

# %% slideshow={"slide_type": "skip"} tags=["check"]
with e.restoring():
    e.drag("points", 4, pts[0])
    check_close(e.curve(0.0), e.curve(1.0), "dragging P₄ onto P₀ closes the curve")
check(all(a > b for a, b in zip(gaps, gaps[1:])), "from 1 to 5 copies, each extra copy pulls the curve closer")
check_equal(sls.bernstein(3, 1, t) + sls.bernstein(3, 2, t), 3 * t * (1 - t),
            "a doubled point in [A, X, X, B] carries the weight B₁,₃ + B₂,₃ = 3t(1−t)")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Global control
#
# Move one control point $P_j$ by $\Delta$: every point of the curve moves by $B_{j,n}(t)\,\Delta$,
# and $B_{j,n}(t) > 0$ for every $t$ in $(0, 1)$. So there is **no local control**: the whole curve
# (except its two ends, for inner points) moves. This is the price of one polynomial for the whole
# curve, and the reason for splines of low-degree pieces (B-splines, lesson 11).

# %% slideshow={"slide_type": "skip"} tags=["check"]
before = e.curve(ts)
with e.restoring():
    delta = np.array([0.0, 1.0])
    e.drag("points", 2, np.asarray(pts[2]) + delta)
    moved = e.curve(ts) - before
    check_close(moved, sl.basis.bernstein(4, ts)[:, 2:3] * delta, "moving P₂ by Δ moves Q(t) by B₂,₄(t)Δ")
    check(np.all(np.linalg.norm(moved[1:-1], axis=1) > 0), "every interior point of the curve moves")
    check_close(moved[[0, -1]], np.zeros((2, 2)), "only the two ends stay")
check_close(e.values("points"), pts, "the explorer is back at its starting points")
check_equal(set(e.pixel_positions()), {"P0", "P1", "P2", "P3", "P4", "A", "B"},
            "all 7 handles (5 points, A, B) are on screen")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. A cubic Bézier has $P_0 = (0,0)$, $P_1 = (1,0)$. What is $Q'(0)$?
# <details><summary>Answer</summary>$3(P_1 - P_0) = (3, 0)$.</details>
#
# 2. What is $B_{2,4}(1/2)$, and which row of Pascal's triangle tells you?
# <details><summary>Answer</summary>$\binom{4}{2}/2^4 = 6/16 = 3/8$: row 4 is 1 4 6 4 1.</details>
#
# 3. Can a line cross a cubic Bézier curve 4 times?
# <details><summary>Answer</summary>No: the control polygon has 3 legs, so a line crosses it at
# most 3 times, and the curve no more often (variation diminishing).</details>

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Check yourself (continued)
#
# 4. You want the perspective image of a Bézier curve. Why is mapping the control points wrong,
# and what works?
# <details><summary>Answer</summary>Perspective divides by a depth that varies from point to
# point, which does not commute with the curve's weighted average. Map the homogeneous points of a
# rational Bézier curve (weights = the denominators) and divide at the end.</details>
#
# 5. Which entry of $M_n$ is nonzero in the last row, and why?
# <details><summary>Answer</summary>Only the first: the constant term of $Q$ is $Q(0) = P_0$.</details>
#
# 6. The four control points of a cubic lie on one line. Is the curve a segment?
# <details><summary>Answer</summary>Exactly when $x(t)$ stays between its end values. Inner
# points between the outer two suffice; $x = (0, 1.2, 0.5, 1)$ works too.</details>

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/bezier_matrix/bezier_matrix.ipynb`: build the Bernstein polynomials and the basis
# matrix $M_n$ of any degree in SymPy, and convert Hermite data to Bézier points.
