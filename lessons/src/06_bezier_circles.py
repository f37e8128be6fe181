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
# # 06 · Bézier circles
#
# **Objectives.** After this lesson you can
#
# 1. show exactly what a single closed, $C^1$ cubic Bézier curve must be (and correct the notes'
#    answer);
# 2. derive the handle length $k = \tfrac43(\sqrt2 - 1) \approx 0.5523$ of the four-arc circle from
#    the midpoint condition;
# 3. find the largest radial error of that circle ($\approx 2.7\times10^{-4}$ of the radius), where
#    it occurs, and the $k$ that makes the largest error as small as possible;
# 4. generalize to an arc of any angle, $k = \tfrac43\tan(\theta/4)$, and predict how the error
#    falls as the number of arcs grows;
# 5. write the *exact* circle as rational quadratic Bézier arcs.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: the UCT notes pose "make a circle from one closed cubic" as an exercise. It is a
# trick question, and SymPy answers it in three lines. Then we do what everyone actually does
# (fonts, PostScript, SVG): four cubic arcs, with the famous magic number 0.5523.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

import splinelab as sl
import splinelab.symbolic as sls
from splinelab.widgets.bezier import (
    CircleExplorer,
    arc_control_points,
    circle_error,
    midpoint_k,
    minimax_k,
)

t = sp.Symbol("t", real=True)
k = sp.Symbol("k", positive=True)
ts = np.linspace(0.0, 1.0, 2001)


def quiet(fig):
    """Static figures: no ipympl toolbar/header (they are pictures, not tools)."""
    for attr in ("toolbar_visible", "header_visible", "footer_visible", "resizable"):
        if hasattr(fig.canvas, attr):
            setattr(fig.canvas, attr, False)
    return fig


def cubic(P):
    """The cubic Bézier curve of four sympy column vectors."""
    return sum((sls.bernstein(3, i, t) * P[i] for i in range(4)), sp.zeros(2, 1))


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The notes' exercise: one closed cubic
#
# *Create a single closed cubic Bézier curve that approximates a circle.* Closed means
# $Q(1) = Q(0)$, so $P_3 = P_0$. $C^1$ at the closure means $Q'(1) = Q'(0)$:
# $3(P_3 - P_2) = 3(P_1 - P_0)$, so $P_2 = 2P_0 - P_1$: $P_0$ is the midpoint of $P_1P_2$.
# All four points lie on one line, so by the convex hull property the whole curve lies on that
# line. SymPy tells us exactly what is left:
# $$Q(t) = P_0 + 3t(1-t)(1-2t)\,(P_1 - P_0).$$

# %% slideshow={"slide_type": "fragment"}
P0, P1, P2, P3 = (sp.Matrix(sp.symbols(f"{n}x {n}y")) for n in ("P0", "P1", "P2", "P3"))
Q = cubic([P0, P1, P2, P3])
closed = {P3[0]: P0[0], P3[1]: P0[1]}
c1 = sp.solve(list((Q.diff(t).subs(t, 1) - Q.diff(t).subs(t, 0)).subs(closed)), list(P2))
assert c1 == {P2[0]: 2 * P0[0] - P1[0], P2[1]: 2 * P0[1] - P1[1]}
Qc = sp.expand(Q.subs(closed).subs(c1))
assert sp.expand(Qc - (P0 + 3 * t * (1 - t) * (1 - 2 * t) * (P1 - P0))) == sp.zeros(2, 1)
# collinear: P1 - P0 and P2 - P0 are parallel
d1, d2 = P1 - P0, (P2 - P0).subs(c1)
assert sp.expand(d1[0] * d2[1] - d1[1] * d2[0]) == 0
Qc.T

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## What it degenerates to: a segment, not a point
#
# The scalar factor $g(t) = 3t(1-t)(1-2t)$ starts at 0, rises to $\sqrt3/6$ at
# $t = \tfrac12 - \tfrac{\sqrt3}{6}$, returns to 0 at $t = \tfrac12$, falls to $-\sqrt3/6$ and
# comes back. So the curve runs from $P_0$ out towards $P_1$, back through $P_0$, out the other
# way and back: a **line segment** of length $|P_1 - P_0|/\sqrt3$ centred at $P_0$, traced twice.
#
# **Correction to the notes:** their answer (d) says "this is a point, not a circle". It is a
# point only in the special case $P_1 = P_0$; in general it is that segment. The conclusion
# stands (no circle), and it survives weakening $C^1$ to $G^1$ ($P_1 - P_0 = \lambda(P_3 - P_2)$
# with $\lambda > 0$ still makes the four points collinear).

# %% slideshow={"slide_type": "fragment"}
g = 3 * t * (1 - t) * (1 - 2 * t)
crit = sp.solve(sp.diff(g, t), t)
assert set(crit) == {sp.Rational(1, 2) - sp.sqrt(3) / 6, sp.Rational(1, 2) + sp.sqrt(3) / 6}
assert {sp.simplify(g.subs(t, c)) for c in crit} == {sp.sqrt(3) / 6, -sp.sqrt(3) / 6}
assert sp.solve(g, t) == [0, sp.Rational(1, 2), 1]
lam = sp.Symbol("lambda", positive=True)
g1 = sp.solve(list((P1 - P0 - lam * (P0 - P2))), list(P2))       # G1 closure, P3 = P0
d2g = (P2 - P0).subs(g1)
assert sp.simplify(d1[0] * d2g[1] - d1[1] * d2g[0]) == 0          # still collinear
# numeric mirror
p0, p1 = np.array([1.0, 2.0]), np.array([3.0, 3.0])
bz = sl.Bezier([p0, p1, 2 * p0 - p1, p0])
q = bz(ts)
assert np.allclose(bz(0.0), bz(1.0)) and np.allclose(bz.derivative()(0.0), bz.derivative()(1.0))
assert np.allclose(np.cross(q - p0, p1 - p0), 0)                                  # on a line
proj = (q - p0) @ (p1 - p0) / np.linalg.norm(p1 - p0)
assert np.isclose(proj.max() - proj.min(), np.linalg.norm(p1 - p0) / np.sqrt(3), rtol=1e-6)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Four arcs: the midpoint condition
#
# Split the circle into four quarters. For the quarter from $(1, 0)$ to $(0, 1)$ the ends are on
# the circle and the handles follow the tangents there, with a length $k$ (radius 1):
# $$P_0 = (1, 0),\ P_1 = (1, k),\ P_2 = (k, 1),\ P_3 = (0, 1).$$
# The arcs meet with $C^1$ continuity whatever $k$ is (by symmetry). Choose $k$ so that the
# midpoint of the arc lies on the circle: $Q(\tfrac12) = \tfrac18(P_0 + 3P_1 + 3P_2 + P_3)$ must be
# $(\tfrac{\sqrt2}{2}, \tfrac{\sqrt2}{2})$.

# %% slideshow={"slide_type": "fragment"}
Pq = [sp.Matrix([1, 0]), sp.Matrix([1, k]), sp.Matrix([k, 1]), sp.Matrix([0, 1])]
Qq = cubic(Pq)
mid = sp.simplify(Qq.subs(t, sp.Rational(1, 2)))
assert sp.expand(mid[0] - (4 + 3 * k) / 8) == 0 and sp.expand(mid[0] - mid[1]) == 0
k_mid = sp.solve(sp.Eq(mid[0], sp.sqrt(2) / 2), k)[0]
assert sp.simplify(k_mid - 4 * (sp.sqrt(2) - 1) / 3) == 0
assert abs(float(k_mid) - 0.5522847498) < 1e-10
# the end tangents point along the circle's tangents at (1, 0) and (0, 1)
assert Qq.diff(t).subs(t, 0) == sp.Matrix([0, 3 * k]) and Qq.diff(t).subs(t, 1) == sp.Matrix([-3 * k, 0])
# numeric mirror: the explorer's model
assert np.isclose(midpoint_k(np.pi / 2), float(k_mid), rtol=1e-15)
assert np.allclose(arc_control_points(np.pi / 2, float(k_mid)), np.array(
    [[float(c) for c in p.subs(k, k_mid)] for p in Pq]))
k_mid

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## How far off is it, and where?
#
# The radial error is $e(t) = |Q(t)| - 1$. Its extremes are where $\frac{d}{dt}|Q(t)|^2 = 0$.
# SymPy factors that derivative: besides the ends and the midpoint, the roots are
# $t = \tfrac12 \pm \tfrac{\sqrt3}{6} \approx 0.211,\ 0.789$ (with the midpoint $k$). There the curve
# is *outside* the circle by about $2.7 \times 10^{-4}$ of the radius, at about $19.4°$ and
# $70.6°$; it never goes inside.

# %% slideshow={"slide_type": "fragment"}
r2 = sp.expand(Qq.dot(Qq))
dr2 = sp.factor(sp.diff(r2, t).subs(k, k_mid))
roots = set(sp.solve(dr2, t))
t_star = sp.Rational(1, 2) - sp.sqrt(3) / 6
assert roots == {0, 1, sp.Rational(1, 2), t_star, 1 - t_star}
e_max = sp.sqrt(r2.subs({k: k_mid, t: t_star})) - 1
q_star = Qq.subs({k: k_mid, t: t_star})
angle_star = float(sp.atan2(q_star[1], q_star[0])) * 180 / np.pi
assert 2.72e-4 < float(e_max) < 2.73e-4
assert abs(angle_star - 19.4) < 0.1
# numeric mirror: dense sampling finds the same maximum at the same place
arc = sl.Bezier(arc_control_points(np.pi / 2, float(k_mid)))
err = np.linalg.norm(arc(ts), axis=1) - 1
assert np.isclose(err.max(), float(e_max), rtol=1e-6) and err.min() > -1e-15
assert min(abs(ts[np.argmax(err)] - float(t_star)), abs(ts[np.argmax(err)] - 1 + float(t_star))) < 1e-3
f"largest error {float(e_max):.4e} at t = {float(t_star):.4f} ({angle_star:.2f} degrees)"

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The best $k$: equal errors out and in
#
# The midpoint $k$ keeps the curve outside the circle everywhere. A slightly smaller $k$ pulls
# the whole arc in: the humps shrink and the midpoint dips inside. The largest error is smallest
# when they balance (*equioscillation*): the outward error at the interior extreme equals the inward
# error at $t = \tfrac12$. Two unknowns ($t$, $k$), two equations: solved numerically by SymPy.
# The result, $k \approx 0.551915$, lowers the largest error from $2.7\times10^{-4}$ to about
# $1.96 \times 10^{-4}$, at the price of the midpoint no longer being on the circle.

# %% slideshow={"slide_type": "fragment"}
r = sp.sqrt(r2)
eqs = [sp.diff(r2, t), (r - 1) + (r.subs(t, sp.Rational(1, 2)) - 1)]
t_opt, k_opt = sp.nsolve(eqs, (t, k), (0.21, 0.5519), prec=30)
k_opt = float(k_opt)
assert abs(k_opt - 0.5519150244935) < 1e-10
assert abs(k_opt - minimax_k(np.pi / 2)) < 1e-9            # the explorer's bisection agrees
err_opt = np.linalg.norm(sl.Bezier(arc_control_points(np.pi / 2, k_opt))(ts), axis=1) - 1
assert np.isclose(err_opt.max(), -err_opt.min(), rtol=1e-4)
assert 1.95e-4 < np.abs(err_opt).max() < 1.97e-4 < err.max()
for dk in (-1e-4, 1e-4):                                     # any other k is worse
    other = np.linalg.norm(sl.Bezier(arc_control_points(np.pi / 2, k_opt + dk))(ts), axis=1) - 1
    assert np.abs(other).max() > np.abs(err_opt).max()
f"k = {k_opt:.10f}, largest error {np.abs(err_opt).max():.4e}"

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Any angle: $k = \tfrac43\tan(\theta/4)$
#
# Take the arc of angle $\theta$ symmetric about the $x$ axis: $P_0 = (\cos\frac\theta2,
# -\sin\frac\theta2)$, $P_1 = P_0 + k(\sin\frac\theta2, \cos\frac\theta2)$, and $P_2, P_3$ mirrored.
# By symmetry $Q(\tfrac12)$ is on the axis, $Q_x(\tfrac12) = \tfrac14(P_{0x} + 3P_{1x})$, and
# setting it to 1 gives $k = \frac{4(1 - \cos(\theta/2))}{3\sin(\theta/2)}$, which the half-angle
# identity turns into $\tfrac43\tan(\theta/4)$. For $\theta = \pi/2$: $\tfrac43\tan(\pi/8) =
# \tfrac43(\sqrt2 - 1)$, as before.

# %% slideshow={"slide_type": "fragment"}
th = sp.Symbol("theta", positive=True)
c, s_ = sp.cos(th / 2), sp.sin(th / 2)
A0 = sp.Matrix([c, -s_])
A1 = A0 + k * sp.Matrix([s_, c])
A2, A3 = sp.Matrix([A1[0], -A1[1]]), sp.Matrix([c, s_])
Qa = cubic([A0, A1, A2, A3])
assert sp.simplify(Qa.subs(t, sp.Rational(1, 2))[1]) == 0
k_theta = sp.solve(sp.Eq(Qa.subs(t, sp.Rational(1, 2))[0], 1), k)[0]
assert sp.simplify(k_theta - 4 * (1 - c) / (3 * s_)) == 0
for val in (sp.pi / 2, sp.pi / 3, 2 * sp.pi / 5, sp.pi / 7):
    assert abs(float(k_theta.subs(th, val) - sp.Rational(4, 3) * sp.tan(val / 4))) < 1e-14
assert sp.simplify((sp.Rational(4, 3) * sp.tan(th / 4)).subs(th, sp.pi / 2) - k_mid) == 0
for n in range(2, 13):
    assert np.isclose(midpoint_k(2 * np.pi / n), float(k_theta.subs(th, 2 * sp.pi / n)))

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## More arcs, much smaller error
#
# With $n$ arcs, $\theta = 2\pi/n$. The error falls like $\theta^6$: doubling the number of arcs
# divides it by about $2^6 = 64$. (A cubic matches the circle's position, tangent and, by
# symmetry, enough further terms at the ends and the midpoint that the first mismatch is of
# order six.) Eight arcs are already at $4\times10^{-6}$ ($3\times10^{-6}$ with the best $k$);
# that is why fonts and vector formats are happy with cubics.

# %% slideshow={"slide_type": "fragment"}
ns = np.arange(2, 13)
errs = np.array([np.abs(circle_error(int(n), midpoint_k(2 * np.pi / n), 2001)[1]).max()
                 for n in ns])
assert np.isclose(errs[ns == 4][0], float(e_max), rtol=1e-6)
assert np.all(np.diff(errs) < 0)
slope = np.polyfit(np.log(ns[3:]), np.log(errs[3:]), 1)[0]
assert -6.3 < slope < -5.7, slope
assert 55 < errs[ns == 4][0] / errs[ns == 8][0] < 70
best = np.array([np.abs(circle_error(int(n), minimax_k(2 * np.pi / n), 2001)[1]).max()
                 for n in ns])
assert np.all(best < errs)
fig, ax = plt.subplots(figsize=(6, 3))
quiet(fig)
ax.loglog(ns, errs, "o-", label="midpoint k")
ax.loglog(ns, best, "s--", label="minimax k")
ax.loglog(ns, errs[2] * (ns / 4.0) ** -6, "k:", label="slope -6")
ax.set_xlabel("number of arcs n")
ax.set_ylabel("largest radial error")
ax.legend(fontsize="small")
list(zip(ns.tolist(), [f"{x:.1e}" for x in errs]))

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Drag it: arcs, $k$ and the error curve
#
# Left: the circle (thick grey) and the $n$ cubic arcs with their control polygons; the red
# handle is $P_1$ of the first arc: drag it up or down to change $k$. Right: the radial error
# $|Q| - 1$ around the whole circle, with the worst point marked. The dropdown picks $k$ by the
# midpoint rule, the minimax rule, or by hand.

# %% slideshow={"slide_type": "-"}
explorer = CircleExplorer(n_arcs=4, rule="midpoint")
explorer

# %% [markdown] slideshow={"slide_type": "notes"}
# Demo: with the midpoint rule the error curve touches zero at every arc end and midpoint and
# never goes below: always outside. Switch to minimax: the curve shifts down until the humps and
# dips are equal. Drag the handle: too long and the arcs bulge, too short and they flatten. Then
# raise the arc count: the scale of the right panel collapses.

# %% slideshow={"slide_type": "fragment"}
ex = explorer
assert np.isclose(ex.k, float(k_mid)) and np.isclose(ex.max_error, float(e_max), rtol=1e-4)
assert "arcs = 4; k = 0.552285" in ex.readout_text
ex.controls["rule"].value = "minimax"
assert np.isclose(ex.k, k_opt, atol=1e-9) and ex.max_error < float(e_max)
ex.controls["arcs"].value = 8
assert np.isclose(ex.k, minimax_k(np.pi / 4), rtol=1e-12) and ex.max_error < 3.1e-6
ex.controls["rule"].value = "midpoint"
assert np.isclose(ex.k, 4 / 3 * np.tan(np.pi / 16))
ex.drag("handle", 0, (1.0, 0.3))
assert ex.controls["rule"].value == "manual" and np.isclose(ex.k, 0.3)
assert "k = 0.300000" in ex.readout_text
ex.controls["arcs"].value = 4
ex.controls["rule"].value = "midpoint"
assert np.isclose(ex.k, float(k_mid))
assert set(ex.pixel_positions()) == {"P1"}

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The exact circle: rational quadratic arcs
#
# No polynomial curve is a circle (lesson 13), but a **rational** one is. A quarter circle is the
# rational quadratic with points $(1,0), (1,1), (0,1)$ and weights $1, \tfrac{\sqrt2}{2}, 1$; in
# general, an arc of angle $\theta$ has the middle weight $\cos(\theta/2)$ and its middle point
# where the end tangents meet. SymPy shows $x^2 + y^2 = 1$ identically; `NURBS.circle` strings
# four such arcs together.

# %% slideshow={"slide_type": "fragment"}
w = sp.sqrt(2) / 2
B2 = [sls.bernstein(2, i, t) for i in range(3)]
pts_q = [sp.Matrix([1, 0]), sp.Matrix([1, 1]), sp.Matrix([0, 1])]
weights = [1, w, 1]
num = sum((B2[i] * weights[i] * pts_q[i] for i in range(3)), sp.zeros(2, 1))
den = sum(B2[i] * weights[i] for i in range(3))
assert sp.simplify(num.dot(num) - den**2) == 0                     # x^2 + y^2 = 1 exactly
wt = sp.Symbol("w", positive=True)                                  # ... and only for this w
num_w = sum((B2[i] * [1, wt, 1][i] * pts_q[i] for i in range(3)), sp.zeros(2, 1))
den_w = sum(B2[i] * [1, wt, 1][i] for i in range(3))
assert sp.solve(sp.expand(num_w.dot(num_w) - den_w**2).subs(t, sp.Rational(1, 2)), wt) == [w]
quarter = sl.RationalBezier([(1, 0), (1, 1), (0, 1)], [1, np.sqrt(2) / 2, 1])
assert np.abs(np.linalg.norm(quarter(ts), axis=1) - 1).max() < 1e-15
circ = sl.NURBS.circle((0.0, 0.0), 1.0)
tt = np.linspace(*circ.domain, 4001)
assert np.abs(np.linalg.norm(circ(tt), axis=1) - 1).max() < 1e-15
assert np.allclose(circ.weights, [1, float(w)] * 4 + [1])

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. A closed cubic Bézier curve has $P_3 = P_0$ but $P_2 \ne 2P_0 - P_1$. Can it look like a
# circle?
# <details><summary>Answer</summary>It can be a closed loop (a teardrop), but it has a corner or
# kink at $P_0$ unless the end tangents are parallel and equally directed, and then the four points
# are collinear. No single cubic gives a smooth closed loop, let alone a circle.</details>
#
# 2. Where is the four-arc circle furthest from the true circle, and is it inside or outside?
# <details><summary>Answer</summary>At $t = \tfrac12 \pm \tfrac{\sqrt3}{6}$ of each arc (about
# $19.4°$ and $70.6°$ into each quarter), outside, by about $2.7\times10^{-4}$ of the radius.</details>
#
# 3. What is $k$ for six arcs?
# <details><summary>Answer</summary>$\theta = 60°$, $k = \tfrac43\tan 15° = \tfrac43(2 -
# \sqrt3) \approx 0.357$.</details>
#
# 4. You double the number of arcs. By what factor does the largest error shrink?
# <details><summary>Answer</summary>About $2^6 = 64$.</details>
#
# 5. Which weight makes the rational quadratic with points $(1,0), (1,1), (0,1)$ a quarter circle?
# <details><summary>Answer</summary>$\cos 45° = \sqrt2/2$ on the middle point, 1 on the ends.</details>

# %% [markdown] slideshow={"slide_type": "fragment"}
# ## Exercise
#
# The graded exercise **`circle_constant`** (in `exercises/source/circle_constant/`) asks you to
# derive $k$ with SymPy from the midpoint condition, for the quarter circle and for any angle, and
# to compute the largest radial error.
