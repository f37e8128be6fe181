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
# 3. draw a curve by adaptive subdivision with a flatness criterion, and say why it needs fewer
#    segments than even sampling and where it puts them;
# 4. raise the degree of a curve without changing its shape;
# 5. explain why the power form is unstable at high degree and de Casteljau is not;
# 6. trim, intersect, transform and measure curves (`splinelab.ops`).

# %% [markdown] slideshow={"slide_type": "notes"}
# One algorithm, many uses. The construction is pure geometry (points on segments), so it is
# stable, it works in any dimension, and the same triangle of points that gives Q(t) also hands
# us the two halves of the curve. Subdivision then gives rendering and intersection almost for
# free.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

import splinelab as sl
import splinelab.symbolic as sls
from splinelab import plot as slp
from splinelab.geometry import polyline_error
from splinelab.lesson import check, check_close, check_equal
from splinelab.widgets.bezier import BezierExplorer

t, s = sp.symbols("t s")
ts = np.linspace(0.0, 1.0, 401)


def quiet(fig):
    """Static figures: no ipympl toolbar/header (they are pictures, not tools)."""
    for attr in ("toolbar_visible", "header_visible", "footer_visible", "resizable"):
        if hasattr(fig.canvas, attr):
            setattr(fig.canvas, attr, False)
    return fig


def bernstein_sum(points, u):
    n = len(points) - 1
    return sum((sls.bernstein(n, i, t) * points[i] for i in range(n + 1)),
               0 * points[0]).subs(t, u)


def sym_points(n):
    return [sp.Matrix([sp.symbols(f"P{j}x P{j}y")]) for j in range(n + 1)]


def zero_row(expr):
    return sp.expand(expr) == sp.zeros(1, 2)


def points_to_polyline(q, vertices, chunk=256):
    """Distance of each point q to the polyline through vertices (point-to-segment)."""
    a, ab = vertices[:-1], np.diff(vertices, axis=0)
    den = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300)
    out = []
    for block in np.array_split(q, max(1, len(q) // chunk)):
        w = block[:, None, :] - a[None]
        u = np.clip(np.einsum("mkj,kj->mk", w, ab) / den, 0.0, 1.0)
        out.append(np.linalg.norm(w - u[..., None] * ab[None], axis=2).min(axis=1))
    return np.concatenate(out)


def polyline_to_curve(curve, poly, per_chord=5, dense=3000):
    """Largest distance from points along each chord of poly to the curve (to a polyline of
    `dense` curve samples; its own chord error, about 10⁻⁶ here, is the method's slack)."""
    u = np.linspace(0, 1, per_chord)[:, None, None]
    along = (poly[:-1][None] * (1 - u) + poly[1:][None] * u).reshape(-1, poly.shape[1])
    return float(points_to_polyline(along, curve(np.linspace(*curve.domain, dense))).max())


def hausdorff(curve, poly):
    """Both directions: curve samples → polyline and polyline points → curve."""
    return max(polyline_error(curve, poly, 2000), polyline_to_curve(curve, poly))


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

# %% slideshow={"slide_type": "subslide"}
def casteljau(points, u):
    """Every level of the construction: [P, P^1, ..., P^n]."""
    levels = [list(points)]
    while len(levels[-1]) > 1:
        q = levels[-1]
        levels.append([(1 - u) * a + u * b for a, b in zip(q[:-1], q[1:])])
    return levels


pts = np.array([(0.0, 0.0), (1.0, 2.5), (3.0, 3.0), (4.5, 0.5)])
casteljau(pts, 0.5)[-1][0]

# %% slideshow={"slide_type": "skip"} tags=["check"]
ok_apex = ok_level = True
for n in range(1, 7):
    P = sym_points(n)
    lv = casteljau(P, t)
    ok_apex &= zero_row(lv[-1][0] - bernstein_sum(P, t))
    r = n // 2
    ok_level &= zero_row(lv[r][0] - bernstein_sum(P[: r + 1], t))
check(ok_apex, "the apex P₀ⁿ equals the Bernstein sum (n = 1 … 6, exact)")
check(ok_level, "level r, point i is the degree-r Bézier curve of P_i … P_{i+r}")
ok = True
for u in (0.0, 0.3, 0.5, 0.9, 1.0):
    lib = sl.Bezier(pts).de_casteljau(u)
    ok &= all(np.allclose(np.array(a), b) for a, b in zip(casteljau(pts, u), lib, strict=True))
    ok &= np.allclose(lib[-1][0], sl.Bezier(pts)(u))
check(ok, "the library's de_casteljau levels are the hand recursion, and end in Q(t)")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Drag it: the construction at $t$
#
# Slide $t$: the coloured polylines are the levels $P^1, P^2$, the black dot $P^3_0 = Q(t)$.
# Tick *split at t*: the orange and green polygons are the two halves (next slide). *flatten*
# shows the adaptive polyline for the tolerance slider; *elevate* the raised-degree polygon.
# The readout reports $Q(t)$, the segment count of the flattening and the elevated degree.

# %% slideshow={"slide_type": "subslide"}
explorer = BezierExplorer(pts, split=True, title="de Casteljau")
explorer

# %% slideshow={"slide_type": "skip"} tags=["check"]
e = explorer
with e.restoring():
    e.controls["t"].value = 0.3
    hand = casteljau(pts, 0.3)
    check(all(np.allclose(line.get_xydata(), lv)
              for line, lv in zip(e.level_lines, hand[1:-1], strict=True)),
          "at t = 0.3 the drawn levels are P¹ and P²")
    check_close(e.marker.get_xydata(), hand[-1], "the black dot is P₀³ = Q(0.3)")
    q = hand[-1][0]
    check(f"t = 0.300; Q(t) = ({q[0]:.3f}, {q[1]:.3f})" in e.readout_text, "the readout shows Q(0.3)")
    e.drag("points", 2, (3.0, 1.0))
    check_close(e.level_lines[-1].get_xydata(), casteljau(e.values("points"), 0.3)[2],
                "dragging P₂ redraws the construction")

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
# SymPy proves it for a symbolic split parameter $\tau$; halving also brings the polygon
# closer to the curve, about 4 times per halving.

# %% slideshow={"slide_type": "skip"} tags=["check"]
tau = sp.Symbol("tau")
P = sym_points(3)
lv = casteljau(P, tau)
left = [lv[r][0] for r in range(4)]
right = [lv[3 - r][r] for r in range(4)]
check(zero_row(bernstein_sum(left, s) - bernstein_sum(P, tau * s)), "left(s) = Q(τ s), exactly")
check(zero_row(bernstein_sum(right, s) - bernstein_sum(P, tau + (1 - tau) * s)),
      "right(s) = Q(τ + (1 − τ) s), exactly")
with e.restoring():
    e.controls["t"].value = 0.4
    a, b = sl.Bezier(pts).split(0.4)
    check(np.allclose(e.left_line.get_xydata(), a.control_points)
          and np.allclose(e.right_line.get_xydata(), b.control_points),
          "the explorer's orange and green polygons are Bezier.split(0.4)")
    check_close([a(ts), b(ts)], [sl.Bezier(pts)(0.4 * ts), sl.Bezier(pts)(0.4 + 0.6 * ts)],
                "numerically the halves are the curve over [0, 0.4] and [0.4, 1]")


def gap(c):
    return max(np.min(np.linalg.norm(c(ts) - p, axis=1)) for p in c.control_points)


check(max(gap(c) for c in sl.Bezier(pts).split(0.5)) < gap(sl.Bezier(pts)) / 3,
      "after one halving the polygons are over 3 times closer to the curve")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Drawing a curve: even sampling vs adaptive subdivision
#
# *Even sampling* evaluates $Q$ at $m$ equally spaced $t$ and joins the dots: the same $m$ is
# spent on straight parts and on tight bends. *Adaptive subdivision* (the COS 426 notes'
# `Display` procedure): if the control polygon is flat within $\varepsilon$, draw the chord
# $P_0P_n$; otherwise split at $\tfrac12$ and recurse on both halves.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The flatness criterion, and what it guarantees
#
# The notes compare the polygon's length with the chord's,
# $\sum|P_{i+1} - P_i| \le (1+\varepsilon)\,|P_n - P_0|$: relative and cheap, but not a distance
# in drawing units. We use **the largest distance of a control point from the chord**. By the
# convex hull property the piece lies within that distance of its chord, so every point of the
# *curve* is within tol of the polyline. The other direction holds too (every chord point is
# within tol of the curve); we measure **both** below, the Hausdorff distance.

# %% slideshow={"slide_type": "fragment"}
e.toggle("split", False)
e.toggle("flatten", True)
counts, dist = {}, {}
for lt in (-1.0, -2.0, -3.0, -4.0):
    e.controls["log_tol"].value = lt
    poly = e.flat_line.get_xydata()
    counts[10.0**lt] = len(poly) - 1
    dist[10.0**lt] = hausdorff(e.curve, poly)
print({tol: n for tol, n in counts.items()})

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(all(len(sl.Bezier(pts).flatten(tol)) - 1 == counts[tol] for tol in counts),
      "the drawn polylines are the library's flatten(tol)")
check(all(dist[tol] <= tol for tol in dist),
      "Hausdorff distance ≤ tol: curve → polyline and polyline → curve, at each tolerance")
check(f"segments = {counts[1e-4]}" in e.readout_text, "the readout shows the segment count")
check(counts[1e-1] < counts[1e-2] < counts[1e-3] < counts[1e-4], "a looser tolerance needs fewer segments")
slope = np.polyfit(np.log10(list(counts)), np.log10(list(counts.values())), 1)[0]
check(-0.65 < slope < -0.35, f"the count grows like tol^(−1/2) (fitted exponent {slope:.2f})")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Where the segments go
#
# A curve with one tight bend shows the difference. With the same number of segments, even
# sampling misses the bend by far more than tol, while adaptive subdivision puts its vertices
# where the curvature is: short segments in the bend, long ones on the flanks.

# %% slideshow={"slide_type": "skip"}
sharp = sl.Bezier([(0.0, 0.0), (2.0, 4.0), (2.2, 4.0), (4.0, 0.0)])
adaptive = sharp.flatten(1e-3)
m = len(adaptive) - 1
even = sharp(np.linspace(0, 1, m + 1))
err_adaptive, err_even = hausdorff(sharp, adaptive), hausdorff(sharp, even)


def plot_even_vs_adaptive():
    fig, axs = plt.subplots(1, 2, figsize=(7, 2.6), sharey=True)
    quiet(fig)
    for ax, poly, name, err in ((axs[0], even, "even", err_even),
                                (axs[1], adaptive, "adaptive", err_adaptive)):
        slp.plot_curve(sharp, ax, n=600, color="0.8", lw=4)
        ax.plot(*poly.T, "k.-", lw=1, ms=4)
        ax.set_title(f"{name}: {m} segments, error {err:.1e}", fontsize="medium")
        ax.set_aspect("equal")
    fig.tight_layout()

# %% slideshow={"slide_type": "fragment"}
plot_even_vs_adaptive()

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(err_adaptive <= 1e-3 < err_even,
      f"same {m} segments: adaptive within 10⁻³ (both ways), even sampling off by {err_even:.1e}")
lengths = np.linalg.norm(np.diff(adaptive, axis=0), axis=1)
check(lengths.max() > 4 * lengths.min(), "adaptive segments vary in length by more than 4×")
check(abs(adaptive[np.argmin(lengths), 0] - 2.05) < 0.5, "and the shortest sits at the bend")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Degree elevation
#
# Any degree-$n$ curve is also a degree-$(n+1)$ curve: multiply by $1 = (1-t) + t$ and collect
# the Bernstein terms. The new points are cuts of the old legs,
# $$Q_i = \tfrac{i}{n+1}P_{i-1} + \big(1 - \tfrac{i}{n+1}\big)P_i, \qquad i = 0, \dots, n+1.$$
# It is used to join curves of different degree, or to give a designer one more point to drag.
# Elevating again and again, the polygon converges to the curve itself.

# %% slideshow={"slide_type": "skip"} tags=["check"]
n = 3
P = sym_points(n)
Qe = [sp.Rational(i, n + 1) * (P[i - 1] if i > 0 else 0 * P[0])
      + (1 - sp.Rational(i, n + 1)) * (P[i] if i <= n else 0 * P[0]) for i in range(n + 2)]
check(zero_row(bernstein_sum(Qe, t) - bernstein_sum(P, t)), "the elevated points give the same cubic")
unknown = [sp.Matrix([sp.symbols(f"Q{j}x Q{j}y")]) for j in range(n + 2)]
eqs = sp.expand(bernstein_sum(unknown, t) - bernstein_sum(P, t))
sol = sp.solve([c for comp in eqs for c in sp.Poly(comp, t).all_coeffs()],
               [x for q in unknown for x in q])
check(all(sp.simplify(sol[unknown[i][k]] - Qe[i][k]) == 0 for i in range(n + 2) for k in range(2)),
      "coefficient matching gives exactly these points (the formula is the only solution)")
with e.restoring():
    e.toggle("flatten", False)
    e.controls["elevate"].value = 1
    check_close(e.elevated_line.get_xydata(), sl.Bezier(pts).elevate().control_points,
                "the explorer draws Bezier.elevate()'s polygon")
    check_close(sl.Bezier(e.elevated_line.get_xydata())(ts), sl.Bezier(pts)(ts),
                "the degree-4 polygon gives the same curve")
    check("elevated to degree 4" in e.readout_text, "the readout says degree 4")
    dist_el = [max(np.min(np.linalg.norm(sl.Bezier(pts)(ts) - p, axis=1))
                   for p in sl.Bezier(pts).elevate(k).control_points) for k in (1, 4, 16, 64)]
    check(all(a > b for a, b in zip(dist_el, dist_el[1:])),
          "elevating 1, 4, 16, 64 times: the polygon closes in on the curve")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Stability: power form versus de Casteljau at degree 20
#
# The same polynomial can be stored as power coefficients $Q(t) = \sum_k a_k t^k$ and evaluated
# by Horner's rule. At degree 20 the coefficients reach $10^8$ with alternating signs and cancel
# to values of size 1: every rounding error of size $10^{-16}\cdot 10^8$ survives. de Casteljau
# only forms convex combinations of numbers of size 1, so its error stays at one rounding. We
# measure both against **exact** evaluation (rational arithmetic on the same inputs).

# %% slideshow={"slide_type": "skip"}
rng = np.random.default_rng(20)
P20 = rng.uniform(-1.0, 1.0, size=(21, 2))
b20 = sl.Bezier(P20)
p20 = sl.PowerCurve.from_bezier(b20)
tt = np.linspace(0.0, 1.0, 201)
exact = b20.evaluate_exact(tt)
err_bez = np.linalg.norm(b20(tt) - exact, axis=1)
err_pow = np.linalg.norm(p20(tt) - exact, axis=1)


def plot_stability():
    fig, ax = plt.subplots(figsize=(6.5, 2.6))
    quiet(fig)
    ax.semilogy(tt, np.maximum(err_pow, 1e-18), label="power form (Horner)")
    ax.semilogy(tt, np.maximum(err_bez, 1e-18), label="Bernstein / de Casteljau")
    ax.axhline(1e-14, color="k", lw=0.8, ls=":")
    ax.set_xlabel("t")
    ax.set_ylabel("error vs exact")
    ax.legend(fontsize="small")
    fig.tight_layout()

# %% slideshow={"slide_type": "subslide"}
plot_stability()
print(f"largest error: power {err_pow.max():.1e}, "
      f"de Casteljau {err_bez.max():.1e}")

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(err_bez.max() <= 1e-14, "de Casteljau at degree 20 is within 10⁻¹⁴ of exact")
check(err_pow.max() > 1e-10 and err_pow.max() > 1e4 * err_bez.max(),
      "the power form is off by more than 10⁻¹⁰, over 10⁴ times worse")
check(np.abs(p20.coefficients).max() > 1e6, "its coefficients exceed 10⁶")
check_close(p20.coefficients, sl.basis.bezier_matrix(20) @ P20,
            "the power coefficients are M₂₀·P (the closed form of lesson 04)", rtol=1e-12, atol=1e-6)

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

# %% slideshow={"slide_type": "skip"} tags=["check"]
t0, t1 = sp.Rational(1, 5), sp.Rational(7, 10)
a_ = sp.symbols("a0:4")
re = sp.Poly(sp.expand(sum(a_[k] * t**k for k in range(4)).subs(t, t0 + (t1 - t0) * s)), s)
delta = t1 - t0
check(all(sp.expand(re.coeff_monomial(s**r) - delta**r * sum(
    sp.binomial(k, r) * a_[k] * t0**(k - r) for k in range(r, 4))) == 0 for r in range(4)),
      "the trimmed power coefficients follow Eq. 2.68")
bz = sl.Bezier(pts)
tb = sl.ops.trim(bz, 0.2, 0.7)
check(type(tb) is sl.Bezier and np.allclose(tb(ts), bz(0.2 + 0.5 * ts)),
      "trim(Bézier, 0.2, 0.7) is a Bézier curve over [0.2, 0.7]")
left07, _ = bz.split(0.7)
check_close(left07.split(0.2 / 0.7)[1].control_points, tb.control_points,
            "it equals two splits: at 0.7, then at 0.2/0.7")
tp = sl.ops.trim(sl.PowerCurve.from_bezier(bz), 0.2, 0.7)
check(type(tp) is sl.PowerCurve and np.allclose(tp(ts), bz(0.2 + 0.5 * ts)),
      "trimming the power form gives a power curve, the same piece")
pieces = sl.ops.segment(bz, [0.25, 0.6])
check_close(np.vstack([p(1.0) for p in pieces]), bz([0.25, 0.6, 1.0]),
            "segment() at 0.25 and 0.6 gives three pieces ending at those parameters")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Intersection: subdivide, then Newton
#
# Two curves meet where $P(s) = Q(t)$: two equations, two unknowns, nonlinear. Newton–Raphson
# (the CAD notes' suggestion) converges fast but needs a starting guess near each solution. Bézier
# curves supply the guesses: if the bounding boxes of two pieces do not overlap, they cannot meet
# (convex hull); otherwise split the larger piece and recurse, until both pieces are flat; the
# chords' crossing is the seed. Tangential contacts are merged; disjoint curves give none.

# %% slideshow={"slide_type": "fragment"}
A = sl.Bezier([(0.0, 0.0), (1.0, 2.0), (2.0, -1.0), (3.0, 1.0)])
B = sl.Bezier([(0.0, 1.5), (1.5, -2.0), (2.5, 2.0), (3.2, -0.5)])
hits = sl.ops.intersect(A, B)
hits

# %% slideshow={"slide_type": "skip"} tags=["check"]
def polyline_crossings(p, q):
    """Independent check: crossings of two dense polylines (segment-segment intersections)."""
    out = []
    for i in range(len(p) - 1):
        d1, d2 = p[i + 1] - p[i], q[1:] - q[:-1]
        den = d1[0] * d2[:, 1] - d1[1] * d2[:, 0]
        w = q[:-1] - p[i]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = (w[:, 0] * d2[:, 1] - w[:, 1] * d2[:, 0]) / den
            v = (w[:, 0] * d1[1] - w[:, 1] * d1[0]) / den
        ok = (u >= 0) & (u < 1) & (v >= 0) & (v < 1)
        out += [p[i] + uu * d1 for uu in u[ok]]
    return np.array(out)


check_close(A(hits[:, 0]), B(hits[:, 1]), "at each (s, t) found, A(s) = B(t)", atol=1e-12)
dense = polyline_crossings(A(np.linspace(0, 1, 801)), B(np.linspace(0, 1, 801)))
check(len(dense) == len(hits) and np.allclose(np.sort(dense[:, 0]), np.sort(A(hits[:, 0])[:, 0]),
                                              atol=1e-3),
      f"dense polylines cross at the same {len(hits)} places")
par = sl.Bezier([(-1.0, 0.0), (0.0, -2.0), (1.0, 0.0)])
touch = sl.ops.intersect(par, sl.Bezier([(-1.0, -1.0), (1.0, -1.0)]))
check(len(touch) == 1 and np.allclose(par(touch[0, 0]), (0.0, -1.0), atol=1e-6),
      "a tangential contact (parabola and y = −1) is reported once, at (0, −1)")
check_equal(sl.ops.intersect(par, sl.Bezier([(-1.0, -1.5), (1.0, -1.5)])).shape, (0, 2),
            "the parabola and the line y = −1.5 below it give no intersection")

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
L = sl.ops.arc_length(bz)
unit = sl.ops.arc_length_parametrize(bz)
print(f"L = {L:.10f}; the unit-speed curve runs over {unit.domain}")

# %% slideshow={"slide_type": "skip"} tags=["check"]
aff, shift = np.array([[0.0, -2.0], [1.0, 0.5]]), np.array([1.0, 3.0])
check(all(np.allclose(sl.ops.transform(c, aff, shift)(ts), sl.ops.transform_samples(c, aff, ts, shift))
          for c in (bz, sl.PowerCurve.from_bezier(bz))), "affine: transforming the data equals transforming samples")
H = np.array([[1.0, 0, 0], [0, 1.0, 0], [0.3, 0.1, 1.0]])
check(not np.allclose(sl.ops.transform(bz, H)(ts), sl.ops.transform_samples(bz, H, ts), atol=1e-3),
      "perspective: the polynomial on mapped points is a different curve")
rb = sl.RationalBezier(pts, np.ones(4))
check_close(sl.ops.transform(rb, H)(ts), sl.ops.transform_samples(rb, H, ts),
            "the rational curve's homogeneous points give the exact image")
nodes, weights = np.polynomial.legendre.leggauss(20)        # independent: 64 × 20-point Gauss
edges = np.linspace(0, 1, 65)
mid, half_w = (edges[1:] + edges[:-1]) / 2, np.diff(edges) / 2
u_all = (mid[:, None] + half_w[:, None] * nodes[None]).ravel()
L_gauss = np.sum(np.linalg.norm(bz.derivative()(u_all), axis=1) * (half_w[:, None] * weights).ravel())
check_close(L, L_gauss, "arc_length equals a fixed 1280-point Gauss–Legendre sum", atol=1e-10)
chords = [np.sum(np.linalg.norm(np.diff(bz.flatten(tol), axis=0), axis=1))
          for tol in (1e-1, 1e-2, 1e-3, 1e-4)]
check(all(x <= y + 1e-12 for x, y in zip(chords, chords[1:])) and chords[-1] <= L,
      "the 4 flattened polylines (tol 10⁻¹ … 10⁻⁴) grow towards L, each at most L (a chord is "
      "never longer than its arc)")
check(L - chords[-1] < 1e-3, "at tol 10⁻⁴ the polyline is within 10⁻³ of L")
sig = np.linspace(*unit.domain, 50)
check(np.isclose(unit.domain[1], L) and np.allclose(np.linalg.norm(unit.derivative()(sig), axis=1),
                                                     1.0, atol=1e-6),
      "the arc-length parametrization runs over [0, L] at unit speed")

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

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Check yourself (continued)
#
# 4. Elevating a cubic once: how many control points, and does the curve change?
# <details><summary>Answer</summary>Five; the curve is exactly the same polynomial.</details>
#
# 5. Why is Horner's rule on power coefficients inaccurate for degree 20 on $[0, 1]$?
# <details><summary>Answer</summary>The coefficients are huge with alternating signs; their
# rounding errors do not cancel while the values do. de Casteljau only averages values of the
# size of the control points.</details>
#
# 6. "The polyline is within tol of the curve": which distance is that?
# <details><summary>Answer</summary>Both ways: every curve point is within tol of the polyline
# and every polyline point within tol of the curve (Hausdorff distance ≤ tol).</details>

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/de_casteljau/de_casteljau.ipynb`: write de Casteljau evaluation (vectorized over
# many $t$) and the split, checked against the Bernstein sum.
