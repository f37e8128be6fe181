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
# # 13 · Rational curves and NURBS
#
# **Objectives.** After this lesson you can
#
# 1. write a point in homogeneous coordinates and a rational curve as the projection of a
#    polynomial curve one dimension up;
# 2. say what a weight does, and predict it in the weights explorer;
# 3. build an exact circle (and the other conics) as rational quadratics, and find the weight
#    $\tfrac{\sqrt2}{2}$ yourself;
# 4. prove that no polynomial curve is a circle;
# 5. explain and check projective (perspective) invariance: transforming the control points is
#    the same as transforming the curve, for rational curves only.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: the one trick is the extra coordinate. A NURBS curve is an ordinary B-spline
# drawn in (wx, wy, w) space and then seen through a pinhole at the origin onto the plane
# w = 1. Every property follows: weights move the lifted points along rays; perspective maps
# are linear maps of the lifted space; conics are the shadows of parabolas.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import numpy as np
import sympy as sp
import splinelab as sl
import splinelab.symbolic as sls
from splinelab.curves.homogeneous import projective_map
from splinelab.lesson import check, check_close, check_equal

rng = np.random.default_rng(13)
t = sp.Symbol("t", real=True)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Homogeneous coordinates
#
# The point $(x, y)$ is represented by any $(wx, wy, w)$ with $w > 0$; dividing by the last
# coordinate brings it back. A **rational curve** is a polynomial curve $H(t) = (A(t), w(t))$
# in this lifted space, projected:
# $$C(t) = \frac{A(t)}{w(t)} = \frac{\sum_i N_{i,p}(t)\, w_i P_i}{\sum_i N_{i,p}(t)\, w_i}.$$
# With B-spline basis functions and any knot vector this is a **NURBS** (non-uniform rational
# B-spline). The lifted control points are $(w_i P_i, w_i)$. Equal weights cancel: the plain
# B-spline is the special case $w_i = 1$.

# %% slideshow={"slide_type": "subslide"}
P = np.array([[0, 0], [1, 2], [3, 2], [4, 0.0]])
w = np.array([1.0, 3.0, 0.5, 1.0])
curve = sl.NURBS([0, 0, 0, 0, 1, 1, 1, 1], P, w, 3)
ts = np.linspace(0, 1, 41)
lifted = sl.BSpline(
    curve.knots, np.column_stack([P * w[:, None], w]), 3
)
# project the lifted curve
by_hand = lifted(ts)[:, :2] / lifted(ts)[:, 2:]
print("C(0.5) =", curve(0.5), " projected lift:", by_hand[20])

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_close(curve(ts), by_hand, "the NURBS is the projection of its lifted B-spline",
            atol=1e-13)
R = curve.basis(ts)                                              # rational basis functions
check(np.allclose(R.sum(axis=1), 1.0) and np.all(R >= 0),
      "the rational basis is still ≥ 0 and sums to 1")
plain = sl.NURBS(curve.knots, P, np.full(4, 2.5), 3)             # equal weights cancel
check_close(plain(ts), sl.Bezier(P)(ts), "equal weights cancel: the plain Bézier curve",
            atol=1e-13);

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The weights explorer
#
# Drag the control points of the exact circle below, or pick a point and change its weight.
# A larger weight pulls the curve towards its point, a smaller one pushes it away; with all
# weights 1 you get the grey polynomial B-spline, which is *not* a circle.

# %% slideshow={"slide_type": "subslide"}
from splinelab.widgets.nurbs import WeightsExplorer

weights = WeightsExplorer()
weights

# %% [markdown] slideshow={"slide_type": "notes"}
# Demo: pick P1 (a corner of the square) and move its weight from 0.707 up: the arc bulges into
# the corner; at 0.707 it is round again. Then drag P1 itself: the circle becomes an ellipse-like
# conic arc, still exact as a conic.

# %% slideshow={"slide_type": "skip"} tags=["check"]
# the explorer driven from the kernel, then put back as it was
e = weights
check(e.radius_error() <= 1e-14, "the explorer starts as an exact circle")
with e.restoring():
    e.controls["point"].value = "P1"
    dist = []
    for wv in (0.3, np.sqrt(0.5), 1.5, 4.0):
        e.controls["weight"].value = wv
        dist.append(np.min(np.linalg.norm(e.curve(e.samples_t) - e.values("points")[1], axis=1)))
    check(np.all(np.diff(dist) < 0), "a larger weight on P1 pulls the curve closer to P1")
    check("selected P1: w = 4.000" in e.readout_text, "the readout shows the selected weight")
check(e.radius_error() <= 1e-14, "w = √2/2 again: the exact circle is back")
check(np.max(np.abs(np.linalg.norm(e.polynomial(e.samples_t), axis=1) - 1)) > 0.05,
      "the grey polynomial B-spline (all weights 1) is off the circle by more than 0.05");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## An exact quarter circle, derived
#
# A rational quadratic Bézier arc with ends $P_0 = (1, 0)$, $P_2 = (0, 1)$, the middle point
# where the end tangents meet, $P_1 = (1, 1)$, and weights $1, w, 1$. Which $w$ makes
# $x^2 + y^2 = 1$ for **every** $t$?

# %% slideshow={"slide_type": "fragment"}
wm = sp.Symbol("w", positive=True)
B = [(1 - t) ** 2, 2 * t * (1 - t), t**2]
pts = [(1, 0), (1, 1), (0, 1)]
ws = [1, wm, 1]
den = sum(b * wi for b, wi in zip(B, ws))
x = sum(b * wi * p[0] for b, wi, p in zip(B, ws, pts)) / den
y = sum(b * wi * p[1] for b, wi, p in zip(B, ws, pts)) / den
residual = sp.factor(sp.numer(sp.together(x**2 + y**2 - 1)))
print("numerator of x^2 + y^2 - 1:", residual)
# zero for all t
sol = sp.solve(
    sp.Poly(sp.expand(residual), t).coeffs(), wm, dict=True
)
print("w =", sol)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(sol, [{wm: sp.sqrt(2) / 2}], "the only weight is w = √2/2")
check_equal((x**2 + y**2).subs(wm, sp.sqrt(2) / 2), 1, "with it, x² + y² = 1 for every t");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The whole circle, numerically exact
#
# Four such quarter arcs (nine control points on a square, weights $1, \tfrac{\sqrt2}{2}, 1,
# \dots$, double interior knots) make the full circle. Its radius error is at rounding level.

# %% slideshow={"slide_type": "fragment"}
circ = sl.NURBS.circle((2.0, -1.0), 3.0)
ts = np.linspace(*circ.domain, 100001)
err = np.max(
    np.abs(np.linalg.norm(circ(ts) - (2.0, -1.0), axis=1) - 3.0)
)
print(f"NURBS circle: max radius error = {err:.1e}")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### What a polynomial cubic gets
#
# A *polynomial* cubic quarter can only approximate the arc. The classic handle
# $k = \tfrac43(\sqrt2 - 1) \approx 0.5523$ puts the midpoint on the circle and is off by
# $2.725\times10^{-4}$ (always outside); it is **not** the best cubic: the minimax handle
# $k \approx 0.551915$ of lesson 06 spreads the error to both sides, $\pm 1.961\times10^{-4}$.

# %% slideshow={"slide_type": "subslide"}
def cubic_quarter_error(k):
    """Largest |r - 1| of the cubic quarter with handle k."""
    quarter = sl.Bezier([[1, 0], [1, k], [k, 1], [0, 1]])
    return np.max(
        np.abs(
            np.linalg.norm(quarter(np.linspace(0, 1, 20001)), axis=1)
            - 1
        )
    )


# the classic 0.5523
midpoint_k = 4 * (np.sqrt(2) - 1) / 3
for k in (midpoint_k, 0.551915):
    print(
        f"k = {k:.6f}: max radius error {cubic_quarter_error(k):.4g}"
    )

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(err <= 1e-14 * 3.0 and circ.control_points.shape == (9, 2),
      "the nine-point NURBS circle of radius 3 is exact to rounding")
unit = sl.NURBS.circle((0.0, 0.0), 1.0)
check(np.max(np.abs(np.linalg.norm(unit(ts), axis=1) - 1.0)) <= 1e-14, "so is the unit circle")
check_close(circ.weights, [1, np.sqrt(0.5)] * 4 + [1], "weights 1, √2/2, 1, …, 1")
check_close(cubic_quarter_error(midpoint_k), 2.725e-4, "k = 0.5523 (midpoint on the circle): "
            "error 2.725·10⁻⁴", atol=0, rtol=1e-3)
check_close(cubic_quarter_error(0.551915), 1.961e-4, "k = 0.551915 (minimax): error 1.961·10⁻⁴",
            atol=0, rtol=1e-3)
ks = np.linspace(0.5515, 0.5525, 201)
best = ks[np.argmin([cubic_quarter_error(k) for k in ks])]
check(abs(best - 0.551915) < 1e-5 and abs(best - midpoint_k) > 3e-4,
      f"a search over k finds the best cubic at k = {best:.6f}, not at 0.5523")
ell = sl.NURBS.ellipse((0, 0), 3.0, 1.0, rotation=0.0)
q = ell(np.linspace(0, 1, 2001))
check_close((q[:, 0] / 3) ** 2 + q[:, 1] ** 2, np.ones(len(q)), "NURBS.ellipse is exact too",
            atol=1e-14);


# %% [markdown] slideshow={"slide_type": "slide"}
# ## All the conics from one weight
#
# One rational quadratic segment $P_0, P_1, P_2$ with weights $1, w, 1$ is an arc of a conic:
# an **ellipse** for $w < 1$, a **parabola** for $w = 1$ (the ordinary quadratic Bézier), a
# **hyperbola** for $w > 1$. We check by fitting the implicit conic
# $Ax^2 + Bxy + Cy^2 + Dx + Ey + F = 0$ through the samples and reading the sign of
# $B^2 - 4AC$.

# %% slideshow={"slide_type": "fragment"}
def conic_through(samples):
    """Coefficients (A..F) of the conic through the samples, and the
    largest residual of the samples in it."""
    xs, ys = samples[:, 0], samples[:, 1]
    design = np.column_stack(
        [xs**2, xs * ys, ys**2, xs, ys, np.ones_like(xs)]
    )
    coeffs = np.linalg.svd(design)[2][-1]
    return coeffs, np.max(np.abs(design @ coeffs))

# %% slideshow={"slide_type": "subslide"}
kinds, worst = {}, 0.0
for wv, kind in [
    (0.5, "ellipse"),
    (1.0, "parabola"),
    (2.0, "hyperbola"),
]:
    arc = sl.NURBS.conic_arc((0, 0), (1, 2), (2, 0), wv)
    (A, Bc, C, *_), res = conic_through(arc(np.linspace(0, 1, 50)))
    kinds[kind], worst = Bc**2 - 4 * A * C, max(worst, res)
print({k: f"{v:+.3g}" for k, v in kinds.items()})

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(worst < 1e-12, "every arc's samples lie on one conic (residual < 1e-12)")
check(kinds["ellipse"] < -1e-6 and abs(kinds["parabola"]) < 1e-9 and kinds["hyperbola"] > 1e-6,
      "B² − 4AC < 0 for w = 1/2, = 0 for w = 1, > 0 for w = 2");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Why no polynomial curve is a circle
#
# Suppose $x(t), y(t)$ are real polynomials with $x^2 + y^2 = 1$ for all $t$, of degree at most
# $d$ with leading coefficients $a_d, b_d$. The coefficient of $t^{2d}$ in $x^2 + y^2$ is
# $a_d^2 + b_d^2$, which must be 0, so $a_d = b_d = 0$ (real numbers). Repeat with $d - 1$,
# down to degree 0: $x$ and $y$ are constants, a single point, not a circle. (Over the
# complex numbers: $(x + iy)(x - iy) = 1$, and polynomials whose product is a nonzero
# constant are constants.) SymPy confirms the sketch for degree 2:

# %% slideshow={"slide_type": "fragment"}
a = sp.symbols("a0:3", real=True)
b = sp.symbols("b0:3", real=True)
xp = a[0] + a[1] * t + a[2] * t**2
yp = b[0] + b[1] * t + b[2] * t**2
coeffs = sp.Poly(sp.expand(xp**2 + yp**2 - 1), t).all_coeffs()
solutions = sp.solve(coeffs, list(a) + list(b), dict=True)
print(*solutions, sep="\n")

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(coeffs[0], a[2]**2 + b[2]**2, "the t⁴ coefficient is a₂² + b₂²")
check(solutions and all(s[a[1]] == s[a[2]] == s[b[1]] == s[b[2]] == 0 for s in solutions),
      "every real solution is constant: a single point, not a circle");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Perspective invariance
#
# A perspective (projective) map of the plane is a $3 \times 3$ matrix acting on homogeneous
# coordinates, followed by the division. Because a NURBS is a polynomial curve in those
# coordinates, mapping its **lifted control points** gives exactly the mapped curve: new
# points, new weights, same knots. A polynomial B-spline is only *affinely* invariant: mapping
# its control points under a perspective gives a different curve.

# %% slideshow={"slide_type": "subslide"}
# a perspective
Hmat = np.array(
    [[1.0, 0.2, 0.5], [0.1, 0.9, -0.3], [0.15, -0.1, 1.0]]
)
nurbs = sl.NURBS(
    [0, 0, 0, 0, 0.5, 1, 1, 1, 1],
    rng.uniform(0, 2, (5, 2)),
    [1.0, 2.0, 0.5, 1.5, 1.0],
    3,
)
ts = np.linspace(0, 1, 201)
# control points mapped
mapped_curve = nurbs.transform(Hmat)
poly = sl.BSpline(nurbs.knots, nurbs.control_points, 3)
naive = sl.BSpline(
    poly.knots, projective_map(poly.control_points, Hmat), 3
)
gap = np.max(
    np.linalg.norm(
        naive(ts) - projective_map(poly(ts), Hmat), axis=1
    )
)
print(
    f"B-spline, points mapped vs curve mapped: {gap:.3f}"
)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_close(mapped_curve(ts), projective_map(nurbs(ts), Hmat),
            "NURBS: mapping the lifted control points maps the curve", atol=1e-12)
check(not np.allclose(mapped_curve.weights, nurbs.weights), "… with new weights")
check(gap > 1e-3, "a polynomial B-spline is not perspective invariant")
as_nurbs = sl.NURBS(poly.knots, poly.control_points, np.ones(5), 3).transform(Hmat)
check_close(as_nurbs(ts), projective_map(poly(ts), Hmat),
            "written as a NURBS with weights 1, it is", atol=1e-12)
circle_seen = sl.NURBS.circle((0, 0), 1).transform(Hmat)          # a circle in perspective
(A, Bc, C, *_), res = conic_through(circle_seen(np.linspace(0, 1, 400)))
check(res < 1e-12, "a circle seen in perspective is still exactly a conic");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. What happens to a NURBS curve if every weight is multiplied by 7?
# 2. A rational quadratic arc has weights $1, w, 1$ with $w = 1$. Which conic, and which
#    familiar curve is it?
# 3. Why does a quarter circle need $w = \cos 45^\circ$ and not 1?
# 4. Why must the weights stay positive?
#
# <details><summary>Answers</summary>
#
# 1. Nothing: the factor cancels between numerator and denominator.
# 2. A parabola: the ordinary quadratic Bézier curve.
# 3. With $w = 1$ the arc is a parabola, which is not a circle; the circle condition
#    $x^2 + y^2 = 1$ for all $t$ forces $w^2 = \tfrac12$.
# 4. A zero or negative weight can make the denominator $\sum N_i w_i$ vanish, and the curve
#    runs off to infinity (and the convex hull property is lost).
#
# </details>

# %% slideshow={"slide_type": "skip"} tags=["check"] jupyter={"outputs_hidden": true}
P9 = rng.normal(size=(6, 2)); w9 = rng.uniform(0.5, 2, 6)
k9 = [0, 0, 0, 1, 2, 3, 4, 4, 4]
ts = np.linspace(0, 4, 33)
check_close(sl.NURBS(k9, P9, w9, 2)(ts), sl.NURBS(k9, P9, 7 * w9, 2)(ts),
            "answer 1: weights × 7 leave the curve unchanged", atol=1e-13)
check_close(sl.NURBS.conic_arc((0, 0), (1, 2), (2, 0), 1.0)(ts / 4),
            sl.Bezier([[0, 0], [1, 2], [2, 0]])(ts / 4),
            "answer 2: w = 1 is the quadratic Bézier curve (a parabola)", atol=1e-13)
w_, t_ = sp.symbols("w t", positive=True)
den = (1 - t_) ** 2 + 2 * w_ * t_ * (1 - t_) + t_**2               # arc (1,0) → (1,1) → (0,1)
x_, y_ = ((1 - t_) ** 2 + 2 * w_ * t_ * (1 - t_)) / den, (2 * w_ * t_ * (1 - t_) + t_**2) / den
on_circle = sp.Poly(sp.numer(sp.together(x_**2 + y_**2 - 1)), t_).coeffs()
check_equal(sp.solve(on_circle, w_), [(sp.sqrt(2) / 2,)],
            "answer 3: x² + y² = 1 for every t only for w = √2/2 = cos 45° (SymPy)");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/nurbs_circle/nurbs_circle.ipynb`: find the weight of the quarter-circle arc with
# SymPy, build the nine-point NURBS circle yourself (points, weights, knots) and measure its
# radius error. Before you hand it in, run `nbgrader validate nurbs_circle.ipynb` in its folder.
