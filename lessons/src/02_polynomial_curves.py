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
# # 02 · Polynomial curves and basis matrices
#
# **Objectives.** After this lesson you can
#
# 1. write a polynomial curve as $Q(t) = T\,C = T\,M\,G$ and say what each factor holds;
# 2. derive a basis matrix $M$ by inverting a constraint matrix (line, quadratic through three points);
# 3. explain why raw power coefficients are a poor handle on a shape, and see it happen;
# 4. read blending functions $T\,M$ and check them for partition of unity;
# 5. argue, by counting degrees of freedom, why the cubic is the workhorse;
# 6. measure how badly the power basis behaves at high degree;
# 7. list the goals of a curve representation and say which ones the power form misses.

# %% [markdown] slideshow={"slide_type": "notes"}
# The single idea is "same curve, different coordinates": C (power coefficients), G (geometry)
# and M (the dictionary between them). Every later curve family (Hermite, Bézier, B-spline,
# Catmull–Rom) is just another M. Keep the algebra on the slide short; let SymPy do it. The
# closing scorecard is the motivation for the families that follow.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import numpy as np
import sympy as sp
import splinelab as sl
import splinelab.symbolic as sls
from splinelab.lesson import check, check_close, check_equal

rng = np.random.default_rng(2)
t = sp.Symbol("t")  # the same symbol splinelab.symbolic uses

# %% [markdown] slideshow={"slide_type": "slide"}
# ## A curve is a weighted sum of powers of $t$
#
# Each coordinate of a cubic is a cubic polynomial, $x(t) = a_x t^3 + b_x t^2 + c_x t + d_x$, and
# likewise for $y$ and $z$. Stack the coefficients as rows of a matrix $C$ (one row per power,
# one column per coordinate) and the powers in a row $T = [t^3, t^2, t, 1]$:
#
# $$Q(t) = [x(t)\; y(t)\; z(t)] = T\,C, \qquad Q'(t) = [3t^2,\ 2t,\ 1,\ 0]\,C.$$
#
# The coefficients $C$ say nothing geometric, except $d = Q(0)$ and $c = Q'(0)$. So we write
# $C = M\,G$: $G$ holds things a designer understands (end points, tangents, control points),
# and the **basis matrix** $M$ converts them to coefficients.

# %% slideshow={"slide_type": "skip"} tags=["check"]
coef = sp.Matrix(4, 3, sp.symbols("a_x a_y a_z b_x b_y b_z c_x c_y c_z d_x d_y d_z"))
T = sp.Matrix([[t**3, t**2, t, 1]])
Q = T * coef
check_equal(Q[0], coef[0, 0] * t**3 + coef[1, 0] * t**2 + coef[2, 0] * t + coef[3, 0],
            "x(t) = a_x t³ + b_x t² + c_x t + d_x")
check_equal(Q.diff(t), T.diff(t) * coef, "Q'(t) = [3t², 2t, 1, 0] C")
check(Q.subs(t, 0) == coef[3, :] and Q.diff(t).subs(t, 0) == coef[2, :], "d = Q(0) and c = Q'(0)")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Deriving a basis matrix: the line
#
# Geometry of a line segment: its two end points, $G = \begin{bmatrix}P_0\\P_1\end{bmatrix}$,
# with $T = [t, 1]$. Requiring $Q(0) = P_0$ and $Q(1) = P_1$ means
# $$\underbrace{\begin{bmatrix}T(0)\\T(1)\end{bmatrix}}_{A} M\,G = G \quad\text{for every } G
# \;\Longrightarrow\; A\,M = I \;\Longrightarrow\; M = A^{-1}.$$
# The recipe is general: **write the constraints as rows of $T$ (or its derivatives) at the
# constraint parameters, then invert.**

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The line matrix, by SymPy

# %% slideshow={"slide_type": "-"}
T1 = sp.Matrix([[t, 1]])
A_line = sp.Matrix.vstack(T1.subs(t, 0), T1.subs(t, 1))
M_line = A_line.inv()
blend_line = (T1 * M_line).applyfunc(sp.expand)
print("A =", A_line.tolist(), "  M = A^-1 =", M_line.tolist())
print("T M =", list(blend_line))

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(M_line, sp.Matrix([[-1, 1], [1, 0]]), "M_line = [[−1, 1], [1, 0]] (as in the Skidmore notes)")
check_equal(M_line, sls.line_matrix(), "splinelab.symbolic derives the same matrix")
check_equal(np.array(M_line, dtype=float), sl.basis.LINE, "and sl.basis.LINE is its float mirror")
check_equal(list(blend_line), sls.blending(M_line), "blending functions 1 − t and t")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The same recipe, one degree up
#
# A quadratic through three points $P_0, P_{1/2}, P_1$ at $t = 0, \tfrac12, 1$:

# %% slideshow={"slide_type": "fragment"}
T2 = sp.Matrix([[t**2, t, 1]])
A_quad = sp.Matrix.vstack(*[T2.subs(t, v) for v in (0, sp.Rational(1, 2), 1)])
M_quad = A_quad.inv()
blend_quad = [sp.factor(b) for b in T2 * M_quad]
print("M =", M_quad.tolist())
print("blending functions:", blend_quad)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(M_quad, sp.Matrix([[2, -4, 2], [-3, 4, -1], [1, 0, 0]]), "M_quad = [[2,−4,2],[−3,4,−1],[1,0,0]]")
check_equal(sp.expand(sum(blend_quad)), 1, "its blending functions sum to 1")
check_equal(M_quad, sls.constraint_matrix(2, [(0, 0), (sp.Rational(1, 2), 0), (1, 0)]).inv(),
            "the library's constraint matrix gives the same M")
G3 = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]])
check_close(sl.basis.power_basis(2, [0.0, 0.5, 1.0]) @ (np.array(M_quad, dtype=float) @ G3), G3,
            "numerically, T M G passes through the three points at t = 0, ½, 1")

# %% [markdown] slideshow={"slide_type": "notes"}
# Ask: what goes wrong if two constraint parameters coincide (both at t = 0)? A has two
# equal rows and is singular: you cannot ask for two different positions at one parameter.
# Asking for a position and a derivative at the same t is fine: that is Hermite (lesson 03).

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Blending functions
#
# $Q(t) = (T\,M)\,G = \sum_j b_j(t)\,G_j$: the row $T\,M$ holds one **blending function** per
# geometry row, the weight with which that row enters the curve at parameter $t$.
#
# If every $G_j$ is a *point* and the weights sum to one (**partition of unity**), the curve
# is an affine combination of points: moving all of them by $v$ moves the curve by $v$. The
# power basis fails this: its "geometry" is $C$ itself ($M = I$), and adding $v$ to every row
# of $C$ moves $Q(t)$ by $(t^3 + t^2 + t + 1)\,v$, not by $v$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
blend_bez = sls.blending(sls.bezier_matrix(3))
blend_power = sls.blending(sp.eye(4))
check_equal(sp.expand(sum(blend_bez)), 1, "the cubic Bézier blending functions sum to 1")
check_equal(sp.expand(sum(blend_power)), t**3 + t**2 + t + 1,
            "the power 'blending functions' sum to t³ + t² + t + 1, not 1")
ts = np.linspace(0, 1, 11)
check_close(sl.basis.blending(sl.basis.BEZIER, ts).sum(axis=1), np.ones(11),
            "numerically too: Bézier weights sum to 1")
check_close(sl.basis.blending(np.eye(4), ts).sum(axis=1), ts**3 + ts**2 + ts + 1,
            "power weights sum to t³ + t² + t + 1")

# %% slideshow={"slide_type": "skip"}
import matplotlib.pyplot as plt
from splinelab.plot import plot_blending


def plot_three_bases():
    with plt.ioff():
        fig, axs = plt.subplots(1, 3, figsize=(7, 2.4), sharey=True)
    fig.canvas.toolbar_visible = fig.canvas.header_visible = False
    plot_blending(sl.basis.LINE, axs[0], labels=["1-t (P0)", "t (P1)"])
    plot_blending(np.eye(4), axs[1], labels=["t³", "t²", "t", "1"])
    plot_blending(sl.basis.BEZIER, axs[2], labels=["P0", "P1", "P2", "P3"])
    for ax_, name in zip(axs, ["line", "power", "Bézier"]):
        ax_.set_title(name)
    fig.tight_layout()
    return fig.canvas

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Three sets of blending functions

# %% slideshow={"slide_type": "-"}
plot_three_bases()

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Why power coefficients are hard to control
#
# Power coefficients *are* a valid geometry matrix, but a terrible user interface:
#
# * changing $a$ (the $t^3$ row) by $\delta$ moves $Q(t)$ by $\delta\,t^3$: every point except
#   $Q(0)$ moves, the far end most;
# * the end point $Q(1) = a + b + c + d$ depends on *all four* rows;
# * a perfectly tame curve can have large coefficients of alternating sign.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Explore: coefficients versus control points
#
# Sliders edit $C$; red dots are the same curve's Bézier points $G = M_B^{-1} C$. Move a
# slider: points you did not touch jump. Drag a point: several sliders move. Grey: the shape
# before your last change.

# %% slideshow={"slide_type": "-"}
from splinelab.widgets.polynomial import PowerBasisExplorer

power_explorer = PowerBasisExplorer(figsize=(6.0, 3.2))
power_explorer

# %% [markdown] slideshow={"slide_type": "notes"}
# Good demo order: (1) nudge the t³ x-slider: the start stays, the end moves, the middle moves a
# bit; (2) nudge the constant slider: pure translation, but that is the only intuitive one;
# (3) drag P3 and watch three sliders move at once.

# %% slideshow={"slide_type": "skip"} tags=["check"]
e = power_explorer
with e.restoring():
    before, ctrl_before = e.curve(ts).copy(), e.values("points")
    e.controls["a_x"].value = e.controls["a_x"].value + 1.0      # the t^3 coefficient of x
    check_close(e.curve(ts) - before, np.column_stack([ts**3, 0 * ts]),
                "raising a_x by 1 moves Q(t) by (t³, 0)")
    check_close(e.ghost_line.get_xydata(), e.previous(e.samples_t), "the grey curve shows the shape before")
    moved = np.linalg.norm(e.values("points") - ctrl_before, axis=1)
    check_close(moved, [0.0, 0.0, 0.0, 1.0], "changing a moves only P3 …")
    e.controls["c_x"].value = e.controls["c_x"].value + 3.0
    moved = np.linalg.norm(e.values("points") - ctrl_before, axis=1)
    check_close(moved, [0.0, 1.0, 2.0, 4.0], "… but changing c (the t row) moves P1, P2 and P3")
    C_before = e.coefficients
    e.drag("points", 3, e.values("points")[3] + (0.0, 1.0))
    changed = ~np.isclose(e.coefficients, C_before)
    check(changed[:, 1].sum() == 1 and changed[0, 1], "dragging P3 up changes only a_y")
    e.drag("points", 1, e.values("points")[1] + (1.0, 0.0))
    changed = ~np.isclose(e.coefficients, C_before)
    check_equal(int(changed[:, 0].sum()), 3, "dragging P1 sideways changes a_x, b_x and c_x at once")
    check(f"{e.controls['c_x'].value:.3f}" in e.readout_text, "the readout shows the new c_x")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Why cubic? Count the degrees of freedom
#
# A designer wants to fix, for each segment, **both end points and both end tangents**:
# four vector conditions. A degree-$n$ polynomial has $n + 1$ coefficient rows. The constraint
# matrix $A$ (rows $T(0), T(1), T'(0), T'(1)$) has $4$ rows and $n + 1$ columns:
#
# * $n = 2$: rank 3 < 4 conditions: generic end data has **no** solution;
# * $n = 3$: square and invertible: exactly one solution (this is Hermite, lesson 03);
# * $n = 4$: rank 4 < 5 unknowns: a free coefficient left over, which a solver must pin
#   somehow, and which shows up as extra wiggles.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Ranks of the end-condition matrices

# %% slideshow={"slide_type": "-"}
def end_constraints(n):
    Tn = sp.Matrix([[t**p for p in range(n, -1, -1)]])
    return sp.Matrix.vstack(Tn.subs(t, 0), Tn.subs(t, 1),
                            Tn.diff(t).subs(t, 0), Tn.diff(t).subs(t, 1))


for n in (2, 3, 4):
    A_n = end_constraints(n)
    print(f"degree {n}: rank {A_n.rank()}, free: {len(A_n.nullspace())}")

# %% slideshow={"slide_type": "skip"} tags=["check"]
for n, (rank, free) in {2: (3, 0), 3: (4, 0), 4: (4, 1)}.items():
    A_n = end_constraints(n)
    check(A_n.rank() == rank and len(A_n.nullspace()) == free,
          f"degree {n}: rank {rank}, {free} free coefficient(s)")
a2, b2, c2 = sp.symbols("a2 b2 c2")
check_equal(sp.linsolve((end_constraints(2), sp.Matrix([0, 1, 0, 0])), [a2, b2, c2]),
            sp.EmptySet, "no quadratic has P(0) = 0, P(1) = 1, P'(0) = P'(1) = 0")
check_equal(end_constraints(3).solve(sp.Matrix([0, 1, 0, 0])), sp.Matrix([-2, 3, 0, 0]),
            "the cubic −2t³ + 3t² does")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Inflections and twisting need degree 3
#
# * **Inflection** (the curve changes which way it bends): the sign of $x'y'' - y'x''$
#   changes. For a quadratic this quantity is a *constant*, so a quadratic never inflects.
#   For a cubic it is a quadratic in $t$ and can change sign, e.g. $(t, t^3)$.
# * **Non-planar**: a space curve leaves every plane where $\det[Q', Q'', Q'''] \ne 0$.
#   A quadratic has $Q''' = 0$, so it is always planar; the twisted cubic $(t, t^2, t^3)$ is not.

# %% slideshow={"slide_type": "skip"} tags=["check"]
qx, qy = [sum(sp.Symbol(f"{k}{p}") * t**p for p in range(3)) for k in "xy"]   # generic quadratic
bend_quadratic = sp.expand(qx.diff(t) * qy.diff(t, 2) - qy.diff(t) * qx.diff(t, 2))
check_equal(sp.degree(bend_quadratic, t), 0, "x'y'' − y'x'' of any quadratic is constant: no inflection")
check_equal(sp.expand(sp.diff(t, t) * sp.diff(t**3, t, 2)), 6 * t,
            "for (t, t³) it is 6t, which changes sign at t = 0")
quad3 = sp.Matrix([sum(sp.Symbol(f"{k}{p}") * t**p for p in range(3)) for k in "xyz"])
check_equal(sp.Matrix.hstack(quad3.diff(t), quad3.diff(t, 2), quad3.diff(t, 3)).det(), 0,
            "every space quadratic is planar: det[Q', Q'', Q'''] = 0")
tw = sp.Matrix([t, t**2, t**3])
check_equal(sp.Matrix.hstack(tw.diff(t), tw.diff(t, 2), tw.diff(t, 3)).det(), 12,
            "the twisted cubic has det[Q', Q'', Q'''] = 12: not planar")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Higher degree oscillates
#
# Interpolating more points with *one* polynomial raises its degree, and equally spaced
# interpolation points make the polynomial overshoot between them (Runge's phenomenon).
# Piecewise cubics do not: that is why the course builds long curves from cubic pieces.

# %% slideshow={"slide_type": "fragment"}
runge = lambda v: 1.0 / (1.0 + 25.0 * v**2)
fine = np.linspace(-1, 1, 801)
errors = {}
for n in (4, 8, 12, 16):
    nodes = np.linspace(-1, 1, n + 1)
    fit = np.polyval(np.polyfit(nodes, runge(nodes), n), fine)
    errors[n] = np.max(np.abs(fit - runge(fine)))
nodes = np.linspace(-1, 1, 17)
spline = sl.CubicSpline(np.column_stack([nodes, runge(nodes)]))  # 16 pieces
on_spline = spline(np.linspace(*spline.domain, 1601))
spline_error = np.max(np.abs(on_spline[:, 1] - runge(on_spline[:, 0])))
print({n: round(e_, 3) for n, e_ in errors.items()})
print("piecewise cubic:", round(spline_error, 4))

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(errors[16] > errors[12] > errors[8] and errors[16] > 10,
      "one interpolating polynomial gets worse from degree 8 to 12 to 16 (error > 10 at degree 16)")
check(spline_error < 0.05, "the piecewise cubic through the same 17 points stays within 0.05")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The power basis at high degree: conditioning
#
# Even where a high degree is wanted, the power basis is numerically poor on $[0, 1]$: the
# functions $t^{n}, t^{n-1}, \dots$ look almost alike there, so the matrix that maps
# coefficients to values is nearly singular, and a shape with modest control points needs
# huge, cancelling coefficients. Take a random degree-20 Bézier curve, convert it to power
# form with the exact $M_B$, and evaluate both ways against exact rational arithmetic:

# %% slideshow={"slide_type": "skip"}
from fractions import Fraction


def exact_bezier_values(ctrl, ts):
    """T·M_B·G in exact rational arithmetic (SymPy), rounded to floats at the end."""
    n = len(ctrl) - 1
    G = sp.Matrix([[sp.Rational(Fraction(v)) for v in row] for row in ctrl])
    T_ = sp.Matrix([[sp.Rational(Fraction(float(v))) ** p for p in range(n, -1, -1)] for v in ts])
    return np.array(T_ * (sls.bezier_matrix(n) * G), dtype=float)

# %% slideshow={"slide_type": "fragment"}
n = 20
ctrl = rng.uniform(-1, 1, (n + 1, 2))
C20 = sl.basis.bezier_matrix(n) @ ctrl
ts = np.linspace(0, 1, 41)
exact_vals = exact_bezier_values(ctrl, ts)
err_power = np.max(np.abs(sl.basis.power_basis(n, ts) @ C20 - exact_vals))
err_bern = np.max(np.abs(sl.basis.bernstein(n, ts) @ ctrl - exact_vals))
print(f"largest |coefficient| {np.max(np.abs(C20)):.1e}, points in [-1, 1]")
print(f"error: power form {err_power:.1e}, Bernstein form {err_bern:.1e}")

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(np.array(sls.bezier_matrix(n), dtype=float), sl.basis.bezier_matrix(n),
            "the numeric degree-20 M_B equals the exact one")
check(np.max(np.abs(C20)) > 1e6, "power coefficients exceed 10⁶ for control points in [−1, 1]")
check(err_bern < 1e-14 and err_power > 1e4 * err_bern,
      "the power form loses over 4 digits against the Bernstein form")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Condition numbers by degree

# %% slideshow={"slide_type": "-"}
conds = {d: (np.linalg.cond(sl.basis.power_basis(d, np.linspace(0, 1, d + 1))),
             np.linalg.cond(sl.basis.bernstein(d, np.linspace(0, 1, d + 1))))
         for d in (3, 6, 10, 15)}
for d, (cp, cb) in conds.items():
    print(f"degree {d:2d}: cond power {cp:9.2e}, Bernstein {cb:9.2e}")

# %% slideshow={"slide_type": "skip"} tags=["check"]
worse = [np.linalg.cond(sl.basis.power_basis(d, np.linspace(0, 1, d + 1)))
         > np.linalg.cond(sl.basis.bernstein(d, np.linspace(0, 1, d + 1))) for d in range(2, 21)]
check(all(worse), "the power basis is worse conditioned at every degree from 2 to 20")
check(conds[15][0] > 1e12 and conds[15][0] > 1e5 * conds[15][1],
      "at degree 15: cond > 10¹², 10⁵ times the Bernstein basis")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## What we want from a curve representation
#
# Course notes on curves (Princeton's COS 426, UCT's Advanced Computer Graphics) open with a
# wish list. Merged, and scored for the power form $T\,C$:
#
# | goal | meaning | power form |
# | --- | --- | --- |
# | predictable, intuitive control | the handles say where the curve goes | no |
# | multiple values | turn back, close up, vertical tangents | yes (parametric) |
# | affine invariance | transform the handles = transform the curve | no (weights ≠ 1) |
# | convex hull, no oscillation | the curve stays near its handles | no |
# | local control | a handle changes only a nearby part | no (global) |
# | continuity on demand | join pieces as smoothly as needed | needs pieces |
# | compact, efficient, stable | few numbers, cheap accurate evaluation | unstable |
#
# The answer the course builds: **piecewise, parametric, polynomial** curves with a better
# geometry matrix than $C$: Hermite (lesson 03), Bézier (04–06), B-splines (10–11).

# %% slideshow={"slide_type": "skip"} tags=["check"]
loop = sl.Bezier([[0.0, 0.0], [3.0, 2.0], [-2.0, 2.0], [1.0, 0.0]])
xs_ = loop(np.linspace(0, 1, 201))[:, 0]
check(np.any(np.diff(xs_) > 0) and np.any(np.diff(xs_) < 0),
      "multiple values: one parametric cubic turns back in x")
A2 = np.array([[0.0, -2.0], [1.5, 0.5]])
shift = np.array([4.0, -1.0])
bez = sl.Bezier(ctrl[:4])
check_close(sl.Bezier(ctrl[:4] @ A2.T + shift)(ts), bez(ts) @ A2.T + shift,
            "affine invariance: mapping the Bézier points maps the curve")
C4 = sl.basis.BEZIER @ ctrl[:4]
power_moved = sl.basis.power_basis(3, ts) @ (C4 + shift)
check(not np.allclose(power_moved, bez(ts) + shift),
      "the power form is not: shifting every coefficient row does not shift the curve")
check(np.all(sl.basis.bernstein(3, ts[1:-1]) > 0),
      "no local control in one polynomial: every Bézier point moves every interior Q(t)")
check(len(bez.flatten(1e-3)) > 4,
      "compact: 4 control points stand for a polyline that needs more vertices at tolerance 10⁻³")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. In $Q(t) = T\,M\,G$, which factor changes when you switch from Hermite to Bézier, and which
#    when you move a control point?
# 2. Derive the line basis matrix for $T = [t, 1]$ with the points at $t = -1$ and $t = 1$.
# 3. Why is a power-basis "translation" not adding a vector to every coefficient row?
#
# <details><summary>Answers</summary>
#
# 1. Switching family changes $M$ (and the meaning of $G$); moving a control point changes $G$.
# 2. $A = \begin{bmatrix}-1 & 1\\ 1 & 1\end{bmatrix}$, $M = A^{-1} = \tfrac12\begin{bmatrix}-1 & 1\\ 1 & 1\end{bmatrix}$,
#    blending functions $\tfrac{1-t}{2}, \tfrac{1+t}{2}$.
# 3. Translation by $v$ adds $v$ only to the constant row $d$; adding $v$ to every row adds
#    $(t^3 + t^2 + t + 1)v$, because the power blending functions do not sum to one.
#
# </details>

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Check yourself (continued)
#
# 4. Which geometric feature can a cubic plane curve have that a quadratic cannot?
# 5. Your coefficients are around $10^8$ but the curve fits in a unit box. What do you expect of
#    its float evaluation?
# 6. Which goal of the wish list does a *single* Bézier curve of high degree still miss?
#
# <details><summary>Answers</summary>
#
# 4. An inflection point (and in 3D, a twist out of the plane).
# 5. Cancellation: errors around $10^8 \cdot 10^{-16} = 10^{-8}$, far above machine precision.
#    Evaluate in the Bernstein/de Casteljau form instead.
# 6. Local control: every Bernstein polynomial is positive on all of $(0, 1)$, so each control
#    point moves the whole curve. Pieces (B-splines) fix that.
#
# </details>

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/hermite_basis/hermite_basis.ipynb`: derive the Hermite basis matrix by inverting
# its constraint matrix with SymPy, exactly as the line and the quadratic were derived here,
# then check your blending functions. Lesson 03 uses the result.
