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
# # 08 · A worked example, and the Bézier join conditions
#
# **Objectives.** After this lesson you can
#
# 1. classify the notes' example $n(t) = (t^2 + 2t - 2,\ t^2)$, $r(t) = (t^2 + 2t + 1,\ t + 1)$
#    at $n(1) = r(0)$ order by order: $C^0/G^0$, $C^1/G^1$, $C^2/G^2$, with the curvatures;
# 2. tell what can be repaired by re-timing (the parametrization) and what cannot (the shape);
# 3. derive the $C^0$, $C^1$, $G^1$, $C^2$ and $G^2$ conditions on Bézier control points from
#    scratch with SymPy;
# 4. spot and correct the errors the notes make about them, and convert the Hermite slides'
#    $k\,R_4$ into our convention.
#
# *Notation (as in lesson 07):* $k > 0$ is the $G^1$ ratio in $P'(1) = k\,Q'(0)$;
# $\beta_1 = 1/k$ and $\beta_2$ (any real number) are the $G^2$ parameters.

# %% [markdown] slideshow={"slide_type": "notes"}
# The notes work this example up to G1 and stop. We go one order further, because the second
# order is where the definitions of lesson 07 start to matter. Then the same questions for Bézier
# control points, which is how a designer actually builds joins.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

import splinelab as sl
import splinelab.symbolic as sls
from splinelab import plot as slp
from splinelab.continuity import hermite_join, join_c1, join_c2, join_g1, join_g2, junction
from splinelab.lesson import check, check_close, check_equal
from splinelab.widgets.continuity import CoefficientExplorer

t, u = sp.symbols("t u", real=True)
rng = np.random.default_rng(8)


def quiet(fig):
    """Static figures: no ipympl toolbar/header (they are pictures, not tools)."""
    for attr in ("toolbar_visible", "header_visible", "footer_visible", "resizable"):
        if hasattr(fig.canvas, attr):
            setattr(fig.canvas, attr, False)
    return fig


def signed_curvature(c, at):
    """(x'y'' - y'x'') / |c'|^3 at t = at, exactly."""
    d1, d2 = c.diff(t).subs(t, at), c.diff(t, 2).subs(t, at)
    return sp.radsimp((d1[0] * d2[1] - d1[1] * d2[0]) / ((d1.T * d1)[0]) ** sp.Rational(3, 2))


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The example, step 1: do they meet? ($C^0$, $G^0$)
#
# $$n(t) = (t^2 + 2t - 2,\ t^2), \qquad r(t) = (t^2 + 2t + 1,\ t + 1), \qquad t \in [0, 1].$$
# $n$ ends at $n(1) = (1 + 2 - 2,\ 1) = (1, 1)$ and $r$ starts at $r(0) = (1, 1)$. Same point:
# the joint is $C^0$, and $G^0$ (the two mean the same thing).

# %% slideshow={"slide_type": "fragment"}
n = sp.Matrix([t**2 + 2*t - 2, t**2])
r = sp.Matrix([t**2 + 2*t + 1, t + 1])
# PowerCurve rows: highest power first; one column per axis
n_num = sl.PowerCurve([[1, 1], [2, 0], [-2, 0]])
r_num = sl.PowerCurve([[1, 0], [2, 1], [1, 1]])
n.subs(t, 1).T, r.subs(t, 0).T

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(n.subs(t, 1) == r.subs(t, 0) == sp.Matrix([1, 1]), "n(1) = r(0) = (1, 1): C0 and G0")
check_close([n_num(1.0), r_num(0.0)], [(1, 1), (1, 1)], "the numeric curves meet at (1, 1) too")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Step 2: velocities ($C^1$, $G^1$)
#
# $n'(t) = (2t + 2,\ 2t)$, so $n'(1) = (4, 2)$; $r'(t) = (2t + 2,\ 1)$, so $r'(0) = (2, 1)$.
#
# * Not equal: **not $C^1$**. (The notes write "since $n(1) \ne r(0)$": a typo for
#   $n'(1) \ne r'(0)$; the points *are* equal.)
# * But $n'(1) = 2\,r'(0)$ with $2 > 0$: same direction, **$G^1$** with ratio $k = 2$. The curve
#   has no corner; a point moving along it halves its speed at the joint.

# %% slideshow={"slide_type": "skip"} tags=["check"]
dn, dr = n.diff(t).subs(t, 1), r.diff(t).subs(t, 0)
check(dn == sp.Matrix([4, 2]) and dr == sp.Matrix([2, 1]), "n'(1) = (4, 2), r'(0) = (2, 1)")
check(dn != dr and dn == 2 * dr, "not equal (not C1), but n'(1) = 2 r'(0): G1 with k = 2")
J = sls.junction(n, r, t)
check(J.meets and J.C == 0 and J.G == 1 and J.ratio == 2, "the exact junction: C = 0, G = 1, k = 2")
jn = junction(n_num, r_num)
check((jn.C, jn.G) == (0, 1) and np.isclose(jn.ratio, 2.0)
      and np.allclose(jn.derivatives_a[1], (4, 2)) and np.allclose(jn.derivatives_b[1], (2, 1)),
      "the numeric junction finds the same")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Re-timing repairs $C^1$
#
# $G^1$ means *some* re-timing of $r$ is $C^1$. Here the obvious one: run $r$ twice as fast,
# $\tilde r(u) = r(2u)$ for $u \in [0, \tfrac12]$. Same points, same shape, and
# $\tilde r'(0) = 2\,r'(0) = n'(1)$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
r_fast = r.subs(t, 2 * u)
check_equal(r_fast.diff(u).subs(u, 0), dn, "r(2u) leaves with velocity n'(1) = (4, 2)")
check(sls.junction(n, r_fast.subs(u, t), t).C >= 1, "so n followed by r(2u) is C1")
check_equal(r_fast.subs(u, t / 2), r, "and r(2u) has the same points as r")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Step 3: second order ($C^2$, $G^2$)
#
# $n'' = (2, 2)$ and $r'' = (2, 0)$: **not $C^2$** (and no re-timing fixes the second order
# unless the curvatures agree). The curvature of a plane curve, with sign (positive: turning
# left), is $\kappa = (x'y'' - y'x'')/|c'|^3$:
# $$\kappa_n(1) = \frac{4\cdot 2 - 2\cdot 2}{20^{3/2}} = \frac{\sqrt5}{50} \approx 0.045, \qquad
# \kappa_r(0) = \frac{2\cdot 0 - 1\cdot 2}{5^{3/2}} = -\frac{2\sqrt5}{25} \approx -0.179.$$
# Opposite signs: $n$ arrives bending left, $r$ leaves bending right (and four times as
# sharply). **Not $G^2$.** The joint is an inflection made of two different circles.

# %% slideshow={"slide_type": "skip"} tags=["check"]
d2n, d2r = n.diff(t, 2).subs(t, 1), r.diff(t, 2).subs(t, 0)
check(d2n == sp.Matrix([2, 2]) and d2r == sp.Matrix([2, 0]), "n''(1) = (2, 2), r''(0) = (2, 0): not C2")
kn, kr = signed_curvature(n, 1), signed_curvature(r, 0)
check(kn == sp.sqrt(5) / 50 and kr == -2 * sp.sqrt(5) / 25, "κ_n(1) = √5/50, κ_r(0) = −2√5/25")
check(kn * kr < 0 and sp.simplify(abs(kr) / abs(kn)) == 4, "opposite signs, and r bends 4 times as sharply")
check(J.curvature_p == sp.sqrt(5) / 50 and J.curvature_q == 2 * sp.sqrt(5) / 25,
      "the exact junction reports the same curvatures")
b2 = sp.Symbol("beta_2", real=True)
check_equal(sp.solve(list(d2r - (sp.Rational(1, 4) * d2n + b2 * dn)), b2), [],
            "r'' = β₁² n'' + β₂ n' (β₁ = ½) has no real solution β₂: not G2")
check(np.isclose(sl.geometry.signed_curvature(n_num, 1.0), np.sqrt(5) / 50)
      and np.isclose(sl.geometry.signed_curvature(r_num, 0.0), -2 * np.sqrt(5) / 25)
      and np.isclose(jn.curvature_a, np.sqrt(5) / 50)
      and np.isclose(jn.curvature_b, 2 * np.sqrt(5) / 25), "numerically the same curvatures")

# %% slideshow={"slide_type": "skip"}
def plot_example():
    fig, ax = plt.subplots(figsize=(6, 3.2))
    quiet(fig)
    for c, color, name in ((n_num, "C0", "n"), (r_num, "C1", "r")):
        slp.plot_curve(c, ax, color=color, lw=2.5, label=name)
        slp.plot_curvature_comb(c, ax, n=40, scale=4.0, color=color)
    slp.plot_tangents(n_num, [1.0], ax, scale=0.3, color="C0")
    slp.plot_tangents(r_num, [0.0], ax, scale=0.3, color="C1")
    ax.set_aspect("equal")
    ax.legend(loc="upper left")
    ax.set_title("n then r: G1 (k = 2), combs on opposite sides at the joint", fontsize=10)
    fig.tight_layout()

# %% slideshow={"slide_type": "subslide"}
plot_example()

# %% slideshow={"slide_type": "skip"} tags=["check"]
base, tip = slp.curvature_comb(r_num, [0.0], 4.0)
check_close(np.linalg.norm(tip - base), 4.0 * 2 * np.sqrt(5) / 25,
            "the comb tooth of r at the joint is 4·|κ_r(0)| long")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Which $r$ would be $G^2$?
#
# Keep $r(0)$ and $r'(0)$ and choose $r''(0) = \beta_1^2 n''(1) + \beta_2 n'(1)$ with
# $\beta_1 = \tfrac12$. With $\beta_2 = 0$: $r''(0) = (\tfrac12, \tfrac12)$, so
# $r_2(t) = (\tfrac14 t^2 + 2t + 1,\ \tfrac14 t^2 + t + 1)$: $G^2$, still not $C^1$.
# And if we also ask for $C^1$ and $C^2$ with quadratics, $r$ can only be $n$ continued,
# $r(t) = n(1 + t)$: a quadratic is fixed by its value and two derivatives at one point.

# %% slideshow={"slide_type": "skip"} tags=["check"]
r2 = sp.Matrix([t**2 / 4 + 2*t + 1, t**2 / 4 + t + 1])
check_equal(r2.diff(t, 2).subs(t, 0), d2n / 4, "r₂''(0) = n''(1)/4 (β₂ = 0)")
J2 = sls.junction(n, r2, t)
check((J2.C, J2.G, J2.ratio, J2.beta2) == (0, 2, 2, 0), "r₂: G2 with k = 2, β₂ = 0, not C1")
check_equal(signed_curvature(r2, 0), kn, "and the same curvature √5/50 on both sides")
r_c2 = sp.expand(n.subs(t, 1 + t))
check_equal(r_c2, sp.Matrix([t**2 + 4*t + 1, t**2 + 2*t + 1]), "n continued: r(t) = n(1 + t)")
check(sls.junction(n, r_c2, t).C == sls.junction(n, r_c2, t).max_order,
      "agrees with n in every derivative")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Edit the coefficients
#
# Each slider is one coefficient ($t^2$, $t$, constant; $x$ and $y$) of $n$ or $r$. The black
# dots are $n(1)$ and $r(0)$: drag them to move a curve's constant term. The readout
# reclassifies after every change, with the two signed curvatures at the joint. Try: make
# $r'(0) = (4, 2)$ (C1), then $r'' = n''$ and watch the readout; then break the join by
# dragging $r(0)$ away.

# %% slideshow={"slide_type": "subslide"}
editor = CoefficientExplorer(figsize=(6.0, 3.2))
editor

# %% slideshow={"slide_type": "skip"} tags=["check"]
ed = editor
check("C = 0; G = 1" in ed.readout_text and "ratio k = 2.000" in ed.readout_text,
      "the editor starts at the notes' example: C = 0, G = 1, ratio 2")
check(f"curvature n = {np.sqrt(5) / 50:.4f}; curvature r = {-2 * np.sqrt(5) / 25:.4f}"
      in ed.readout_text, "with curvatures 0.0447 and −0.1789")
with ed.restoring():
    ed.controls["r_1x"].value = 4.0
    ed.controls["r_1y"].value = 2.0
    check("C = 1; G = 1" in ed.readout_text, "setting r'(0) = (4, 2) makes it C1")
    ed.controls["r_2y"].value = 1.0
    check(ed.junction.C == ed.junction.max_order and np.allclose(ed.r_curve(0.5), (1.5**2 + 3 - 2, 1.5**2)),
          "with r'' = n'' as well, r is n continued: r(0.5) = n(1.5)")
    ed.set_curve("r", [[0.25, 0.25], [2, 1], [1, 1]])
    check("C = 0; G = 2" in ed.readout_text, "the G2 version r₂: C = 0, G = 2")
    ed.drag("ends", 1, (1.5, 1.0))
    check("C = -1; G = -1" in ed.readout_text and np.allclose(ed.coefficients["r"][-1], (1.5, 1.0)),
          "dragging r(0) away: the curves no longer meet")
    ed.set_curve("r", [[1, 0], [2, 1], [1, 1]])
    check("C = 0; G = 1" in ed.readout_text and ed.controls["r_0x"].value == 1.0,
          "back to the notes' r")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Bézier joins, derived from scratch
#
# For a cubic Bézier $P$ with points $p_0..p_3$ and $Q$ with $q_0..q_3$, the end derivatives
# follow from the Bernstein form (differentiate, set $t$):
# $P'(1) = 3(p_3 - p_2)$, $P''(1) = 6(p_3 - 2p_2 + p_1)$, $Q'(0) = 3(q_1 - q_0)$,
# $Q''(0) = 6(q_2 - 2q_1 + q_0)$. Each condition is then linear in the $q$'s: solve it for the
# next unknown point (one coordinate at a time; the conditions hold per axis).

# %% slideshow={"slide_type": "skip"}
p = sp.Matrix(sp.symbols("p0:4"))
q = sp.Matrix(sp.symbols("q0:4"))
k = sp.Symbol("k", positive=True)            # G1 ratio
beta2 = sp.Symbol("beta_2", real=True)       # any real number
T3 = sp.Matrix([[t**3, t**2, t, 1]])
P = (T3 * sls.bezier_matrix(3) * p)[0]
Q = (T3 * sls.bezier_matrix(3) * q)[0]
P1_, P2_ = P.diff(t).subs(t, 1), P.diff(t, 2).subs(t, 1)
Q0_, Q1_, Q2_ = Q.subs(t, 0), Q.diff(t).subs(t, 0), Q.diff(t, 2).subs(t, 0)

# %% slideshow={"slide_type": "fragment"}
q0 = sp.solve(sp.Eq(Q0_, P.subs(t, 1)), q[0])[0]                       # C0
q1_c1 = sp.solve(sp.Eq(Q1_, P1_).subs(q[0], q0), q[1])[0]              # C1
q1_g1 = sp.solve(sp.Eq(k * Q1_, P1_).subs(q[0], q0), q[1])[0]     # P' = k Q'
q2_c2 = sp.solve(sp.Eq(Q2_, P2_).subs({q[0]: q0, q[1]: q1_c1}), q[2])[0]
g2_eq = sp.Eq(Q2_, P2_ / k**2 + beta2 * P1_)                       # β1 = 1/k
q2_g2 = sp.solve(g2_eq.subs({q[0]: q0, q[1]: q1_g1}), q[2])[0]
{"q0": q0, "q1 (C1)": q1_c1, "q1 (G1)": q1_g1, "q2 (C2)": q2_c2}

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(sp.expand(P1_ - 3 * (p[3] - p[2])) == 0 and sp.expand(Q2_ - 6 * (q[2] - 2 * q[1] + q[0])) == 0,
      "P'(1) = 3(p₃ − p₂) and Q''(0) = 6(q₂ − 2q₁ + q₀)")
check_equal(q0, p[3], "C0: q₀ = p₃")
check_equal(q1_c1, 2 * p[3] - p[2], "C1: q₁ = 2p₃ − p₂")
check_equal(q1_g1, p[3] + (p[3] - p[2]) / k, "G1: q₁ = p₃ + (p₃ − p₂)/k")
check_equal(q2_c2, p[1] - 4 * p[2] + 4 * p[3], "C2: q₂ = p₁ − 4p₂ + 4p₃")
check(sp.diff(q2_g2, beta2) != 0 and q2_g2.subs(beta2, -1) != q2_g2.subs(beta2, 1),
      "G2: q₂ depends on β₂, and negative β₂ give other valid joins")
f = {name: sp.lambdify((p, k, beta2), expr) for name, expr in
     (("q1_g1", q1_g1), ("q2_c2", q2_c2), ("q2_g2", q2_g2))}
ok_pts = ok_junction = True
for _ in range(5):
    pa, qb = rng.normal(size=(4, 2)), rng.normal(size=(4, 2))
    kk, bb = rng.uniform(0.3, 3.0), rng.normal()
    a_, b_ = sl.Bezier(pa), sl.Bezier(qb)
    c1, g1, c2, g2 = join_c1(a_, b_), join_g1(a_, b_, kk), join_c2(a_, b_), join_g2(a_, b_, kk, bb)

    def cols(name, kv=1.0, bv=0.0):
        return np.array([f[name](pa[:, i], kv, bv) for i in (0, 1)])

    ok_pts &= (np.allclose(c1.control_points[1], 2 * pa[3] - pa[2])
               and np.allclose(g1.control_points[1], cols("q1_g1", kk))
               and np.allclose(c2.control_points[2], cols("q2_c2"))
               and np.allclose(g2.control_points[2], cols("q2_g2", kk, bb))
               and np.allclose(c2.control_points[3], qb[3]) and np.allclose(g1.control_points[2:], qb[2:]))
    jg2 = junction(a_, g2, tol=1e-7)
    ok_junction &= (junction(a_, c1).C >= 1 and junction(a_, g1).G >= 1 and junction(a_, c2).C >= 2
                    and jg2.G == 2 and np.isclose(jg2.ratio, kk) and np.isclose(jg2.beta2, bb))
check(ok_pts, "5 random cubics: the library's join builders move exactly these points")
check(ok_junction, "and junction confirms C1, G1, C2 and G2 (with the chosen k and β₂, either sign)")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Checking the notes
#
# **1. "$p_3 - p_2 = q_1 - q_3$" for $C^1$ is a typo.** The derivation gives $p_3 - p_2 = q_1 - q_0$:
# the two legs at the joint are equal vectors. The printed version ties $q_1$ to the *far* end
# $q_3$; a pair can satisfy it and still have a corner.
#
# **2. "$p_3 - p_2 = k(q_1 - q_3)$" for $G^1$**: the same typo; correct is
# $p_3 - p_2 = k\,(q_1 - q_0)$, which is $P'(1) = k\,Q'(0)$, our convention ($k > 0$).
#
# **3. "$P'' = k\,Q''$" for $G^2$ is wrong** (lesson 07): it must be
# $Q'' = \beta_1^2 P'' + \beta_2 P'$.
#
# **4. The Hermite slides** join $[P_1, P_4, R_1, R_4]$ to $[P_4, P_7, k_S R_4, R_7]$, that is
# $Q'(0) = k_S\,P'(1)$: their $k_S$ is the reciprocal of ours, $k = 1/k_S$.
#
# **5. The CAD chapter** (§2.4.2) says that for $C^1$ the last leg of the first polygon and
# the first leg of the second must "form a straight line". Collinear legs give only $G^1$;
# $C^1$ needs equal legs, $3(p_3 - p_2) = 3(q_1 - q_0)$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
P_, Q_typo = np.array([(0, 0), (1, 1), (2, 1), (3, 0)], float), np.zeros((4, 2))
Q_typo[0], Q_typo[3], Q_typo[2] = P_[3], (5, 2), (4.5, 0)
Q_typo[1] = Q_typo[3] + (P_[3] - P_[2])                  # "p3 - p2 = q1 - q3"
j_typo = junction(sl.Bezier(P_), sl.Bezier(Q_typo))
check(np.allclose(P_[3] - P_[2], Q_typo[1] - Q_typo[3]) and j_typo.C == 0 and j_typo.G == 0,
      "1: a pair with p₃ − p₂ = q₁ − q₃ (the printed C1) meets at a corner")
Q_ok = Q_typo.copy()
Q_ok[1] = Q_ok[0] + (P_[3] - P_[2])
check(junction(sl.Bezier(P_), sl.Bezier(Q_ok)).C >= 1, "with p₃ − p₂ = q₁ − q₀ it is C1")
Q_line = Q_ok.copy()
Q_line[1] = Q_line[0] + 0.5 * (P_[3] - P_[2])            # collinear legs, half as long
j_line = junction(sl.Bezier(P_), sl.Bezier(Q_line))
check(j_line.G >= 1 and j_line.C == 0,
      "5: legs on one straight line but of lengths 2 : 1 give G1, not C1")
Q_g1 = join_g1(sl.Bezier(P_), sl.Bezier(Q_ok), 2.0).control_points
check_close(P_[3] - P_[2], 2.0 * (Q_g1[1] - Q_g1[0]), "2: G1 with k = 2 is p₃ − p₂ = 2(q₁ − q₀)")
Q_prop = join_c1(sl.Bezier(P_), sl.Bezier(Q_ok)).control_points.copy()
P2n = 6 * (P_[3] - 2 * P_[2] + P_[1])
Q_prop[2] = P2n / 2 / 6 + 2 * Q_prop[1] - Q_prop[0]      # Q''(0) = P''(1) / 2
jp = junction(sl.Bezier(P_), sl.Bezier(Q_prop))
check(np.allclose(jp.derivatives_b[2], P2n / 2) and jp.C == 1 and jp.G == 1
      and not np.isclose(jp.curvature_a, jp.curvature_b),
      "3: a C1 joint with Q'' = P''/2 (proportional) has unequal curvatures: not G2")
P1h, P4h, R1h, R4h, P7h, R7h = (np.array(v, float) for v in
                                ((0, 0), (3, 1), (3, 3), (3, -1), (6, 0), (2, 2)))
seg1 = sl.Hermite(P1h, P4h, R1h, R4h)
seg2_slides = sl.Hermite(P4h, P7h, 3.0 * R4h, R7h)
check_close(hermite_join(seg1, P7h, R7h, k=1 / 3.0)(np.linspace(0, 1, 9)),
            seg2_slides(np.linspace(0, 1, 9)), "4: the slides' k_S = 3 is our k = 1/3")
check_close(junction(seg1, seg2_slides).ratio, 1 / 3.0, "junction reports the ratio 1/3")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. $P'(1) = (6, 3)$ and $Q'(0) = (2, 1)$. Which $k$, and is it $C^1$?
# <details><summary>Answer</summary>$k = 3 > 0$: $G^1$, not $C^1$. Running $Q$ three times as
# fast, $Q(3u)$, makes it $C^1$ without changing the shape.</details>
#
# 2. Cubic Bézier $P$ ends with $p_2 = (2, 1)$, $p_3 = (3, 0)$. Where must $q_0, q_1$ go for $C^1$?
# <details><summary>Answer</summary>$q_0 = p_3 = (3, 0)$ and $q_1 = 2p_3 - p_2 = (4, -1)$.</details>
#
# 3. Same $P$, $G^1$ with $k = 2$?
# <details><summary>Answer</summary>$q_1 = p_3 + (p_3 - p_2)/2 = (3.5, -0.5)$: the leg of $Q$ is
# half as long, since $P' = 2\,Q'$.</details>

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Check yourself (continued)
#
# 4. Can re-timing make the notes' example $G^2$?
# <details><summary>Answer</summary>No. $G^2$ compares curvature vectors, which re-timing does
# not change; here even the signs differ ($\sqrt5/50$ against $-2\sqrt5/25$).</details>
#
# 5. The Hermite slides use $k_S = 0.5$. What is our ratio $k$?
# <details><summary>Answer</summary>$k = 1/k_S = 2$: their next tangent is $0.5\,R_4$, so
# $P'(1) = R_4 = 2\,Q'(0)$.</details>

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/bezier_c1_join/bezier_c1_join.ipynb`: write `c1_join`, `g1_join` and `c2_join`,
# which move the first control points of the next Bézier curve (any degrees, any dimension) so
# the joint is $C^1$, $G^1$ with ratio $k$, or $C^2$.
