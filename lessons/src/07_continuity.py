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
# # 07 · Continuity at a joint: $C^n$ and $G^n$
#
# **Objectives.** After this lesson you can
#
# 1. state $C^0, C^1, \dots, C^n$ (parametric) and $G^0, G^1, G^2$ (geometric) continuity
#    precisely, and say which one a picture shows;
# 2. derive the $G^1$ and $G^2$ conditions from "some reparametrization makes it $C^n$" with the
#    chain rule, including the correct second-order condition $Q'' = \beta_1^2 P'' + \beta_2 P'$;
# 3. refute the common slide version of $G^2$ (second derivatives proportional) with an exact
#    counter-example, in both directions;
# 4. read a curvature comb and see $G^2$ (or its absence) at a glance;
# 5. classify any joint with `splinelab.continuity.junction` and its exact twin
#    `splinelab.symbolic.junction`.
#
# *Notation:* $n$ is the order of continuity; $k$ is always the $G^1$ ratio in $P' = k\,Q'$,
# first curve's end tangent over second curve's start tangent. Lesson 03 writes it the other
# way round, $Q_2'(0) = k\,Q_1'(1)$ (the second over the first), so its $k$ is our $1/k$.

# %% [markdown] slideshow={"slide_type": "notes"}
# Every piecewise curve in the course (Hermite and Bézier splines, B-splines) lives or dies by
# what happens at its joints. Two families of definitions: C^n asks about the derivative vectors
# (it sees the parametrization: speed, acceleration); G^n asks only about the shape (tangent
# direction, curvature). The student notes get C^n right; their G1 paragraph ends with the C1
# sentence and their G2 is wrong. We fix both.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

import splinelab as sl
import splinelab.symbolic as sls
from splinelab import plot as slp
from splinelab.continuity import (cross_curvature_condition, join_c0, join_c1, join_c2,
                                  join_g1, join_g2, junction)
from splinelab.lesson import check, check_close, check_equal
from splinelab.widgets.continuity import JunctionExplorer

t, s = sp.symbols("t s", real=True)
T3 = sp.Matrix([[t**3, t**2, t, 1]])
M_B = sls.bezier_matrix(3)


def quiet(fig):
    """Static figures: no ipympl toolbar/header (they are pictures, not tools)."""
    for attr in ("toolbar_visible", "header_visible", "footer_visible", "resizable"):
        if hasattr(fig.canvas, attr):
            setattr(fig.canvas, attr, False)
    return fig


def exact_bezier(curve):
    """The cubic Bézier `curve` as an exact sympy row (T·M_B·G with rational G)."""
    G = sp.Matrix(curve.control_points.tolist()).applyfunc(
        lambda v: sp.nsimplify(v, rational=True))
    return T3 * M_B * G


def kappa_N(d1, d2):
    """Curvature vector from the first two derivatives (any dimension)."""
    sp2 = (d1.T * d1)[0]
    return ((d2 - (d2.T * d1)[0] / sp2 * d1) / sp2).applyfunc(sp.cancel)


def plot_pair_with_combs(ax, pieces, title, scale=0.5, n=40):
    for c, color in zip(pieces, ("C0", "C1")):
        slp.plot_curve(c, ax, color=color, lw=2)
        slp.plot_curvature_comb(c, ax, n=n, scale=scale, color=color)
    ax.set_title(title, fontsize=8)
    ax.set_aspect("equal")


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: two kinds of smooth
#
# Curve $P$ ends where curve $Q$ starts: $P(1)$ and $Q(0)$. How smooth is the joint?
#
# * **Parametric** $C^n$ compares the *derivative vectors*: position, velocity, acceleration, ...
#   Think of a point moving along the curve with the parameter as time. $C^n$ says the motion
#   has no jump in any of its first $n$ derivatives. It depends on how fast we travel.
# * **Geometric** $G^n$ compares only the *shape*: is there a corner, does the bending jump?
#   A curve can be re-timed by any increasing function $t = \varphi(s)$ without changing its
#   shape. $G^n$ means: *some* such re-timing of $Q$ makes the joint $C^n$.
#
# So $C^n$ (with a nonzero velocity) implies $G^n$. The converse fails in general ($G^1$ with
# $k = 2$ is not $C^1$); it holds only when the re-timing needed is the identity.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## The definitions side by side
#
# | order | parametric $C^n$ | geometric $G^n$ | what you see |
# |---|---|---|---|
# | 0 | $P(1) = Q(0)$ | same | no gap |
# | 1 | and $P'(1) = Q'(0)$ | and $P'(1) = k\,Q'(0)$, $k > 0$, both $\ne 0$ | no corner |
# | 2 | and $P''(1) = Q''(0)$ | and equal **curvature vectors** $\kappa N$ | no jump in bending |
# | $n$ | and $P^{(j)}(1) = Q^{(j)}(0)$, $j \le n$ | a re-timing makes it $C^n$ | |
#
# $k > 0$: a negative factor is a cusp, a zero velocity has no direction. And $G^2$ is
# **not** "$P'' = k\,Q''$" (derived next).

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The student notes' $G^1$ paragraph
#
# The student notes define $G^1$ by $P'(t_2) = k\,Q'(t_1)$ with $k > 0$, and then, in the same
# paragraph, repeat their $C^1$ sentence: "A junction between two curves is said to be
# C1-continuous if … all their first derivatives (dx/ds, dy/ds, dz/ds) agree at their
# junction". That sentence is the definition of $C^1$, not of $G^1$, and it contradicts
# the line before it. $G^1$ asks only for one **tangent direction**: equal unit tangents
# $P'/|P'| = Q'/|Q'|$ (both nonzero), which is $P' = k\,Q'$ with $k > 0$. The derivatives
# themselves may differ, as at every $G^1$ joint with $k \ne 1$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
a = sl.Bezier([(0, 0), (1, 2), (3, 2), (4, 1)])
b0 = sl.Bezier([(4, 1), (6, 2), (6, -1), (8, 0)])
g1_pair = join_g1(a, b0, 2.0)
jg1 = junction(a, g1_pair)
da, db = a.derivative()(1.0), g1_pair.derivative()(0.0)
check(jg1.G >= 1 and np.isclose(jg1.ratio, 2.0), "join_g1 with k = 2 gives a G1 joint, P' = 2Q'")
lesson03 = sl.Bezier(np.array([a.control_points[-1], a.control_points[-1] + 3 * (a.control_points[-1]
                     - a.control_points[-2]), (7, 0), (9, 1)]))          # Q₂′(0) = 3·Q₁′(1)
check_close(lesson03.derivative()(0.0), 3 * a.derivative()(1.0), "a joint written as in lesson "
            "03: the second tangent is 3 times the first")
check(np.isclose(junction(a, lesson03).ratio, 1 / 3), "here k = 1/3: lesson 03's k is our 1/k")
check_close(da / np.linalg.norm(da), db / np.linalg.norm(db), "its unit tangents agree")
check(not np.allclose(da, db) and jg1.C == 0,
      "but its first derivatives do not: agreeing first derivatives, the notes' sentence, is C1, not G1")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Deriving $G^1$ and $G^2$ with the chain rule
#
# Re-time $Q$ by $t = \varphi(s)$ with $\varphi' > 0$ and $\varphi(0) = 0$. The chain rule gives
# $$(Q\circ\varphi)' = \varphi'\,Q', \qquad (Q\circ\varphi)'' = \varphi'^2\,Q'' + \varphi''\,Q'.$$
# $C^1$ after re-timing: $P' = \varphi'(0)\,Q'$, that is $G^1$ with $k = \varphi'(0) > 0$.
# $C^2$: $P'' = k^2 Q'' + \gamma\,Q'$ with $\gamma = \varphi''(0)$, **any real number** (the
# re-timing may speed up or slow down). Solved for $Q''$ (with $Q' = P'/k$):
# $$Q''(0) = \beta_1^2\,P''(1) + \beta_2\,P'(1), \qquad \beta_1 = 1/k > 0,\ \ \beta_2 = -\gamma/k^3 \in \mathbb{R}.$$

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Solving for $Q$'' with SymPy

# %% slideshow={"slide_type": "-"}
k = sp.Symbol("k", positive=True)               # the G1 ratio: positive
gamma = sp.Symbol("gamma", real=True)           # φ''(0): any sign
P1v, P2v, Q2v = (sp.Matrix(sp.symbols(f"{n}_x {n}_y"))
                 for n in ("P1", "P2", "Q2"))
sol = sp.solve(list(P2v - (k**2 * Q2v + gamma * P1v / k)), list(Q2v))
beta1, beta2 = 1 / k, -gamma / k**3
beta2

# %% slideshow={"slide_type": "skip"} tags=["check"]
phi = sp.Function("varphi")
Qx, Qy = sp.Function("Q_x"), sp.Function("Q_y")
retimed = sp.Matrix([Qx(phi(s)), Qy(phi(s))])
Q = sp.Matrix([Qx(t), Qy(t)])
sub = {t: phi(s)}
check_equal(retimed.diff(s), phi(s).diff(s) * Q.diff(t).subs(sub), "(Q∘φ)' = φ' Q'")
check_equal(retimed.diff(s, 2), phi(s).diff(s)**2 * Q.diff(t, 2).subs(sub)
            + phi(s).diff(s, 2) * Q.diff(t).subs(sub), "(Q∘φ)'' = φ'² Q'' + φ'' Q'")
check(all(sp.simplify(sol[Q2v[i]] - (beta1**2 * P2v[i] + beta2 * P1v[i])) == 0 for i in (0, 1)),
      "solving gives Q'' = β₁² P'' + β₂ P' with β₁ = 1/k, β₂ = −γ/k³")
check(beta2.subs({k: 2, gamma: 8}) < 0 < beta2.subs({k: 2, gamma: -8}),
      "β₂ takes either sign (γ = ±8, k = 2 give β₂ = ∓1): it must not be declared positive")
check(beta2.is_positive is None and beta2.is_negative is None,
      "β₂'s sign is not determined by the assumptions (k > 0, γ real)")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## $G^2$ = equal curvature vectors
#
# Split $P''$ into a part along the unit tangent $u = P'/|P'|$ and a part across it. The
# **curvature vector** $\kappa N = \dfrac{P'' - (P''\cdot u)\,u}{|P'|^2}$ keeps only the part
# across, scaled by the speed squared: its length is the curvature $\kappa$ and it points to the
# centre of the osculating circle. It does not change under re-timing, so it is a property of
# the shape, and $G^2$ (with $G^1$) is exactly "$\kappa N$ equal on both sides". Checked below
# on $r(t) = (t, t^3 + t)$ re-timed by $t = s^2/2 + s$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
r = sp.Matrix([t, t**3 + t])
phi_s = s**2 / 2 + s
r_phi = r.subs(t, phi_s)
lhs = kappa_N(r_phi.diff(s), r_phi.diff(s, 2))
rhs = kappa_N(r.diff(t), r.diff(t, 2)).subs(t, phi_s)
check_equal((lhs - rhs).applyfunc(sp.cancel), sp.zeros(2, 1), "κN of the re-timed curve is the same")
check((r_phi.diff(s) - r.diff(t).subs(t, phi_s)).applyfunc(sp.expand) != sp.zeros(2, 1),
      "while its velocity is not")
check_equal((sls.curvature_vector(r.diff(t), r.diff(t, 2))
             - kappa_N(r.diff(t), r.diff(t, 2))).applyfunc(sp.cancel), sp.zeros(2, 1),
            "the library's curvature_vector is this formula")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Pictures: one curve, five joints
#
# The same first Bézier curve $P$ (blue), and five second curves $Q$ built by moving as few of
# its control points as possible (`join_c0`, `join_g1`, `join_c1`, `join_g2`, `join_c2`). The
# thin teeth are a **curvature comb**: at each point a tooth across the curve, as long as the
# curvature there. At the joint: $C^0$ has a corner; $G^1$, $C^1$ no corner, but the comb jumps;
# $G^2$, $C^2$: the comb passes without a jump. $G^1$ and $C^1$ look the same, and so do $G^2$
# and $C^2$: the difference is only in how the curve is travelled (lesson 09).

# %% slideshow={"slide_type": "skip"}
joins = {"C0": join_c0(a, b0), "G1 (k = 2)": join_g1(a, b0, 2.0), "C1": join_c1(a, b0),
         "G2 (k = 2, β2 = 1)": join_g2(a, b0, 2.0, 1.0), "C2": join_c2(a, b0)}


def plot_five_joints():
    fig, axs = plt.subplots(2, 3, figsize=(7, 3.4), sharex=True, sharey=True)
    quiet(fig)
    for ax, (name, b) in zip(axs.flat, joins.items()):
        plot_pair_with_combs(ax, (a, b), f"{name}: {junction(a, b).summary}")
        slp.plot_points(b.control_points, ax, color="C1", ms=3)
        ax.set_xlim(-0.5, 9.5)
    axs.flat[-1].axis("off")
    fig.tight_layout()

# %% slideshow={"slide_type": "subslide"}
plot_five_joints()

# %% slideshow={"slide_type": "skip"} tags=["check"]
expected = {"C0": (0, 0), "G1 (k = 2)": (0, 1), "C1": (1, 1), "G2 (k = 2, β2 = 1)": (0, 2),
            "C2": (2, 2)}
for name, b in joins.items():
    j, jx = junction(a, b), sls.junction(exact_bezier(a), exact_bezier(b), t)
    check((j.C, j.G) == expected[name] and (jx.C, jx.G) == (j.C, j.G)
          and (j.ratio is None or np.isclose(float(jx.ratio), j.ratio)),
          f"{name}: numeric and exact junction agree on C = {j.C}, G = {j.G}")
jx = sls.junction(exact_bezier(a), exact_bezier(joins["G2 (k = 2, β2 = 1)"]), t)
check(jx.ratio == 2 and jx.beta2 == 1, "the exact analysis finds k = 2 and β₂ = 1 for the G2 join")
p = a.control_points
check_close(joins["C2"].control_points[2], p[1] - 4 * p[2] + 4 * p[3],
            "the C2 join puts Q₂ at P₁ − 4P₂ + 4P₃ (derived in lesson 08)")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The trap: proportional second derivatives are not $G^2$
#
# The notes' slides define $G^2$ by "P''(t2) = k * Q''(t1) for all x,y,z and k > 0", second
# derivatives proportional. Counter-example, both
# ways. Take $P(t) = (t,\ t^2/2)$ and two continuations from $P(1) = (1, \tfrac12)$ with the
# same velocity $(1, 1)$ (so $C^1$):
#
# * $Q_a(t) = (1 + t,\ \tfrac12 + t + t^2)$: $Q_a'' = (0, 2) = 2\,P''$, proportional, yet the
#   curvature doubles: **not** $G^2$;
# * $Q_b(t) = (1 + t + \tfrac12 t^2,\ \tfrac12 + t + t^2)$: $Q_b'' = (1, 2)$ is not a multiple of
#   $P'' = (0, 1)$, yet $Q_b'' = P'' + 1\cdot P'$: **$G^2$** with $\beta_1 = 1$, $\beta_2 = 1$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
P = sp.Matrix([t, t**2 / 2])
Qa = sp.Matrix([1 + t, sp.Rational(1, 2) + t + t**2])
Qb = sp.Matrix([1 + t + t**2 / 2, sp.Rational(1, 2) + t + t**2])
P1, P2 = P.diff(t).subs(t, 1), P.diff(t, 2).subs(t, 1)
check(all(Qc.subs(t, 0) == P.subs(t, 1) and Qc.diff(t).subs(t, 0) == P1 for Qc in (Qa, Qb)),
      "both continuations meet P with the same velocity (C1)")
Qa2, Qb2 = Qa.diff(t, 2).subs(t, 0), Qb.diff(t, 2).subs(t, 0)
kP, kQa = kappa_N(P1, P2), kappa_N(Qa.diff(t).subs(t, 0), Qa2)
check(Qa2 == 2 * P2 and kQa == 2 * kP and kP != sp.zeros(2, 1),
      "Q_a'' = 2P'' (proportional), yet its curvature vector is twice P's: not G2")
check_equal([sp.sqrt((kP.T * kP)[0]), sp.sqrt((kQa.T * kQa)[0])], [sp.sqrt(2) / 4, sp.sqrt(2) / 2],
            "curvatures √2/4 and √2/2")
check(Qb2 == P2 + P1 and Qb2[0] * P2[1] - Qb2[1] * P2[0] != 0
      and kappa_N(Qb.diff(t).subs(t, 0), Qb2) == kP,
      "Q_b'' = P'' + P' is not proportional to P'', yet the curvature vectors agree: G2")
ja, jb = sls.junction(P, Qa, t), sls.junction(P, Qb, t)
check((ja.C, ja.G) == (1, 1) and (jb.C, jb.G) == (1, 2) and jb.beta2 == 1,
      "the exact junction: Q_a is G1 only, Q_b is G2 with β₂ = 1")

# %% slideshow={"slide_type": "skip"}
Pn = sl.PowerCurve([[0, 0.5], [1, 0], [0, 0]])           # highest power first
Qan = sl.PowerCurve([[0, 1], [1, 1], [1, 0.5]])
Qbn = sl.PowerCurve([[0.5, 1], [1, 1], [1, 0.5]])


def plot_trap():
    fig, axs = plt.subplots(1, 2, figsize=(7, 2.6), sharey=True)
    quiet(fig)
    plot_pair_with_combs(axs[0], (Pn, Qan), "Q'' = 2P'': not G2", scale=0.6, n=30)
    plot_pair_with_combs(axs[1], (Pn, Qbn), "Q'' = P'' + P': G2", scale=0.6, n=30)
    fig.tight_layout()

# %% slideshow={"slide_type": "subslide"}
plot_trap()

# %% slideshow={"slide_type": "skip"} tags=["check"]
ja_n, jb_n = junction(Pn, Qan), junction(Pn, Qbn)
check((ja_n.C, ja_n.G, jb_n.C, jb_n.G) == (1, 1, 1, 2), "numerically too: G1 only, and G2")
check(np.isclose(ja_n.curvature_a, np.sqrt(2) / 4) and np.isclose(ja_n.curvature_b, np.sqrt(2) / 2),
      "with curvatures √2/4 and √2/2 across the first joint")
check(np.isclose(jb_n.beta2, 1.0) and np.isclose(jb_n.ratio, 1.0), "and k = 1, β₂ = 1 at the second")
check("proportional" in ja_n.explanation, "the library's explanation flags the proportional trap")
base_p, tip_p = slp.curvature_comb(Pn, [1.0], 0.6)
combs = [slp.curvature_comb(Qc, [0.0], 0.6) for Qc in (Qan, Qbn)]
check(all(np.allclose(base_p, bq) for bq, _ in combs) and not np.allclose(tip_p, combs[0][1])
      and np.allclose(tip_p, combs[1][1]), "the comb teeth at the joint match only for the G2 pair")

# %% [markdown] slideshow={"slide_type": "notes"}
# The picture is the argument: on the left the comb teeth double in length at the joint even
# though the two second derivatives point the same way. On the right Q'' points elsewhere, but
# the extra part lies along the tangent, which only changes the speed: the comb is continuous.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Where the notes' other criterion fits
#
# The CAD chapter checks curvature continuity of blended curves with
# $P'\times P''/|P'|^3 = Q'\times Q''/|Q'|^3$ (the vector $\kappa B$). The cross product ignores
# the tangential part of $P''$, so it accepts any $\beta_2$, as it should. But on its own it also
# accepts a *corner* between two pieces bending equally (two straight lines, say): it is a
# correct $G^2$ criterion only together with $G^1$, and the chapter does apply it after its
# slope condition. Its follow-up $Q'' = (\alpha_2/\alpha_1)^2 P''$ is the special case
# $\beta_2 = 0$: sufficient, not necessary.
#
# The chapter's real slip is in the names. Its slope condition $P_1'(a) = \alpha_1 T$,
# $P_2'(0) = \alpha_2 T$ with arbitrary constants $\alpha_1, \alpha_2$ is what it calls
# "C 1 continuity", and curvature continuity on top of it "C 2 continuity". With
# $\alpha_1 \ne \alpha_2$ the derivatives differ: these are $G^1$ and $G^2$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(cross_curvature_condition(Pn, Qbn) and not cross_curvature_condition(Pn, Qan),
      "the cross-product criterion accepts the G2 pair and rejects the proportional one")
line1 = sl.PowerCurve([[1, 0], [0, 0]])                   # (t, 0)
line2 = sl.PowerCurve([[0, 1], [1, 0]])                   # (1, t): a right angle at (1, 0)
jc = junction(line1, line2)
check(cross_curvature_condition(line1, line2) and jc.G == 0 and jc.C == 0,
      "but it also accepts a right-angle corner between two lines (κB = 0 on both): needs G1")
check(jg1.G >= 1 and jg1.C == 0 and np.isclose(np.linalg.norm(da) / np.linalg.norm(db), 2),
      "slope continuity with α₁ = 2α₂ (the join_g1 pair above): G1, and not C1 as the chapter "
      "calls it")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Curvature combs
#
# A comb draws, at sample points, a tooth along $-\kappa N$ (away from the centre of curvature),
# $\kappa$ times a fixed scale long; the dotted line joins the tips. It turns the second-order
# behaviour, invisible in the curve itself, into something the eye catches at once:
#
# * a **gap or kink in the envelope** at a joint: the curvature jumps, no $G^2$;
# * teeth **switching sides**: the curve changes the way it bends (an inflection, or at a
#   joint: the two sides bend opposite ways);
# * a tooth of **zero length**: a straight point.
#
# Designers of car bodies and ship hulls read combs (and their surface cousins, reflection
# lines) to find joints that are $G^1$ but not $G^2$: those show as a crease in reflections.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Drag it: a junction explorer
#
# Blue is $P$ (points $P_0..P_3$), orange is $Q$ ($Q_0..Q_3$). Drag any point. The **join**
# menu makes the library enforce a continuity after every move: it rebuilds $Q$ from $P$ and
# moves only $Q_0$ (C0), $Q_0, Q_1$ (G1, C1) or $Q_0, Q_1, Q_2$ (G2, C2). The readout shows
# what `junction` finds and the signed curvatures on both sides. Try: choose C1, then drag
# $Q_2$: the comb jumps at the joint. Then choose C2 and drag $P_1$: $Q$ follows.

# %% slideshow={"slide_type": "subslide"}
explorer = JunctionExplorer(figsize=(6.5, 3.4))
explorer

# %% slideshow={"slide_type": "skip"} tags=["check"]
e = explorer
with e.restoring():
    start_a, start_b = e.values("a"), e.values("b")
    check("C = 0; G = 0" in e.readout_text, "the default pair meets at a corner: C = 0, G = 0")
    e.set_join("C1")
    pts, q = e.values("a"), e.values("b")
    check(np.allclose(q[0], pts[3]) and np.allclose(q[1], 2 * pts[3] - pts[2])
          and "C = 1; G = 1" in e.readout_text, "join C1 puts Q₀ = P₃ and Q₁ = 2P₃ − P₂: C = 1")
    e.set_join("G1", k=2.0)
    check(np.allclose(e.values("b")[1], pts[3] + (pts[3] - pts[2]) / 2)
          and "C = 0; G = 1" in e.readout_text and "ratio k = 2.000" in e.readout_text,
          "join G1 with k = 2 shortens Q's first leg to half: G = 1, ratio 2")
    e.set_join("C2")
    check("C = 2; G = 2" in e.readout_text and np.isclose(e.junction.curvature_a, e.junction.curvature_b),
          "join C2: C = 2, the same curvature on both sides")
    e.drag("a", 1, (1.0, 2.5))
    check(e.junction.C == 2 and np.allclose(e.values("a")[1], (1.0, 2.5)), "dragging P₁: Q follows, still C2")
    e.drag("a", 1, start_a[1])
    e.set_join("free")
    check_close(e.values("b"), start_b, "back to free: the original Q returns")
    check(e.readout_text.splitlines()[0].startswith("P") and set(e.pixel_positions()) >= {"P0", "Q3"},
          "the handles are on screen")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. $P'(1) = (2, 0)$ and $Q'(0) = (-1, 0)$ at a common point. $C^1$? $G^1$?
# <details><summary>Answer</summary>Neither. The vectors are parallel, but $P' = -2\,Q'$ with a
# negative factor: the curve reverses direction, a cusp. $G^1$ needs $k > 0$.</details>
#
# 2. A joint is $C^1$ and the second derivatives satisfy $P'' = 3\,Q''$. Is it $G^2$?
# <details><summary>Answer</summary>Not in general. $C^1$ gives $k = 1$, so $G^2$ needs
# $Q'' = P'' + \beta_2 P'$; $Q'' = P''/3$ fits only if $P''$ is parallel to $P'$ (both curvatures
# zero). Compare the curvature vectors instead.</details>
#
# 3. A joint is $C^2$ but $P'(1) = Q'(0) = 0$. Is it $G^1$?
# <details><summary>Answer</summary>Not decided: with zero velocity there is no tangent direction,
# and a cusp can hide there (try $P(t) = (t^3, t^2)$ around $t = 0$).</details>

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Check yourself (continued)
#
# 4. Why is $\beta_2$ allowed to be any number, negative included?
# <details><summary>Answer</summary>It comes from $\varphi''(0)$ of the re-timing: accelerating or
# braking along the curve adds a multiple of the tangent to the second derivative without bending
# the curve.</details>
#
# 5. On a comb, what does a $G^1$-but-not-$G^2$ joint look like?
# <details><summary>Answer</summary>The teeth jump in length (or switch sides) at the joint: the
# envelope has a gap there, though the curve itself has no corner.</details>
#
# 6. $P'(1) = (2, 2)$, $Q'(0) = (1, 1)$. Which sentence of the notes' $G^1$ paragraph holds?
# <details><summary>Answer</summary>$P' = 2\,Q'$ with $k = 2 > 0$: $G^1$. "All first derivatives
# agree" does not hold; that sentence defines $C^1$.</details>

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/classify_junction/classify_junction.ipynb`: compute the derivatives at a joint by
# hand, then write `parametric_order` and `geometric_order`, which classify any joint from its
# derivative values (with the correct $G^2$ criterion and the zero-tangent case).
