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
# # 12 · Catmull–Rom and cardinal splines
#
# **Objectives.** After this lesson you can
#
# 1. build an interpolating spline from points alone, with tangents $R_i = \tau\,(P_{i+1} - P_{i-1})$;
# 2. derive the cardinal (and Catmull–Rom) basis matrix with SymPy, two independent ways;
# 3. solve the notes' exercise "derive this matrix": Catmull–Rom points to Bézier points;
# 4. say what the tension $\tau$ does, and show with a counter-example that there is no convex
#    hull property;
# 5. compare uniform, centripetal and chordal parametrizations, and see the loop that the
#    uniform one can make.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: Hermite needs tangents the designer has to supply; Catmull–Rom guesses them
# from the neighbours. The price: only C1, no convex hull, and (uniform version) possible loops
# and cusps when the points are unevenly spaced. The derivation is a two-line change of basis,
# so let SymPy do it and spend the time on the pictures.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import numpy as np
import sympy as sp
import splinelab as sl
import splinelab.symbolic as sls
from splinelab.lesson import check, check_close, check_equal

t = sp.Symbol("t")
T = sp.Matrix([[t**3, t**2, t, 1]])

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: let the neighbours choose the tangents
#
# Points $P_0, \dots, P_{n}$. The segment from $P_i$ to $P_{i+1}$ is a Hermite cubic on
# $t \in [0, 1]$ whose end tangents are **the chords of the neighbours**, scaled by the tension:
#
# $$Q_i(0) = P_i,\quad Q_i(1) = P_{i+1},\quad Q_i'(0) = \tau (P_{i+1} - P_{i-1}),\quad
# Q_i'(1) = \tau (P_{i+2} - P_i).$$
#
# Consecutive segments use the same tangent at their shared point, so the spline is $C^1$ and
# passes through every point except the first and last (which only steer the ends): $n+1$
# points give $n - 2$ segments. $\tau = \tfrac12$ is **Catmull–Rom**; $\tau = 0$ gives
# zero tangents (a polyline traced with stops).

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Deriving the matrix, way 1: the four constraints directly
#
# Unknown coefficients $C$ (rows for $t^3, t^2, t, 1$); the four conditions above in terms of
# $G = [P_{i-1}, P_i, P_{i+1}, P_{i+2}]$. Solve for $C$ and read off $C = M\,G$.

# %% slideshow={"slide_type": "subslide"}
tau = sp.Symbol("tau", positive=True)
# P_{i-1}, P_i, P_{i+1}, P_{i+2}
G = sp.Matrix(sp.symbols("P0:4"))
c = sp.Matrix(sp.symbols("a b c d"))
Q = (T * c)[0]
dQ = Q.diff(t)
eqs = [
    Q.subs(t, 0) - G[1],
    Q.subs(t, 1) - G[2],
    dQ.subs(t, 0) - tau * (G[2] - G[0]),
    dQ.subs(t, 1) - tau * (G[3] - G[1]),
]
sol = sp.solve(eqs, list(c), dict=True)[0]
M_card = sp.Matrix(
    [[sp.expand(sol[ci]).coeff(g) for g in G] for ci in c]
)
M_card

# %% slideshow={"slide_type": "subslide"}
# Catmull–Rom
M_cr = M_card.subs(tau, sp.Rational(1, 2))
2 * M_cr

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(M_card, sp.Matrix([[-tau, 2 - tau, tau - 2, tau],
                               [2 * tau, tau - 3, 3 - 2 * tau, -tau],
                               [-tau, 0, tau, 0],
                               [0, 1, 0, 0]]), "the cardinal matrix M(τ), from the constraints")
check_equal(2 * M_cr, sp.Matrix([[-1, 3, -3, 1], [2, -5, 4, -1], [-1, 0, 1, 0], [0, 2, 0, 0]]),
            "τ = 1/2: 2·M_CR = [[−1, 3, −3, 1], [2, −5, 4, −1], [−1, 0, 1, 0], [0, 2, 0, 0]]");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Way 2: Hermite times a geometry map
#
# $[P_i, P_{i+1}, R_i, R_{i+1}] = S\,G$ with a constant $4 \times 4$ matrix $S$, so
# $Q = T\,M_H\,S\,G$ and $M = M_H S$. Same answer, and the library's derivation and its float
# mirror agree:

# %% slideshow={"slide_type": "fragment"}
S = sp.Matrix(
    [
        [0, 1, 0, 0],
        [0, 0, 1, 0],
        [-tau, 0, tau, 0],
        [0, -tau, 0, tau],
    ]
)
M_way2 = (sls.hermite_matrix() * S).applyfunc(sp.expand)
M_way2

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(S * G, sp.Matrix([G[1], G[2], tau * (G[2] - G[0]), tau * (G[3] - G[1])]),
            "S·G = [P_i, P_{i+1}, R_i, R_{i+1}]")
check_equal(M_way2, M_card, "way 2 (M_H·S) gives the same matrix as way 1")
vals = (sp.Rational(1, 2), sp.Rational(1, 3), 1)
check(all(sls.cardinal_matrix(v) == M_card.subs(tau, v) for v in vals),
      "splinelab.symbolic.cardinal_matrix agrees for τ = 1/2, 1/3, 1")
check(all(np.allclose(sl.basis.cardinal_matrix(float(v)), np.array(M_card.subs(tau, v), float))
          for v in vals), "and so does the numeric sl.basis.cardinal_matrix")
check_close(sl.basis.CATMULL_ROM, np.array(M_cr, dtype=float), "sl.basis.CATMULL_ROM = M(1/2)");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The notes' exercise: Catmull–Rom to Bézier
#
# The Princeton COS 426 notes (Finkelstein) build each Catmull–Rom segment as a cubic Bézier and give the
# conversion $B = C_{CR \to B}\,V$ with entries $0, 1, \pm\tfrac16$, asking us to derive it
# ("Hint: in this case, $\tau$ is not 1/2").
#
# The same curve in two bases: $T M_B B = T M_{CR} V$ for all $t$, so $B = M_B^{-1} M_{CR} V$.

# %% slideshow={"slide_type": "fragment"}
C_crb = (sls.bezier_matrix(3).inv() * M_card).applyfunc(sp.expand)
C_crb

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(C_crb, sp.Matrix([[0, 1, 0, 0], [-tau / 3, 1, tau / 3, 0],
                              [0, tau / 3, 1, -tau / 3], [0, 0, 1, 0]]),
            "M_B⁻¹·M(τ): entries 0, 1 and ±τ/3")
C_half = C_crb.subs(tau, sp.Rational(1, 2))
check_equal(6 * C_half, sp.Matrix([[0, 6, 0, 0], [-1, 6, 1, 0], [0, 1, 6, -1], [0, 0, 6, 0]]),
            "τ = 1/2: the notes' matrix with entries 0, 1, ±1/6")
check_equal(C_half, sls.catmull_rom_to_bezier(), "splinelab.symbolic.catmull_rom_to_bezier agrees");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### What the hint means
#
# Reading the rows: $B_0 = V_1$, $B_1 = V_1 + \tfrac{\tau}{3}(V_2 - V_0)$,
# $B_2 = V_2 - \tfrac{\tau}{3}(V_3 - V_1)$, $B_3 = V_2$. A Bézier handle sits a third of the
# tangent away from its end point. With the Catmull–Rom tangent $\tfrac12 (V_2 - V_0)$ the
# handle offset is $\tfrac16 (V_2 - V_0)$: in the *Bézier-handle* form the constant that
# multiplies the neighbour chord is $\tfrac{\tau}{3} = \tfrac16$, not $\tfrac12$. That is the
# hint: the $\tfrac16$ in the notes' matrix is the handle constant, $\tfrac12$ is the tangent
# constant.

# %% slideshow={"slide_type": "fragment"}
rng = np.random.default_rng(12)
pts = rng.normal(size=(7, 2))
cr = sl.CatmullRom(pts)  # tension 1/2
# (n - 3, 4, 2)
bez = cr.bezier_control_points()
print("segment 0 as Bézier points:\n", bez[0].round(3))

# %% slideshow={"slide_type": "skip"} tags=["check"]
C_num, s = np.array(C_half, dtype=float), np.linspace(0, 1, 11)
check(all(np.allclose(bez[i], C_num @ pts[i:i + 4]) for i in range(len(bez))),
      "the derived matrix gives the library's Bézier points of every segment")
check(all(np.allclose(seg(s), cr(i + s), atol=1e-13) for i, seg in enumerate(cr.to_bezier())),
      "and those Bézier segments trace the Catmull–Rom curve")
check_close(cr(np.arange(5.0)), pts[1:-1], "the spline interpolates P₁ … P_{n−1}");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Tension
#
# Drag the points, move the tension slider, switch on the Bézier points to see the handles
# grow with $\tau$. Try $\tau = 0$ (corners with zero speed), $\tfrac12$ (Catmull–Rom) and $1$.

# %% slideshow={"slide_type": "subslide"}
from splinelab.widgets.cardinal import CardinalExplorer

cardinal = CardinalExplorer()
cardinal

# %% [markdown] slideshow={"slide_type": "notes"}
# Point out that the spline always goes through the inner points, whatever τ: tension changes
# only how fast it leaves them. At τ = 0 the derivative vanishes at every point: the curve
# looks like the polygon but is only G0 there.

# %% slideshow={"slide_type": "skip"} tags=["check"]
# the explorer driven from the kernel, then put back as it was
e = cardinal
P = e.values("points")
with e.restoring():
    interp, tangent, handle = [], [], []
    for v in (0.0, 0.5, 1.0):
        e.controls["tension"].value = v
        interp.append(np.allclose(e.curve(np.arange(4.0)), P[1:-1]))
        tangent.append(np.allclose(e.curve.derivative()(1.0), v * (P[3] - P[1])))
        handle.append(np.allclose(e.curve.bezier_control_points()[1][1], P[2] + v / 3 * (P[3] - P[1])))
    check(all(interp), "at τ = 0, 1/2 and 1 the spline passes through the inner points")
    check(all(tangent), "R₂ = τ (P₃ − P₁)")
    check(all(handle), "the Bézier handle sits τ/3 · (P₃ − P₁) from P₂")
    check("tension = 1.00" in e.readout_text, "the readout shows the tension")
    old = P[3].copy()
    e.drag("points", 3, (4.0, 2.0))
    check_close(e.curve(2.0), [4.0, 2.0], "a dragged point is still interpolated")
    e.drag("points", 3, old)
    e.controls["tension"].value = 0.5
    check_close(e.values("points"), P, "explorer back as it was");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## No convex hull property: a counter-example
#
# Bézier and B-spline curves stay inside the convex hull of their control points (weights
# $\ge 0$ summing to 1). Catmull–Rom weights can be **negative**: on the square
# $P_0 = (0,0), P_1 = (0,1), P_2 = (1,1), P_3 = (1,0)$ the segment from $P_1$ to $P_2$ bulges
# above $y = 1$, outside the hull of all four points.
#
# So "affine combination" does not imply "inside the convex hull", as the UCT slides argue
# ("Curve is an affine combination of the control points and so lies inside the convex
# hull"). An affine combination has weights summing to 1, which gives affine invariance; the
# hull needs the weights to be nonnegative as well. Catmull–Rom's sum to 1 and include $-1/16$.

# %% slideshow={"slide_type": "fragment"}
sq = np.array([[0, 0], [0, 1], [1, 1], [1, 0.0]])
seg = sl.CatmullRom(sq)
y_mid = seg(0.5)[1]
print("y(1/2) =", y_mid)
weights = [sp.factor(w) for w in T * M_cr]
print("Catmull-Rom blending functions:", *weights, sep="\n  ")

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(np.isclose(y_mid, 1.125) and y_mid > sq[:, 1].max(), "y(1/2) = 1.125 > 1: outside the square")
y_exact = (T * M_cr * sp.Matrix(sq[:, 1].astype(int)))[0]
check_equal(y_exact, 1 + t * (1 - t) / 2, "exactly y(t) = 1 + t(1 − t)/2, above 1 inside the segment")
check_equal(weights[0].subs(t, sp.Rational(1, 2)), sp.Rational(-1, 16),
            "the first blending function is −1/16 at t = 1/2: a negative weight")
check_equal(sp.expand(sum(weights)), 1, "and the four weights sum to 1: an affine combination "
            "that leaves the hull");


# %% [markdown] slideshow={"slide_type": "slide"}
# ## Parametrization and cusps
#
# The uniform version gives every segment the same parameter length, however long or short
# the chord. With a short chord between long ones the tangents are far too long for the
# segment and it **loops** (or makes a cusp). Giving the knots the spacing
# $|P_{i+1} - P_i|^\alpha$ fixes this: $\alpha = \tfrac12$ (**centripetal**) provably has no
# cusps or self-intersections inside a segment; $\alpha = 1$ is **chordal**.

# %% slideshow={"slide_type": "fragment"}
def self_intersects(q):
    """Does the polyline q cross itself?"""
    a, d = q[:-1], np.diff(q, axis=0)
    i, j = np.triu_indices(len(a), 2)
    den = d[i, 0] * d[j, 1] - d[i, 1] * d[j, 0]
    w = a[j] - a[i]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = (w[:, 0] * d[j, 1] - w[:, 1] * d[j, 0]) / den
        v = (w[:, 0] * d[i, 1] - w[:, 1] * d[i, 0]) / den
    return bool(
        np.any((den != 0) & (u > 0) & (u < 1) & (v > 0) & (v < 1))
    )

# %% slideshow={"slide_type": "subslide"}
loop_pts = np.array([[0.1, 0.5], [1.0, 2.0], [1.2, 2.2], [4.0, 3.9]])
s = np.linspace(0, 1, 400)
curves = {par: sl.CatmullRom(loop_pts, parametrization=par)
          for par in ("uniform", "centripetal", "chordal")}
found = {par: self_intersects(c(s)) for par, c in curves.items()}
print("self-intersection:", found)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(found, {"uniform": True, "centripetal": False, "chordal": False},
            "only the uniform parametrization loops on these points")
check(all(np.allclose(c(np.array([0.0, 1.0])), loop_pts[1:3]) for c in curves.values()),
      "all three still interpolate P₁ and P₂")
check(not self_intersects(np.column_stack([s, s**2]))
      and self_intersects(np.array([[0, 0], [1, 1], [1, 0], [0, 1.0]])),
      "self_intersects: no for a parabola arc, yes for a bow tie");

# %% slideshow={"slide_type": "subslide"} tags=["hide-input"]
import matplotlib.pyplot as plt

fig, ax = plt.subplots(figsize=(6, 3.5))
fig.canvas.toolbar_visible = False
ax.plot(*loop_pts.T, "o--", color="C3", lw=1)
for par, col in [
    ("uniform", "C0"),
    ("centripetal", "C1"),
    ("chordal", "C2"),
]:
    ax.plot(
        *sl.CatmullRom(loop_pts, parametrization=par)(s).T,
        color=col,
        label=par,
    )
ax.set_aspect("equal")
ax.legend(fontsize="small")
plt.show()

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. How many segments does a Catmull–Rom spline through 10 points have, and which points
#    does it pass through?
# 2. Which entries of the cardinal matrix depend on $\tau$, and why does the last row not?
# 3. Give the Bézier points of the segment from $V_1$ to $V_2$ for tension $\tau = 1$.
# 4. Why can the curve leave the convex hull, in one sentence?
#
# <details><summary>Answers</summary>
#
# 1. $10 - 3 = 7$ segments, through $P_1, \dots, P_8$ (the end points only steer).
# 2. The rows of $t^3, t^2, t$; the last row is $Q(0) = P_i$, which does not involve tangents.
# 3. $V_1$, $V_1 + \tfrac13(V_2 - V_0)$, $V_2 - \tfrac13(V_3 - V_1)$, $V_2$.
# 4. Some blending functions are negative (e.g. $-\tfrac1{16}$ at $t = \tfrac12$), so the curve
#    is not a convex combination of its points.
#
# </details>

# %% slideshow={"slide_type": "skip"} tags=["check"] jupyter={"outputs_hidden": true}
ten = np.random.default_rng(0).normal(size=(10, 2))
check(len(sl.CatmullRom(ten).to_bezier()) == 7
      and np.allclose(sl.CatmullRom(ten)(np.arange(8.0)), ten[1:-1]),
      "answer 1: 7 segments through P₁ … P₈")
check(all(M_card[3, j].free_symbols == set() for j in range(4))
      and all(M_card[r, j].has(tau) for r in range(3) for j in (0, 2)),
      "answer 2: the rows of t³, t², t carry τ, the last row does not")
check_equal(C_crb.subs(tau, 1)[1, :], sp.Matrix([[-sp.Rational(1, 3), 1, sp.Rational(1, 3), 0]]),
            "answer 3: B₁ = V₁ + (V₂ − V₀)/3 at τ = 1");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/catmull_rom_bezier/catmull_rom_bezier.ipynb`: derive the cardinal matrix, convert
# Catmull–Rom points to Bézier control points (one segment and a whole spline), and confirm
# that the two curves agree. Before you hand it in, run
# `nbgrader validate catmull_rom_bezier.ipynb` in its folder.
