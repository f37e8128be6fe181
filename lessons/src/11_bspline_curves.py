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
# # 11 · B-spline curves
#
# **Objectives.** After this lesson you can
#
# 1. count everything a B-spline needs: $n+1$ points, order $k$, $n+k+1$ knots, $n-k+2$ segments;
# 2. work the eight-point cubic example from scratch and spot what the notes' table gets wrong;
# 3. choose between uniform, open-uniform and nonuniform knot vectors;
# 4. see local control (one point moves at most $k$ segments) and explain it from the basis;
# 5. derive the uniform cubic B-spline matrix with SymPy and prove the curve is $C^2$;
# 6. insert knots, convert to Bézier segments, and recognise Bézier as the case $k = n+1$;
# 7. explain why the quadratic B-spline touches the midpoints of the polygon legs, and watch
#    Chaikin's corner cutting converge to it.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: the curve is Q(t) = Σ N_{i,p}(t) P_i with the basis of lesson 10. Everything
# else in this lesson is a consequence of local support and partition of unity. Translate the
# notes' k (order) into our degree p = k − 1 every time it comes up.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import numpy as np
import sympy as sp
import splinelab as sl
import splinelab.symbolic as sls
from splinelab.lesson import check, check_close, check_equal

rng = np.random.default_rng(11)
t = sp.Symbol("t")


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea, and the counts
#
# $Q(t) = \sum_{i=0}^{n} N_{i,p}(t)\,P_i$ for $t$ in the domain $[u_p, u_{n+1}]$: a moving
# weighted average of the control points, with weights from lesson 10.
#
# The notes count with $n + 1$ control points $P_0 \dots P_n$ and the **order** $k = p + 1$:
#
# * each $N_{i,p}$ needs $p + 2 = k + 1$ knots, and consecutive functions share all but one,
#   so $n + 1$ functions need $(n + 1) + k$ = **$n + k + 1$ knots**;
# * the domain runs from $u_{k-1}$ to $u_{n+1}$: that is $n + 1 - (k - 1)$ = **$n - k + 2$ spans**,
#   one polynomial segment each (when the knots there are distinct);
# * $2 \le k \le n + 1$: at least a line; the largest order $k = n + 1$ leaves **exactly one**
#   segment ($n - k + 2 = 1$). With open-uniform (clamped) knots that segment is the Bézier
#   curve of the $n + 1$ points; with uniform knots it is not (it does not even start at $P_0$).
#
# The student decks say that for a cubic "the knots are “n+4”". With $n + 1$ points and
# $k = 4$ that is one short: $n + k + 1 = n + 5$, and the deck's own next line counts
# $7 + 4 + 1 = 12$ knots for its eight points, not $7 + 4 = 11$.

# %% slideshow={"slide_type": "subslide"}
def counts(n_points, k):
    n = n_points - 1
    return {
        "n": n,
        "degree": k - 1,
        "knots": n + k + 1,
        "segments": n - k + 2,
    }


c8 = counts(8, 4)
print(c8)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(c8, {"n": 7, "degree": 3, "knots": 12, "segments": 5},
            "8 points, order 4: n = 7, degree 3, 12 knots, 5 segments")
curve8 = sl.BSpline.uniform(rng.normal(size=(8, 2)), degree=3)
check(curve8.knots.size == 12 and len(curve8.to_bezier()) == 5,
      "a uniform cubic on 8 points has 12 knots and falls into 5 Bézier segments")
check(all(sl.BSpline.clamped(rng.normal(size=(m, 2)), 3).knots.size == (m - 1) + 5
          for m in range(4, 30)),
      "cubic B-splines on 4 … 29 points (n = 3 … 28): always n + 5 knots, never the decks' n + 4")
one = sl.BSpline.clamped(rng.normal(size=(6, 2)), degree=5)
check(counts(6, 6)["segments"] == 1 and len(one.to_bezier()) == 1,
      "k = n + 1 (6 points, order 6) gives exactly one segment")
P4 = np.array([[0, 0], [1, 2], [3, 2], [4, 0.0]])
one_uniform = sl.BSpline(np.arange(8.0), P4, 3)              # n = 3, k = 4 on knots 0 … 7
check(one_uniform.domain == (3.0, 4.0) and not np.allclose(one_uniform(3.0), P4[0])
      and np.allclose(one_uniform(3.0), (P4[0] + 4 * P4[1] + P4[2]) / 6),
      "uniform knots 0 … 7, n = 3, k = 4: one segment, but it starts at (P₀ + 4P₁ + P₂)/6 = "
      f"({one_uniform(3.0)[0]:.3f}, {one_uniform(3.0)[1]:.3f}), not at P₀: not the Bézier curve");


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The eight-point cubic, from scratch
#
# $n + 1 = 8$ points, $k = 4$ (cubic): 12 knots, 5 segments. Segment $S_j$ lives on the span
# $[u_{j+3}, u_{j+4}]$, where exactly $N_{j}, \dots, N_{j+3}$ are nonzero, so it uses
# $P_j, \dots, P_{j+3}$.
#
# Two standard knot vectors and the parameter ranges they give:
#
# * uniform $u_i = i$: $0, 1, \dots, 11$; $S_j$ on $[3 + j, 4 + j]$, the curve on $[3, 8]$;
# * open uniform (the notes' rule $u_i = 0$ for $i < k$, $i - k + 1$ for $k \le i \le n$,
#   $n - k + 2$ for $i > n$): $0,0,0,0,1,2,3,4,5,5,5,5$; $S_j$ on $[j, j+1]$, the curve on $[0, 5]$.

# %% slideshow={"slide_type": "subslide"}
def segment_table(knots, degree, n_points):
    rows = []
    for span in range(degree, n_points):
        if knots[span] < knots[span + 1]:
            j = len(rows)
            rows.append(
                (
                    f"S{j}",
                    [
                        f"P{i}"
                        for i in range(span - degree, span + 1)
                    ],
                    (float(knots[span]), float(knots[span + 1])),
                )
            )
    return rows

# %% slideshow={"slide_type": "subslide"}
n, k = 7, 4
open_uniform = [
    0 if i < k else (i - k + 1 if i <= n else n - k + 2)
    for i in range(n + k + 1)
]
for name, kv in [
    ("uniform", list(range(12))),
    ("open uniform", open_uniform),
]:
    print(name, kv)
    for row in segment_table(kv, 3, 8):
        print("   ", row)
table = segment_table(open_uniform, 3, 8)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(open_uniform, [0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5],
            "the open-uniform rule gives 0,0,0,0,1,2,3,4,5,5,5,5")
check_equal([r[1] for r in table], [[f"P{i}" for i in range(j, j + 4)] for j in range(5)],
            "segment S_j uses P_j … P_{j+3}")
check_equal([r[2] for r in table], [(j, j + 1) for j in range(5)],
            "open uniform: S_j runs over [j, j + 1]")
check_equal([r[2] for r in segment_table(list(range(12)), 3, 8)],
            [(3 + j, 4 + j) for j in range(5)], "uniform: S_j runs over [3 + j, 4 + j]");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The notes' table, checked
#
# The notes list S0 … S4 with the right control points ($P_j \dots P_{j+3}$) but the ranges
# $0 \le t \le 2$, $2 \le t \le 3$, $3 \le t \le 4$, $4 \le t \le 5$, $5 \le t \le 6$.
# **That is not what either of their knot vectors gives**: five unit segments cover five units,
# and neither uniform nor open-uniform knots make one segment twice as long as the others.
# Those ranges belong to a *nonuniform* knot vector, $0,0,0,0,2,3,4,5,6,6,6,6$. With the
# notes' own open-uniform rule the correct ranges are $[0,1], [1,2], [2,3], [3,4], [4,5]$.

# %% slideshow={"slide_type": "skip"} tags=["check"]
notes_ranges = [(0, 2), (2, 3), (3, 4), (4, 5), (5, 6)]
check([r[2] for r in table] != notes_ranges, "the notes' ranges are not those of their own rule")
odd = [0, 0, 0, 0, 2, 3, 4, 5, 6, 6, 6, 6]                  # the knot vector it would need
check_equal([r[2] for r in segment_table(odd, 3, 8)], notes_ranges,
            "they are the ranges of the nonuniform knots 0,0,0,0,2,3,4,5,6,6,6,6")
# local control: P_i enters exactly the segments whose control list names it
Pr = rng.normal(size=(8, 2))
base = sl.BSpline(open_uniform, Pr, 3)
agree = []
for i in range(8):
    moved = Pr.copy(); moved[i] += 1.0
    other = sl.BSpline(open_uniform, moved, 3)
    changed = [j for j, (_, pts, (a, b)) in enumerate(table)
               if not np.allclose(base(np.linspace(a, b, 7)), other(np.linspace(a, b, 7)))]
    agree.append(changed == [j for j, row in enumerate(table) if f"P{i}" in row[1]])
check(all(agree), "moving P_i changes exactly the segments whose list names P_i");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Uniform, open uniform, nonuniform
#
# * **uniform** knots: every segment is the same polynomial blend of its four points (one
#   matrix, derived below); the curve does not reach the first or last point;
# * **open uniform** (clamped): $k$ equal knots at each end make the curve start at $P_0$ and end
#   at $P_n$, tangent to the first and last legs;
#   **the CAD chapter of the notes is wrong here**: its property 4 has the curve end at
#   "$P_{n+1}$", tangent to $P_{n+1} - P_n$. With $n + 1$ points $P_0 \dots P_n$ there is no
#   $P_{n+1}$; the curve ends at $P_n$, tangent to the last leg $P_n - P_{n-1}$;
# * **nonuniform**: any nondecreasing knots; spacing changes how long each point keeps its
#   influence, and repeated interior knots lower the smoothness (lesson 10).

# %% slideshow={"slide_type": "subslide"}
P = np.array([[0, 0], [1, 2], [2.5, 2.5], [4, 1],
              [5, 2.5], [6.5, 2], [7, 0], [8, 1.0]])
uni, clamp = sl.BSpline.uniform(P, 3), sl.BSpline.clamped(P, 3)
nonuni = sl.BSpline([0, 0, 0, 0, 0.1, 0.2, 0.6, 0.7, 1, 1, 1, 1], P, 3)
print("uniform starts at", uni(uni.domain[0]),
      " clamped at", clamp(0.0), "=", P[0])
print("clamped ends at", clamp(1.0),
      "= P_7; there are", len(P), "points P_0 … P_7")

# %% slideshow={"slide_type": "skip"} tags=["check"]
def cross2(a, b):
    """z-component of the cross product of two plane vectors."""
    return a[0] * b[1] - a[1] * b[0]


check(not np.allclose(uni(uni.domain[0]), P[0]), "uniform knots: the curve misses P₀ …")
check_close(uni(uni.domain[0]), (P[0] + 4 * P[1] + P[2]) / 6, "… and starts at (P₀ + 4P₁ + P₂)/6")
check_close(clamp(0.0), P[0], "clamped: starts at P₀")
check(len(P) == 8 and np.allclose(clamp(1.0), P[7]), "clamped: ends at P_n = P₇, the last point "
      "(no P_{n+1} exists)")
d0, d1 = clamp.derivative()(0.0), clamp.derivative()(1.0)
check(abs(cross2(d0, P[1] - P[0])) < 1e-12 and d0 @ (P[1] - P[0]) > 0,
      "clamped: tangent to the first leg P₁ − P₀")
check(abs(cross2(d1, P[7] - P[6])) < 1e-12 and d1 @ (P[7] - P[6]) > 0,
      "clamped: tangent to the last leg P_n − P_{n−1}")
check(np.allclose(nonuni(0.0), P[0]) and nonuni.continuity_at(0.6) == 2,
      "nonuniform clamped knots: starts at P₀, still C² at a simple knot");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Local control
#
# Drag a control point: the orange part is what moved, the grey curve is where it was. With
# degree $p$ a point belongs to at most $p + 1$ segments, whatever the number of points. Try the
# degree slider and the clamped knots.

# %% slideshow={"slide_type": "subslide"}
from splinelab.widgets.bspline import LocalControlExplorer

local = LocalControlExplorer(P, degree=3, knots="uniform")
local

# %% [markdown] slideshow={"slide_type": "notes"}
# Contrast with Bézier (lesson on Bézier curves): there every point moves the whole curve. Drag
# P0 with uniform knots: only segment 0 moves. Drag P3: four segments. Switch to clamped.

# %% slideshow={"slide_type": "skip"} tags=["check"]
# the explorer driven from the kernel; every point is put back afterwards
e = local
with e.restoring():
    moved_right = []
    for i in range(8):
        e.drag("points", i, P[i] + (0.0, 0.5))
        want = list(range(max(0, i - 3), min(i, 4) + 1))         # P_i enters S_{i-3} ... S_i
        moved_right.append(e.changed_segments == want == e.support_segments(i))
        e.drag("points", i, P[i])                                # put it back
    check(all(moved_right), "dragging P_i moves exactly S_{i−3} … S_i (at most 4 segments)")
    check("changed segments = 4" in e.readout_text, "the readout counts the changed segments")
    e.controls["degree"].value = 2
    e.drag("points", 0, P[0] + (0.3, 0.0))
    check(e.changed_segments == [0] and len(e.segment_parameters()) == 6,
          "degree 2: six segments, P₀ moves only the first")
    e.drag("points", 0, P[0])
    e.controls["degree"].value = 3
    check_close(e.values("points"), P, "the explorer is back as it was");


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The uniform cubic matrix, derived
#
# On uniform knots every segment is the same: with $G = [P_{j}, P_{j+1}, P_{j+2}, P_{j+3}]$ and
# local parameter $s \in [0,1]$, $Q_j(s) = [s^3, s^2, s, 1]\,M_{BS}\,G$. Column $i$ of $M_{BS}$ holds
# the coefficients of $N_{i}(3 + s)$ on the knots $0, 1, \dots, 7$: the four bells seen through
# the window $[3, 4]$.

# %% slideshow={"slide_type": "fragment"}
def N_piece(i, span, knots):
    return sls.cox_de_boor_piece(knots, i, 3, span, t)


s = sp.Symbol("s")
cols = [
    sp.Poly(
        sp.expand(N_piece(i, 3, list(range(8))).subs(t, s + 3)), s
    ).all_coeffs()
    for i in range(4)
]
M_bs = sp.Matrix(
    4, 4, lambda r, c: ([0] * (4 - len(cols[c])) + cols[c])[r]
)
print("M_BS = 1/6 *", (6 * M_bs).tolist())

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(6 * M_bs, sp.Matrix([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]]),
            "6·M_BS = [[−1, 3, −3, 1], [3, −6, 3, 0], [−3, 0, 3, 0], [1, 4, 1, 0]]")
check_equal(M_bs, sls.bspline_matrix(3), "splinelab.symbolic derives the same matrix")
check_close(np.array(M_bs, dtype=float), sl.basis.BSPLINE, "the numeric sl.basis.BSPLINE mirrors it")
S = sp.Matrix([[s**3, s**2, s, 1]])
check_equal(sum(S * M_bs), 1, "the four blending functions sum to 1");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Proof that the uniform cubic B-spline is $C^2$
#
# Segments $j$ and $j+1$ share three points. Take five arbitrary points; compare value, first,
# second and third derivatives where $Q_j$ ends ($s = 1$) and $Q_{j+1}$ starts ($s = 0$):

# %% slideshow={"slide_type": "fragment"}
P5 = sp.Matrix(sp.symbols("P0:5"))
Qa = (S * M_bs * P5[0:4, :])[0]
Qb = (S * M_bs * P5[1:5, :])[0]
diffs = [
    sp.expand(Qa.diff(s, r).subs(s, 1) - Qb.diff(s, r).subs(s, 0))
    for r in range(4)
]
print(diffs)
print("Q_j(1) =", sp.factor(Qa.subs(s, 1)))

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(diffs[:3] == [0, 0, 0] and diffs[3] != 0,
      "for any five points: value, first and second derivatives agree, the third does not")
check_equal(Qa.subs(s, 1), (P5[1] + 4 * P5[2] + P5[3]) / 6, "Q_j(1) = (P₁ + 4P₂ + P₃)/6")
x = 5.0                                                       # an interior knot of `uni`
check(all(np.allclose(f(x - 1e-9), f(x + 1e-9), atol=1e-6)
          for f in (uni, uni.derivative(), uni.derivative(2))),
      "numerically: the library's curve, Q′ and Q″ are continuous across a knot");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Knot insertion (Boehm)
#
# Inserting a knot $\bar u$ in span $[u_r, u_{r+1})$ keeps the curve. It keeps
# $P_0 \dots P_{r-p}$ and $P_r \dots P_n$, and replaces the $p - 1$ points
# $P_{r-p+1} \dots P_{r-1}$ by $p$ new points $Q_{r-p+1} \dots Q_r$ on the old legs:
# $Q_i = (1 - a_i) P_{i-1} + a_i P_i$, $a_i = \frac{\bar u - u_i}{u_{i+p} - u_i}$.
# One point more, one knot more.

# %% slideshow={"slide_type": "fragment"}
kv = clamp.knots
ubar, r, p = 0.3, int(np.searchsorted(kv, 0.3, side="right") - 1), 3
Q = [P[i] for i in range(r - p + 1)]
for i in range(r - p + 1, r + 1):
    a = (ubar - kv[i]) / (kv[i + p] - kv[i])
    Q.append((1 - a) * P[i - 1] + a * P[i])
Q += [P[i] for i in range(r, len(P))]
Q = np.array(Q)
refined = clamp.insert_knot(ubar)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_close(refined.control_points, Q, "the hand formula gives the library's insert_knot")
ts = np.linspace(0, 1, 201)
check_close(refined(ts), clamp(ts), "the curve did not change", atol=1e-13)
kept = [i for i in range(len(P)) if np.any(np.all(np.isclose(refined.control_points, P[i]), 1))]
check_equal(kept, [*range(r - p + 1), *range(r, len(P))],
            f"kept P₀ … P_(r−p) and P_r … P_n (r = {r}): p − 1 = 2 old points replaced")
check(refined.multiplicity(ubar) == 1 and refined.control_points.shape == (9, 2),
      "by p = 3 new points: 8 − 2 + 3 = 9 points, one knot more");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Conversion to Bézier
#
# Raise every interior knot to multiplicity $p$ by insertion: the curve falls apart into Bézier
# segments whose control points are the new B-spline points. For the uniform cubic the change
# of basis is exact and short, $G_B = M_B^{-1} M_{BS}\, G_{BS}$:

# %% slideshow={"slide_type": "fragment"}
C = sls.bezier_matrix(3).inv() * M_bs
print("B-spline -> Bezier:", C.tolist())
segs = uni.to_bezier()

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(C, sp.Matrix([[1, 4, 1, 0], [0, 4, 2, 0], [0, 2, 4, 0], [0, 1, 4, 1]]) / 6,
            "M_B⁻¹·M_BS = [[1,4,1,0], [0,4,2,0], [0,2,4,0], [0,1,4,1]] / 6")
check_equal(C, sls.bspline_to_bezier(3), "splinelab.symbolic agrees")
Cf, s9 = np.array(C, dtype=float), np.linspace(0, 1, 9)
check(len(segs) == 5 and all(np.allclose(g.control_points, Cf @ P[j:j + 4])
                             for j, g in enumerate(segs)),
      "to_bezier: five segments whose points are C·(P_j … P_{j+3})")
check(all(np.allclose(g(s9), uni(np.linspace(3 + j, 4 + j, 9)), atol=1e-13)
          for j, g in enumerate(segs)), "each Bézier segment traces its span of the B-spline")
spans = [i for i in range(3, 8) if nonuni.knots[i] < nonuni.knots[i + 1]]
check(all(np.allclose(g(s9), nonuni(np.linspace(nonuni.knots[i], nonuni.knots[i + 1], 9)),
                      atol=1e-13) for g, i in zip(nonuni.to_bezier(), spans)),
      "nonuniform knots too");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Bézier is the B-spline with $k = n + 1$
#
# With $n + 1$ points and order $k = n + 1$ there is one segment and the open-uniform knot vector
# is $n+1$ zeros and $n+1$ ones: lesson 10 showed that this basis *is* Bernstein.

# %% slideshow={"slide_type": "skip"} tags=["check"]
ts, same = np.linspace(0, 1, 33), []
for deg in (2, 3, 5):
    pts = rng.normal(size=(deg + 1, 2))
    bs = sl.BSpline.clamped(pts, degree=deg)
    same.append(bs.knots.tolist() == [0.0] * (deg + 1) + [1.0] * (deg + 1)
                and np.allclose(bs(ts), sl.Bezier(pts)(ts), atol=1e-13))
check(all(same), "degrees 2, 3, 5: n+1 zeros and n+1 ones, and the curve is the Bézier curve");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The quadratic B-spline and the midpoints of the legs
#
# For a uniform quadratic, the derivation of the segment (here with SymPy) shows that segment
# $j$ starts at the midpoint of leg $P_jP_{j+1}$, ends at the midpoint of $P_{j+1}P_{j+2}$ and is
# tangent to both legs there: the curve touches every *inner* leg at its midpoint.

# %% slideshow={"slide_type": "fragment"}
M2 = sls.bspline_matrix(2)
S2 = sp.Matrix([[s**2, s, 1]])
G3 = sp.Matrix(sp.symbols("P0:3"))
Q2 = (S2 * M2 * G3)[0]
print("Q(0) =", Q2.subs(s, 0), "  Q(1) =", Q2.subs(s, 1))
print(
    "Q'(0) =",
    Q2.diff(s).subs(s, 0),
    "  Q'(1) =",
    Q2.diff(s).subs(s, 1),
)
quad = sl.BSpline.uniform(P, 2)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal([Q2.subs(s, 0), Q2.subs(s, 1)], [(G3[0] + G3[1]) / 2, (G3[1] + G3[2]) / 2],
            "a quadratic segment runs from midpoint to midpoint of its legs")
check_equal([Q2.diff(s).subs(s, 0), Q2.diff(s).subs(s, 1)], [G3[1] - G3[0], G3[2] - G3[1]],
            "… tangent to the legs there")
mids = (P[:-1] + P[1:]) / 2                                  # midpoints of all legs
check_close(quad(np.arange(2.0, 9.0)), mids, "the library's curve touches all 7 leg midpoints");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Chaikin's corner cutting converges to that curve
#
# Replace every leg by its points at $\tfrac14$ and $\tfrac34$, and repeat. Each round is a
# knot insertion into the uniform quadratic B-spline (every span halved), so the polygon after
# any number of rounds is a control polygon **of the same curve**, and the polygons converge to
# it: the inner vertices get 4 times closer per round (the end vertices only 2 times:
# they slide along the first and last legs towards the curve's ends).

# %% slideshow={"slide_type": "subslide"}
errors, x = [], np.linspace(*quad.domain, 51)
for rounds in range(7):
    poly = sl.chaikin(P, rounds)
    # the same curve, reparametrized
    same = sl.BSpline.uniform(poly, 2)
    # inner vertices vs the middle of "their" segments
    gap = poly[1:-1] - same(2.5 + np.arange(len(poly) - 2))
    errors.append(np.linalg.norm(gap, axis=1).max())
ratios = np.array(errors[:-1]) / np.array(errors[1:])
print(
    "max distance of the inner vertices to the curve:",
    np.round(errors, 6),
)
print("ratio per round:", np.round(ratios, 2))

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(all(np.allclose(sl.BSpline.uniform(sl.chaikin(P, r), 2)(2 + 2**r * (x - 2)), quad(x),
                      atol=1e-12) for r in range(7)),
      "after every round the polygon is a control polygon of the same curve")
check(np.allclose(ratios, 4.0) and errors[-1] < 1e-3, "inner vertices: 4 times closer per round")
ends = [np.linalg.norm(sl.chaikin(P, r)[0] - quad(2.0)) for r in range(4)]
check_close(np.array(ends[:-1]) / np.array(ends[1:]), [2.0] * 3,
            "the end vertices only halve their distance per round");

# %% slideshow={"slide_type": "subslide"} tags=["hide-input"]
import matplotlib.pyplot as plt

dense = quad(np.linspace(*quad.domain, 801))
fig, ax = plt.subplots(figsize=(6, 3))
fig.canvas.toolbar_visible = False
ax.plot(*P.T, "o--", color="C3", lw=1, label="polygon")
for rounds, c in [(1, "C2"), (3, "C4")]:
    ax.plot(
        *sl.chaikin(P, rounds).T,
        lw=1,
        color=c,
        label=f"Chaikin x{rounds}",
    )
ax.plot(
    *dense.T, color="C0", lw=2, label="uniform quadratic B-spline"
)
ax.legend(fontsize="small")
ax.set_aspect("equal")
plt.show()

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Four more properties, each checked
#
# 1. **Strong convex hull**: on each span, $Q(t)$ is a convex combination of the $p + 1$ points
#    that are active there, so each *segment* lies in the hull of its own $p + 1$ points, a
#    much smaller region than the hull of the whole polygon.
# 2. **Variation diminishing**: a straight line crosses the curve **at most** as often as it
#    crosses the control polygon (a theorem). The CAD chapter of the notes (property 7) says
#    the two counts are equal; that is wrong: some lines cross the polygon more often than the
#    curve (a minority of random lines, counted below).
# 3. **Lower degree tends to stay closer to the polygon**: degree 1 *is* the polygon, and each
#    degree up averages over more points, which *tends to* pull the curve further from the
#    corners. A tendency, not a theorem: for many polygons the distance shrinks at some
#    degree step (the frequency is measured below).
# 4. **Repeated control points pull the curve**: stacking copies of $P_i$ pulls the curve
#    towards it; with $p$ copies a degree-$p$ curve passes through it.

# %% slideshow={"slide_type": "subslide"} tags=["hide-input"]
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(7, 2.6))
fig.canvas.toolbar_visible = False
# hull of S_j's four points
for j in range(5):
    q = P[j : j + 4]
    order = np.argsort(np.arctan2(*(q - q.mean(0)).T[::-1]))
    ax1.fill(*q[order].T, f"C{j + 1}", alpha=0.25)
ax1.plot(*P.T, "k.--", lw=0.8)
ax1.plot(*clamp(np.linspace(0, 1, 400)).T, "C0", lw=2)
ax1.set_title("each segment in its own hull", fontsize="small")
for deg, c in [(1, "k"), (2, "C2"), (3, "C0"), (5, "C3")]:
    ax2.plot(
        *sl.BSpline.clamped(P, deg)(np.linspace(0, 1, 400)).T,
        c,
        lw=1.5,
        label=f"degree {deg}",
    )
ax2.legend(fontsize="x-small")
ax2.set_title("lower degree, closer (for these points)", fontsize="small")
for a in (ax1, ax2):
    a.set_aspect("equal"), a.set_axis_off()
plt.show()

# %% [markdown] slideshow={"slide_type": "notes"}
# The hulls are drawn by sorting each four-point set by angle around its centroid; for these
# points that is the convex quadrilateral (the check below uses a proper hull). Ask students
# to predict which hull the curve is in at a knot (both neighbouring ones: three shared points).

# %% slideshow={"slide_type": "skip"} tags=["check"]
def in_hull(points, corners, tol=1e-12):
    """Points (m, 2) inside the convex hull of corners (k, 2): monotone chain + half-planes."""
    c = sorted(map(tuple, corners))
    def chain(seq):
        out = []
        for q in seq:
            while len(out) >= 2 and cross2(np.subtract(out[-1], out[-2]),
                                           np.subtract(q, out[-2])) <= 0:
                out.pop()
            out.append(q)
        return out[:-1]
    hull = np.array(chain(c) + chain(c[::-1]))                # counter-clockwise
    edges = np.roll(hull, -1, axis=0) - hull
    rel = points[:, None, :] - hull[None]
    return np.all(edges[None, :, 0] * rel[..., 1] - edges[None, :, 1] * rel[..., 0] >= -tol, axis=1)


rough = rng.normal(size=(9, 2))
wiggly = sl.BSpline.clamped(rough, 3)
t_span = np.linspace(0, 1, 361)
N9 = sl.basis.bspline_basis(wiggly.knots, 3, t_span)           # 9 points: 6 spans of 1/6
span_of = np.minimum((t_span * 6).astype(int), 5)
check_close(N9 @ rough, wiggly(t_span), "N(t)·P is the clamped cubic of 9 points")
inside = []
for q in [rough] + [rng.normal(size=(9, 2)) for _ in range(99)]:   # 100 random polygons
    inside += [in_hull((N9 @ q)[span_of == j], q[j:j + 4]).all() for j in range(6)]
check(all(inside), "strong convex hull: on 100 random 9-point polygons each of the 6 segments "
      "lies in the hull of its own 4 points")
check(in_hull(clamp(np.linspace(0, 1, 300)), P).all(), "so the whole curve lies in the hull of P")
check(not in_hull(wiggly(np.linspace(*wiggly.knots[[3, 4]], 60)), rough[4:8]).all(),
      "and not in the hull of another four points: the property is about the own span");

# %% slideshow={"slide_type": "skip"} tags=["check"]
def crossings(values):
    """Sign changes along a sequence of signed distances (zeros skipped)."""
    sgn = np.sign(values)
    sgn = sgn[sgn != 0]
    return int(np.count_nonzero(sgn[1:] != sgn[:-1]))


lines = np.random.default_rng(7)
curve_pts = clamp(np.linspace(0, 1, 4001))
fewer, more = 0, 0
for _ in range(300):                                          # random lines through the hull
    normal = np.array([np.cos(a := lines.uniform(0, np.pi)), np.sin(a)])
    offset = lines.uniform((P @ normal).min(), (P @ normal).max())
    on_curve, on_polygon = crossings(curve_pts @ normal - offset), crossings(P @ normal - offset)
    more += on_curve > on_polygon
    fewer += on_curve < on_polygon
check_equal(more, 0, "variation diminishing: none of 300 random lines crosses the curve more "
            "often than the polygon")
check(0 < fewer < 150, f"'equal' is wrong, for a minority of lines: {fewer} of 300 "
      f"({fewer / 3:.0f} %) cross the polygon more often than the curve");

# %% slideshow={"slide_type": "skip"} tags=["check"]
from splinelab.geometry import segment_distances


def to_polygon(pts, poly):
    """Distance of each point to the polyline poly."""
    return np.min([segment_distances(pts, a, b) for a, b in zip(poly[:-1], poly[1:])], axis=0)


ts = np.linspace(0, 1, 2001)
far = [to_polygon(sl.BSpline.clamped(P, d)(ts), P).max() for d in range(1, 8)]
check(far[0] < 1e-12, "degree 1 is the polygon itself")
check(np.all(np.diff(far) > 0), "for this polygon the largest distance to it grows with every "
      f"degree ({', '.join(f'{x:.2f}' for x in far[1:])})")
polygons, t_coarse = np.random.default_rng(111), np.linspace(0, 1, 501)
basis_of = {deg: sl.basis.bspline_basis(sl.BSpline.clamped(P, deg).knots, deg, t_coarse)
            for deg in range(1, 8)}                            # clamped knots: the same for all
check(all(np.allclose(basis_of[deg] @ Pr, sl.BSpline.clamped(Pr, deg)(t_coarse), atol=1e-12)
          for deg in range(1, 8)), "N(t)·P is the clamped curve, degrees 1 … 7")
grows, farther = 0, 0
for _ in range(100):                                           # 100 random 8-point polygons
    q = polygons.normal(size=(8, 2))
    d = [to_polygon(basis_of[deg] @ q, q).max() for deg in range(1, 8)]
    grows += bool(np.all(np.diff(d) > 0))
    farther += d[-1] > d[1]
check(farther > 50 and grows < 100, f"a tendency, not a theorem: over 100 random 8-point "
      f"polygons degree 7 is farther from the polygon than degree 2 for {farther}, but the "
      f"distance grows at every degree step for only {grows}")
near = []
for copies in (1, 2, 3):
    Pm = np.vstack([P[:3], *[P[3:4]] * copies, P[4:]])
    cm = sl.BSpline.clamped(Pm, 3)
    near.append(np.linalg.norm(cm(cm.knots[3:-3]) - P[3], axis=1).min())
check(near[0] > near[1] > near[2], "a second and a third copy of P₃ each pull the curve closer "
      "to it")
check(near[2] < 1e-12, "three copies (= the degree): the curve passes through P₃");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. Ten control points, cubic: how many knots, how many segments, and which points shape
#    segment 4?
# 2. Why does the open-uniform curve pass through $P_0$ but the uniform one does not?
# 3. After inserting a knot, the control polygon has one more point. Why is the curve unchanged?
# 4. Which knot vector turns an eight-point B-spline of order 8 into a Bézier curve?
#
# <details><summary>Answers</summary>
#
# 1. $n = 9$, $k = 4$: $9 + 4 + 1 = 14$ knots and $9 - 4 + 2 = 7$ segments; segment 4 uses
#    $P_4, P_5, P_6, P_7$.
# 2. With $k$ equal knots at $u_0$ only $N_{0}$ is nonzero there, and it equals 1; with uniform
#    knots three functions overlap at the start of the domain ($\tfrac16, \tfrac46, \tfrac16$).
# 3. The new basis spans the same piecewise polynomials (and more); the new points are chosen
#    so that the combination is the old curve (a refinement, not a change).
# 4. Eight zeros followed by eight ones: one segment of degree 7, the Bernstein basis.
#
# </details>

# %% slideshow={"slide_type": "skip"} tags=["check"] jupyter={"outputs_hidden": true}
check_equal(counts(10, 4), {"n": 9, "degree": 3, "knots": 14, "segments": 7},
            "answer 1: 14 knots, 7 segments")
check_equal(segment_table(list(range(14)), 3, 10)[4][1], ["P4", "P5", "P6", "P7"],
            "answer 1: segment 4 uses P₄ … P₇")
check_close(sl.basis.bspline_basis(list(range(8)), 3, 3.0)[0], [1 / 6, 4 / 6, 1 / 6, 0],
            "answer 2: uniform knots start with weights 1/6, 4/6, 1/6")
check_equal(sl.BSpline.clamped(rng.normal(size=(8, 2)), 7).knots.tolist(), [0.0] * 8 + [1.0] * 8,
            "answer 4: order 8 on eight points: eight zeros, eight ones");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/knot_vectors/knot_vectors.ipynb`: build uniform and open-uniform knot vectors,
# count knots and segments, list the control points and parameter range of every segment, and
# repair a wrong segment table. Before you hand it in, run `nbgrader validate knot_vectors.ipynb`
# in its folder.
