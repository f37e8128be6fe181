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
# # 07 · Continuity at a joint: $C^k$ and $G^k$
#
# **Objectives.** After this lesson you can
#
# 1. state $C^0, C^1, \dots, C^k$ (parametric) and $G^0, G^1, G^2$ (geometric) continuity
#    precisely, and say which one a picture shows;
# 2. derive the $G^1$ and $G^2$ conditions from "some reparametrization makes it $C^k$" with the
#    chain rule, including the correct second-order condition $Q'' = \beta_1^2 P'' + \beta_2 P'$;
# 3. refute the common slide version of $G^2$ ("second derivatives proportional") with an exact
#    counter-example, in both directions;
# 4. read a curvature comb and see $G^2$ (or its absence) at a glance;
# 5. classify any joint with `splinelab.continuity.junction` and its exact twin
#    `splinelab.symbolic.junction`.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: every piecewise curve in the course (Hermite and Bézier splines, B-splines)
# lives or dies by what happens at its joints. Two families of definitions: C^k asks about the
# derivative vectors (it sees the parametrization: speed, acceleration); G^k asks only about
# the shape (tangent direction, curvature). The notes get C^k right and G^2 wrong; we fix it.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

import splinelab as sl
import splinelab.symbolic as sls
from splinelab import plot as slp
from splinelab.continuity import join_c0, join_c1, join_c2, join_g1, join_g2, junction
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
    G = sp.Matrix(curve.control_points.tolist()).applyfunc(lambda v: sp.nsimplify(v, rational=True))
    return T3 * M_B * G


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: two kinds of smooth
#
# Curve $P$ ends where curve $Q$ starts: $P(1)$ and $Q(0)$. How smooth is the joint?
#
# * **Parametric** $C^k$ compares the *derivative vectors*: position, velocity, acceleration, ...
#   Think of a point moving along the curve with the parameter as time. $C^k$ says the motion
#   has no jump in any of its first $k$ derivatives. It depends on how fast we travel.
# * **Geometric** $G^k$ compares only the *shape*: is there a corner, does the bending jump?
#   A curve can be travelled faster or slower, or re-timed by any increasing function
#   $t = \varphi(s)$, without changing its shape. $G^k$ means: *some* such re-timing of $Q$
#   makes the joint $C^k$.
#
# So $C^k$ (with a nonzero velocity) implies $G^k$, never the other way round.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## The definitions side by side
#
# | order | parametric $C^k$ | geometric $G^k$ | what you see |
# |---|---|---|---|
# | 0 | $P(1) = Q(0)$ | same: $P(1) = Q(0)$ | no gap |
# | 1 | and $P'(1) = Q'(0)$ | and $P'(1) = k\,Q'(0)$ with $k > 0$ (both nonzero) | no corner: one tangent *direction* |
# | 2 | and $P''(1) = Q''(0)$ | and equal **curvature vectors** $\kappa N$ | no jump in bending: one osculating circle |
# | $k$ | and $P^{(j)}(1) = Q^{(j)}(0)$, $j \le k$ | a re-timing makes it $C^k$ | |
#
# Two details that matter:
#
# * $k > 0$ in $G^1$: a negative factor means the curve turns back on itself (a cusp), and a
#   zero velocity has no direction at all. `junction` reports a zero tangent instead of calling
#   it $G^1$.
# * $G^2$ is **not** "$P'' = k\,Q''$". We derive the right condition next.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Deriving $G^1$ and $G^2$ with the chain rule
#
# Re-time $Q$ by $t = \varphi(s)$ with $\varphi' > 0$ and $\varphi(0) = 0$. The chain rule gives
# $$(Q\circ\varphi)' = \varphi'\,Q', \qquad (Q\circ\varphi)'' = \varphi'^2\,Q'' + \varphi''\,Q'.$$
# Ask for $C^1$ after re-timing: $P' = \varphi'(0)\,Q'$, that is $G^1$ with $k = \varphi'(0) > 0$.
# Ask for $C^2$: $P'' = k^2 Q'' + \varphi''(0)\,Q'$. Solved for $Q''$ (with $Q' = P'/k$):
# $$Q''(0) = \beta_1^2\,P''(1) + \beta_2\,P'(1), \qquad \beta_1 = 1/k > 0,\ \beta_2 \text{ any real}.$$
# $\beta_2$ is free because $\varphi''(0)$ is free: the tangential part of the second derivative
# only speeds the point up or slows it down, it does not bend the curve.

# %% slideshow={"slide_type": "fragment"}
phi = sp.Function("varphi")
Qx, Qy = sp.Function("Q_x"), sp.Function("Q_y")
retimed = sp.Matrix([Qx(phi(s)), Qy(phi(s))])
Q = sp.Matrix([Qx(t), Qy(t)])
d1 = retimed.diff(s)
d2 = retimed.diff(s, 2)
sub = {t: phi(s)}
assert sp.simplify(d1 - phi(s).diff(s) * Q.diff(t).subs(sub)) == sp.zeros(2, 1)
assert sp.simplify(d2 - (phi(s).diff(s)**2 * Q.diff(t, 2).subs(sub)
                         + phi(s).diff(s, 2) * Q.diff(t).subs(sub))) == sp.zeros(2, 1)
# solve P'' = k^2 Q'' + g Q' (with Q' = P'/k) for Q''
k, g = sp.symbols("k gamma", positive=True)
P1v, P2v, Q2v = (sp.Matrix(sp.symbols(f"{n}_x {n}_y")) for n in ("P1", "P2", "Q2"))
sol = sp.solve(list(P2v - (k**2 * Q2v + g * P1v / k)), list(Q2v))
beta1, beta2 = 1 / k, -g / k**3
assert all(sp.simplify(sol[Q2v[i]] - (beta1**2 * P2v[i] + beta2 * P1v[i])) == 0 for i in (0, 1))
sp.Eq(sp.Symbol("Q''"), sp.Symbol("beta_1")**2 * sp.Symbol("P''") + sp.Symbol("beta_2") * sp.Symbol("P'"))


# %% [markdown] slideshow={"slide_type": "subslide"}
# ## $G^2$ = equal curvature vectors
#
# Split $P''$ into a part along the unit tangent $u = P'/|P'|$ and a part across it. The
# **curvature vector** $\kappa N = \dfrac{P'' - (P''\cdot u)\,u}{|P'|^2}$ keeps only the part
# across, scaled by the speed squared: its length is the curvature $\kappa$ and it points to the
# centre of the osculating circle. It does not change under re-timing, so it is a property of
# the shape, and $G^2$ (with $G^1$) is exactly "$\kappa N$ equal on both sides". Check it on a
# concrete curve and a concrete re-timing:

# %% slideshow={"slide_type": "fragment"}
def kappa_N(d1, d2):
    """Curvature vector from the first two derivatives (any dimension)."""
    sp2 = (d1.T * d1)[0]
    return ((d2 - (d2.T * d1)[0] / sp2 * d1) / sp2).applyfunc(sp.cancel)


r = sp.Matrix([t, t**3 + t])              # some plane curve
phi_s = s**2 / 2 + s                      # an increasing re-timing on [0, 1]
r_phi = r.subs(t, phi_s)
lhs = kappa_N(r_phi.diff(s), r_phi.diff(s, 2))
rhs = kappa_N(r.diff(t), r.diff(t, 2)).subs(t, phi_s)
assert (lhs - rhs).applyfunc(sp.cancel) == sp.zeros(2, 1)   # κN is the same: shape only
assert (r_phi.diff(s) - r.diff(t).subs(t, phi_s)).applyfunc(sp.expand) != sp.zeros(2, 1)
# the library's exact helper agrees with this formula
assert (sls.curvature_vector(r.diff(t), r.diff(t, 2))
        - kappa_N(r.diff(t), r.diff(t, 2))).applyfunc(sp.cancel) == sp.zeros(2, 1)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Pictures: one curve, five joints
#
# The same first Bézier curve $P$ (blue), and five second curves $Q$ built by moving as few of
# its control points as possible (`join_c0`, `join_g1`, `join_c1`, `join_g2`, `join_c2`). The
# thin teeth are a **curvature comb**: at each point a tooth across the curve, as long as the
# curvature there. Look at the joint:
#
# * $C^0$: a corner;  $G^1$, $C^1$: no corner, but the comb jumps: the bending changes abruptly;
# * $G^2$, $C^2$: the comb passes the joint without a jump.
#
# $G^1$ and $C^1$ look the same, and so do $G^2$ and $C^2$: the difference is only in how the
# curve is travelled (lesson 09).

# %% slideshow={"slide_type": "fragment"}
a = sl.Bezier([(0, 0), (1, 2), (3, 2), (4, 1)])
b0 = sl.Bezier([(4, 1), (6, 2), (6, -1), (8, 0)])
joins = {"C0": join_c0(a, b0), "G1 (k = 2)": join_g1(a, b0, 2.0), "C1": join_c1(a, b0),
         "G2 (k = 2, β2 = 1)": join_g2(a, b0, 2.0, 1.0), "C2": join_c2(a, b0)}
expected = {"C0": (0, 0), "G1 (k = 2)": (0, 1), "C1": (1, 1), "G2 (k = 2, β2 = 1)": (0, 2),
            "C2": (2, 2)}
fig, axs = plt.subplots(1, 5, figsize=(13, 2.8), sharey=True)
quiet(fig)
tt = np.linspace(0, 1, 80)
for ax, (name, b) in zip(axs, joins.items(), strict=True):
    j = junction(a, b)
    assert (j.C, j.G) == expected[name], (name, j.summary)
    for c, color in ((a, "C0"), (b, "C1")):
        slp.plot_curve(c, ax, color=color, lw=2)
        slp.plot_curvature_comb(c, ax, n=40, scale=0.5, color=color)
    slp.plot_points(b.control_points, ax, color="C1", ms=3)
    ax.set_title(f"{name}\n{j.summary}", fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlim(-0.5, 9.5)

# %% slideshow={"slide_type": "fragment"}
# the exact analysis agrees with the numeric one on every joint, and finds the same ratio and β2
for name, b in joins.items():
    jx = sls.junction(exact_bezier(a), exact_bezier(b), t)
    jn = junction(a, b)
    assert (jx.C, jx.G) == (jn.C, jn.G), name
    if jn.ratio is not None:
        assert np.isclose(float(jx.ratio), jn.ratio)
jx = sls.junction(exact_bezier(a), exact_bezier(joins["G2 (k = 2, β2 = 1)"]), t)
assert jx.ratio == 2 and jx.beta2 == 1
# C2 joins of cubics: q2 = p1 - 4 p2 + 4 p3 (derived in lesson 08), here exactly
p = a.control_points
assert np.allclose(joins["C2"].control_points[2], p[1] - 4 * p[2] + 4 * p[3])

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The trap: "second derivatives proportional" is not $G^2$
#
# The notes' slides define $G^2$ as "$P''(1) = k\,Q''(0)$ for some $k > 0$". Counter-example, both
# ways. Take $P(t) = (t,\ t^2/2)$ and two continuations from $P(1) = (1, \tfrac12)$ with the
# same velocity $(1, 1)$ (so $C^1$):
#
# * $Q_a(t) = (1 + t,\ \tfrac12 + t + t^2)$: $Q_a'' = (0, 2) = 2\,P''$, proportional, yet the
#   curvature doubles: **not** $G^2$;
# * $Q_b(t) = (1 + t + \tfrac12 t^2,\ \tfrac12 + t + t^2)$: $Q_b'' = (1, 2)$ is not a multiple of
#   $P'' = (0, 1)$, yet $Q_b'' = P'' + 1\cdot P'$: **$G^2$** with $\beta_1 = 1$, $\beta_2 = 1$.

# %% slideshow={"slide_type": "fragment"}
P = sp.Matrix([t, t**2 / 2])
Qa = sp.Matrix([1 + t, sp.Rational(1, 2) + t + t**2])
Qb = sp.Matrix([1 + t + t**2 / 2, sp.Rational(1, 2) + t + t**2])
P1, P2 = P.diff(t).subs(t, 1), P.diff(t, 2).subs(t, 1)
for Qc in (Qa, Qb):
    assert Qc.subs(t, 0) == P.subs(t, 1) and Qc.diff(t).subs(t, 0) == P1        # C1
Qa2, Qb2 = Qa.diff(t, 2).subs(t, 0), Qb.diff(t, 2).subs(t, 0)
assert Qa2 == 2 * P2                                      # proportional ...
kP, kQa = kappa_N(P1, P2), kappa_N(Qa.diff(t).subs(t, 0), Qa2)
assert kQa == 2 * kP and kP != sp.zeros(2, 1)            # ... yet twice the curvature
curv = lambda v: sp.sqrt((v.T * v)[0])                    # noqa: E731
assert curv(kP) == sp.sqrt(2) / 4 and curv(kQa) == sp.sqrt(2) / 2
assert Qb2 == P2 + 1 * P1                                 # β1 = 1, β2 = 1
assert Qb2[0] * P2[1] - Qb2[1] * P2[0] != 0               # not proportional ...
assert kappa_N(Qb.diff(t).subs(t, 0), Qb2) == kP         # ... yet the same curvature vector
ja, jb = sls.junction(P, Qa, t), sls.junction(P, Qb, t)
assert (ja.C, ja.G) == (1, 1) and (jb.C, jb.G) == (1, 2) and jb.beta2 == 1
print(ja.explanation)

# %% slideshow={"slide_type": "fragment"}
# numeric mirror: the same curves as PowerCurves (coefficients highest power first)
Pn = sl.PowerCurve([[0, 0.5], [1, 0], [0, 0]])
Qan = sl.PowerCurve([[0, 1], [1, 1], [1, 0.5]])
Qbn = sl.PowerCurve([[0.5, 1], [1, 1], [1, 0.5]])
ja_n, jb_n = junction(Pn, Qan), junction(Pn, Qbn)
assert (ja_n.C, ja_n.G, jb_n.C, jb_n.G) == (1, 1, 1, 2)
assert np.isclose(ja_n.curvature_a, np.sqrt(2) / 4) and np.isclose(ja_n.curvature_b, np.sqrt(2) / 2)
assert np.isclose(jb_n.beta2, 1.0) and np.isclose(jb_n.ratio, 1.0)
assert "proportional" in ja_n.explanation               # the library flags the trap itself
ja_n

# %% slideshow={"slide_type": "fragment"}
fig, axs = plt.subplots(1, 2, figsize=(9, 3), sharey=True)
quiet(fig)
for ax, (Qc, title) in zip(axs, ((Qan, "Q'' = 2P'': not G2"), (Qbn, "Q'' = P'' + P': G2")),
                           strict=True):
    for c, color in ((Pn, "C0"), (Qc, "C1")):
        slp.plot_curve(c, ax, color=color, lw=2)
        teeth, env = slp.plot_curvature_comb(c, ax, n=30, scale=0.6, color=color)
    ax.set_title(title, fontsize=10)
    ax.set_aspect("equal")
# the comb's tooth at the joint: equal lengths on both sides only for the G2 pair
base_p, tip_p = slp.curvature_comb(Pn, [1.0], 0.6)
for Qc, same in ((Qan, False), (Qbn, True)):
    base_q, tip_q = slp.curvature_comb(Qc, [0.0], 0.6)
    assert np.allclose(base_p, base_q) and np.allclose(tip_p, tip_q) == same

# %% [markdown] slideshow={"slide_type": "notes"}
# The picture is the argument: on the left the comb teeth double in length at the joint even
# though the two second derivatives point the same way. On the right Q'' points elsewhere, but
# the extra part lies along the tangent, which only changes the speed: the comb is continuous.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Where the notes' other test fits
#
# The CAD chapter tests curvature continuity of blended curves with
# $P'\times P''/|P'|^3 = Q'\times Q''/|Q'|^3$ (the vector $\kappa B$). The cross product ignores
# the tangential part of $P''$, so it accepts any $\beta_2$, as it should. But on its own it also
# accepts a *corner* between two pieces bending equally (two straight lines, say): it is a correct $G^2$ test only together
# with $G^1$. Its follow-up $Q'' = (\alpha_2/\alpha_1)^2 P''$ is the special case $\beta_2 = 0$:
# sufficient, not necessary.

# %% slideshow={"slide_type": "fragment"}
from splinelab.continuity import cross_curvature_condition  # noqa: E402

assert cross_curvature_condition(Pn, Qbn) and not cross_curvature_condition(Pn, Qan)
# a corner between two straight pieces: κB = 0 on both sides, so Eq. 2.63 holds, yet no G1
line1 = sl.PowerCurve([[1, 0], [0, 0]])                   # (t, 0)
line2 = sl.PowerCurve([[0, 1], [1, 0]])                   # (1, t): a right angle at (1, 0)
jc = junction(line1, line2)
assert cross_curvature_condition(line1, line2) and jc.G == 0 and jc.C == 0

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
# lines) to find joints that are $G^1$ but not $G^2$: those show as a visible crease in
# reflections, even though the surface has no corner.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Drag it: a junction explorer
#
# Blue is $P$ (points $P_0..P_3$), orange is $Q$ ($Q_0..Q_3$). Drag any point. The **join**
# menu makes the library enforce a continuity after every move: it rebuilds $Q$ from $P$ and
# moves only $Q_0$ (C0), $Q_0, Q_1$ (G1, C1) or $Q_0, Q_1, Q_2$ (G2, C2). The readout shows
# what `junction` finds and the signed curvatures on both sides. Try: choose C1, then drag
# $Q_2$: the comb jumps at the joint. Then choose C2 and drag $P_1$: $Q$ follows.

# %% slideshow={"slide_type": "-"}
explorer = JunctionExplorer()
explorer

# %% slideshow={"slide_type": "fragment"}
e = explorer
start_a, start_b = e.values("a"), e.values("b")
assert "C = 0; G = 0" in e.readout_text                      # the default pair: a corner
e.set_join("C1")
pts, q = e.values("a"), e.values("b")
assert np.allclose(q[0], pts[3]) and np.allclose(q[1], 2 * pts[3] - pts[2])   # q1 = 2p3 - p2
assert "C = 1; G = 1" in e.readout_text and e.junction.C == 1
e.set_join("G1", k=2.0)
assert np.allclose(e.values("b")[1], pts[3] + (pts[3] - pts[2]) / 2)          # a' = 2 b'
assert "C = 0; G = 1" in e.readout_text and "ratio k = 2.000" in e.readout_text
e.set_join("C2")
assert "C = 2; G = 2" in e.readout_text
ka, kb = e.junction.curvature_a, e.junction.curvature_b
assert np.isclose(ka, kb)                                    # same curvature both sides
e.drag("a", 1, (1.0, 2.5))                                   # Q follows P
assert e.junction.C == 2 and np.allclose(e.values("a")[1], (1.0, 2.5))
e.drag("a", 1, start_a[1])
e.set_join("free")
assert np.allclose(e.values("b"), start_b)                   # the student's Q is back
e.controls["join"].value = "free"
assert e.readout_text.splitlines()[0].startswith("P") and set(e.pixel_positions()) >= {"P0", "Q3"}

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
# and a cusp can hide there (try $P(t) = (t^3, t^2)$ around $t = 0$). That is why $C^k$ implies
# $G^k$ only with a nonzero velocity.</details>
#
# 4. Why is $\beta_2$ allowed to be any number?
# <details><summary>Answer</summary>It comes from $\varphi''(0)$ of the re-timing: accelerating
# along the curve adds a multiple of the tangent to the second derivative without bending the
# curve.</details>
#
# 5. On a comb, what does a $G^1$-but-not-$G^2$ joint look like?
# <details><summary>Answer</summary>The teeth jump in length (or switch sides) at the joint: the
# envelope has a gap there, though the curve itself has no corner.</details>

# %% [markdown] slideshow={"slide_type": "fragment"}
# ## Exercise
#
# `exercises/source/classify_junction`: compute the derivatives at a joint by hand, then write
# `parametric_order` and `geometric_order`, which classify any joint from its derivative values
# (with the correct $G^2$ test and the zero-tangent case). The join builders come in lesson 08
# (`exercises/source/bezier_c1_join`) and the ratio in lesson 09 (`exercises/source/g1_ratio`).
