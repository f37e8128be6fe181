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
# * $2 \le k \le n + 1$: at least a line, at most one segment.

# %% slideshow={"slide_type": "fragment"}
def counts(n_points, k):
    n = n_points - 1
    return {"n": n, "degree": k - 1, "knots": n + k + 1, "segments": n - k + 2}

c8 = counts(8, 4)
print(c8)
assert c8 == {"n": 7, "degree": 3, "knots": 12, "segments": 5}
curve8 = sl.BSpline.uniform(rng.normal(size=(8, 2)), degree=3)
assert curve8.knots.size == c8["knots"] and len(curve8.to_bezier()) == c8["segments"]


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

# %% slideshow={"slide_type": "fragment"}
def segment_table(knots, degree, n_points):
    rows = []
    for span in range(degree, n_points):
        if knots[span] < knots[span + 1]:
            j = len(rows)
            rows.append((f"S{j}", [f"P{i}" for i in range(span - degree, span + 1)],
                         (float(knots[span]), float(knots[span + 1]))))
    return rows

n, k = 7, 4
open_uniform = [0 if i < k else (i - k + 1 if i <= n else n - k + 2) for i in range(n + k + 1)]
assert open_uniform == [0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5]
for name, kv in [("uniform", list(range(12))), ("open uniform", open_uniform)]:
    print(name, kv)
    for row in segment_table(kv, 3, 8):
        print("   ", row)
table = segment_table(open_uniform, 3, 8)
assert [r[1] for r in table] == [[f"P{i}" for i in range(j, j + 4)] for j in range(5)]
assert [r[2] for r in table] == [(j, j + 1) for j in range(5)]
assert [r[2] for r in segment_table(list(range(12)), 3, 8)] == [(3 + j, 4 + j) for j in range(5)]

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The notes' table, checked
#
# The notes list S0 … S4 with the right control points ($P_j \dots P_{j+3}$) but the ranges
# $0 \le t \le 2$, $2 \le t \le 3$, $3 \le t \le 4$, $4 \le t \le 5$, $5 \le t \le 6$.
# **That is not what either of their knot vectors gives**: five unit segments cover five units,
# and neither uniform nor open-uniform knots make one segment twice as long as the others.
# Those ranges belong to a *nonuniform* knot vector, $0,0,0,0,2,3,4,5,6,6,6,6$. With the
# notes' own open-uniform rule the correct ranges are $[0,1], [1,2], [2,3], [3,4], [4,5]$.

# %% slideshow={"slide_type": "fragment"}
notes_ranges = [(0, 2), (2, 3), (3, 4), (4, 5), (5, 6)]
assert [r[2] for r in table] != notes_ranges                # the table does not follow its rule
odd = [0, 0, 0, 0, 2, 3, 4, 5, 6, 6, 6, 6]                  # the knot vector it would need
assert [r[2] for r in segment_table(odd, 3, 8)] == notes_ranges
# local control: P_i enters exactly the segments whose control list names it
P = rng.normal(size=(8, 2))
base = sl.BSpline(open_uniform, P, 3)
for i in range(8):
    moved = P.copy(); moved[i] += 1.0
    other = sl.BSpline(open_uniform, moved, 3)
    changed = [j for j, (_, pts, (a, b)) in enumerate(table)
               if not np.allclose(base(np.linspace(a, b, 7)), other(np.linspace(a, b, 7)))]
    assert changed == [j for j, row in enumerate(table) if f"P{i}" in row[1]]

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Uniform, open uniform, nonuniform
#
# * **uniform** knots: every segment is the same polynomial blend of its four points (one
#   matrix, derived below); the curve does not reach the first or last point;
# * **open uniform** (clamped): $k$ equal knots at each end make the curve start at $P_0$ and end
#   at $P_n$, tangent to the first and last legs;
# * **nonuniform**: any nondecreasing knots; spacing changes how long each point keeps its
#   influence, and repeated interior knots lower the smoothness (lesson 10).

# %% slideshow={"slide_type": "fragment"}
P = np.array([[0, 0], [1, 2], [2.5, 2.5], [4, 1], [5, 2.5], [6.5, 2], [7, 0], [8, 1.0]])
uni, clamp = sl.BSpline.uniform(P, 3), sl.BSpline.clamped(P, 3)
assert not np.allclose(uni(uni.domain[0]), P[0])             # uniform: misses the end point
assert np.allclose(uni(uni.domain[0]), (P[0] + 4 * P[1] + P[2]) / 6)
assert np.allclose(clamp(0.0), P[0]) and np.allclose(clamp(1.0), P[-1])
d0 = clamp.derivative()(0.0)
assert np.isclose(np.cross(d0, P[1] - P[0]), 0.0) and d0 @ (P[1] - P[0]) > 0
nonuni = sl.BSpline([0, 0, 0, 0, 0.1, 0.2, 0.6, 0.7, 1, 1, 1, 1], P, 3)
assert np.allclose(nonuni(0.0), P[0]) and nonuni.continuity_at(0.6) == 2

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Local control
#
# Drag a control point: the orange part is what moved, the grey curve is where it was. With
# degree $p$ a point belongs to at most $p + 1$ segments, whatever the number of points. Try the
# degree slider and the clamped knots.

# %% slideshow={"slide_type": "-"}
from splinelab.widgets.bspline import LocalControlExplorer

local = LocalControlExplorer(P, degree=3, knots="uniform")
local

# %% [markdown] slideshow={"slide_type": "notes"}
# Contrast with Bézier (lesson on Bézier curves): there every point moves the whole curve. Drag
# P0 with uniform knots: only segment 0 moves. Drag P3: four segments. Switch to clamped.

# %% slideshow={"slide_type": "fragment"}
e = local
for i in range(8):
    e.drag("points", i, P[i] + (0.0, 0.5))
    want = list(range(max(0, i - 3), min(i, 4) + 1))         # P_i enters S_{i-3} ... S_i
    assert e.changed_segments == want == e.support_segments(i), (i, e.changed_segments)
    e.drag("points", i, P[i])                                # put it back
assert "changed segments = 4" in e.readout_text
e.controls["degree"].value = 2
e.drag("points", 0, P[0] + (0.3, 0.0))
assert e.changed_segments == [0] and len(e.segment_parameters()) == 6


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
cols = [sp.Poly(sp.expand(N_piece(i, 3, list(range(8))).subs(t, s + 3)), s).all_coeffs()
        for i in range(4)]
M_bs = sp.Matrix(4, 4, lambda r, c: ([0] * (4 - len(cols[c])) + cols[c])[r])
print("M_BS = 1/6 *", (6 * M_bs).tolist())
assert 6 * M_bs == sp.Matrix([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]])
assert M_bs == sls.bspline_matrix(3)                         # the library's derivation agrees
assert np.allclose(np.array(M_bs, dtype=float), sl.basis.BSPLINE)
S = sp.Matrix([[s**3, s**2, s, 1]])
assert sp.expand(sum(S * M_bs) - 1) == 0                     # partition of unity

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Proof that the uniform cubic B-spline is $C^2$
#
# Segments $j$ and $j+1$ share three points. Take five arbitrary points; compare value, first,
# second and third derivatives where $Q_j$ ends ($s = 1$) and $Q_{j+1}$ starts ($s = 0$):

# %% slideshow={"slide_type": "fragment"}
P5 = sp.Matrix(sp.symbols("P0:5"))
Qa = (S * M_bs * P5[0:4, :])[0]
Qb = (S * M_bs * P5[1:5, :])[0]
diffs = [sp.expand(Qa.diff(s, r).subs(s, 1) - Qb.diff(s, r).subs(s, 0)) for r in range(4)]
print(diffs)
assert diffs[:3] == [0, 0, 0]                                # C0, C1, C2 for any points
assert diffs[3] != 0                                         # but not C3 in general
print("Q_j(1) =", sp.factor(Qa.subs(s, 1)))
assert sp.expand(Qa.subs(s, 1) - (P5[1] + 4 * P5[2] + P5[3]) / 6) == 0
# numeric mirror: the library's curve has matching derivatives at an interior knot
d1, d2 = uni.derivative(), uni.derivative(2)
x = 5.0
for f in (uni, d1, d2):
    assert np.allclose(f(x - 1e-9), f(x + 1e-9), atol=1e-6)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Knot insertion (Boehm)
#
# Inserting a knot $\bar u$ in span $[u_r, u_{r+1})$ keeps the curve and replaces the $p$ points
# $P_{r-p+1} \dots P_r$ by $p+1$ points on the old legs:
# $Q_i = (1 - a_i) P_{i-1} + a_i P_i$, $a_i = \frac{\bar u - u_i}{u_{i+p} - u_i}$.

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
assert np.allclose(refined.control_points, Q)               # the hand formula = the library
ts = np.linspace(0, 1, 201)
assert np.allclose(refined(ts), clamp(ts), atol=1e-13)      # the curve did not change
assert refined.multiplicity(ubar) == 1 and refined.control_points.shape == (9, 2)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Conversion to Bézier
#
# Raise every interior knot to multiplicity $p$ by insertion: the curve falls apart into Bézier
# segments whose control points are the new B-spline points. For the uniform cubic the change
# of basis is exact and short, $G_B = M_B^{-1} M_{BS}\, G_{BS}$:

# %% slideshow={"slide_type": "fragment"}
C = sls.bezier_matrix(3).inv() * M_bs
print("B-spline -> Bezier:", C.tolist())
assert C == sp.Matrix([[1, 4, 1, 0], [0, 4, 2, 0], [0, 2, 4, 0], [0, 1, 4, 1]]) / 6
assert C == sls.bspline_to_bezier(3)
segs = uni.to_bezier()
assert len(segs) == 5
for j, seg in enumerate(segs):
    assert np.allclose(seg.control_points, np.array(C, dtype=float) @ P[j:j + 4])
    a, b = uni.knots[3 + j], uni.knots[4 + j]
    assert np.allclose(seg(np.linspace(0, 1, 9)), uni(np.linspace(a, b, 9)), atol=1e-13)
for j, seg in enumerate(nonuni.to_bezier()):                # nonuniform knots too
    spans = [i for i in range(3, 8) if nonuni.knots[i] < nonuni.knots[i + 1]]
    a, b = nonuni.knots[spans[j]], nonuni.knots[spans[j] + 1]
    assert np.allclose(seg(np.linspace(0, 1, 9)), nonuni(np.linspace(a, b, 9)), atol=1e-13)

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Bézier is the B-spline with $k = n + 1$
#
# With $n + 1$ points and order $k = n + 1$ there is one segment and the open-uniform knot vector
# is $n+1$ zeros and $n+1$ ones: lesson 10 showed that this basis *is* Bernstein.

# %% slideshow={"slide_type": "fragment"}
for deg in (2, 3, 5):
    pts = rng.normal(size=(deg + 1, 2))
    bs = sl.BSpline.clamped(pts, degree=deg)
    assert bs.knots.tolist() == [0.0] * (deg + 1) + [1.0] * (deg + 1)
    assert counts(deg + 1, deg + 1)["segments"] == 1
    ts = np.linspace(0, 1, 33)
    assert np.allclose(bs(ts), sl.Bezier(pts)(ts), atol=1e-13)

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
assert sp.expand(Q2.subs(s, 0) - (G3[0] + G3[1]) / 2) == 0
assert sp.expand(Q2.subs(s, 1) - (G3[1] + G3[2]) / 2) == 0
assert sp.expand(Q2.diff(s).subs(s, 0) - (G3[1] - G3[0])) == 0   # along the leg P0 P1
assert sp.expand(Q2.diff(s).subs(s, 1) - (G3[2] - G3[1])) == 0
quad = sl.BSpline.uniform(P, 2)
mids = (P[1:-1] + P[2:]) / 2                                 # midpoints of the inner legs
assert np.allclose(quad(np.arange(3.0, 8.0)), mids[:-1])
assert np.allclose(quad(np.array([2.0, 8.0])), [(P[0] + P[1]) / 2, (P[-2] + P[-1]) / 2])

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Chaikin's corner cutting converges to that curve
#
# Replace every leg by its points at $\tfrac14$ and $\tfrac34$, and repeat. Each round is a
# knot insertion into the uniform quadratic B-spline (every span halved), so the polygon after
# any number of rounds is a control polygon **of the same curve**, and the polygons converge to
# it: the inner vertices get 4 times closer per round (the end vertices only 2 times:
# they slide along the first and last legs towards the curve's ends).

# %% slideshow={"slide_type": "fragment"}
import matplotlib.pyplot as plt

errors = []
for rounds in range(7):
    poly = sl.chaikin(P, rounds)
    same = sl.BSpline.uniform(poly, 2)                       # the same curve, reparametrized
    x = np.linspace(*quad.domain, 51)
    assert np.allclose(same(2 + 2**rounds * (x - 2)), quad(x), atol=1e-12)
    # each inner vertex against the curve point in the middle of "its" segment
    gap = poly[1:-1] - same(2.5 + np.arange(len(poly) - 2))
    errors.append(np.linalg.norm(gap, axis=1).max())
ratios = np.array(errors[:-1]) / np.array(errors[1:])
print("max distance of the inner vertices to the curve:", np.round(errors, 6))
print("ratio per round:", np.round(ratios, 2))
assert np.allclose(ratios, 4.0) and errors[-1] < 1e-3     # second differences quarter
# the two end vertices slide along the first and last legs towards the curve's ends and
# only halve their distance each round
ends = [np.linalg.norm(sl.chaikin(P, r)[0] - quad(2.0)) for r in range(4)]
assert np.allclose(np.array(ends[:-1]) / np.array(ends[1:]), 2.0)

dense = quad(np.linspace(*quad.domain, 801))
fig, ax = plt.subplots(figsize=(6, 3))
fig.canvas.toolbar_visible = False
ax.plot(*P.T, "o--", color="C3", lw=1, label="polygon")
for rounds, c in [(1, "C2"), (3, "C4")]:
    ax.plot(*sl.chaikin(P, rounds).T, lw=1, color=c, label=f"Chaikin x{rounds}")
ax.plot(*dense.T, color="C0", lw=2, label="uniform quadratic B-spline")
ax.legend(fontsize="small"); ax.set_aspect("equal")
plt.show()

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

# %% slideshow={"slide_type": "fragment"}
assert counts(10, 4) == {"n": 9, "degree": 3, "knots": 14, "segments": 7}
assert segment_table(list(range(14)), 3, 10)[4][1] == ["P4", "P5", "P6", "P7"]
assert np.allclose(sl.basis.bspline_basis(list(range(8)), 3, 3.0)[0], [1 / 6, 4 / 6, 1 / 6, 0])

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/source/knot_vectors`: build uniform and open-uniform knot vectors, count knots and
# segments, list the control points and parameter range of every segment, and repair a wrong
# segment table. Release it with `make release`; check your work with
# `nbgrader validate knot_vectors.ipynb`.
