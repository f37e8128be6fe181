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
# # 10 · B-spline basis functions
#
# **Objectives.** After this lesson you can
#
# 1. run the Cox–de Boor recursion by hand, one degree at a time, and say what $0/0 := 0$ means;
# 2. derive B-spline basis functions exactly with SymPy and check a numeric evaluation against them;
# 3. state and check the three basis properties: nonnegativity, partition of unity, local support;
# 4. predict how stacking knots (raising a multiplicity) lowers the smoothness at that knot;
# 5. read a knot vector: how many functions it carries and where they sum to one.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: Bézier gave us one polynomial over the whole curve, so every control point
# pulls everywhere. B-splines keep the "weighted sum of control points" idea but make each
# weight a *piecewise* polynomial that is zero almost everywhere. Today only the weights; the
# curves come in lesson 11. Spend the time on the recursion table: once students can fill it
# in by hand, the rest is bookkeeping.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import numpy as np
import sympy as sp
import splinelab as sl
import splinelab.symbolic as sls
from splinelab.lesson import check, check_close, check_equal

rng = np.random.default_rng(10)
t = sp.Symbol("t")  # the same symbol splinelab.symbolic uses


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: weights made of pieces
#
# A **knot vector** $u_0 \le u_1 \le \dots \le u_m$ cuts the parameter line into *spans*
# $[u_j, u_{j+1})$. A B-spline basis function $N_{i,p}$ of degree $p$ is a polynomial of
# degree $p$ on each span, zero outside the $p + 1$ spans from $u_i$ to $u_{i+p+1}$, and
# glued smoothly at the knots.
#
# We never write those polynomials down directly. We *build* them:
#
# * degree 0: $N_{i,0}$ is 1 on its own span $[u_i, u_{i+1})$ and 0 elsewhere (a box);
# * degree $p$: blend two neighbours of degree $p-1$ with linear ramps,
#
# $$N_{i,p}(t) = \frac{t - u_i}{u_{i+p} - u_i}\,N_{i,p-1}(t)
#   + \frac{u_{i+p+1} - t}{u_{i+p+1} - u_{i+1}}\,N_{i+1,p-1}(t).$$
#
# The first ramp climbs from 0 to 1 across the support of $N_{i,p-1}$, the second falls from
# 1 to 0 across the support of $N_{i+1,p-1}$. When two knots coincide a denominator is zero;
# its function $N_{\cdot,p-1}$ is then zero too, and we drop the term (**$0/0 := 0$**).

# %% [markdown] slideshow={"slide_type": "notes"}
# Draw it: boxes, then hats (degree 1), then bells (degree 2). Each step widens the support
# by one span and raises the smoothness by one. The notes call p + 1 the *order* k; we keep
# the degree p everywhere in code.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Why the box is half open
#
# The CAD chapter (Eq. 2.52) defines the box on the *closed* span, $N_{i,1} = 1$ for
# $t_i \le t \le t_{i+1}$ (its order-1 function is our degree 0). Then at an interior knot two
# boxes are 1 at once, and the basis sums to 2 there instead of 1. With half-open spans
# $[u_i, u_{i+1})$ each parameter lies in exactly one span; only the very last span is closed,
# so that the domain's right end is covered.

# %% slideshow={"slide_type": "skip"} tags=["check"]
knots_box = [0, 1, 2, 3]
closed = [int(knots_box[i] <= 1 <= knots_box[i + 1]) for i in range(3)]
half_open = [int(knots_box[i] <= 1 < knots_box[i + 1]) for i in range(3)]
check(sum(closed) == 2 and sum(half_open) == 1,
      "at the interior knot t = 1: closed boxes sum to 2 (Eq. 2.52 as printed), half-open to 1")
check_close(sl.basis.bspline_basis(knots_box, 0, np.array([0.0, 1.0, 2.0, 2.5, 3.0])).sum(axis=1),
            np.ones(5), "the library's degree-0 basis sums to 1 at every knot, the last end "
            "included");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Cox–de Boor step by step, in SymPy
#
# We write the recursion ourselves, span by span: on span $j$ every $N_{i,0}$ is the constant
# 1 (if $i = j$ and the span is nonempty) or 0, so the recursion produces the polynomial
# *piece* of $N_{i,p}$ on that span.

# %% slideshow={"slide_type": "fragment"}
def piece(knots, i, p, j):
    """N_{i,p} on the span [u_j, u_{j+1}) (0/0 := 0)."""
    u = [sp.nsimplify(x) for x in knots]
    if p == 0:
        return sp.Integer(1 if (i == j and u[j] < u[j + 1]) else 0)
    out = sp.Integer(0)
    if u[i + p] != u[i]:
        out += (
            (t - u[i])
            / (u[i + p] - u[i])
            * piece(knots, i, p - 1, j)
        )
    if u[i + p + 1] != u[i + 1]:
        ramp = (u[i + p + 1] - t) / (u[i + p + 1] - u[i + 1])
        out += ramp * piece(knots, i + 1, p - 1, j)
    return sp.expand(out)

# %% slideshow={"slide_type": "subslide"}
uniform = [0, 1, 2, 3, 4, 5, 6]
# degree 1 on spans 0, 1, 2
hat = [piece(uniform, 0, 1, j) for j in range(3)]
# degree 2
bell = [piece(uniform, 0, 2, j) for j in range(4)]
print("N_{0,1} pieces:", hat)
print("N_{0,2} pieces:", bell)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(hat, [t, 2 - t, 0], "the hat N_{0,1} is t, then 2 − t, then 0")
check_equal(bell, [t**2 / 2, sp.expand(-t**2 + 3 * t - sp.Rational(3, 2)),
                   sp.expand((3 - t)**2 / 2), 0],
            "the bell N_{0,2} is t²/2, −t² + 3t − 3/2, (3 − t)²/2, then 0")
check_equal([sls.cox_de_boor_piece(uniform, 0, 2, j, t) for j in range(4)], bell,
            "splinelab.symbolic runs the same recursion, piece for piece");


# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Gluing: how smooth are the pieces where they meet?
#
# At an interior knot of a uniform quadratic the two neighbouring pieces agree in value and
# first derivative, not in the second: $C^1 = C^{p-1}$.

# %% slideshow={"slide_type": "fragment"}
def jumps(left, right, at, upto):
    """Jumps right - left of the derivatives 0..upto at t = at."""
    return [
        sp.simplify((right.diff(t, k) - left.diff(t, k)).subs(t, at))
        for k in range(upto + 1)
    ]


print(
    "quadratic, jumps of N, N', N'' at t = 1:",
    jumps(bell[0], bell[1], 1, 2),
)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(jumps(bell[0], bell[1], 1, 2), [0, 0, -3],
            "quadratic at t = 1: value and slope agree, N'' jumps by −3")
check_equal(jumps(bell[1], bell[2], 2, 2), [0, 0, 3], "quadratic at t = 2: N'' jumps by 3")
cubic = [piece(uniform, 0, 3, j) for j in range(4)]
jc = jumps(cubic[1], cubic[2], 2, 3)
check(jc[:3] == [0, 0, 0] and jc[3] != 0, "cubic at a simple knot: C² and not C³");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The triangle of values at one parameter
#
# To *evaluate* at one $t$ we do not need the polynomials: only the $p + 1$ functions that are
# nonzero on the span of $t$ survive, and the recursion becomes a small triangle. Knots
# $0, 1, \dots, 6$, degree 2, $t = 2.5$ (span $[2, 3)$):
#
# * degree 0: $N_{2,0} = 1$
# * degree 1: $N_{1,1} = \tfrac{3 - 2.5}{1} = \tfrac12$, $\;N_{2,1} = \tfrac{2.5 - 2}{1} = \tfrac12$
# * degree 2: $N_{0,2} = \tfrac{3-2.5}{2}\cdot\tfrac12 = \tfrac18$,
#   $\;N_{1,2} = \tfrac{1.5}{2}\cdot\tfrac12 + \tfrac{1.5}{2}\cdot\tfrac12 = \tfrac34$,
#   $\;N_{2,2} = \tfrac{0.5}{2}\cdot\tfrac12 = \tfrac18$

# %% slideshow={"slide_type": "subslide"}
by_hand = [
    sp.Rational(1, 8),
    sp.Rational(3, 4),
    sp.Rational(1, 8),
    0,
]
# (1, n_ctrl) = (1, 4)
numeric = sl.basis.bspline_basis(uniform, 2, 2.5)
print("numeric N_{i,2}(2.5) =", numeric[0])

# %% slideshow={"slide_type": "skip"} tags=["check"]
exact_vals = [piece(uniform, i, 2, 2).subs(t, sp.Rational(5, 2)) for i in range(4)]
check_equal(exact_vals, by_hand, "the exact pieces at t = 5/2 give the triangle's 1/8, 3/4, 1/8")
check_close(numeric[0], np.array(by_hand, dtype=float), "bspline_basis agrees to 1e-15",
            atol=1e-15);

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Repeated knots and $0/0$
#
# With the knot vector $[0,0,0,1,1,1]$ every interior denominator that would divide by a zero
# span is dropped, and the recursion returns the **Bernstein polynomials**: the Bézier basis is
# the B-spline basis of a knot vector with no interior knots.

# %% slideshow={"slide_type": "fragment"}
bez_knots = [0, 0, 0, 1, 1, 1]
print([piece(bez_knots, i, 2, 2) for i in range(3)])

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal([piece(bez_knots, i, 2, 2) for i in range(3)],
            [sp.expand(sls.bernstein(2, i, t)) for i in range(3)],
            "knots [0,0,0,1,1,1] give exactly the Bernstein polynomials of degree 2")
ts = np.linspace(0, 1, 9)
check_close(sl.basis.bspline_basis(bez_knots, 2, ts), sl.basis.bernstein(2, ts),
            "numerically too", atol=1e-14);

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Three properties
#
# 1. **Nonnegativity**: $N_{i,p}(t) \ge 0$. Each step multiplies nonnegative functions by ramps
#    that are nonnegative on the support.
# 2. **Partition of unity**: $\sum_i N_{i,p}(t) = 1$ on the *domain* $[u_p, u_{m-p}]$ (where a
#    full set of $p+1$ functions overlaps). Summing the recursion over $i$, the two ramps of
#    every $N_{i,p-1}$ add up to 1, so the sum at degree $p$ equals the sum at degree $p - 1$.
# 3. **Local support**: $N_{i,p} = 0$ outside $[u_i, u_{i+p+1})$; on each span exactly
#    $p+1$ functions can be nonzero.
#
# Below: an exact check on a nonuniform knot vector with a repeated knot, then a numeric one on
# random knot vectors.

# %% slideshow={"slide_type": "skip"} tags=["check"]
knots = [0, 1, 1, 3, 4, sp.Rational(9, 2), 6, 7]            # nonuniform, a double knot
p = 2
n_fun = len(knots) - p - 1
spans = [j for j in range(p, n_fun) if knots[j] < knots[j + 1]]   # the domain [u_2, u_5]


def smallest_on_span(f, lo, hi):
    """Exact minimum of a polynomial piece on [lo, hi] (ends and critical points)."""
    crit = [c for c in sp.solve(f.diff(t), t) if c.is_real and lo <= c <= hi]
    return min(f.subs(t, x) for x in [lo, hi, *crit])


check(all(sp.simplify(sum(piece(knots, i, p, j) for i in range(n_fun)) - 1) == 0
          for j in spans), "exact: the quadratic basis sums to 1 on every span of the domain")
check(all([i for i in range(n_fun) if piece(knots, i, p, j) != 0] == list(range(j - p, j + 1))
          for j in spans), "exact: on span j exactly N_{j−2}, N_{j−1}, N_j are nonzero")
check(all(smallest_on_span(piece(knots, i, p, j), knots[j], knots[j + 1]) >= 0
          for j in spans for i in range(j - p, j + 1)), "exact: every piece is ≥ 0 on its span");

# %% slideshow={"slide_type": "skip"} tags=["check"]
n_vectors, worst_sum, negative, leaks = 0, 0.0, 0.0, 0
for trial in range(20):                                     # numeric mirror, random knot vectors
    p = int(rng.integers(1, 5))
    kv = np.sort(rng.integers(0, 8, size=int(rng.integers(2 * p + 3, 14)))).astype(float)
    kv[: p + 1], kv[-p - 1:] = kv[0], kv[-1] + 1            # keep the domain nonempty
    if np.any(np.bincount(kv.astype(int)) > p + 1):
        continue
    ts = np.linspace(kv[p], kv[kv.size - p - 1], 101)
    N = sl.basis.bspline_basis(kv, p, ts)
    n_vectors += 1
    worst_sum = max(worst_sum, np.abs(N.sum(axis=1) - 1).max())
    negative = min(negative, N.min())
    outside = (ts[:, None] < kv[None, :-p - 1]) | (ts[:, None] > kv[None, p + 1:])
    leaks += int(np.count_nonzero(N[outside]))
check(n_vectors >= 10, f"{n_vectors} random knot vectors of degrees 1–4 tried")
check(worst_sum < 1e-13 and negative >= -1e-15,
      "numeric: each sums to 1 on its domain and no value is negative")
check_equal(leaks, 0, "numeric: no N_{i,p} is nonzero outside [u_i, u_{i+p+1}]");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The knot-vector editor
#
# Each coloured curve is one $N_{i,p}$; the dotted line is their sum, drawn only on the domain
# (the shaded band). The triangles under the axis are the knots:
#
# * **drag** a knot left or right (it cannot pass its neighbours);
# * drop it **onto a neighbour** to stack it there: the multiplicity goes up and the stack
#   grows downwards;
# * the **degree** slider rebuilds every function from the same knots.
#
# Watch what a double knot does to a quadratic: the functions get a corner there.

# %% slideshow={"slide_type": "subslide"}
from splinelab.widgets.bspline import KnotVectorEditor

editor = KnotVectorEditor(knots=range(12), degree=2)
editor

# %% [markdown] slideshow={"slide_type": "notes"}
# Demo: (1) drag u4 slowly towards u3: the two bells around it get narrower and taller; (2) drop
# it on u3: a corner appears (C0 for a quadratic); (3) set degree 3: the corner smooths to C1;
# (4) stack a third knot at degree 2: a function jumps (C^-1), the curve would break there.

# %% slideshow={"slide_type": "skip"} tags=["check"]
# the editor driven from the kernel, as a student would with the mouse; restored afterwards
e = editor
check(e.n_functions == 9 and e.domain == (2.0, 9.0), "12 knots at degree 2: 9 functions on [2, 9]")
with e.restoring():
    e.drag("knots", 5, (4.0 + e.snap / 2, 0.0))                 # drop u5 next to u4: it snaps
    check(e.multiplicity(4.0) == 2 and e.continuity()[4.0] == 0 and "C0 at 4" in e.readout_text,
          "u5 dropped next to u4 stacks there: a double knot, C⁰ for a quadratic")
    inside = (e.samples_t >= 2) & (e.samples_t <= 9)
    check_close(e.basis_values[inside].sum(axis=1), np.ones(inside.sum()),
                "still a partition of unity on the domain", atol=1e-12)
    span = (e.samples_t >= 3) & (e.samples_t < 4)               # N_{3,2} on [3, 4), exactly
    exact_piece = sp.lambdify(t, piece(list(e.knots), 3, 2, 3))
    check_close(e.basis_values[span, 3], exact_piece(e.samples_t[span]),
                "the drawn N_{3,2} on [3, 4) is the exact SymPy piece", atol=1e-12)
    e.controls["degree"].value = 3                              # the same knots, one degree up
    check(e.n_functions == 8 and e.continuity()[4.0] == 1, "degree 3 on the same knots: C¹ there")
    e.drag("knots", 5, (5.0, 0.0))                              # unstack, back to where it was
    e.controls["degree"].value = 2
    check(e.multiplicity(4.0) == 1 and e.continuity()[4.0] == 1 and np.allclose(e.knots, range(12)),
          "u5 back at 5: a simple knot again, C¹ for the quadratic (editor as it was)");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Multiplicity and smoothness
#
# A knot of multiplicity $m$ leaves the basis functions $C^{p-m}$ there: each stacked copy
# removes one continuous derivative. Exactly, for the cubic basis function that straddles a
# double knot:

# %% slideshow={"slide_type": "fragment"}
double = [0, 1, 2, 2, 3, 4]  # N_{0,3}: support [0, 4), knot 2 twice
left, right = piece(double, 0, 3, 1), piece(double, 0, 3, 3)
jmp = jumps(left, right, 2, 3)
print("jumps of value, N', N'', N''' at the double knot:", jmp)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(jmp[0] == 0 and jmp[1] == 0 and jmp[2] != 0, "cubic, double knot: C¹ = C^(3−2), not C²")
triple = [0, 1, 1, 1, 2]                                     # N_{0,3} with a triple knot: C0
jt = jumps(piece(triple, 0, 3, 0), piece(triple, 0, 3, 3), 1, 1)
check(jt[0] == 0 and jt[1] != 0, "cubic, triple knot: C⁰ = C^(3−3), not C¹")
kv_num = np.array([0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 3.0])
curve = sl.BSpline(kv_num, rng.normal(size=(7, 2)), 3)
check(curve.multiplicity(2.0) == 2 and curve.continuity_at(2.0) == 1,
      "BSpline.continuity_at reports C¹ at a double knot of a cubic");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. How many basis functions does a knot vector of 12 knots carry at degree 3? On which
#    interval do they sum to one, in terms of the knots?
# 2. Fill in the triangle for knots $0,1,2,3,4,5$, degree 2, at $t = 2$. Which functions are nonzero?
# 3. Why is $0/0 := 0$ not an arbitrary choice?
# 4. A quadratic basis has a triple knot at $t = 3$. What happens to a curve built on it there?

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Check yourself: answers
#
# <details><summary>Answers</summary>
#
# 1. $12 - 3 - 1 = 8$ functions; they sum to one on $[u_3, u_8]$.
# 2. $t = 2$ lies in span $[2, 3)$: $N_{2,0} = 1$; $N_{1,1}(2) = 1$, $N_{2,1}(2) = 0$;
#    $N_{0,2}(2) = \tfrac12$, $N_{1,2}(2) = \tfrac12$, $N_{2,2}(2) = 0$.
# 3. A zero denominator comes from an empty span, and the function it multiplies is
#    supported on that empty span, so it is identically zero; the product is zero whatever
#    finite value the ramp would have had.
# 4. Multiplicity $3 = p + 1$: $C^{-1}$, the basis functions jump, the curve may break
#    into two pieces there (it interpolates a control point on each side).
#
# </details>

# %% slideshow={"slide_type": "skip"} tags=["check"] jupyter={"outputs_hidden": true}
# the answers, checked
eight = sl.basis.bspline_basis(np.arange(12.0), 3, np.linspace(3, 8, 11))
check(eight.shape[1] == 8 and np.allclose(eight.sum(axis=1), 1), "answer 1: 8 functions, sum 1 on [u_3, u_8]")
N2 = sl.basis.bspline_basis([0, 1, 2, 3, 4, 5], 2, 2.0)[0]
check_close(N2, [0.5, 0.5, 0.0], "answer 2: N_{0,2}(2) = N_{1,2}(2) = 1/2, N_{2,2}(2) = 0")
check_equal([piece([0, 1, 2, 3, 4, 5], i, 2, 2).subs(t, 2) for i in range(3)],
            [sp.Rational(1, 2), sp.Rational(1, 2), 0], "answer 2, exactly")
kv3 = [0, 1, 2, 3, 3, 3, 4, 5, 6]
jq = jumps(piece(kv3, 2, 2, 2), piece(kv3, 2, 2, 5), 3, 0)
check(jq[0] != 0, "answer 4: a triple knot of a quadratic lets the basis jump (C⁻¹)");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/cox_de_boor/cox_de_boor.ipynb`: implement the Cox–de Boor recursion yourself
# (degree 0 boxes, the two ramps, $0/0 := 0$), evaluate all basis functions at a parameter, and
# confirm the three properties. Before you hand it in, run
# `nbgrader validate cox_de_boor.ipynb` in its folder.
