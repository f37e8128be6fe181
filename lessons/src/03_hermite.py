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
# # 03 · Hermite curves and cubic splines
#
# **Objectives.** After this lesson you can
#
# 1. derive the Hermite basis matrix $M_H$ by inverting a constraint matrix, and its derivative
#    matrix $M_H'$ with $Q'(t) = T\,M_H'\,G$;
# 2. read the four Hermite blending functions and say what each one does;
# 3. predict what the *length* and the *direction* of an end tangent each do to the shape;
# 4. join two segments with $G^1$ or $C^1$ continuity using $k\,R$, and say why $k$ must be positive;
# 5. derive the tridiagonal system that makes a spline through points $C^2$, with natural,
#    clamped and closed ends, and solve it in $O(n)$.

# %% [markdown] slideshow={"slide_type": "notes"}
# Lesson 02 ended with "a basis matrix is the inverse of a constraint matrix". Hermite is the
# first basis that is *useful*: the designer states where the curve starts and ends and which way
# it leaves and arrives. The second half turns the question around: given only points, choose
# the tangents so that the curve is as smooth as a cubic can be (C2).

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

import splinelab as sl
import splinelab.symbolic as sls
from splinelab import plot as slp
from splinelab.lesson import check, check_close, check_equal
from splinelab.widgets import HermiteExplorer, SplineExplorer

t = sp.Symbol("t")
T = sp.Matrix([[t**3, t**2, t, 1]])
ts = np.linspace(0.0, 1.0, 201)


def quiet(fig):
    """Static figures: no ipympl toolbar/header (they are pictures, not tools)."""
    for attr in ("toolbar_visible", "header_visible", "footer_visible", "resizable"):
        if hasattr(fig.canvas, attr):
            setattr(fig.canvas, attr, False)
    return fig


def crosses_itself(curve, n=300):
    """True if the polyline through n samples has two non-adjacent segments that cross."""
    p = curve(np.linspace(*curve.domain, n))
    a, d = p[:-1], np.diff(p, axis=0)

    def side(q):  # [i, j]: which side of segment i the point q[j] lies on
        return d[:, None, 0] * (q[None, :, 1] - a[:, None, 1]) \
            - d[:, None, 1] * (q[None, :, 0] - a[:, None, 0])

    split = side(a) * side(p[1:]) < 0
    i, j = np.nonzero(split & split.T)
    return bool(np.any(np.abs(i - j) > 1))


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: shape a cubic by its ends
#
# A cubic segment has four coefficient rows, so four vector conditions fix it. Hermite picks the
# four a designer can see at the two ends of the segment:
#
# * where it starts and ends, $P_0 = Q(0)$ and $P_1 = Q(1)$;
# * with which velocity it leaves and arrives, $R_0 = Q'(0)$ and $R_1 = Q'(1)$.
#
# So the geometry matrix is $G = [P_0;\ P_1;\ R_0;\ R_1]$ (one row each, one column per
# coordinate) and the curve is $Q(t) = T\,M_H\,G$ with $T = [t^3, t^2, t, 1]$. The tangent rows
# are *vectors*, not points: their direction sets the heading, their length sets how long the
# curve keeps that heading.
#
# (The Skidmore notes call the same four rows $P_1, P_4, R_1, R_4$; they are the same thing.)

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Deriving $M_H$: constraints, then invert
#
# Write each condition as a row of $T$ or $T' = [3t^2, 2t, 1, 0]$ at the end it applies to:
# $$
# \underbrace{\begin{bmatrix} T(0)\\ T(1)\\ T'(0)\\ T'(1)\end{bmatrix}}_{A} M_H\,G = G
# \quad\text{for every } G \;\Longrightarrow\; A\,M_H = I \;\Longrightarrow\; M_H = A^{-1}.
# $$

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### $M_H = A^{-1}$

# %% slideshow={"slide_type": "-"}
dT = T.diff(t)
A = sp.Matrix.vstack(T.subs(t, 0), T.subs(t, 1), dT.subs(t, 0), dT.subs(t, 1))
M_H = A.inv()
M_H

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(A, sp.Matrix([[0, 0, 0, 1], [1, 1, 1, 1], [0, 0, 1, 0], [3, 2, 1, 0]]),
            "A has the rows T(0), T(1), T'(0), T'(1)")
check_equal(M_H, sp.Matrix([[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]]),
            "M_H = [[2,−2,1,1], [−3,3,−2,−1], [0,0,1,0], [1,0,0,0]]")
check_equal(A * M_H, sp.eye(4), "A·M_H = I: M_H reproduces the four constraints")
check_equal(sls.hermite_matrix(), M_H, "splinelab.symbolic derives the same M_H")
check_equal(sl.basis.HERMITE, np.array(M_H, dtype=float), "sl.basis.HERMITE is its float mirror")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## The derivative matrix $M_H'$
#
# Differentiating $Q(t) = T\,M_H\,G$ only touches $T$, and $T' = T\,D$ with a shift matrix $D$:
# $$Q'(t) = T'\,M_H\,G = T\,(D\,M_H)\,G = T\,M_H'\,G, \qquad M_H' = D\,M_H .$$
# Its first row is zero: the tangent of a cubic is a quadratic. (The CAD notes print Eq. 2.43
# in a garbled form; this is the matrix it should show.)

# %% slideshow={"slide_type": "fragment"}
D = sp.Matrix(4, 4, lambda r, c: (3 - c) if r == c + 1 else 0)
dM_H = D * M_H
dM_H

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(T * D, dT, "T' = T·D")
check_equal(dM_H, sp.Matrix([[0, 0, 0, 0], [6, -6, 3, 3], [-6, 6, -4, -2], [0, 0, 1, 0]]),
            "M_H' = D·M_H = [[0,0,0,0], [6,−6,3,3], [−6,6,−4,−2], [0,0,1,0]]")
check_equal(T * dM_H, (T * M_H).diff(t), "T·M_H' is the derivative of the blending functions")
check_equal(sls.hermite_derivative_matrix(), dM_H, "the library derives the same M_H'")
check_equal(sl.basis.HERMITE_DERIVATIVE, np.array(dM_H, dtype=float), "and mirrors it in floats")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Blending functions
#
# $T\,M_H$ is a row of four cubics; $Q(t) = H_0 P_0 + H_1 P_1 + H_2 R_0 + H_3 R_1$:
#
# * $H_0 = 2t^3 - 3t^2 + 1$ and $H_1 = -2t^3 + 3t^2$ carry the points; they sum to 1, so moving
#   both points by the same offset moves the whole curve by it (tangents are vectors, they
#   must not move);
# * $H_2 = t^3 - 2t^2 + t$ and $H_3 = t^3 - t^2$ carry the tangents; they vanish at *both* ends
#   (a tangent never moves an end point) and have slope 1 at their own end, 0 at the other;
# * mirror symmetry: $H_1(t) = H_0(1-t)$ and $H_3(t) = -H_2(1-t)$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
H = sp.expand(T * M_H)
check_equal(list(H), [2*t**3 - 3*t**2 + 1, -2*t**3 + 3*t**2, t**3 - 2*t**2 + t, t**3 - t**2],
            "H = [2t³−3t²+1, −2t³+3t², t³−2t²+t, t³−t²]")
check_equal(list(H), sls.blending(M_H), "the library's blending functions are the same")
check_equal(H[0] + H[1], 1, "H₀ + H₁ = 1")
ok = all([H[j].subs(t, 0), H[j].subs(t, 1), H[j].diff(t).subs(t, 0), H[j].diff(t).subs(t, 1)]
         == [int(i == j) for i in range(4)] for j in range(4))
check(ok, "each H_j has value or slope 1 at its own condition and 0 at the other three")
check_equal(H[1], H[0].subs(t, 1 - t), "mirror symmetry: H₁(t) = H₀(1−t)")
check_equal(H[3], -H[2].subs(t, 1 - t), "and H₃(t) = −H₂(1−t)")
H_num = sp.lambdify(t, list(H), "numpy")
check_close(np.column_stack(H_num(ts)), sl.basis.blending(sl.basis.HERMITE, ts),
            "numeric blending functions equal SymPy's")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The four blending functions

# %% slideshow={"slide_type": "-"}
fig, ax = plt.subplots(figsize=(6, 2.8), layout="constrained")
quiet(fig)
labels = ["$H_0$ (P0)", "$H_1$ (P1)", "$H_2$ (R0)", "$H_3$ (R1)"]
lines = slp.plot_blending(sl.basis.HERMITE, ax, t=ts, labels=labels)
ax.axhline(0, color="0.7", lw=0.8)
ax.set_title("Hermite blending functions $T\\,M_H$");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Drag it: end points and tangent handles
#
# Red dots are $P_0, P_1$; green diamonds are the tangent **handles**, drawn at $P_j + R_j/3$
# (why a third? it makes the handles exactly the Bézier control points of the same curve, next
# lesson). Dragging a handle changes $R_j$. The sliders change a tangent's **length** and its
# **direction** separately. The `t` slider moves the black dot along the curve and the cursor
# over the blending functions: the dot is the blend of the four rows at that $t$.

# %% slideshow={"slide_type": "subslide"}
explorer = HermiteExplorer(p0=(0, 0), p1=(3, 0), v0=(3, 3), v1=(3, -3),
                           show_blending=True, figsize=(7.0, 3.2))
explorer

# %% [markdown] slideshow={"slide_type": "notes"}
# Demo order: (1) drag P1 around: the curve follows, the tangent handle rides along with P1
# (tangents are vectors anchored at their point); (2) lengthen R0 alone with its slider: the
# curve hugs the R0 direction longer, but with R1 = (3, −3) it never loops (not for any |R0| up
# to 200); (3) set *both* length sliders to their maximum, 12.73 = 9√2: the symmetric curve
# gets a cusp at t = 1/2 (Q'(1/2) = 0); drag either handle further out and it loops;
# (4) turn R1 by 180 degrees: the curve must arrive going the other way and swings round.

# %% slideshow={"slide_type": "skip"} tags=["check"]
e = explorer
with e.restoring():
    e.drag("points", 1, (2.5, 1.0))
    check_equal(e.readout_text.splitlines()[0], "P1 = (2.500, 1.000)", "dragging P1 shows in the readout")
    check_close([e.curve(1.0), e.curve(0.0)], [(2.5, 1.0), (0, 0)], "the curve follows P1; P0 stays")
    check_close(e.curve_line.get_xydata(), e.curve(np.linspace(0, 1, e.n_samples)),
                "the drawn line is the new curve")
    check_close(e.position("tangents", 1), np.array([2.5, 1.0]) + np.array([3, -3]) / 3,
                "the R1 handle rides along with P1 (drawn at P1 + R1/3)")
    e.set_tangent("tangents", 0, length=2 * np.hypot(3, 3))        # same direction, twice as long
    check_close(e.curve.derivative()(0.0), (6, 6), "doubling |R0| keeps its direction: Q'(0) = (6, 6)")
    e.controls["angle0"].value = 90.0                               # same length, straight up
    check_close(e.curve.derivative()(0.0), (0, 2 * np.hypot(3, 3)), "turning R0 to 90° keeps its length")
    check("|R0| = 8.49; angle R0 = 90.0°" in e.readout_text, "the readout shows |R0| and its angle")
check_equal(set(e.pixel_positions()), {"P0", "P1", "R0", "R1"},
            "all 4 handles (P0, P1, R0, R1) are on screen")
u0, u1 = np.array([1.0, 1.0]) / np.sqrt(2), np.array([1.0, -1.0]) / np.sqrt(2)
check_close(e.controls["length0"].max, 9 * np.sqrt(2), "the length slider stops at 9√2 ≈ 12.73",
            atol=0.01)
check(not any(crosses_itself(sl.Hermite((0, 0), (3, 0), L * u0, (3, -3)))
              for L in np.linspace(0.5, 200, 60)),
      "lengthening R0 alone (R1 = (3, −3)) never makes a loop, for |R0| up to 200")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Length is not direction
#
# Keep $R_0$ and $R_1$ pointing the same way (at ±45°) and give both the length $s$. The end
# points and the headings never change, but the shape does: a short tangent makes the curve turn
# early (nearly the chord), a long one makes it run along the tangent first. At
# $s = 9\sqrt2 \approx 12.7$ the curve stops for an instant at $t = \tfrac12$ (a cusp); any
# longer and it loops.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### One direction, four lengths

# %% slideshow={"slide_type": "-"}
fig, ax = plt.subplots(figsize=(6, 3.2))
quiet(fig)
family = {s: sl.Hermite((0, 0), (3, 0), s * u0, s * u1)
          for s in (1.0, 4.0, 9 * np.sqrt(2), 20.0)}
for s, c in family.items():
    slp.plot_curve(c, ax, label=f"|R| = {s:.4g}")
ax.legend(fontsize="small", loc="upper left")
ax.set_aspect("equal")

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(all(np.allclose([c.tangent(0.0), c.tangent(1.0)], [u0, u1]) for c in family.values()),
      "every member leaves at +45° and arrives at −45°")
check_close([c.speed(0.0) for c in family.values()], list(family), "|Q'(0)| = s for each member")
s_ = sp.Symbol("s", positive=True)
Q_s = T * M_H * sp.Matrix([[0, 0], [3, 0], [s_ / sp.sqrt(2), s_ / sp.sqrt(2)],
                           [s_ / sp.sqrt(2), -s_ / sp.sqrt(2)]])
check_equal(sp.solve(Q_s.diff(t).subs(t, sp.Rational(1, 2))[0], s_), [9 * sp.sqrt(2)],
            "Q'(1/2) = 0 exactly at s = 9√2 (the cusp)")
below_cusp = np.linspace(0.05, 9 * np.sqrt(2) - 0.05, 120)
check(not any(crosses_itself(sl.Hermite((0, 0), (3, 0), s * u0, s * u1)) for s in below_cusp),
      "for 120 lengths from 0.05 to 9√2 − 0.05 the symmetric curve never crosses itself")
check(crosses_itself(sl.Hermite((0, 0), (3, 0), 12.8 * u0, 12.8 * u1)) and
      crosses_itself(family[20.0]), "above 9√2 it loops (|R| = 12.8 and 20)")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Joining segments: $G^1$ versus $C^1$
#
# Segment 1 has $G_1 = [P_1;\ P_4;\ R_1;\ R_4]$. Start segment 2 where segment 1 ends and give it
# a start tangent *proportional* to the end tangent of segment 1:
# $$G_2 = [P_4;\ P_7;\ k\,R_4;\ R_7].$$
# Then $Q_1(1) = Q_2(0) = P_4$ (C0) and $Q_2'(0) = k\,Q_1'(1)$:
#
# * for any $k > 0$ the two unit tangents agree: **$G^1$** (geometric continuity), the joint has no
#   corner;
# * for $k = 1$ the velocity itself is continuous: **$C^1$**.
#
# **Correction to the notes:** they allow any $k$. A negative $k$ makes the second segment leave
# backwards along the tangent line: the unit tangent flips, the joint is a cusp, and it is *not*
# $G^1$. ($k = 0$ is not $G^1$ either: the tangent vanishes.)

# %% slideshow={"slide_type": "skip"} tags=["check"]
P1, P4, P7 = (sp.Matrix([sp.symbols(f"{n}_x {n}_y")]) for n in ("P1", "P4", "P7"))
R1, R4, R7 = (sp.Matrix([sp.symbols(f"{n}_x {n}_y")]) for n in ("R1", "R4", "R7"))
k = sp.Symbol("k", positive=True)
Q1 = sp.expand(T * M_H * sp.Matrix.vstack(P1, P4, R1, R4))
Q2 = sp.expand(T * M_H * sp.Matrix.vstack(P4, P7, k * R4, R7))
check(Q1.subs(t, 1) == P4 and Q2.subs(t, 0) == P4, "Q₁(1) = Q₂(0) = P₄: the segments meet")
check_equal(Q2.diff(t).subs(t, 0), k * Q1.diff(t).subs(t, 1), "Q₂'(0) = k·Q₁'(1)")
geo = {"P1": (0, 0), "R1": (3, 3), "P4": (3, 1), "R4": (3, -1), "P7": (6, 0), "R7": (2, 2)}


def pair(kval):
    g1 = sp.Matrix([geo["P1"], geo["P4"], geo["R1"], geo["R4"]])
    g2 = sp.Matrix([geo["P4"], geo["P7"], kval * sp.Matrix([geo["R4"]]), geo["R7"]])
    return sp.expand(T * M_H * g1), sp.expand(T * M_H * g2)


for kval, C, G in [(2, 0, 1), (sp.Rational(1, 2), 0, 1), (1, 1, 1), (-1, 0, 0)]:
    j = sls.junction(*pair(kval), t)
    check((j.C >= 1) == (C == 1) and min(j.G, 1) == G
          and (kval < 0 or j.ratio == 1 / sp.sympify(kval)),
          f"exact junction at k = {kval}: " + ("C1" if C else "G1, not C1" if G else "not G1"))

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Second segments for k = 0.3, 1, 3 and −1

# %% slideshow={"slide_type": "skip"}
P1n, P4n, P7n = (np.array(geo[n], float) for n in ("P1", "P4", "P7"))
R1n, R4n, R7n = (np.array(geo[n], float) for n in ("R1", "R4", "R7"))
first = sl.Hermite(P1n, P4n, R1n, R4n)
seconds = {kv: sl.Hermite(P4n, P7n, kv * R4n, R7n)
           for kv in (0.3, 1.0, 3.0, -1.0)}


def plot_joins():
    fig, ax = plt.subplots(figsize=(7, 2.8))
    quiet(fig)
    slp.plot_curve(first, ax, color="k", label="segment 1")
    for kval, second in seconds.items():
        slp.plot_curve(second, ax, label=f"k = {kval:g}")
    slp.plot_points([P1n, P4n, P7n], ax, color="C3")
    ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.subplots_adjust(right=0.78)
    ax.set_aspect("equal")

# %% slideshow={"slide_type": "-"}
plot_joins()

# %% slideshow={"slide_type": "skip"} tags=["check"]
for kval, second in seconds.items():
    jn = sl.continuity.junction(first, second)
    check(jn.C >= 0 and (jn.G >= 1) == (kval > 0) and (jn.C >= 1) == (kval == 1.0)
          and (kval < 0 or np.isclose(jn.ratio, 1 / kval)),
          f"numeric junction at k = {kval:g}: G1 exactly when k > 0, C1 exactly when k = 1")

# %% [markdown] slideshow={"slide_type": "notes"}
# Point at the k = -1 curve: it leaves P4 going back towards segment 1, a visible cusp. That is
# the counterexample to the slides' claim that any k gives G1. Ask the room: which k looks smoothest? Usually k = 1,
# but G1 with k != 1 is as smooth to the eye; it matters for animation (speed jumps), not shape.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## A spline through points: choose the tangents
#
# Now only points $P_0, \dots, P_{n-1}$ are given; segment $i$ runs from $P_i$ to $P_{i+1}$ on
# $[i, i+1]$ with unknown tangents $R_i$. A Hermite spline is $C^1$ by construction; ask also for
# $C^2$ at every interior point: $Q_{i-1}''(1) = Q_i''(0)$. The second-derivative matrix is
# $M_H'' = D^2 M_H$, and SymPy does the rest.

# %% slideshow={"slide_type": "fragment"}
Pm, Pi, Pp, Rm, Ri, Rp = sp.symbols("P_{i-1} P_i P_{i+1} R_{i-1} R_i R_{i+1}")
d2 = T * D * D * M_H                             # T·M_H'': four functions
left = sp.expand((d2 * sp.Matrix([Pm, Pi, Rm, Ri]))[0].subs(t, 1))
right = sp.expand((d2 * sp.Matrix([Pi, Pp, Ri, Rp]))[0].subs(t, 0))
c2 = sp.expand((left - right) / 2)
sp.Eq(Rm + 4*Ri + Rp, 3*(Pp - Pm))

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(left, 6*Pm - 6*Pi + 2*Rm + 4*Ri, "Q_{i−1}''(1) = 6P_{i−1} − 6P_i + 2R_{i−1} + 4R_i")
check_equal(right, -6*Pi + 6*Pp - 4*Ri - 2*Rp, "Q_i''(0) = −6P_i + 6P_{i+1} − 4R_i − 2R_{i+1}")
check_equal(c2, (Rm + 4*Ri + Rp) - 3*(Pp - Pm), "C2 ⇔ R_{i−1} + 4R_i + R_{i+1} = 3(P_{i+1} − P_{i−1})")
check_equal(sp.solve(c2, Ri)[0], (3*(Pp - Pm) - Rm - Rp) / 4,
            "the CAD notes' Eq. 2.45 is this row solved for R_i")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Closing the system at the ends
#
# $n$ unknown tangents, $n - 2$ interior equations: two more conditions are needed.
#
# * **natural**: no bending at the ends, $Q_0''(0) = 0$ and $Q_{n-2}''(1) = 0$, giving
#   $2R_0 + R_1 = 3(P_1 - P_0)$ and $R_{n-2} + 2R_{n-1} = 3(P_{n-1} - P_{n-2})$;
# * **clamped**: the end tangents $R_0$, $R_{n-1}$ are given (rows of the identity);
# * **closed**: one more segment $P_{n-1} \to P_0$ and the interior rule at every point, with
#   indices taken mod $n$ (a *cyclic* tridiagonal system).
#
# Each system is tridiagonal, so it is solved in $O(n)$ (Thomas algorithm; Sherman–Morrison for
# the cyclic one). **Correction to the Skidmore notes:** they say a natural spline needs an
# expensive $(n+1)\times(n+1)$ inversion. It needs no inversion at all: a tridiagonal solve is
# linear in $n$. What *is* true is that every tangent depends on every point (global control).

# %% slideshow={"slide_type": "skip"}
def plot_end_conditions():
    fig, axs = plt.subplots(1, 3, figsize=(7, 2.2), sharex=True, sharey=True)
    quiet(fig)
    for ax, (bc, s) in zip(axs, splines.items(), strict=True):
        slp.plot_curve(s, ax, n=400)
        kmax = np.max(np.abs(s.signed_curvature(s.parameters(400))))
        slp.plot_curvature_comb(s, ax, n=150, scale=0.8 / kmax)  # longest: 0.8
        slp.plot_points(P, ax, color="C3")
        if bc == "clamped":
            slp.plot_tangents(s, [0.0, 6.0], ax, scale=0.5, color="C2")
        ax.set_title(bc)
        ax.set_aspect("equal")
    fig.tight_layout()


def tangent_system(P, bc, ends=None):
    """The dense matrix of the system above (for checking; the library solves it in O(n))."""
    n = len(P)
    A = np.zeros((n, n))
    b = np.zeros_like(P)
    for i in range(n):
        if bc == "closed" or 0 < i < n - 1:
            A[i, [(i - 1) % n, i, (i + 1) % n]] += [1, 4, 1]
            b[i] = 3 * (P[(i + 1) % n] - P[(i - 1) % n])
    if bc == "natural":
        A[0, :2], b[0] = [2, 1], 3 * (P[1] - P[0])
        A[-1, -2:], b[-1] = [1, 2], 3 * (P[-1] - P[-2])
    elif bc == "clamped":
        A[0, 0] = A[-1, -1] = 1
        b[0], b[-1] = ends
    return A, b

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Three end conditions, one set of points

# %% slideshow={"slide_type": "-"}
rng = np.random.default_rng(3)
P = np.array([(0, 0), (1, 1.5), (2.5, 2), (4, 0.8), (5, 2.2), (6.5, 1.8),
              (7.5, 0.2)])
P = P + 0.05 * rng.normal(size=P.shape)          # a little seeded noise
ends = np.array([[2.0, 0.0], [0.0, -2.0]])
splines = {bc: sl.CubicSpline(P, bc=bc,
                              end_tangents=ends if bc == "clamped" else None)
           for bc in ("natural", "clamped", "closed")}

# %% slideshow={"slide_type": "skip"} tags=["check"]
natural_start = sp.expand((d2 * sp.Matrix([Pi, Pp, Ri, Rp]))[0].subs(t, 0))   # Q_0''(0)
natural_end = sp.expand((d2 * sp.Matrix([Pm, Pi, Rm, Ri]))[0].subs(t, 1))     # Q_last''(1)
check_equal(natural_start / -2, (2*Ri + Rp) - 3*(Pp - Pi), "natural start: 2R₀ + R₁ = 3(P₁ − P₀)")
check_equal(natural_end / 2, (Rm + 2*Ri) - 3*(Pi - Pm), "natural end: R_{n−2} + 2R_{n−1} = 3(P_{n−1} − P_{n−2})")
for bc, s in splines.items():
    A_num, b_num = tangent_system(P, bc, ends)
    joints = np.arange(1, len(P) if bc != "closed" else len(P))
    d2s = s.derivative(2)
    check(np.allclose(s.tangents, np.linalg.solve(A_num, b_num))
          and np.allclose(d2s(joints - 1e-12), d2s(joints + 1e-12), atol=1e-6)
          and np.allclose(s(np.arange(len(P), dtype=float)), P),
          f"{bc}: the library's tangents solve the system; the spline interpolates and is C2")
check_close(splines["natural"].derivative(2)([0.0, 6.0]), np.zeros((2, 2)), "natural: Q'' = 0 at both ends")
check_close(splines["clamped"].derivative(1)([0.0, 6.0]), ends, "clamped: the given end tangents")
closed = splines["closed"]
check(all(np.allclose(closed.derivative(nu)(0.0), closed.derivative(nu)(7.0)) for nu in (0, 1, 2)),
      "closed: position, Q' and Q'' agree at t = 0 and t = 7 (periodic)")

# %% slideshow={"slide_type": "fragment"}
plot_end_conditions()

# %% [markdown] slideshow={"slide_type": "notes"}
# Compare the ends: natural ends go straight (the comb shrinks to zero at the end points),
# clamped ends follow the given tangents, closed has no ends at all. The comb is continuous
# through every joint in all three: that is C2 made visible (a C1-only spline would show a jump
# in the comb).

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Drag the spline
#
# Drag any point; pick the end condition in the dropdown. With *clamped*, two more green handles
# set the end tangents. The orange ticks are the solved tangents $R_i/3$ at every point. Watch
# how far a change travels: moving one point changes *every* tangent. Near the point the
# pattern is uneven (the point's own tangent may barely move), but far away the change dies
# out, by a factor of about 0.27 per point in a long spline (checked below).

# %% slideshow={"slide_type": "subslide"}
spline_explorer = SplineExplorer(bc="natural", figsize=(6.5, 3.2))
spline_explorer

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Why the influence decays
#
# Away from the ends, a disturbance $x_i$ of the tangents solves $x_{i-1} + 4x_i + x_{i+1} = 0$,
# so $x_i \propto r^i$ with $r^2 + 4r + 1 = 0$; the decaying root is
# $r = \sqrt3 - 2 \approx -0.27$: each point further away feels about a quarter as much, with
# alternating sign.

# %% slideshow={"slide_type": "skip"} tags=["check"]
se = spline_explorer
with se.restoring():
    before = se.curve.tangents.copy()
    pts0 = se.values("points")
    se.drag("points", 1, pts0[1] + (0.0, 1.0))
    check_close(se.curve(1.0), pts0[1] + (0.0, 1.0), "the spline passes through the dragged point")
    check("P1 = (1.000, 3.000)" in se.readout_text, "the readout shows P1 = (1.000, 3.000)")
    change = np.linalg.norm(se.curve.tangents - before, axis=1)
    check(np.all(change > 0.1) and change.argmin() == len(change) - 1,
          f"global control: all {len(change)} tangents move (by {change.min():.2f} to "
          f"{change.max():.2f}), the one farthest from P₁ least")
    r = sp.Symbol("r")
    check(sp.sqrt(3) - 2 in sp.solve(r**2 + 4 * r + 1), "r = √3 − 2 solves r² + 4r + 1 = 0")
    A_big = np.diag(np.full(41, 4.0)) + np.diag(np.ones(40), 1) + np.diag(np.ones(40), -1)
    column = np.linalg.inv(A_big)[:, 20]           # response to a unit change at the middle row
    check_close(column[21:26] / column[20:25], np.full(5, np.sqrt(3) - 2),
                "in a 41-row system, each of the 5 steps away from the middle multiplies the "
                "response by √3 − 2 ≈ −0.27", atol=0, rtol=1e-6)
    check_close(se.curve_line.get_xydata(), se.curve(se.curve.parameters(se.n_samples)),
                "the drawn line is the new spline")
    se.set_bc("clamped")
    check(se.curve.bc == "clamped" and "bc = clamped" in se.readout_text, "the end condition switches to clamped")
    se.set_bc("closed")
    check_equal(se.curve.domain, (0.0, 5.0), "closed: one more segment, domain [0, 5]")
    se.set_bc("natural")
    se.drag("points", 1, pts0[1])
    check_close(se.curve.tangents, before, "back to natural with P1 restored: the same tangents")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. Which rows of $G$ change if you translate a Hermite segment by a vector $v$?
# <details><summary>Answer</summary>Only $P_0$ and $P_1$ (each gains $v$). Tangents are
# differences of points, so they do not change; this works because $H_0 + H_1 = 1$.</details>
#
# 2. $R_0$ keeps its direction but doubles in length. Which of these change: $Q(0)$, the unit
# tangent at 0, the shape?
# <details><summary>Answer</summary>Only the shape. $Q(0) = P_0$ and the unit tangent
# $R_0/|R_0|$ stay; the curve follows the tangent direction for longer.</details>
#
# 3. Segment 2 starts with $-R_4$ where segment 1 ends with $R_4$. $C^1$, $G^1$, or neither?
# <details><summary>Answer</summary>Neither: $k = -1 < 0$ reverses the unit tangent, a cusp.
# $G^1$ needs $k > 0$; $C^1$ needs $k = 1$.</details>

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Check yourself (continued)
#
# 4. Why does a natural spline through 1000 points not need a $1000 \times 1000$ inverse?
# <details><summary>Answer</summary>Its system is tridiagonal, so one forward sweep and one back
# substitution (Thomas algorithm) solve it in $O(n)$ operations and memory.</details>
#
# 5. What is $Q''$ at the end points of a natural spline, and why is it called natural?
# <details><summary>Answer</summary>Zero: the curve leaves its end points without bending,
# like a thin elastic strip (a draughtsman's spline) that is free at its ends.</details>
#
# 6. $P_0 = (0, 0)$, $P_1 = (3, 0)$, $R_0 = (a, a)$, $R_1 = (a, -a)$: for which $a$ does the
# curve stop for an instant?
# <details><summary>Answer</summary>$Q'(\tfrac12) = (\tfrac92 - \tfrac a2, 0)$ vanishes at
# $a = 9$, i.e. $|R| = 9\sqrt2$: a cusp. For larger $a$ the curve loops.</details>

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/hermite_spline/hermite_spline.ipynb`: evaluate Hermite segments with numpy
# (vectorized), then solve the natural spline's tangent system yourself in $O(n)$.
