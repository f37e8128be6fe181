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
# # 05 · de Casteljau: evaluate, split, draw, elevate, manipulate
#
# **Objectives.** After this lesson you can
#
# 1. evaluate a Bézier curve by repeated linear interpolation and prove it equals the Bernstein sum;
# 2. split a curve at any $t$ into two Bézier curves, using the by-products of that evaluation;
# 3. draw a curve by adaptive subdivision with a flatness test, and say why it needs fewer
#    segments than even sampling and where it puts them;
# 4. raise the degree of a curve without changing its shape;
# 5. explain why the power form is unstable at high degree and de Casteljau is not;
# 6. trim, intersect, transform and measure curves (`splinelab.ops`).

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: one algorithm, many uses. The construction is pure geometry (points on
# segments), so it is stable, it works in any dimension, and the same triangle of points that
# gives Q(t) also hands us the two halves of the curve. Subdivision then gives rendering and
# intersection almost for free.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from scipy.integrate import quad

import splinelab as sl
import splinelab.symbolic as sls
from splinelab import plot as slp
from splinelab.curves._bernstein import exact_evaluate
from splinelab.widgets.bezier import BezierExplorer, polyline_error

t, s = sp.symbols("t s")
ts = np.linspace(0.0, 1.0, 401)


def quiet(fig):
    """Static figures: no ipympl toolbar/header (they are pictures, not tools)."""
    for attr in ("toolbar_visible", "header_visible", "footer_visible", "resizable"):
        if hasattr(fig.canvas, attr):
            setattr(fig.canvas, attr, False)
    return fig


def casteljau(points, u):
    """Every level of the construction, written out: [P, P^1, ..., P^n]."""
    levels = [list(points)]
    while len(levels[-1]) > 1:
        q = levels[-1]
        levels.append([(1 - u) * q[i] + u * q[i + 1] for i in range(len(q) - 1)])
    return levels


def bernstein_sum(points, u):
    n = len(points) - 1
    return sum((sls.bernstein(n, i, t) * points[i] for i in range(n + 1)), 0 * points[0]).subs(t, u)


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: interpolate, and interpolate again
#
# Fix $t$. On every leg of the control polygon put the point a fraction $t$ of the way along.
# That gives $n$ points, so $n - 1$ legs: do it again. After $n$ rounds one point is left, and
# it is $Q(t)$:
# $$P_i^{0} = P_i,\qquad P_i^{r} = (1-t)\,P_i^{r-1} + t\,P_{i+1}^{r-1},\qquad Q(t) = P_0^{n}.$$
# Why it is the Bernstein sum: each round multiplies by $(1-t)$ or $t$ on the way down a
# triangle, and the number of paths from $P_i$ to the apex is $\binom{n}{i}$ (Pascal again), so
# $P_i$ arrives with weight $\binom{n}{i}t^i(1-t)^{n-i} = B_{i,n}(t)$.

# %% slideshow={"slide_type": "fragment"}
for n in range(1, 7):
    P = [sp.Matrix([sp.symbols(f"P{j}x P{j}y")]) for j in range(n + 1)]
    apex = casteljau(P, t)[-1][0]
    assert sp.expand(apex - bernstein_sum(P, t)) == sp.zeros(1, 2)
    # level r, point i is the degree-r Bezier curve of P_i .. P_{i+r}
    lv = casteljau(P, t)
    r, i = n // 2, 0
    assert sp.expand(lv[r][i] - bernstein_sum(P[i:i + r + 1], t)) == sp.zeros(1, 2)
# numeric mirror: the library's levels are the hand recursion
pts = np.array([(0.0, 0.0), (1.0, 2.5), (3.0, 3.0), (4.5, 0.5)])
for u in (0.0, 0.3, 0.5, 0.9, 1.0):
    ours = casteljau(pts, u)
    lib = sl.Bezier(pts).de_casteljau(u)
    assert all(np.allclose(np.array(a), b) for a, b in zip(ours, lib, strict=True))
    assert np.allclose(lib[-1][0], sl.Bezier(pts)(u))

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Drag it: the construction at $t$
#
# Slide $t$: the coloured polylines are the levels $P^1, P^2$, the black dot $P^3_0 = Q(t)$.
# Tick *split at t*: the orange and green polygons are the two halves (next slide). *flatten*
# shows the adaptive polyline for the tolerance slider; *elevate* the raised-degree polygon.
# The readout reports $Q(t)$, the segment count of the flattening and the elevated degree.

# %% slideshow={"slide_type": "-"}
explorer = BezierExplorer(pts, split=True, title="de Casteljau")
explorer

# %% slideshow={"slide_type": "fragment"}
e = explorer
e.controls["t"].value = 0.3
hand = casteljau(pts, 0.3)
for line, lv in zip(e.level_lines, hand[1:-1], strict=True):
    assert np.allclose(line.get_xydata(), lv)
assert np.allclose(e.marker.get_xydata(), hand[-1])
q = hand[-1][0]
assert f"t = 0.300; Q(t) = ({q[0]:.3f}, {q[1]:.3f})" in e.readout_text
e.drag("points", 2, (3.0, 1.0))
assert np.allclose(e.level_lines[-1].get_xydata(), casteljau(e.values("points"), 0.3)[2])
e.drag("points", 2, pts[2])

# %% [markdown] slideshow={"slide_type": "notes"}
# Ask: at t = 0.3 the dot is 30 % along the last green segment. Which two points does the last
# segment join? (The two level-2 points.) Then tick split: both halves are Bézier curves of the
# same degree whose polygons hug the curve more closely than the original one.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Splitting: the triangle's edges are the halves
#
# The left edge of the triangle, $P_0^0, P_0^1, \dots, P_0^n$, is the control polygon of the part
# over $[0, t]$; the right edge, $P_0^n, P_1^{n-1}, \dots, P_n^0$, of the part over $[t, 1]$.
# Each is re-parametrized to $[0, 1]$: left$(s) = Q(t\,s)$, right$(s) = Q(t + (1-t)s)$.
# SymPy proves it for a symbolic split parameter $\tau$.

# %% slideshow={"slide_type": "fragment"}
tau = sp.Symbol("tau")
P = [sp.Matrix([sp.symbols(f"P{j}x P{j}y")]) for j in range(4)]
lv = casteljau(P, tau)
left = [lv[r][0] for r in range(4)]
right = [lv[3 - r][r] for r in range(4)]
assert sp.expand(bernstein_sum(left, s) - bernstein_sum(P, tau * s)) == sp.zeros(1, 2)
assert sp.expand(bernstein_sum(right, s) - bernstein_sum(P, tau + (1 - tau) * s)) == sp.zeros(1, 2)
# the explorer's orange/green polygons, and Bezier.split, are these edges
e.controls["t"].value = 0.4
a, b = sl.Bezier(pts).split(0.4)
assert np.allclose(e.left_line.get_xydata(), a.control_points)
assert np.allclose(e.right_line.get_xydata(), b.control_points)
assert np.allclose(a(ts), sl.Bezier(pts)(0.4 * ts)) and np.allclose(b(ts), sl.Bezier(pts)(0.4 + 0.6 * ts))
# halving shrinks the polygon towards the curve: its largest distance to the curve falls ~4x
gap = lambda c: max(np.min(np.linalg.norm(c(ts) - p, axis=1)) for p in c.control_points)  # noqa: E731
whole = gap(sl.Bezier(pts))
half = max(gap(c) for c in sl.Bezier(pts).split(0.5))
assert half < whole / 3

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Drawing a curve: even sampling vs adaptive subdivision
#
# *Even sampling* evaluates $Q$ at $m$ equally spaced $t$ and joins the dots: simple, but the
# same $m$ is spent on straight parts and on tight bends. *Adaptive subdivision* (the COS 426
# notes' `Display` procedure): if the control polygon is flat within $\varepsilon$, draw the chord
# $P_0P_n$; otherwise split at $\tfrac12$ and recurse on both halves.
#
# The flatness test decides what "within $\varepsilon$" means. The notes compare the polygon's
# length with the chord's, $\sum|P_{i+1} - P_i| \le (1+\varepsilon)\,|P_n - P_0|$: relative and
# cheap, but it does not bound the distance in drawing units. We use **the largest distance of a
# control point from the chord**: by the convex hull property the piece lies within that distance
# of the chord, so the whole polyline is guaranteed to be within tol of the curve.

# %% slideshow={"slide_type": "fragment"}
e.toggle("split", False)
e.toggle("flatten", True)
counts = {}
for lt in (-1.0, -2.0, -3.0, -4.0):
    e.controls["log_tol"].value = lt
    tol = 10.0**lt
    poly = e.flat_line.get_xydata()
    assert polyline_error(e.curve, poly, 4000) <= tol                 # within tol, as promised
    counts[tol] = len(poly) - 1
    assert f"segments = {counts[tol]}" in e.readout_text
assert counts[1e-1] < counts[1e-2] < counts[1e-3] < counts[1e-4]     # looser: fewer segments
# a chord's error is about h^2 |Q''| / 8, so the count grows like tol^(-1/2)
slope = np.polyfit(np.log10(list(counts)), np.log10(list(counts.values())), 1)[0]
assert -0.65 < slope < -0.35, slope
counts

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Where the segments go
#
# A curve with one tight bend shows the difference. With the same number of segments, even
# sampling misses the bend by far more than tol, while adaptive subdivision puts its vertices
# where the curvature is: short segments in the bend, long ones on the flanks.

# %% slideshow={"slide_type": "fragment"}
sharp = sl.Bezier([(0.0, 0.0), (2.0, 4.0), (2.2, 4.0), (4.0, 0.0)])
tol = 1e-3
adaptive = sharp.flatten(tol)
m = len(adaptive) - 1
even = sharp(np.linspace(0, 1, m + 1))
err_adaptive, err_even = polyline_error(sharp, adaptive, 4000), polyline_error(sharp, even, 4000)
assert err_adaptive <= tol < err_even
# vertices cluster at the bend: the shortest adaptive segment is far shorter than the longest
lengths = np.linalg.norm(np.diff(adaptive, axis=0), axis=1)
assert lengths.max() > 4 * lengths.min()
mid = np.argmin(lengths)
assert abs(adaptive[mid, 0] - 2.05) < 0.5                    # ... and the shortest sits at the bend

fig, axs = plt.subplots(1, 2, figsize=(9, 3), sharey=True)
quiet(fig)
for ax, poly, name, err in ((axs[0], even, "even", err_even),
                            (axs[1], adaptive, "adaptive", err_adaptive)):
    slp.plot_curve(sharp, ax, n=600, color="0.8", lw=4)
    ax.plot(*poly.T, "k.-", lw=1, ms=4)
    ax.set_title(f"{name}: {m} segments, error {err:.1e}")
    ax.set_aspect("equal")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Degree elevation
#
# Any degree-$n$ curve is also a degree-$(n+1)$ curve: multiply by $1 = (1-t) + t$ and collect
# the Bernstein terms. The new points are cuts of the old legs,
# $$Q_i = \tfrac{i}{n+1}P_{i-1} + \big(1 - \tfrac{i}{n+1}\big)P_i, \qquad i = 0, \dots, n+1.$$
# It is used to join curves of different degree, or to give a designer one more point to drag.
# Elevating again and again, the polygon converges to the curve itself.

# %% slideshow={"slide_type": "fragment"}
n = 3
P = [sp.Matrix([sp.symbols(f"P{j}x P{j}y")]) for j in range(n + 1)]
Qe = [sp.Rational(i, n + 1) * (P[i - 1] if i > 0 else 0 * P[0])
      + (1 - sp.Rational(i, n + 1)) * (P[i] if i <= n else 0 * P[0]) for i in range(n + 2)]
assert sp.expand(bernstein_sum(Qe, t) - bernstein_sum(P, t)) == sp.zeros(1, 2)
# the same from (1 - t + t) * Q(t): coefficient matching, solved by SymPy
unknown = [sp.Matrix([sp.symbols(f"Q{j}x Q{j}y")]) for j in range(n + 2)]
eqs = sp.expand(bernstein_sum(unknown, t) - bernstein_sum(P, t))
coeffs = [c for comp in eqs for c in sp.Poly(comp, t).all_coeffs()]
sol = sp.solve(coeffs, [x for q in unknown for x in q])
assert all(sp.simplify(sol[unknown[i][k]] - Qe[i][k]) == 0 for i in range(n + 2) for k in range(2))
e.toggle("flatten", False)
e.controls["elevate"].value = 1
assert np.allclose(e.elevated_line.get_xydata(), sl.Bezier(pts).elevate().control_points)
assert np.allclose(sl.Bezier(e.elevated_line.get_xydata())(ts), sl.Bezier(pts)(ts))
assert "elevated to degree 4" in e.readout_text
dist = []
for k in (1, 4, 16, 64):
    poly = sl.Bezier(pts).elevate(k).control_points
    dist.append(max(np.min(np.linalg.norm(sl.Bezier(pts)(ts) - p, axis=1)) for p in poly))
assert all(a > b for a, b in zip(dist, dist[1:]))            # the polygon closes in on the curve
e.controls["elevate"].value = 0

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Stability: power form versus de Casteljau at degree 20
#
# The same polynomial can be stored as power coefficients $Q(t) = \sum_k a_k t^k$ (the matrix form
# $T\,M_n\,P$ multiplied out) and evaluated by Horner's rule. At degree 20 the coefficients reach
# $10^8$ with alternating signs and cancel to values of size 1: every rounding error of size
# $10^{-16}\cdot 10^8$ survives. de Casteljau only forms convex combinations of numbers of size 1,
# so its error stays at the level of one rounding. We measure both against **exact** evaluation
# (de Casteljau in integer arithmetic on the same floating-point inputs, rounded once).

# %% slideshow={"slide_type": "fragment"}
rng = np.random.default_rng(20)
P20 = rng.uniform(-1.0, 1.0, size=(21, 2))
b20 = sl.Bezier(P20)
p20 = b20.to_power()
tt = np.linspace(0.0, 1.0, 201)
exact = exact_evaluate(P20, tt)
err_bez = np.linalg.norm(b20(tt) - exact, axis=1)
err_pow = np.linalg.norm(p20(tt) - exact, axis=1)
assert err_bez.max() <= 1e-14                                 # the design goal
assert err_pow.max() > 1e-10 and err_pow.max() > 1e4 * err_bez.max()
assert np.abs(p20.coefficients).max() > 1e6
# the power coefficients are M_20 P (the closed form of lesson 04)
assert np.allclose(p20.coefficients, sl.basis.bezier_matrix(20) @ P20, rtol=1e-12, atol=1e-6)

fig, ax = plt.subplots(figsize=(6.5, 3))
quiet(fig)
ax.semilogy(tt, np.maximum(err_pow, 1e-18), label="power form (Horner)")
ax.semilogy(tt, np.maximum(err_bez, 1e-18), label="Bernstein / de Casteljau")
ax.axhline(1e-14, color="k", lw=0.8, ls=":")
ax.set_xlabel("t")
ax.set_ylabel("error vs exact")
ax.legend(fontsize="small")
ax.set_title("degree 20: error against exact rational evaluation")
f"largest error: power {err_pow.max():.1e}, de Casteljau {err_bez.max():.1e}"

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Curve manipulation: trimming by reparametrization
#
# To keep only $t \in [t_0, t_1]$, substitute $t = t_0 + (t_1 - t_0)\,s$ with $s \in [0, 1]$; the
# result should be a curve *of the same kind*:
#
# * Bézier: split at $t_1$, then split the left part at $t_0/t_1$ (two de Casteljau runs);
# * power form: expand $(t_0 + \Delta s)^k$ with the binomial theorem (the CAD notes' Eq. 2.68),
#   $a'_r = \Delta^r \sum_{k \ge r} \binom{k}{r} a_k\,t_0^{k-r}$.
#
# **Correction to the CAD notes (2.5.4):** splitting the line $P_0P_1$ at $P_2$ gives the lines
# $P_0P_2$ and $P_2P_1$ (the notes print $P_0P_1$ for the second, which is the whole line again).

# %% slideshow={"slide_type": "fragment"}
t0, t1 = sp.Rational(1, 5), sp.Rational(7, 10)
a = sp.symbols("a0:4")
poly = sum(a[k] * t**k for k in range(4))
re = sp.Poly(sp.expand(poly.subs(t, t0 + (t1 - t0) * s)), s)
delta = t1 - t0
for r in range(4):
    formula = delta**r * sum(sp.binomial(k, r) * a[k] * t0**(k - r) for k in range(r, 4))
    assert sp.expand(re.coeff_monomial(s**r) - formula) == 0
# numeric mirror for every family
bz = sl.Bezier(pts)
tb = sl.ops.trim(bz, 0.2, 0.7)
assert type(tb) is sl.Bezier and np.allclose(tb(ts), bz(0.2 + 0.5 * ts))
left, _ = bz.split(0.7)
via_splits = left.split(0.2 / 0.7)[1]
assert np.allclose(via_splits.control_points, tb.control_points)
pc = bz.to_power()
tp = sl.ops.trim(pc, 0.2, 0.7)
assert type(tp) is sl.PowerCurve and np.allclose(tp(ts), bz(0.2 + 0.5 * ts))
pieces = sl.ops.segment(bz, [0.25, 0.6])
assert np.allclose(np.vstack([p(1.0) for p in pieces]), bz([0.25, 0.6, 1.0]))

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Intersection: subdivide, then Newton
#
# Two curves meet where $P(s) = Q(t)$: two equations, two unknowns, nonlinear. Newton–Raphson
# (the CAD notes' suggestion) converges fast but needs a starting guess near each solution. Bézier
# curves supply the guesses: if the bounding boxes of two pieces do not overlap, they cannot meet
# (convex hull); otherwise split the larger piece and recurse, until both pieces are flat; the
# chords' crossing is the seed. Tangential contacts (several seeds, one answer) are merged;
# disjoint curves give none.

# %% slideshow={"slide_type": "fragment"}
A = sl.Bezier([(0.0, 0.0), (1.0, 2.0), (2.0, -1.0), (3.0, 1.0)])
B = sl.Bezier([(0.0, 1.5), (1.5, -2.0), (2.5, 2.0), (3.2, -0.5)])
hits = sl.ops.intersect(A, B)
assert np.allclose(A(hits[:, 0]), B(hits[:, 1]), atol=1e-12)


def polyline_crossings(p, q):
    """Independent check: crossings of two dense polylines (segment-segment tests)."""
    out = []
    for i in range(len(p) - 1):
        d1 = p[i + 1] - p[i]
        d2 = q[1:] - q[:-1]
        den = d1[0] * d2[:, 1] - d1[1] * d2[:, 0]
        w = q[:-1] - p[i]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = (w[:, 0] * d2[:, 1] - w[:, 1] * d2[:, 0]) / den
            v = (w[:, 0] * d1[1] - w[:, 1] * d1[0]) / den
        ok = (u >= 0) & (u < 1) & (v >= 0) & (v < 1)
        out += [p[i] + uu * d1 for uu in u[ok]]
    return np.array(out)


dense = polyline_crossings(A(np.linspace(0, 1, 801)), B(np.linspace(0, 1, 801)))
assert len(dense) == len(hits)
assert np.allclose(np.sort(dense[:, 0]), np.sort(A(hits[:, 0])[:, 0]), atol=1e-3)
# a tangential contact: the parabola y = x^2 - 1 ... and the line y = -1 it touches at x = 0
par = sl.Bezier([(-1.0, 0.0), (0.0, -2.0), (1.0, 0.0)])
touch = sl.ops.intersect(par, sl.Bezier([(-1.0, -1.0), (1.0, -1.0)]))
assert len(touch) == 1 and np.allclose(par(touch[0, 0]), (0.0, -1.0), atol=1e-6)
assert sl.ops.intersect(par, sl.Bezier([(-1.0, -1.5), (1.0, -1.5)])).shape == (0, 2)
hits

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Transformations and arc length
#
# * **Transform** the defining data, not the samples: for affine maps the two agree for every
#   family (lesson 04 shows why); for a perspective map only a rational curve's homogeneous
#   points give the exact image.
# * **Arc length** $L = \int_0^1 |Q'(t)|\,dt$ has no closed form for cubics; it is integrated
#   numerically (adaptive Gauss–Legendre). A flattened polyline is shorter than the curve (a chord
#   is never longer than its arc) and converges to $L$ as tol shrinks.
# * **Arc-length reparametrization** $Q(t(\sigma))$ runs at unit speed: equal steps in $\sigma$
#   are equal distances along the curve.

# %% slideshow={"slide_type": "fragment"}
aff, shift = np.array([[0.0, -2.0], [1.0, 0.5]]), np.array([1.0, 3.0])
for c in (bz, bz.to_power()):
    assert np.allclose(sl.ops.transform(c, aff, shift)(ts), sl.ops.transform_samples(c, aff, ts, shift))
H = np.array([[1.0, 0, 0], [0, 1.0, 0], [0.3, 0.1, 1.0]])
assert not np.allclose(sl.ops.transform(bz, H)(ts), sl.ops.transform_samples(bz, H, ts), atol=1e-3)
rb = sl.RationalBezier(pts, np.ones(4))
assert np.allclose(sl.ops.transform(rb, H)(ts), sl.ops.transform_samples(rb, H, ts))

L = sl.ops.arc_length(bz)
speed = lambda u: np.linalg.norm(bz.derivative()(u))  # noqa: E731
L_quad = quad(speed, 0.0, 1.0, epsabs=1e-13, epsrel=1e-13)[0]
assert abs(L - L_quad) < 1e-10
chords = [np.sum(np.linalg.norm(np.diff(bz.flatten(tol), axis=0), axis=1))
          for tol in (1e-1, 1e-2, 1e-3, 1e-4)]
assert all(x <= y + 1e-12 for x, y in zip(chords, chords[1:])) and chords[-1] <= L
assert L - chords[-1] < 1e-3
unit = sl.ops.arc_length_parametrize(bz)
sig = np.linspace(*unit.domain, 50)
assert np.isclose(unit.domain[1], L) and np.allclose(np.linalg.norm(unit.derivative()(sig), axis=1), 1.0,
                                                     atol=1e-6)
f"L = {L:.10f}"

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. At $t = 1/2$, what is $P_0^1$ for a cubic, and what is $P_0^3$?
# <details><summary>Answer</summary>$P_0^1 = (P_0 + P_1)/2$, the midpoint of the first leg;
# $P_0^3 = (P_0 + 3P_1 + 3P_2 + P_3)/8 = Q(1/2)$.</details>
#
# 2. After splitting at $t = 0.3$, which control points of the left half do you already know
# without computing anything?
# <details><summary>Answer</summary>$P_0$ (it is the start) and $Q(0.3)$ (the end); the inner
# ones are $P_0^1$ and $P_0^2$.</details>
#
# 3. You halve the tolerance of the adaptive flattening. Roughly how many more segments?
# <details><summary>Answer</summary>About $\sqrt2$ times as many: the chord error falls with the
# square of the segment length.</details>
#
# 4. Elevating a cubic once: how many control points, and does the curve change?
# <details><summary>Answer</summary>Five; the curve is exactly the same polynomial.</details>
#
# 5. Why is Horner's rule on power coefficients inaccurate for degree 20 on $[0, 1]$?
# <details><summary>Answer</summary>The coefficients are huge with alternating signs; their
# rounding errors do not cancel while the values do. de Casteljau only averages values of the
# size of the control points.</details>

# %% [markdown] slideshow={"slide_type": "fragment"}
# ## Exercise
#
# The graded exercise **`de_casteljau`** (in `exercises/source/de_casteljau/`) asks you to write
# de Casteljau evaluation (vectorized over many $t$) and the split, and tests them against the
# Bernstein sum.
