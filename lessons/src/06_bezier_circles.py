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
# The UCT notes pose "Create a single closed cubic Bézier curve that approximates a circle" as
# an exercise. It is a trick
# question, and SymPy answers it in three lines. Then we do what everyone actually does (fonts,
# PostScript, SVG): four cubic arcs, with the famous magic number 0.5523.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from matplotlib.ticker import NullFormatter, ScalarFormatter

import splinelab as sl
import splinelab.symbolic as sls
from splinelab.lesson import check, check_close, check_equal
from splinelab.circle_approx import arc_control_points, circle_error, midpoint_k, minimax_k
from splinelab.widgets.bezier import CircleExplorer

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


def radial_error(ctrl):
    """|Q(t)| − 1 of the cubic Bézier arc with control points ctrl, at the samples ts."""
    return np.linalg.norm(sl.Bezier(ctrl)(ts), axis=1) - 1


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The notes' exercise: one closed cubic
#
# *Create a single closed cubic Bézier curve that approximates a circle.* Closed means
# $Q(1) = Q(0)$, so $P_3 = P_0$. $C^1$ at the closure means $Q'(1) = Q'(0)$:
# $3(P_3 - P_2) = 3(P_1 - P_0)$, so $P_2 = 2P_0 - P_1$: $P_0$ is the midpoint of $P_1P_2$.
# All four points lie on one line, so by the convex hull property the whole curve lies on that
# line. SymPy tells us exactly what is left:

# %% slideshow={"slide_type": "fragment"}
P0, P1, P2, P3 = (sp.Matrix(sp.symbols(f"P{j}x P{j}y")) for j in range(4))
Q = cubic([P0, P1, P2, P3])
closed = {P3[0]: P0[0], P3[1]: P0[1]}
ends_c1 = Q.diff(t).subs(t, 1) - Q.diff(t).subs(t, 0)
c1 = sp.solve(list(ends_c1.subs(closed)), list(P2))
Qc = sp.expand(Q.subs(closed).subs(c1))
g_t = sp.factor(3 * t * (1 - t) * (1 - 2 * t))
sp.Eq(sp.Symbol("Q(t)"), P0 + g_t * (P1 - P0))

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(c1, {P2[0]: 2 * P0[0] - P1[0], P2[1]: 2 * P0[1] - P1[1]},
            "closed and C1 forces P₂ = 2P₀ − P₁")
check_equal(Qc, sp.expand(P0 + 3 * t * (1 - t) * (1 - 2 * t) * (P1 - P0)),
            "what is left is Q(t) = P₀ + 3t(1−t)(1−2t)(P₁ − P₀)")
d1, d2 = P1 - P0, (P2 - P0).subs(c1)
check_equal(d1[0] * d2[1] - d1[1] * d2[0], 0, "P₁ − P₀ and P₂ − P₀ are parallel: four collinear points")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## What it degenerates to: a segment, not a point
#
# The factor $g(t) = 3t(1-t)(1-2t)$ starts at 0, rises to $\sqrt3/6$ at
# $t = \tfrac12 - \tfrac{\sqrt3}{6}$, returns to 0 at $t = \tfrac12$, falls to $-\sqrt3/6$ and
# comes back. So the curve runs from $P_0$ towards $P_1$, back through $P_0$, out the other way
# and back: a **segment** of length $|P_1 - P_0|/\sqrt3$ centred at $P_0$, traced twice.
#
# **Correction to the notes:** their answer (d) says "This is a point not a circle". It is a
# point only when $P_1 = P_0$; in general it is that segment. The conclusion stands (no
# circle), and it survives weakening $C^1$ to $G^1$ ($P_1 - P_0 = \lambda(P_3 - P_2)$,
# $\lambda > 0$, still makes the four points collinear).

# %% slideshow={"slide_type": "skip"} tags=["check"]
g = 3 * t * (1 - t) * (1 - 2 * t)
crit = sp.solve(sp.diff(g, t), t)
check_equal(set(crit), {sp.Rational(1, 2) - sp.sqrt(3) / 6, sp.Rational(1, 2) + sp.sqrt(3) / 6},
            "g has its extremes at t = ½ ∓ √3/6")
check_equal({sp.simplify(g.subs(t, c)) for c in crit}, {sp.sqrt(3) / 6, -sp.sqrt(3) / 6},
            "with values ±√3/6")
check_equal(sp.solve(g, t), [0, sp.Rational(1, 2), 1], "and returns to P₀ at t = 0, ½, 1")
lam = sp.Symbol("lambda", positive=True)
g1 = sp.solve(list((P1 - P0 - lam * (P0 - P2))), list(P2))       # G1 closure, P3 = P0
d2g = (P2 - P0).subs(g1)
check_equal(sp.simplify(d1[0] * d2g[1] - d1[1] * d2g[0]), 0, "a G1 closure is collinear too")
p0, p1 = np.array([1.0, 2.0]), np.array([3.0, 3.0])
bz = sl.Bezier([p0, p1, 2 * p0 - p1, p0])
q = bz(ts)
check(np.allclose(bz(0.0), bz(1.0)) and np.allclose(bz.derivative()(0.0), bz.derivative()(1.0)),
      "numerically: the closed cubic with P₂ = 2P₀ − P₁ is C1 at the closure")
u_ = p1 - p0
check_close((q - p0)[:, 0] * u_[1] - (q - p0)[:, 1] * u_[0], np.zeros(len(ts)),
            "it lies on the line through P₀ and P₁", atol=1e-12)
proj = (q - p0) @ u_ / np.linalg.norm(u_)
check_close(proj.max() - proj.min(), np.linalg.norm(u_) / np.sqrt(3),
            "and covers a segment of length |P₁ − P₀|/√3 (not a point)", rtol=1e-6)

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
Pq = [sp.Matrix(p) for p in ([1, 0], [1, k], [k, 1], [0, 1])]
Qq = cubic(Pq)
mid = sp.simplify(Qq.subs(t, sp.Rational(1, 2)))
k_mid = sp.solve(sp.Eq(mid[0], sp.sqrt(2) / 2), k)[0]
k_mid, float(k_mid)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(sp.expand(mid[0] - (4 + 3 * k) / 8) == 0 and sp.expand(mid[0] - mid[1]) == 0,
      "Q(½) = ((4 + 3k)/8, (4 + 3k)/8)")
check_equal(k_mid, 4 * (sp.sqrt(2) - 1) / 3, "k = 4(√2 − 1)/3")
check_close(float(k_mid), 0.5522847498, "≈ 0.5522847498", atol=1e-10)
check(Qq.diff(t).subs(t, 0) == sp.Matrix([0, 3 * k]) and Qq.diff(t).subs(t, 1) == sp.Matrix([-3 * k, 0]),
      "the end tangents follow the circle's tangents at (1, 0) and (0, 1)")
check_close(midpoint_k(np.pi / 2), float(k_mid), "the explorer's midpoint_k agrees", rtol=1e-15)
check_close(arc_control_points(np.pi / 2, float(k_mid)),
            np.array([[float(c) for c in p.subs(k, k_mid)] for p in Pq]),
            "and so do its arc control points")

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
roots = set(sp.solve(sp.factor(sp.diff(r2, t).subs(k, k_mid)), t))
t_star = sp.Rational(1, 2) - sp.sqrt(3) / 6
e_max = sp.sqrt(r2.subs({k: k_mid, t: t_star})) - 1
q_star = Qq.subs({k: k_mid, t: t_star})
angle_star = float(sp.atan2(q_star[1], q_star[0])) * 180 / np.pi
print(f"largest error {float(e_max):.4e} at t = {float(t_star):.4f}, "
      f"{angle_star:.2f}°")

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(roots, {0, 1, sp.Rational(1, 2), t_star, 1 - t_star},
            "d|Q|²/dt vanishes at t = 0, ½, 1 and ½ ± √3/6")
check(2.72e-4 < float(e_max) < 2.73e-4, "the largest radial error is 2.72…×10⁻⁴")
check(abs(angle_star - 19.4) < 0.1, "at about 19.4° into the quarter")
err = radial_error(arc_control_points(np.pi / 2, float(k_mid)))
check(np.isclose(err.max(), float(e_max), rtol=1e-6) and err.min() > -1e-15,
      "dense sampling finds the same maximum, and the arc never dips inside")
check(min(abs(ts[np.argmax(err)] - float(t_star)), abs(ts[np.argmax(err)] - 1 + float(t_star))) < 1e-3,
      "at the same parameter")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The best $k$: equal errors out and in
#
# The midpoint $k$ keeps the curve outside the circle everywhere. A slightly smaller $k$ pulls
# the whole arc in: the humps shrink and the midpoint dips inside. The largest error is smallest
# when they balance (*equioscillation*): the outward error at the interior extreme equals the
# inward error at $t = \tfrac12$. Two unknowns ($t$, $k$), two equations: SymPy solves them
# numerically. $k \approx 0.551915$ lowers the largest error from $2.7\times10^{-4}$ to about
# $1.96 \times 10^{-4}$; the midpoint is then no longer on the circle.

# %% slideshow={"slide_type": "fragment"}
r = sp.sqrt(r2)
eqs = [sp.diff(r2, t), (r - 1) + (r.subs(t, sp.Rational(1, 2)) - 1)]
t_opt, k_opt = sp.nsolve(eqs, (t, k), (0.21, 0.5519), prec=30)
k_opt = float(k_opt)
err_opt = radial_error(arc_control_points(np.pi / 2, k_opt))
print(f"k = {k_opt:.10f}, largest error {np.abs(err_opt).max():.4e}")

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_close(k_opt, 0.5519150244935, "the minimax k is 0.5519150245", atol=1e-10)
check_close(k_opt, minimax_k(np.pi / 2), "the explorer's bisection finds the same k", atol=1e-9)
check_close(err_opt.max(), -err_opt.min(), "the errors out and in are equal", rtol=1e-4)
check(1.95e-4 < np.abs(err_opt).max() < 1.97e-4 < err.max(),
      "largest error 1.96×10⁻⁴, below the midpoint rule's 2.72×10⁻⁴")
check(all(np.abs(radial_error(arc_control_points(np.pi / 2, k_opt + dk))).max()
          > np.abs(err_opt).max() for dk in (-1e-4, 1e-4)), "k ± 10⁻⁴ is worse on both sides")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Any angle: $k = \tfrac43\tan(\theta/4)$
#
# Take the arc of angle $\theta$ symmetric about the $x$ axis: $P_0 = (\cos\frac\theta2,
# -\sin\frac\theta2)$, $P_1 = P_0 + k(\sin\frac\theta2, \cos\frac\theta2)$, and $P_2, P_3$ mirrored.
# By symmetry $Q(\tfrac12)$ is on the axis, $Q_x(\tfrac12) = \tfrac14(P_{0x} + 3P_{1x})$, and
# setting it to 1 gives $k = \frac{4(1 - \cos(\theta/2))}{3\sin(\theta/2)}$, which the half-angle
# identity turns into $\tfrac43\tan(\theta/4)$. For $\theta = \pi/2$: $\tfrac43\tan(\pi/8) =
# \tfrac43(\sqrt2 - 1)$, as before.

# %% slideshow={"slide_type": "skip"} tags=["check"]
th = sp.Symbol("theta", positive=True)
c, s_ = sp.cos(th / 2), sp.sin(th / 2)
A0 = sp.Matrix([c, -s_])
A1 = A0 + k * sp.Matrix([s_, c])
Qa = cubic([A0, A1, sp.Matrix([A1[0], -A1[1]]), sp.Matrix([c, s_])])
check_equal(sp.simplify(Qa.subs(t, sp.Rational(1, 2))[1]), 0, "Q(½) lies on the axis")
k_theta = sp.solve(sp.Eq(Qa.subs(t, sp.Rational(1, 2))[0], 1), k)[0]
check_equal(k_theta, 4 * (1 - c) / (3 * s_), "k = 4(1 − cos θ/2) / (3 sin θ/2)")
check(all(abs(float(k_theta.subs(th, v) - sp.Rational(4, 3) * sp.tan(v / 4))) < 1e-14
          for v in (sp.pi / 2, sp.pi / 3, 2 * sp.pi / 5, sp.pi / 7)), "= (4/3) tan(θ/4) at four angles")
check_equal((sp.Rational(4, 3) * sp.tan(th / 4)).subs(th, sp.pi / 2), k_mid,
            "at θ = π/2 it is the quarter-circle k")
check(all(np.isclose(midpoint_k(2 * np.pi / n), float(k_theta.subs(th, 2 * sp.pi / n)))
          for n in range(2, 13)), "the explorer's midpoint_k agrees for 2 … 12 arcs")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## More arcs, much smaller error
#
# With $n$ arcs, $\theta = 2\pi/n$. The error falls like $\theta^6$: doubling the number of arcs
# divides it by about $2^6 = 64$. (A cubic matches the circle's position, tangent and, by
# symmetry, enough further terms at the ends and the midpoint that the first mismatch is of
# order six.) Eight arcs are already at $4\times10^{-6}$ ($3\times10^{-6}$ with the best $k$).

# %% slideshow={"slide_type": "skip"}
ns = np.arange(2, 13)
errs = np.array([np.abs(circle_error(int(n), midpoint_k(2 * np.pi / n), 2001)[1]).max()
                 for n in ns])
best = np.array([np.abs(circle_error(int(n), minimax_k(2 * np.pi / n), 2001)[1]).max()
                 for n in ns])


def plot_error_vs_arcs():
    fig, ax = plt.subplots(figsize=(6, 2.6))
    quiet(fig)
    ax.loglog(ns, errs, "o-", label="midpoint k")
    ax.loglog(ns, best, "s--", label="minimax k")
    ax.loglog(ns, errs[2] * (ns / 4.0) ** -6, "k:", label="slope −6")
    ax.set_xticks([2, 3, 4, 6, 8, 12])
    ax.xaxis.set_major_formatter(ScalarFormatter())     # plain 2, 3, 4 … (not 2×10⁰)
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("number of arcs n")
    ax.set_ylabel("largest radial error")
    ax.legend(fontsize="small")
    fig.tight_layout()
    return ax

# %% slideshow={"slide_type": "fragment"}
ax_err = plot_error_vs_arcs()

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_close(errs[ns == 4][0], float(e_max), "four arcs: the error found above", rtol=1e-5)
check(np.all(np.diff(errs) < 0), "more arcs, smaller error")
slope = np.polyfit(np.log(ns[3:]), np.log(errs[3:]), 1)[0]
check(-6.3 < slope < -5.7, f"the error falls like n⁻⁶ (fitted exponent {slope:.2f})")
check(55 < errs[ns == 4][0] / errs[ns == 8][0] < 70, "doubling 4 → 8 arcs divides it by about 64")
check(np.all(best < errs), f"the minimax k beats the midpoint k for each of the {ns.size} arc "
      f"counts n = {ns[0]} … {ns[-1]}")
fmt = ax_err.xaxis.get_major_formatter()
check_equal([fmt(v) for v in ax_err.get_xticks()], ["2", "3", "4", "6", "8", "12"],
            "the n axis is labelled 2, 3, 4, 6, 8, 12 (plain numbers)")
check(isinstance(ax_err.xaxis.get_minor_formatter(), NullFormatter), "with no minor labels")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Drag it: arcs, $k$ and the error curve
#
# Left: the circle (thick grey) and the $n$ cubic arcs with their control polygons; the red
# handle is $P_1$ of the first arc: drag it up or down to change $k$. Right: the radial error
# $|Q| - 1$ around the whole circle, with the worst point marked. The dropdown picks $k$ by the
# midpoint rule, the minimax rule, or by hand.

# %% slideshow={"slide_type": "subslide"}
explorer = CircleExplorer(n_arcs=4, rule="midpoint", figsize=(7.0, 3.2))
explorer

# %% [markdown] slideshow={"slide_type": "notes"}
# Demo: with the midpoint rule the error curve touches zero at every arc end and midpoint and
# never goes below: always outside. Switch to minimax: the curve shifts down until the humps and
# dips are equal. Drag the handle: too long and the arcs bulge, too short and they flatten. Then
# raise the arc count: the scale of the right panel collapses.

# %% slideshow={"slide_type": "skip"} tags=["check"]
ex = explorer
check(np.isclose(ex.k, float(k_mid)) and np.isclose(ex.max_error, float(e_max), rtol=1e-4),
      "four arcs, midpoint rule: k = 0.5523, largest error 2.72×10⁻⁴")
check("arcs = 4; k = 0.552285" in ex.readout_text, "the readout shows arcs = 4; k = 0.552285")
with ex.restoring():
    ex.controls["rule"].value = "minimax"
    check(np.isclose(ex.k, k_opt, atol=1e-9) and ex.max_error < float(e_max),
          "switching to minimax gives k = 0.551915 and a smaller error")
    ex.controls["arcs"].value = 8
    check(np.isclose(ex.k, minimax_k(np.pi / 4), rtol=1e-12) and ex.max_error < 3.1e-6,
          "eight arcs, minimax: error below 3.1×10⁻⁶")
    ex.controls["rule"].value = "midpoint"
    check_close(ex.k, 4 / 3 * np.tan(np.pi / 16), "eight arcs, midpoint: k = (4/3) tan(π/16)")
    ex.drag("handle", 0, (1.0, 0.3))
    check(ex.controls["rule"].value == "manual" and np.isclose(ex.k, 0.3) and "k = 0.300000" in ex.readout_text,
          "dragging the handle to height 0.3 switches to manual, k = 0.3")
check(np.isclose(ex.k, float(k_mid)) and set(ex.pixel_positions()) == {"P1"},
      "back to four arcs and the midpoint k; the handle is on screen")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The exact circle: rational quadratic arcs
#
# No polynomial curve is a circle (lesson 13), but a **rational** one is. A quarter circle is the
# rational quadratic with points $(1,0), (1,1), (0,1)$ and weights $1, \tfrac{\sqrt2}{2}, 1$; in
# general, an arc of angle $\theta$ has the middle weight $\cos(\theta/2)$ and its middle point
# where the end tangents meet. SymPy shows $x^2 + y^2 = 1$ identically; `NURBS.circle` strings
# four such arcs together.

# %% slideshow={"slide_type": "fragment"}
quarter = sl.RationalBezier([(1, 0), (1, 1), (0, 1)], [1, np.sqrt(2) / 2, 1])
circ = sl.NURBS.circle((0.0, 0.0), 1.0)
tt = np.linspace(*circ.domain, 4001)
radial = np.abs(np.linalg.norm(circ(tt), axis=1) - 1)
print("largest | |Q| − 1 |:", radial.max())

# %% slideshow={"slide_type": "skip"} tags=["check"]
w = sp.sqrt(2) / 2
B2 = [sls.bernstein(2, i, t) for i in range(3)]
pts_q = [sp.Matrix([1, 0]), sp.Matrix([1, 1]), sp.Matrix([0, 1])]


def rational_quarter(weights):
    num = sum((B2[i] * weights[i] * pts_q[i] for i in range(3)), sp.zeros(2, 1))
    return num, sum(B2[i] * weights[i] for i in range(3))


num, den = rational_quarter([1, w, 1])
check_equal(num.dot(num) - den**2, 0, "with middle weight √2/2: x² + y² = 1 identically")
wt = sp.Symbol("w", positive=True)
num_w, den_w = rational_quarter([1, wt, 1])
check_equal(sp.solve(sp.expand(num_w.dot(num_w) - den_w**2).subs(t, sp.Rational(1, 2)), wt), [w],
            "and √2/2 is the only positive weight that puts the midpoint on the circle")
check(np.abs(np.linalg.norm(quarter(ts), axis=1) - 1).max() < 1e-15,
      "numerically the rational quarter is on the circle to 10⁻¹⁵")
check(np.abs(np.linalg.norm(circ(tt), axis=1) - 1).max() < 1e-15, "so is NURBS.circle")
check_close(circ.weights, [1, float(w)] * 4 + [1], "its weights are 1, √2/2, 1, … , 1")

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

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Check yourself (continued)
#
# 4. You double the number of arcs. By what factor does the largest error shrink?
# <details><summary>Answer</summary>About $2^6 = 64$.</details>
#
# 5. Which weight makes the rational quadratic with points $(1,0), (1,1), (0,1)$ a quarter circle?
# <details><summary>Answer</summary>$\cos 45° = \sqrt2/2$ on the middle point, 1 on the ends.</details>

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/circle_constant/circle_constant.ipynb`: derive $k$ with SymPy from the midpoint
# condition, for the quarter circle and for any angle, and compute the largest radial error.
