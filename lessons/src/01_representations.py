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
# # 01 · Curve representations and analytic curves
#
# **Objectives.** After this lesson you can
#
# 1. write one curve in explicit, implicit and parametric form, and say what each form cannot do;
# 2. compute the tangent vector of a parametric curve, its slopes, its length and its direction cosines;
# 3. generate points on circles, ellipses, parabolas and hyperbolas *incrementally* and count what that saves;
# 4. find the conic through five points and classify it by its discriminant;
# 5. spot (and fix) the wrong formulas in the lecture notes' chapter on analytic curves.

# %% [markdown] slideshow={"slide_type": "notes"}
# This lesson is the vocabulary for the rest of the course. Spend most time on the parametric
# form and the tangent vector; the analytic curves are there to show the parametric form at work
# and to practise deriving things with SymPy instead of trusting a formula sheet. Point out early
# that we *will* find errors in the notes.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import numpy as np
import sympy as sp
import splinelab as sl
from splinelab.lesson import check, check_close, check_equal

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Three ways to write down a curve
#
# * **Explicit**: $y = f(x)$ (in 3D: $y = f(x)$, $z = g(x)$). One $y$ per $x$: a graph.
# * **Implicit**: $F(x, y) = 0$ (in 3D: the intersection of two surfaces $F = 0$, $G = 0$).
#   A curve is a *level set*: the points where some function vanishes.
# * **Parametric**: $Q(t) = (x(t), y(t), z(t))$ for $t$ in an interval. A curve is a *motion*:
#   the parameter is a clock and $Q(t)$ is where the point is at time $t$.
#
# Take the unit circle. Explicit: $y = \pm\sqrt{1 - x^2}$ needs *two* functions, and their
# slope blows up at $x = \pm 1$. Implicit: $x^2 + y^2 - 1 = 0$ is one tidy equation, but to
# *draw* it you must solve for $y$ at every $x$. Parametric: $(\cos t, \sin t)$ hands you
# the points directly.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### What the explicit form cannot do
#
# A function returns one value, so $y = f(x)$ cannot close up or turn back, and a vertical
# tangent is an infinite slope. SymPy makes both failures concrete:

# %% slideshow={"slide_type": "fragment"}
x, y, t = sp.symbols("x y t", real=True)
upper = sp.sqrt(1 - x**2)                   # explicit: the upper half only
slope = sp.diff(upper, x)
roots = sp.solve(sp.Eq(x**2 + y**2, 1), y)  # implicit: TWO y for each x
print("dy/dx =", slope, "   y(x) =", roots)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(sp.limit(slope, x, 1, "-"), -sp.oo, "dy/dx → −∞ at (1, 0): a vertical tangent")
check_equal(len(roots), 2, "the circle has two y for each |x| < 1: no single y = f(x)")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### What the implicit form cannot do (easily)
#
# $F(x, y) = 0$ is excellent for *inside/outside* queries: the sign of $F$ tells the side, and its
# gradient is normal to the curve. It is poor at producing points in order: each point costs a
# root-finding problem, and the equation may have more solutions than you want (half a circle
# needs extra inequalities).

# %% slideshow={"slide_type": "skip"} tags=["check"]
F = x**2 + y**2 - 1
check(F.subs({x: sp.Rational(1, 2), y: 0}) < 0 < F.subs({x: 2, y: 0}),
      "F < 0 inside, F > 0 outside: the inside/outside query is one evaluation")
grad = sp.Matrix([F.diff(x), F.diff(y)])
along = sp.Matrix([-sp.sin(t), sp.cos(t)])
check_equal(grad.subs({x: sp.cos(t), y: sp.sin(t)}).dot(along), 0,
            "∇F is perpendicular to the circle's direction (−sin t, cos t)")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### What the parametric form cannot do: be unique
#
# The same point set has infinitely many parametrizations. The rational parametrization
# $\big(\frac{1-u^2}{1+u^2}, \frac{2u}{1+u^2}\big)$ traces the same circle as $(\cos t, \sin t)$,
# but at a different speed. So "the" tangent vector of a curve is really the tangent vector of
# one parametrization: its **direction** is geometric, its **length** depends on the clock.

# %% slideshow={"slide_type": "fragment"}
u = sp.symbols("u", real=True)
rational = sp.Matrix([(1 - u**2) / (1 + u**2), 2 * u / (1 + u**2)])
trig = sp.Matrix([sp.cos(t), sp.sin(t)])
speed_squared = sp.factor(sp.simplify(rational.diff(u).dot(rational.diff(u))))
print("speed² of the rational parametrization:", speed_squared)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(rational.dot(rational), 1, "the rational parametrization lies on the unit circle")
check_equal(speed_squared, 4 / (1 + u**2) ** 2, "its speed² is 4/(1+u²)², not constant")
check_equal(sp.sqrt(trig.diff(t).dot(trig.diff(t))), 1, "(cos t, sin t) has constant speed 1")

# %% [markdown] slideshow={"slide_type": "notes"}
# Ask the room: which representation would you use to test whether a mouse click is inside
# a shape? (implicit) Which one to draw the shape? (parametric) Which one can a spreadsheet
# plot? (explicit). The non-uniqueness of parametrizations comes back in lesson 07 (G1 vs C1).

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The tangent vector and what it tells you
#
# For $Q(t) = (x(t), y(t), z(t))$ the **tangent vector** is $Q'(t) = (x', y', z')$, the velocity
# of the moving point. Everything the explicit form calls "slope" follows from it:
#
# * slopes: $\frac{dy}{dx} = \frac{y'}{x'}$, $\frac{dz}{dy} = \frac{z'}{y'}$,
#   $\frac{dx}{dz} = \frac{x'}{z'}$ (chain rule); where $x' = 0$ the tangent is simply vertical;
# * magnitude: $|Q'| = \sqrt{x'^2 + y'^2 + z'^2}$;
# * direction cosines: $n = Q'/|Q'| = (n_x, n_y, n_z)$, the cosines of the angles between the
#   tangent and the axes, so $n_x^2 + n_y^2 + n_z^2 = 1$.
#
# We derive these for a helix $Q(t) = (r\cos t, r\sin t, h t)$.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The helix, derived

# %% slideshow={"slide_type": "-"}
r, h = sp.symbols("r h", positive=True)
helix = sp.Matrix([r * sp.cos(t), r * sp.sin(t), h * t])
d = helix.diff(t)
magnitude = sp.simplify(sp.sqrt(d.dot(d)))
n = d / magnitude
slope_yx = sp.simplify(d[1] / d[0])
print("Q'(t) =", list(d), " |Q'| =", magnitude, " dy/dx =", slope_yx)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(magnitude, sp.sqrt(r**2 + h**2), "the helix has constant speed √(r² + h²)")
check_equal(n.dot(n), 1, "its direction cosines satisfy n_x² + n_y² + n_z² = 1")
check_equal(slope_yx, -1 / sp.tan(t), "dy/dx = −cot t: vertical at t = 0 and π")
circle_slope = sp.diff(sp.sin(t), t) / sp.diff(sp.cos(t), t)
gap = [abs(sp.N((circle_slope - slope.subs(x, sp.cos(t))).subs(t, v)))
       for v in (sp.Rational(1, 5), sp.Rational(2, 3), 1)]
check(max(gap) < 1e-12, "on the upper half circle y'/x' equals the explicit slope f'(x)")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Numeric mirror
#
# `splinelab` curves carry the same operations numerically: `derivative()`, `speed(t)` and
# `tangent(t)` (the unit tangent, i.e. the direction cosines). On the twisted cubic
# $Q(t) = (t, t^2, t^3)$, written in power form $Q = T\,C$ with $T = [t^3, t^2, t, 1]$:

# %% slideshow={"slide_type": "fragment"}
# rows: t^3, t^2, t, 1; columns: x, y, z
twisted = sl.PowerCurve([[0, 0, 1], [0, 1, 0], [1, 0, 0], [0, 0, 0]])
print("direction cosines at t = 1:", np.round(twisted.tangent(1.0), 4))

# %% slideshow={"slide_type": "skip"} tags=["check"]
exact = sp.Matrix([t, t**2, t**3])
ts = np.linspace(0, 1, 7)
exact_d = sp.lambdify(t, exact.diff(t).T, "numpy")
num_d = np.vstack([exact_d(v) for v in ts])
check_close(twisted.derivative()(ts), num_d, "Q'(t) = (1, 2t, 3t²) numerically, as SymPy says")
check_close(twisted.speed(ts), np.linalg.norm(num_d, axis=1), "speed(t) = |Q'(t)|")
check_close(twisted.tangent(ts), num_d / np.linalg.norm(num_d, axis=1)[:, None],
            "tangent(t) = Q'/|Q'|, the direction cosines")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Analytic curves: lines
#
# *Through two points:* $P(t) = P_1 + t\,(P_2 - P_1)$, $0 \le t \le 1$. The tangent is the constant
# $P_2 - P_1$ and its direction cosines are $(P_2 - P_1)/L$ with $L = |P_2 - P_1|$.
#
# *Through a point along a unit direction:* $P(s) = P_1 + s\,n$, $s \in \mathbb{R}$. Now the
# parameter *is* arc length, because $|P'| = |n| = 1$.

# %% slideshow={"slide_type": "fragment"}
p1, p2 = np.array([1.0, 2.0, 2.0]), np.array([4.0, 6.0, 14.0])
line = sl.analytic.Line(p1, p2)
print("L =", np.linalg.norm(p2 - p1), "  direction cosines:", line.tangent(0.3))

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(float(np.linalg.norm(p2 - p1)), 13.0, "L = |(3, 4, 12)| = 13")
check_close([line(0.0), line(1.0)], [p1, p2], "P(0) = P₁ and P(1) = P₂")
check_close(line.tangent(0.3), (p2 - p1) / 13.0, "direction cosines (3, 4, 12)/13")
check_close(line.derivative()(np.linspace(0, 1, 101)), np.tile(p2 - p1, (101, 1)),
            "the tangent is P₂ − P₁ at every one of 101 parameters in [0, 1]")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Circles: direct versus incremental generation
#
# Direct: $x = x_c + a\cos t$, $y = y_c + a\sin t$. Every point costs one $\sin$ and one
# $\cos$. **Incremental**: step the angle by a fixed $\Delta t$ and use the addition theorems,
# so the next point comes from the previous one by a *rotation*. SymPy expands
# $\cos(t + \Delta t)$ and $\sin(t + \Delta t)$ in terms of the current point:

# %% slideshow={"slide_type": "fragment"}
a, b, dt, xc, yc = sp.symbols("a b Delta_t x_c y_c", real=True)
xn, yn = xc + a * sp.cos(t), yc + a * sp.sin(t)
x_next = sp.expand_trig(xc + a * sp.cos(t + dt))
y_next = sp.expand_trig(yc + a * sp.sin(t + dt))
rx = xc + (xn - xc) * sp.cos(dt) - (yn - yc) * sp.sin(dt)   # the claim
ry = yc + (yn - yc) * sp.cos(dt) + (xn - xc) * sp.sin(dt)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(x_next - rx, 0, "x_{n+1} = x_c + (x_n − x_c) cos Δt − (y_n − y_c) sin Δt")
check_equal(y_next - ry, 0, "y_{n+1} = y_c + (y_n − y_c) cos Δt + (x_n − x_c) sin Δt")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### A sign error in the notes (Eq. 2.18)
#
# The CAD notes' second line reads
# $y_{n+1} = y_c + (y_n - y_c)\cos\Delta t \;\mathbf{-}\; (x_n - x_c)\sin\Delta t$.
# The sign must be $+$ (derived above). With the minus, the step matrix
# $\begin{pmatrix}\cos & -\sin\\ -\sin & \cos\end{pmatrix}$ is not a rotation (its determinant is
# $\cos^2 - \sin^2 = \cos 2\Delta t \ne 1$), so the points drift off the circle:

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The recurrence, with the notes’ sign as an option

# %% slideshow={"slide_type": "-"}
def circle_incremental(center, radius, start, end, n, sign=+1.0):
    """n points by rotation; sign=-1 reproduces the notes' misprint."""
    step = (end - start) / (n - 1)
    c, s = np.cos(step), np.sin(step)            # the only 2 trig calls
    out = np.empty((n, 2))
    out[0] = center + radius * np.array([np.cos(start), np.sin(start)])
    for i in range(1, n):
        dx, dy = out[i - 1] - center
        out[i] = center + (dx * c - dy * s, dy * c + sign * dx * s)
    return out


center = np.array([1.0, -0.5])
bad = circle_incremental(center, 2.0, 0.0, 2 * np.pi, 400, sign=-1.0)
radius_bad = np.linalg.norm(bad - center, axis=1)
print(f"notes': radius in [{radius_bad.min():.3f}, {radius_bad.max():.3f}]")

# %% slideshow={"slide_type": "skip"} tags=["check"]
c_, s_ = sp.cos(dt), sp.sin(dt)
check_equal(sp.Matrix([[c_, -s_], [s_, c_]]).det(), 1, "the corrected step is a rotation (det 1)")
check_equal(sp.Matrix([[c_, -s_], [-s_, c_]]).det(), sp.cos(2 * dt),
            "the notes' step has det cos 2Δt ≠ 1: not a rotation")
angles = np.linspace(0.0, 2 * np.pi, 400)
direct = center + 2.0 * np.column_stack([np.cos(angles), np.sin(angles)])
check_close(circle_incremental(center, 2.0, 0.0, 2 * np.pi, 400), direct,
            "the corrected recurrence reproduces the 400 direct points", atol=1e-12)
check(radius_bad.max() > 2.5, "the notes' version leaves the circle of radius 2 (radius > 2.5)")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### What incremental generation saves
#
# For $n$ points, direct evaluation calls $\sin$ and $\cos$ $n$ times each ($2n$ calls). The
# recurrence calls each *once*. Each further point then costs **4 multiplications**, and
# **2 additions** when the centre is the origin ($x c - y s$, $y c + x s$). Written as the
# notes write it, with the shift to the centre and back, a centre adds 4 more: 6 additions.
# But the shift folds into two constants computed once: $x' = c\,x - s\,y + k_x$,
# $y' = s\,x + c\,y + k_y$ with $k = C - R\,C$ ($R$ the rotation, $C$ the centre), so a circle
# about any centre costs **4 multiplications and 4 additions** per point. We count by running
# the recurrences on numbers that count what is done to them:

# %% slideshow={"slide_type": "skip"}
class Counted(float):
    """A float that counts the arithmetic done with it (class-wide tallies)."""

    tally = {"mul": 0, "add": 0, "trig": 0}

    def _op(kind, fn):
        def op(self, other):
            Counted.tally[kind] += 1
            return Counted(fn(float(self), float(other)))
        return op

    __mul__ = __rmul__ = _op("mul", lambda p, q: p * q)
    __add__ = __radd__ = _op("add", lambda p, q: p + q)
    __sub__ = _op("add", lambda p, q: p - q)
    __rsub__ = _op("add", lambda p, q: q - p)

    @classmethod
    def trig(cls, fn, v):
        cls.tally["trig"] += 1
        return cls(fn(v))

    @classmethod
    def reset(cls):
        cls.tally = {"mul": 0, "add": 0, "trig": 0}


def step(x_, y_, c, s, cx=None, cy=None):
    """One rotation step; with a centre the point is shifted to it and back."""
    if cx is None:
        return x_ * c - y_ * s, y_ * c + x_ * s
    dx, dy = x_ - cx, y_ - cy
    return cx + (dx * c - dy * s), cy + (dy * c + dx * s)


def step_folded(x_, y_, c, s, kx, ky):
    """One rotation step about a centre with the shift folded into k = C − R·C."""
    return x_ * c - y_ * s + kx, x_ * s + y_ * c + ky


def count(n, centred, folded=False):
    Counted.reset()
    c, s = Counted.trig(np.cos, 2 * np.pi / (n - 1)), Counted.trig(np.sin, 2 * np.pi / (n - 1))
    cx, cy = (Counted(1.0), Counted(-0.5)) if centred else (None, None)
    px, py = (Counted(3.0), Counted(-0.5)) if centred else (Counted(2.0), Counted(0.0))
    if folded:                                   # k = C − R·C, computed once before the loop
        kx, ky = float(cx) - (float(c) * float(cx) - float(s) * float(cy)), \
            float(cy) - (float(s) * float(cx) + float(c) * float(cy))
    trail = []
    for _ in range(n - 1):
        px, py = step_folded(px, py, c, s, kx, ky) if folded else step(px, py, c, s, cx, cy)
        trail.append((float(px), float(py)))
    return dict(Counted.tally), np.array(trail)

# %% slideshow={"slide_type": "fragment"}
n_pts = 1000
origin, _ = count(n_pts, centred=False)
centred, trail = count(n_pts, centred=True)
folded, trail_folded = count(n_pts, centred=True, folded=True)
print("about the origin:", origin, "\nabout (1, -0.5): ", centred,
      "\nfolded, k once:  ", folded)

# %% slideshow={"slide_type": "skip"} tags=["check"]
steps = n_pts - 1
check_equal(origin, {"mul": 4 * steps, "add": 2 * steps, "trig": 2},
            "about the origin: 2 trig calls, then 4 multiplications and 2 additions per point")
check_equal(centred, {"mul": 4 * steps, "add": 6 * steps, "trig": 2},
            "about a centre: 4 multiplications and 6 additions per point")
check_equal(folded, {"mul": 4 * steps, "add": 4 * steps, "trig": 2},
            "about a centre, shift folded into k = C − R·C: 4 multiplications and 4 additions "
            "per point")
check_close(trail_folded, trail, "the folded recurrence visits the same 999 points",
            atol=1e-12)
check_close(trail[-1], (3.0, -0.5), "after a full turn the point is back at its start",
            atol=1e-12)

# %% [markdown] slideshow={"slide_type": "notes"}
# The drift grows roughly linearly with the number of steps (each rotation adds a rounding
# error of order machine epsilon); for display purposes it is irrelevant. The library's
# `incremental` generators use exactly this recurrence. Direct evaluation costs 2n trig calls
# plus 2 multiplications and 2 additions per point, so the saving is the 2n − 2 trig calls.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The library mirror
#
# `sl.analytic.Circle(center, radius, start, end)` is a `Curve` on $[t_s, t_e]$ (an arc
# unless the angles span $2\pi$). Its `incremental(n)` returns the same points as the
# recurrence; its tangent, speed and curvature are what the formulas say ($|Q'| = a$,
# $\kappa = 1/a$).

# %% slideshow={"slide_type": "fragment"}
arc = sl.analytic.Circle(center, 2.0, 0.25, 2.0)
points, saved = arc.incremental(50, return_saved=True)
print("trig calls saved for 50 points:", saved)

# %% slideshow={"slide_type": "skip"} tags=["check"]
ts = np.linspace(0.25, 2.0, 50)
check_close(arc(ts), circle_incremental(center, 2.0, 0.25, 2.0, 50),
            "the library arc equals the recurrence", atol=1e-12)
check_close(points, arc(ts), "arc.incremental(50) equals direct evaluation", atol=1e-12)
check_equal(saved, 2 * 50 - 4, "it saves 2n − 4 trig calls (the recurrence keeps 4)")
check_close([arc.speed(ts), arc.curvature(ts)], [np.full(50, 2.0), np.full(50, 0.5)],
            "speed |Q'| = a = 2 and curvature κ = 1/a = 0.5")
check_close(arc.tangent(ts), np.column_stack([-np.sin(ts), np.cos(ts)]),
            "unit tangent (−sin t, cos t)")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Ellipses
#
# $x = x_c + a\cos t$, $y = y_c + b\sin t$ with semi-axes $a, b$; a full ellipse needs
# $0 \le t \le 2\pi$ (the extracted notes print $\pi$ as the upper bound, which gives only half).
# The same expansion gives the recurrence; now the two coordinates are scaled differently, so
# the cross terms pick up $a/b$ and $b/a$:
#
# $$x_{n+1} = x_c + (x_n - x_c)\cos\Delta t - \tfrac{a}{b}(y_n - y_c)\sin\Delta t,\quad
#   y_{n+1} = y_c + (y_n - y_c)\cos\Delta t + \tfrac{b}{a}(x_n - x_c)\sin\Delta t.$$

# %% slideshow={"slide_type": "skip"} tags=["check"]
xn, yn = xc + a * sp.cos(t), yc + b * sp.sin(t)
x_next = sp.expand_trig(xc + a * sp.cos(t + dt))
y_next = sp.expand_trig(yc + b * sp.sin(t + dt))
ex = xc + (xn - xc) * sp.cos(dt) - (a / b) * (yn - yc) * sp.sin(dt)
ey = yc + (yn - yc) * sp.cos(dt) + (b / a) * (xn - xc) * sp.sin(dt)
notes_ey = yc + (yn - yc) * sp.cos(dt) - (a / b) * (xn - xc) * sp.sin(dt)   # Eq. 2.21 as printed
check_equal(x_next - ex, 0, "the x line of the ellipse recurrence (factor a/b)")
check_equal(y_next - ey, 0, "the y line has the factor +b/a")
check(sp.simplify(y_next - notes_ey) != 0, "the notes' y line (−a/b) is not the ellipse")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The notes' Eq. 2.21 is wrong in its second line
#
# As extracted, the notes reuse $a/b$ (and a minus sign) in the $y$ update. The correct
# factor is $+\,b/a$: the $x$ line is right, the $y$ line is not. For a circle ($a = b$) the
# ratio error disappears but the sign error of Eq. 2.18 remains. Numerically, 300 steps on the
# ellipse $a = 3$, $b = 1$:

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Ellipse recurrence: ours and the notes’

# %% slideshow={"slide_type": "-"}
def ellipse_incremental(center, a_, b_, n, notes=False):
    c, s = np.cos(2 * np.pi / (n - 1)), np.sin(2 * np.pi / (n - 1))
    out = np.empty((n, 2))
    out[0] = center + (a_, 0.0)
    for i in range(1, n):
        dx, dy = out[i - 1] - center
        y_term = -(a_ / b_) * dx * s if notes else (b_ / a_) * dx * s
        out[i] = center + (dx * c - (a_ / b_) * dy * s, dy * c + y_term)
    return out


def residual(points, center, a_, b_):
    """Largest |((x-x_c)/a)² + ((y-y_c)/b)² − 1|: zero on the ellipse."""
    q = (points - center) / (a_, b_)
    return np.max(np.abs(np.sum(q**2, axis=1) - 1))


ours = ellipse_incremental(center, 3.0, 1.0, 300)
theirs = ellipse_incremental(center, 3.0, 1.0, 300, notes=True)
res_ours = residual(ours, center, 3, 1)
res_notes = residual(theirs, center, 3, 1)
print(f"residual: ours {res_ours:.1e}, notes' {res_notes:.1f}")

# %% slideshow={"slide_type": "skip"} tags=["check"]
ell = sl.analytic.Ellipse(center, 3.0, 1.0)
check(residual(ours, center, 3.0, 1.0) < 1e-12, "the corrected recurrence stays on the ellipse")
check(residual(theirs, center, 3.0, 1.0) > 1.0, "the notes' Eq. 2.21 leaves it (residual > 1)")
check_close(ours, ell(np.linspace(*ell.domain, 300)), "it matches the library's ellipse",
            atol=1e-12)
check_close(ell.incremental(300), ours, "and the library's incremental points", atol=1e-12)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Parabolas
#
# $x = x_v + a t^2$, $y = y_v + 2 a t$ has vertex $(x_v, y_v)$ and satisfies
# $(y - y_v)^2 = 4a(x - x_v)$: focus at distance $a$ from the vertex. The notes restrict
# $t \ge 0$, which draws only the upper half; the whole parabola needs $t \in \mathbb{R}$.
# Polynomials need no trigonometry, but the recurrence still saves work (the notes' Eq. 2.23,
# which is correct):
#
# $$x_{n+1} = x_n + (y_n - y_v)\,\Delta t + a\,\Delta t^2, \qquad y_{n+1} = y_n + 2a\,\Delta t.$$

# %% slideshow={"slide_type": "skip"} tags=["check"]
xv, yv = sp.symbols("x_v y_v", real=True)
px, py = xv + a * t**2, yv + 2 * a * t
check_equal(sp.expand((py - yv) ** 2 - 4 * a * (px - xv)), 0, "(y − y_v)² = 4a(x − x_v)")
check_equal(sp.expand(px.subs(t, t + dt) - (px + (py - yv) * dt + a * dt**2)), 0,
            "x_{n+1} = x_n + (y_n − y_v)Δt + aΔt² (Eq. 2.23 holds)")
check_equal(sp.expand(py.subs(t, t + dt) - (py + 2 * a * dt)), 0, "y_{n+1} = y_n + 2aΔt")
par = sl.analytic.Parabola((0.0, 0.0), 0.5, start=-2.0, end=2.0)
pts = par(np.linspace(-2, 2, 9))
check_close(pts[:, 1] ** 2, 4 * 0.5 * pts[:, 0], "the library parabola satisfies y² = 4ax")
check_close(par.incremental(9), pts, "its incremental points equal the direct ones")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Hyperbolas
#
# $x = x_c + a\cosh t$, $y = y_c + b\sinh t$ traces the right branch of
# $\big(\frac{x - x_c}{a}\big)^2 - \big(\frac{y - y_c}{b}\big)^2 = 1$ (because
# $\cosh^2 - \sinh^2 = 1$). The extracted notes write the offset in $x$ as a vertex $x_v$; it
# must be the centre, since $t = 0$ gives the vertex $(x_c + a, y_c)$. They also restrict
# $t \ge 0$ (half a branch) and give no recurrence. The hyperbolic addition theorems give one,
# with the same shape as the ellipse's but **no** minus sign:
#
# $$x_{n+1} = x_c + (x_n - x_c)\cosh\Delta t + \tfrac{a}{b}(y_n - y_c)\sinh\Delta t,\quad
#   y_{n+1} = y_c + (y_n - y_c)\cosh\Delta t + \tfrac{b}{a}(x_n - x_c)\sinh\Delta t.$$

# %% slideshow={"slide_type": "skip"} tags=["check"]
xn, yn = xc + a * sp.cosh(t), yc + b * sp.sinh(t)
check_equal(((xn - xc) / a) ** 2 - ((yn - yc) / b) ** 2, 1, "the point lies on the hyperbola")
hx = xc + (xn - xc) * sp.cosh(dt) + (a / b) * (yn - yc) * sp.sinh(dt)
hy = yc + (yn - yc) * sp.cosh(dt) + (b / a) * (xn - xc) * sp.sinh(dt)
check_equal(sp.expand_trig(xc + a * sp.cosh(t + dt)) - hx, 0, "the x line of the recurrence")
check_equal(sp.expand_trig(yc + b * sp.sinh(t + dt)) - hy, 0, "the y line of the recurrence")
hyp = sl.analytic.Hyperbola((0.0, 0.0), 2.0, 1.0, start=-1.5, end=1.5)
pts = hyp(np.linspace(-1.5, 1.5, 31))
check_close((pts[:, 0] / 2) ** 2 - pts[:, 1] ** 2, np.ones(31),
            "the library hyperbola satisfies (x/2)² − y² = 1")
check_close(hyp.incremental(31), pts, "its incremental points equal the direct ones",
            atol=1e-12)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## A conic through five points
#
# Every conic is a zero set $A x^2 + B xy + C y^2 + D x + E y + F = 0$. The six coefficients
# matter only up to a common factor, so a conic has **five** degrees of freedom: five points
# (no four on a line) fix it. Each point gives one linear equation in $(A, \dots, F)$; the
# conic is the null space of the $5 \times 6$ system.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The null space, in code

# %% slideshow={"slide_type": "-"}
def conic_row(p):
    return [p[0] ** 2, p[0] * p[1], p[1] ** 2, p[0], p[1], 1]


def conic_through(points):
    (null,) = sp.Matrix([conic_row(p) for p in points]).nullspace()  # one
    return null / sp.gcd(list(null))


def classify(c):
    disc = c[1] ** 2 - 4 * c[0] * c[2]
    return "ellipse" if disc < 0 else "parabola" if disc == 0 else "hyperbola"

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Three examples

# %% slideshow={"slide_type": "-"}
R = sp.Rational
square = [(1, 1), (1, -1), (-1, 1), (-1, -1)]
examples = {"ellipse": square + [(0, R(3, 2))],
            "hyperbola": square + [(0, R(1, 2))],
            "parabola": [(0, 0), (1, 1), (-1, 1), (2, 4), (3, 9)]}   # y = x^2
for kind, pts5 in examples.items():
    c = conic_through(pts5)
    print(f"{kind:9s}: {sp.expand(sp.Matrix([conic_row((x, y))]).dot(c))} = 0,"
          f"  B²-4AC = {c[1]**2 - 4 * c[0] * c[2]}")

# %% slideshow={"slide_type": "skip"} tags=["check"]
for kind, pts5 in examples.items():
    c = conic_through(pts5)
    check(classify(c) == kind and all(sp.Matrix([conic_row(p)]).dot(c) == 0 for p in pts5),
          f"the conic through the five {kind} points passes through them and is a {kind}")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Two more corrections to the notes' conic section
#
# 1. **"coefficient a in Eq. (2.25) is assumed to be one"**, $a = 1$. The notes fix the $x^2$
#    coefficient to one to get five equations in
#    five unknowns. That fails for every conic with no $x^2$ term, e.g. the parabola
#    $x = y^2$: no conic with $A = 1$ passes through its points. The null-space formulation
#    above has no such blind spot.
# 2. **"$(1-t)L_1L_2 + tL_3L_4 = 0$, $0 \le t \le 1$."** Through four points pass two line pairs
#    $L_1L_2$ and $L_3L_4$, and every conic through the four points is a combination of them.
#    But the sign of each $L_i$ is arbitrary, so the restriction to $[0, 1]$ means nothing:
#    the hyperbola above needs $t = -3$. (Also: $t$ selects a *conic* of the family; it is not a
#    parameter moving along the curve.)

# %% slideshow={"slide_type": "skip"} tags=["check"]
sideways = [(0, 0), (1, 1), (1, -1), (4, 2), (4, -2)]          # on x = y^2: A = 0
c = conic_through(sideways)
check(c[0] == 0 and classify(c) == "parabola", "the conic through points of x = y² has A = 0")
B, C, D, E, F_ = sp.symbols("B C D E F")
a_is_one = sp.Matrix([conic_row(p)[1:] for p in sideways])
rhs = -sp.Matrix([p[0] ** 2 for p in sideways])
check_equal(sp.linsolve((a_is_one, rhs), [B, C, D, E, F_]), sp.EmptySet,
            "with the notes' A = 1 the system has no solution")


def line_through(p, q):
    return (x - p[0]) * (q[1] - p[1]) - (y - p[1]) * (q[0] - p[0])


P1, P2, P3, P4 = (1, 1), (-1, 1), (-1, -1), (1, -1)              # around the square
tau = sp.Symbol("tau")
pencil = ((1 - tau) * line_through(P1, P2) * line_through(P3, P4)
          + tau * line_through(P2, P3) * line_through(P4, P1))
check_equal(sp.solve(pencil.subs({x: 0, y: R(1, 2)}), tau), [-3],
            "the pencil reaches the fifth point (0, 1/2) only at t = −3, outside [0, 1]")
check(sp.cancel(pencil.subs(tau, -3) / (3 * x**2 - 4 * y**2 + 1)).is_number,
      "and that member is the null-space hyperbola 3x² − 4y² + 1 = 0")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The library mirror
#
# `sl.analytic.conic_through_points(points)` solves the same system numerically (SVD null
# space) and reports the type; the same three examples come out the same.

# %% slideshow={"slide_type": "fragment"}
for kind, pts5 in examples.items():
    conic = sl.analytic.conic_through_points(np.array(pts5, dtype=float))
    print(kind, "→", conic.kind)

# %% slideshow={"slide_type": "skip"} tags=["check"]
for kind, pts5 in examples.items():
    num = sl.analytic.conic_through_points(np.array(pts5, dtype=float))
    exact_c = np.array([float(v) for v in conic_through(pts5)])
    got = np.asarray(num.coefficients, dtype=float)
    check(num.kind == kind and np.allclose(got / np.linalg.norm(got), np.sign(got @ exact_c)
                                           * exact_c / np.linalg.norm(exact_c)),
          f"the numeric {kind} has the exact coefficients (up to scale) and the same type")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Explore: direct versus incremental, and the tangent
#
# Pick a curve type and its parameters. Small dots are the direct points $Q(t_i)$; rings are
# the incremental points (they should sit exactly on the dots). The arrow is the unit
# tangent at the $t$ slider; the readout shows the slope $y'/x'$, the speed, the direction
# cosines and the largest gap between the two point sets.

# %% slideshow={"slide_type": "subslide"}
from splinelab.widgets.analytic import AnalyticExplorer

explorer = AnalyticExplorer(figsize=(6.0, 3.4))
explorer

# %% [markdown] slideshow={"slide_type": "notes"}
# Drag the t slider across t = 0 on the circle: the slope readout goes to infinity-like values
# while the arrow stays perfectly well behaved: that is the whole point of tangent vectors.
# Then switch to the hyperbola and increase the step count.

# %% slideshow={"slide_type": "skip"} tags=["check"]
with explorer.restoring():
    explorer.controls["kind"].value = "ellipse"
    explorer.controls["a"].value = 3.0
    explorer.controls["b"].value = 1.0
    xs, ys = explorer.curve_line.get_data()
    check_close([np.ptp(xs), np.ptp(ys)], [6.0, 2.0], "the drawn ellipse is 2a = 6 wide, 2b = 2 high",
                atol=0.05)
    check(explorer.state["max_gap"] < 1e-9, "its incremental points sit on the direct ones")
    explorer.controls["t"].value = 0.0
    check_close(explorer.state["direction"], [0.0, 1.0], "the tangent at (a, 0) is vertical",
                atol=1e-9)
    check("direction" in explorer.readout.value, "the readout shows the direction cosines")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. Why can't $y = f(x)$ describe a circle? What goes wrong at $(1, 0)$?
# 2. How do you decide whether $(0.6, 0.7)$ is inside $x^2 + y^2 = 1$?
# 3. $Q(t) = (t^2, t^4)$, $R(s) = (s, s^2)$, $s \ge 0$: same points? Same tangents?
#
# <details><summary>Answers</summary>
#
# 1. A function gives one $y$ per $x$; the circle has two. At $(1, 0)$ the tangent is vertical,
#    so $dy/dx$ is infinite.
# 2. Evaluate $F = 0.36 + 0.49 - 1 = -0.15 < 0$: inside.
# 3. Same set (the parabola $y = x^2$, $x \ge 0$), different parametrization: $Q'(t) = (2t, 4t^3)$,
#    $R'(s) = (1, 2s)$. Same direction where both are nonzero, different lengths; $Q'(0) = 0$.
#
# </details>

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Check yourself (continued)
#
# 4. Trig calls and multiplications for 360 incremental points on a circle?
# 5. Five points give a conic with $B^2 - 4AC = 0$. Which kind?
#
# <details><summary>Answers</summary>
#
# 4. Two (one $\sin\Delta t$, one $\cos\Delta t$), plus $4 \cdot 359$ multiplications (and
#    $2 \cdot 359$ additions about the origin, $4 \cdot 359$ about another centre once the
#    shift is folded into constants).
# 5. A parabola (or a degenerate pair of parallel lines).
#
# </details>

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# The graded exercise for this lesson is
# `exercises/incremental_curves/incremental_curves.ipynb`: the circle and ellipse recurrences,
# their operation counts, and a conic through five points, in numpy.
#
# For practice beyond it: derive the incremental recurrence for the spiral $r = e^{ct}$ with
# SymPy (hint: it is a rotation *and* a scaling).
