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
# # 09 · Continuity in motion
#
# **Objectives.** After this lesson you can
#
# 1. say what a camera moving with equal parameter steps feels at a $C^0$, $G^1$, $C^1$ and
#    $C^2$ joint: a snap of direction, a lurch in speed, a jolt in acceleration, or nothing;
# 2. derive the velocity and acceleration jumps at a Bézier joint from the control points;
# 3. explain why $G^1$ (or $G^2$) is enough to *model* a shape but animation needs $C^1$ or $C^2$;
# 4. reparametrize a path by arc length so the camera moves at constant speed, and derive what
#    is left of the acceleration then (the curvature vector).

# %% [markdown] slideshow={"slide_type": "notes"}
# The notes say it in two sentences (a camera on a C1 path feels an abrupt change of
# acceleration at the boundary; C2 is what animation paths need; geometric continuity is enough
# for modelling). This lesson makes the camera real: frames at equal parameter steps, the plots
# a physicist would draw, and the fix that animators use, constant speed by arc length.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import ipywidgets
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

import splinelab as sl
import splinelab.symbolic as sls
from splinelab import plot as slp
from splinelab.continuity import join_c0, join_c1, join_c2, join_g1, junction
from splinelab.lesson import check, check_close, check_equal
from splinelab.widgets.continuity import MotionPlayer

t, u, s = sp.symbols("t u s", real=True)


def quiet(fig):
    """Static figures: no ipympl toolbar/header (they are pictures, not tools)."""
    for attr in ("toolbar_visible", "header_visible", "footer_visible", "resizable"):
        if hasattr(fig.canvas, attr):
            setattr(fig.canvas, attr, False)
    return fig


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: the parameter is time
#
# Play a path as an animation: frame $i$ shows the camera at $r(t_i)$ with equal steps
# $t_i = i\,\Delta t$. Then $r'(t)$ is the camera's **velocity** (dots $\approx |r'|\,\Delta t$
# apart) and $r''(t)$ its **acceleration**, the force a passenger feels. At a joint:
#
# | joint | what jumps | what the passenger feels |
# |---|---|---|
# | $C^0$ only | the direction of $r'$ | the camera snaps round (a corner) |
# | $G^1$, $k \ne 1$ | the length of $r'$ | a lurch: the speed changes by the factor $1/k$ at once |
# | $C^1$ | $r''$ | a jolt: the force changes at once |
# | $C^2$ | nothing up to $r''$ | a smooth ride |

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## The jumps, from the control points
#
# For cubic Béziers $P$ ($p_0..p_3$) then $Q$ ($q_0..q_3$):
# $\Delta v = Q'(0) - P'(1) = 3(q_1 - q_0) - 3(p_3 - p_2)$ and
# $\Delta a = 6(q_2 - 2q_1 + q_0) - 6(p_3 - 2p_2 + p_1)$. With a $C^1$ join ($q_0 = p_3$,
# $q_1 = 2p_3 - p_2$):
# $$\Delta a = 6\,\big(q_2 - (p_1 - 4p_2 + 4p_3)\big),$$
# zero exactly when $q_2$ is the $C^2$ point of lesson 08. With a $G^1$ join of ratio $k$, the
# speed after the joint is $|P'(1)|/k$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
p = sp.Matrix(sp.symbols("p0:4"))
q = sp.Matrix(sp.symbols("q0:4"))
k = sp.Symbol("k", positive=True)
T3 = sp.Matrix([[t**3, t**2, t, 1]])
P = (T3 * sls.bezier_matrix(3) * p)[0]
Q = (T3 * sls.bezier_matrix(3) * q)[0]
dv = Q.diff(t).subs(t, 0) - P.diff(t).subs(t, 1)
da = Q.diff(t, 2).subs(t, 0) - P.diff(t, 2).subs(t, 1)
c1 = {q[0]: p[3], q[1]: 2 * p[3] - p[2]}
check_equal(dv.subs(c1), 0, "a C1 join has no velocity jump")
check_equal(da.subs(c1), 6 * (q[2] - (p[1] - 4 * p[2] + 4 * p[3])),
            "its acceleration jump is Δa = 6(q₂ − (p₁ − 4p₂ + 4p₃))")
g1 = {q[0]: p[3], q[1]: p[3] + (p[3] - p[2]) / k}
check_equal(Q.diff(t).subs(t, 0).subs(g1), P.diff(t).subs(t, 1) / k,
            "after a G1 join of ratio k the velocity is P'(1)/k")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Four paths, one camera
#
# One first curve and four continuations, built by the join builders from the same second
# curve: $C^0$ (a corner), $G^1$ with $k = 2$, $C^1$, $C^2$. The camera runs
# `PiecewiseCurve([a, b])` on $t \in [0, 2]$ with 24 equal steps; the dots are the frames.

# %% slideshow={"slide_type": "skip"}
a = sl.Bezier([(0, 0), (1, 2), (2.5, 2), (3, 1)])
b_free = sl.Bezier([(3, 1), (4, -0.5), (5.5, 0.5), (6, 2)])
paths = {"C0": join_c0(a, b_free), "G1 (k = 2)": join_g1(a, b_free, 2.0),
         "C1": join_c1(a, b_free), "C2": join_c2(a, b_free)}
frames = np.linspace(0.0, 2.0, 25)
left, right = np.linspace(0, 1 - 1e-9, 150), np.linspace(1, 2, 150)


def plot_paths():
    fig, axs = plt.subplots(1, 4, figsize=(7, 1.9), sharex=True, sharey=True)
    quiet(fig)
    for ax, (name, b) in zip(axs, paths.items()):
        path = sl.PiecewiseCurve([a, b])
        slp.plot_curve(path, ax, n=300, color="C0")
        slp.plot_points(path(frames), ax, color="k", ms=2)
        ax.set_title(name, fontsize=8)
        ax.set_aspect("equal")
    fig.tight_layout()


def plot_speed_and_acceleration():
    fig, axs = plt.subplots(2, 4, figsize=(7, 3.2), sharex=True)
    quiet(fig)
    for col, (name, b) in enumerate(paths.items()):
        path = sl.PiecewiseCurve([a, b])
        for row, nu in ((0, 1), (1, 2)):
            d = path.derivative(nu)
            for piece in (left, right):
                axs[row, col].plot(piece, np.linalg.norm(d(piece), axis=1), color="C1")
            axs[row, col].set_ylim(bottom=0)
        axs[0, col].set_title(f"{name}: speed |r'|", fontsize=8)
        axs[1, col].set_title("acceleration |r''|", fontsize=8)
        axs[1, col].set_xlabel("t", fontsize=8)
    fig.tight_layout()

# %% slideshow={"slide_type": "fragment"}
plot_paths()

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Speed and acceleration against time
#
# The $C^0$ path jumps in both; $G^1$ halves its speed at the joint; $C^1$ keeps the speed but
# its acceleration steps; only $C^2$ keeps both continuous.

# %% slideshow={"slide_type": "fragment"}
plot_speed_and_acceleration()

# %% slideshow={"slide_type": "skip"} tags=["check"]
jumps = {}
for name, b in paths.items():
    path = sl.PiecewiseCurve([a, b])
    d1, d2 = path.derivative(1), path.derivative(2)
    jumps[name] = (np.linalg.norm(d1(1.0) - d1(1 - 1e-12)),
                   np.linalg.norm(d2(1.0) - d2(1 - 1e-12)),
                   np.linalg.norm(d1(1.0)) / np.linalg.norm(d1(1 - 1e-12)))
pa = a.control_points
ok = True
for name, b in paths.items():
    qb = b.control_points
    dv_hand = 3 * (qb[1] - qb[0]) - 3 * (pa[3] - pa[2])
    da_hand = 6 * (qb[2] - 2 * qb[1] + qb[0]) - 6 * (pa[3] - 2 * pa[2] + pa[1])
    ok &= np.isclose(jumps[name][0], np.linalg.norm(dv_hand), atol=1e-9)
    ok &= np.isclose(jumps[name][1], np.linalg.norm(da_hand), atol=1e-6)
check(ok, "the jumps of the four paths are the control-point formulas' Δv and Δa")
check(jumps["C0"][0] > 0.5, "C0: the velocity jumps (a corner)")
check(jumps["G1 (k = 2)"][0] > 0.5 and np.isclose(jumps["G1 (k = 2)"][2], 0.5),
      "G1 with k = 2: the speed halves at the joint")
check(jumps["C1"][0] < 1e-9 and jumps["C1"][1] > 1.0, "C1: smooth speed, but the acceleration jumps")
check(jumps["C2"][0] < 1e-9 and jumps["C2"][1] < 1e-6, "C2: neither jumps")
check_close(paths["C2"].control_points[2], pa[1] - 4 * pa[2] + 4 * pa[3],
            "the C2 path's q₂ is p₁ − 4p₂ + 4p₃")

# %% [markdown] slideshow={"slide_type": "notes"}
# Point at the dots first: on the G1 path they bunch up after the joint, the camera halves its
# speed from one frame to the next. On the C1 path the dots are evenly spread across the joint,
# but the acceleration plot has a step: the passenger's coffee spills. Only the C2 path has both
# plots continuous.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Modeling versus animation
#
# A **model** is a set of points: the shape is all that counts, so it may be travelled at any
# speed. A $G^1$ path and its re-timed $C^1$ version are the *same set of points*: for modeling
# $G^1$ (no corner) and $G^2$ (no jump in bending, no crease in the reflections) are the right
# requirements. Asking for $C^n$ there only restricts the designer's control points for nothing.
#
# An **animation** uses the parameter as time, so the derivatives are physical: $C^1$ for
# smooth speed, $C^2$ for smooth forces (camera paths, robot arms, precision machining).

# %% slideshow={"slide_type": "skip"} tags=["check"]
bx = sls.bezier_matrix(3)
gq = sp.Matrix(paths["G1 (k = 2)"].control_points.tolist()).applyfunc(sp.nsimplify)
ga = sp.Matrix(a.control_points.tolist()).applyfunc(sp.nsimplify)
A_, B_ = T3 * bx * ga, T3 * bx * gq
B_fast = B_.subs(t, 2 * u)                                   # u in [0, 1/2]
check_equal(B_fast.diff(u).subs(u, 0), A_.diff(t).subs(t, 1),
            "the G1 path's second piece run twice as fast is C1 with the first")
check_equal(B_fast.subs(u, t / 2), B_, "and is the same set of points")
jx = sls.junction(A_, B_, t)
check(jx.G == 1 and jx.C == 0, "while the original joint is G1, not C1")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Constant speed: reparametrize by arc length
#
# Let $s(t) = \int_0^t |r'(\tau)|\,d\tau$ be the distance travelled, and travel by $s$ instead:
# $\tilde r(s) = r(t(s))$. Since $dt/ds = 1/|r'|$,
# $$\frac{d\tilde r}{ds} = \frac{r'}{|r'|} = \text{the unit tangent}, \qquad
# \frac{d^2\tilde r}{ds^2} = \frac{1}{|r'|}\frac{d}{dt}\frac{r'}{|r'|} = \kappa N .$$
# The camera now moves at speed 1 and what is left of its acceleration is the curvature vector:
# purely sideways, as long as the curvature. So any $G^1$ path becomes $C^1$ by arc length (the
# lurch is gone), and the acceleration is continuous exactly where $\kappa N$ is: at a joint,
# that is **$G^2$**. A $C^1$ path that is not $G^2$ still jolts, sideways.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Arc length of the parabola, and of the paths

# %% slideshow={"slide_type": "-"}
par = sp.Matrix([t, t**2])
s_of_t = sp.integrate(sp.sqrt(1 + 4 * t**2), (t, 0, t))  # along (t, t²)
s_of_t

# %% slideshow={"slide_type": "skip"} tags=["check"]
x, y = sp.Function("x")(t), sp.Function("y")(t)
rr = sp.Matrix([x, y])
speed = sp.sqrt(x.diff(t)**2 + y.diff(t)**2)
unit = rr.diff(t) / speed
check_equal((unit.T * unit)[0], 1, "dr/ds = r'/|r'| has length 1")
second = unit.diff(t) / speed
kN = (rr.diff(t, 2) - (rr.diff(t, 2).T * rr.diff(t))[0] / speed**2 * rr.diff(t)) / speed**2
check_equal(second - kN, sp.zeros(2, 1), "d²r/ds² is the curvature vector κN")
check_equal(s_of_t.diff(t), sp.sqrt(1 + 4 * t**2), "for the parabola, s'(t) = |r'(t)| = √(1 + 4t²)")

# %% slideshow={"slide_type": "fragment"}
arc = {name: sl.ops.arc_length_parametrize(sl.PiecewiseCurve([a, paths[name]]))
       for name in ("G1 (k = 2)", "C1", "C2")}
{name: round(c.length, 6) for name, c in arc.items()}

# %% slideshow={"slide_type": "skip"} tags=["check"]
s_joint = a.arc_length()
for name, c in arc.items():
    ss = np.linspace(0, c.length, 41)
    chords = np.linalg.norm(np.diff(c(ss), axis=0), axis=1)
    step = c.length / 40
    orig = sl.PiecewiseCurve([a, paths[name]])
    d1, d2 = c.derivative(1), c.derivative(2)
    jump_v = np.linalg.norm(d1(s_joint + 1e-9) - d1(s_joint - 1e-9))
    jump_a = np.linalg.norm(d2(s_joint + 1e-9) - d2(s_joint - 1e-9))
    check(np.allclose(np.linalg.norm(d1(ss), axis=1), 1.0)
          and np.all(chords <= step + 1e-12) and np.all(chords > 0.95 * step),
          f"{name} by arc length: speed 1, equal steps of distance")
    check_close(d2(ss[1:-1]), sl.geometry.curvature_vector(orig, c.parameter(ss[1:-1])),
                f"{name}: its acceleration is the original's curvature vector", atol=1e-6)
    if name == "C2":
        check(jump_v < 1e-6 and jump_a < 1e-5, "C2 (so G2): no jump in velocity or acceleration")
    else:
        jn = junction(a, paths[name])
        check(jump_v < 1e-6 and jn.G == 1
              and np.isclose(jump_a, np.linalg.norm(jn.curvature_vector_b - jn.curvature_vector_a),
                             rtol=1e-5),
              f"{name}: no velocity jump, but the acceleration jumps by |Δ(κN)| (G1, not G2)")
check_close(arc["C2"].length, a.arc_length() + paths["C2"].arc_length(),
            "the path's length is the sum of its pieces' lengths")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Play it
#
# The **join** menu picks the path, **ratio k** the $G^1$ factor; drag any control point (the
# join is kept). Press ▶ (or move the frame slider): the green camera travels with equal steps
# of time, its heading drawn as a short bar; the cursors move along the speed and acceleration
# plots. Tick **constant speed** to travel by arc length instead, and compare the plots.

# %% slideshow={"slide_type": "subslide"}
player = MotionPlayer(join="C1", k=2.0, n_frames=40, figsize=(7.0, 3.2))
player

# %% slideshow={"slide_type": "skip"} tags=["check"]
m = player
check(isinstance(m.controls["play"], ipywidgets.Play), "the ▶ control is an ipywidgets Play")
with m.restoring():
    m.controls["play"].value = 10
    path = sl.PiecewiseCurve([m.a_curve, m.b_curve])
    check(m.frame == 10 and "frame = 10 of 40" in m.readout_text
          and np.allclose(m.camera.get_xydata()[0], path(2.0 * 10 / 40)),
          "frame 10 of 40 puts the camera at r(0.5)")
    for join, v_jumps, a_jumps in (("C0", True, True), ("G1", True, True), ("C1", False, True),
                                   ("C2", False, False)):
        m.set_join(join)
        check((m.velocity_jump > 1e-3) == v_jumps and (m.acceleration_jump > 1e-3) == a_jumps
              and f"join = {join}" in m.readout_text,
              f"{join}: velocity {'jumps' if v_jumps else 'continuous'}, "
              f"acceleration {'jumps' if a_jumps else 'continuous'}")
    m.set_join("G1", k=2.0)
    check(np.isclose(m.junction.ratio, 2.0) and "C = 0; G = 1" in m.readout_text, "G1 with ratio 2")
    m.controls["arc"].value = True
    check(m.velocity_jump < 1e-6 and "speed = 1.000" in m.readout_text,
          "constant speed removes the G1 velocity jump")
    m.controls["arc"].value = False
    m.set_join("C1")
    m.set_frame(0)
    check("frame = 0 of 40" in m.readout_text and m.controls["play"].value == 0, "back at frame 0")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. A camera path is $G^1$ with $P'(1) = 3\,Q'(0)$, equal steps in $t$. What happens at the joint?
# <details><summary>Answer</summary>No turn, but the speed drops to a third from one frame to
# the next (the dots bunch up): a lurch.</details>
#
# 2. Why is $C^1$ not enough for a smooth camera ride?
# <details><summary>Answer</summary>The acceleration $r''$ may still jump at the joint, and the
# acceleration is what a passenger (or a motor) feels as force: a jolt. $C^2$ removes it.</details>
#
# 3. A modeler asks for $C^2$ joints on a car body. Is that needed?
# <details><summary>Answer</summary>For the shape, $G^2$ is what matters (no crease in the
# reflections); $C^2$ also fixes the parametrization and so removes design freedom (the ratio
# $k$ and $\beta_2$) that does not change what one sees.</details>

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Check yourself (continued)
#
# 4. After reparametrizing by arc length, what is the acceleration of the camera?
# <details><summary>Answer</summary>The curvature vector $\kappa N$: length $\kappa$, pointing to
# the centre of curvature. It is continuous at a joint exactly when the joint is $G^2$.</details>
#
# 5. Is the arc-length parametrization of a polynomial curve again a polynomial?
# <details><summary>Answer</summary>In general no: already for the parabola $(t, t^2)$,
# $s(t)$ involves $\operatorname{asinh}$, and its inverse is not a polynomial. That is why
# `arc_length_parametrize` tabulates $s(t)$ and inverts it numerically.</details>

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/g1_ratio/g1_ratio.ipynb`: find the ratio $k$ of a $G^1$ join, the re-timing factor
# that makes it $C^1$, and translate between our $k$ and the Hermite slides' $k_S$.
