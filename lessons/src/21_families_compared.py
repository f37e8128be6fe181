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
# # 21 · Appendix: the curve families compared
#
# **Objectives.** After this lesson you can
#
# 1. compare power, Hermite, Bézier, B-spline, Catmull–Rom and NURBS curves on interpolation,
#    convex hull, subdivision, continuity, degree, local control and invariance;
# 2. back every entry of that table with a computation on real curves, not a slogan;
# 3. pick a family for a job from what it guarantees.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: a summary session. Build the table with the class before showing it: each row
# is a question ("does the curve go through its points?"), each entry a one-line experiment.
# Every entry below is computed in the skipped check cells; the table itself is generated from
# those results, so it cannot drift from what the library does. End with the errata page for
# instructors who use the original lecture notes.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import numpy as np
import sympy as sp
from scipy.spatial import ConvexHull

import splinelab as sl
from splinelab.lesson import check, check_equal

P = np.array([[0, 0], [1, 2], [2.5, 2.5], [4, 1], [5, 2.5], [6.5, 2], [7, 0.0]])
tangents = np.gradient(P, axis=0)
t, s = sp.symbols("t s")
FAMILIES = ["power", "Hermite", "Bézier", "B-spline", "Catmull–Rom", "NURBS"]
TABLE: dict[str, dict[str, str]] = {}


def entry(row, family, value, condition, detail=""):
    """Record one table entry and prove it: prints ✓ row · family: value."""
    assert family in FAMILIES, family
    assert family not in TABLE.get(row, {}), f"{row} · {family} is recorded twice"
    check(condition, f"{row} · {family}: {value}" + (f" ({detail})" if detail else ""))
    TABLE.setdefault(row, {})[family] = value


def curves(points):
    """One curve per family from the same points (power: the points as coefficients)."""
    q = np.asarray(points, dtype=float)
    return {"power": sl.PowerCurve(q[:4]),
            "Hermite": sl.HermiteSpline(q, np.gradient(q, axis=0)),
            "Bézier": sl.Bezier(q),
            "B-spline": sl.BSpline.clamped(q, 3),
            "Catmull–Rom": sl.CatmullRom(q),
            "NURBS": sl.NURBS(sl.BSpline.clamped(q, 3).knots, q,
                              [1, 2, 0.5, 1, 3, 1, 1], 3)}


C = curves(P)
assert set(C) == set(FAMILIES)
assert all(isinstance(c, sl.Curve) for c in C.values())


def samples(curve, n=400):
    lo, hi = curve.domain
    return curve(np.linspace(lo, hi, n))

# %% [markdown] slideshow={"slide_type": "slide"}
# ## What a curve representation should give a designer
#
# The course met these goals one family at a time:
#
# * **predictable control**: the curve follows its points (interpolation, convex hull);
# * **local control**: moving one point changes only a nearby piece;
# * **smoothness for free**: continuity that the construction guarantees;
# * **any degree, any length**: many points without high degree;
# * **invariance**: transforming the points transforms the curve (affine; projective for
#   perspective views);
# * **cheap drawing**: exact subdivision into pieces of the same kind.
#
# No family has all of them. The table on the next slides says which has what, for the same
# seven points.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Interpolation and the convex hull
#
# *Interpolation*: which defining points does the curve pass through? *Convex hull*: does the
# curve stay in the convex hull of its points? (Power coefficients and Hermite tangents are not
# positions, so those families have only their points to offer.)

# %% slideshow={"slide_type": "skip"} tags=["check"]
def on_curve(curve, q, tol=1e-9):
    """Which points lie on the curve (distance to a fine sampling)."""
    assert q.ndim == 2 and q.shape[1] == curve.dim
    d = np.linalg.norm(samples(curve, 4001)[:, None] - q[None], axis=2).min(axis=0)
    return d < max(tol, 1e-3)


row = "interpolates"
entry(row, "power", "no (only Q(0))", list(on_curve(C["power"], P[:4])) == [False] * 3 + [True],
      "of the coefficients only the constant one is a point of the curve")
entry(row, "Hermite", "all points", np.allclose(C["Hermite"](np.arange(7.0)), P))
entry(row, "Bézier", "ends", np.allclose(C["Bézier"]([0.0, 1.0]), P[[0, -1]])
      and not on_curve(C["Bézier"], P[1:-1]).any())
bs_ends = C["B-spline"]([0.0, 1.0])
entry(row, "B-spline", "ends (clamped)", np.allclose(bs_ends, P[[0, -1]])
      and not on_curve(C["B-spline"], P[1:-1]).any(), "it ends at P_n, the last point")
entry(row, "Catmull–Rom", "inner points", np.allclose(C["Catmull–Rom"](np.arange(5.0)), P[1:-1]))
entry(row, "NURBS", "ends (clamped)", np.allclose(C["NURBS"]([0.0, 1.0]), P[[0, -1]])
      and not on_curve(C["NURBS"], P[1:-1]).any(), "and none of the 5 inner points");

# %% slideshow={"slide_type": "skip"} tags=["check"]
def inside(points, q, tol=1e-9):
    """Are all `points` in the convex hull of q? (Every facet's half-plane, with a tolerance.)"""
    assert points.shape[1] == q.shape[1] == 2
    facets = ConvexHull(q).equations            # rows (n, c): n·x + c <= 0 inside
    return bool(np.all(points @ facets[:, :-1].T + facets[:, -1] <= tol))


rng = np.random.default_rng(21)
random_sets = [rng.normal(size=(7, 2)) for _ in range(200)]
random_weights = [rng.uniform(0.2, 5, 7) for _ in random_sets]
t_hull = np.linspace(0, 1, 400)                 # 7 points: one knot vector, one basis for all
bern6 = sl.basis.bernstein(6, t_hull)
N3 = sl.basis.bspline_basis(C["B-spline"].knots, 3, t_hull)


def rational(weights):
    """The rational basis w_i N_i / Σ_j w_j N_j on t_hull."""
    return N3 * weights / (N3 @ weights)[:, None]


q0, w0 = random_sets[0], random_weights[0]
check(np.allclose(bern6 @ q0, sl.Bezier(q0)(t_hull)) and np.allclose(N3 @ q0,
      sl.BSpline.clamped(q0, 3)(t_hull)) and np.allclose(rational(w0) @ q0,
      sl.NURBS(C["B-spline"].knots, q0, w0, 3)(t_hull)),
      "basis matrices times the points give the library's Bézier, B-spline and NURBS curves")
row = "convex hull"
entry(row, "power", "no", not inside(samples(C["power"]), P[:4]))
entry(row, "Hermite", "no", not inside(samples(C["Hermite"]), P),
      "the tangents push it out of the hull of its points")
entry(row, "Bézier", "yes", all(inside(bern6 @ q, q) for q in random_sets),
      "200 random polygons")
span_of = np.minimum((t_hull * 4).astype(int), 3)             # clamped, 7 points: 4 unit spans
strong = all(inside((N3 @ q)[span_of == k], q[k:k + 4]) for q in random_sets for k in range(4))
entry(row, "B-spline", "yes, per span", strong,
      "200 random polygons, each span inside the hull of its 4 points")
square = np.array([[0, 0], [0, 1], [1, 1], [1, 0.0]])
entry(row, "Catmull–Rom", "no", sl.CatmullRom(square)(0.5)[1] > 1,
      "on a square it bulges to y = 1.125")
entry(row, "NURBS", "yes (weights > 0)", all(inside(rational(w) @ q, q) for q, w in
                                             zip(random_sets, random_weights)),
      "200 random polygons, random weights in [0.2, 5]");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Subdivision, continuity, degree

# %% slideshow={"slide_type": "skip"} tags=["check"]
def same(a, b, ta, tb):
    return np.allclose(a(ta), b(tb), atol=1e-11)


u = np.linspace(0, 1, 50)
row = "exact subdivision"
left, right = sl.ops.trim(C["power"], 0, 0.4), sl.ops.trim(C["power"], 0.4, 1)
entry(row, "power", "re-expansion", isinstance(left, sl.PolynomialSpline)
      and same(left, C["power"], u, 0.4 * u) and same(right, C["power"], u, 0.4 + 0.6 * u),
      "binomial re-expansion, not averaging")
h = C["Hermite"]
q_mid, v_mid = h(2.5), h.derivative()(2.5)
piece = sl.Hermite(h(2.0), q_mid, h.derivative()(2.0) / 2, v_mid / 2)
entry(row, "Hermite", "by evaluation", same(piece, h, u, 2 + u / 2),
      "new end point and halved tangents")
b_left, b_right = C["Bézier"].split(0.3)
entry(row, "Bézier", "de Casteljau", same(b_left, C["Bézier"], u, 0.3 * u)
      and same(b_right, C["Bézier"], u, 0.3 + 0.7 * u))
entry(row, "B-spline", "knot insertion", same(C["B-spline"].insert_knot(0.3), C["B-spline"], u, u))
cr_more = sl.CatmullRom(np.insert(P, 3, C["Catmull–Rom"](1.5), axis=0))
entry(row, "Catmull–Rom", "no", not np.allclose(cr_more(np.linspace(1, 3, 50)),
                                                C["Catmull–Rom"](np.linspace(1, 2, 50)), atol=1e-3),
      "adding a curve point as data changes the curve")
entry(row, "NURBS", "knot insertion", same(C["NURBS"].insert_knot(0.3), C["NURBS"], u, u));

# %% slideshow={"slide_type": "skip"} tags=["check"]
def joints(spline):
    """Parametric continuity order at each interior break of a unit-spaced PolynomialSpline."""
    pieces = [sl.PowerCurve(c) for c in spline.coefficients]
    return [sl.continuity.junction(a, b).C for a, b in zip(pieces, pieces[1:])]


def bezier_joints(pieces):
    return [sl.continuity.junction(a, b).C for a, b in zip(pieces, pieces[1:])]


row = "continuity (cubic)"
entry(row, "power", "C∞, one piece", len(C["power"].coefficients) == 4
      and C["power"].derivative(4)(u).max() == 0, "a single polynomial: nothing to join")
natural = sl.CubicSpline(P)
entry(row, "Hermite", "C1; C2 if natural", min(joints(C["Hermite"])) == 1
      and min(joints(natural)) >= 2, "the natural spline's tangents make it C2")
two = [sl.Bezier(P[:4]), sl.Bezier(P[3:])]
entry(row, "Bézier", "C0 unless aligned", bezier_joints(two) == [0])
entry(row, "B-spline", "C2 automatically", min(bezier_joints(C["B-spline"].to_bezier())) >= 2)
entry(row, "Catmull–Rom", "C1", set(joints(C["Catmull–Rom"])) == {1})
nurbs_pieces = C["NURBS"].to_bezier()
entry(row, "NURBS", "C2 (simple knots)", min(sl.continuity.junction(a, b).C for a, b in
                                            zip(nurbs_pieces, nurbs_pieces[1:])) >= 2);

# %% slideshow={"slide_type": "skip"} tags=["check"]
row = "degree"
entry(row, "power", "any, one piece", sl.PowerCurve(P).coefficients.shape[0] - 1 == 6)
entry(row, "Hermite", "3", C["Hermite"].coefficients.shape[1] - 1 == 3)
entry(row, "Bézier", "points − 1", C["Bézier"].degree == len(P) - 1)
entry(row, "B-spline", "free (≤ points − 1)",
      [sl.BSpline.clamped(P, d).degree for d in range(1, 7)] == list(range(1, 7)))
entry(row, "Catmull–Rom", "3", C["Catmull–Rom"].coefficients.shape[1] - 1 == 3)
entry(row, "NURBS", "free (≤ points − 1)",
      [sl.NURBS(sl.BSpline.clamped(P, d).knots, P, [1, 2, 0.5, 1, 3, 1, 1], d).degree
       for d in range(1, 7)] == list(range(1, 7)), "degrees 1 … 6 on the 7 points");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Local control and invariance
#
# *Local control*: move $P_3$ and count the pieces that change. *Affine invariance*: mapping
# the points by $x \mapsto Ax + b$ maps the curve. *Projective invariance*: the same for a
# perspective map.

# %% slideshow={"slide_type": "skip"} tags=["check"]
def moved_pieces(make, bounds):
    """How many of the parameter intervals `bounds` change when P_3 moves."""
    assert len(bounds) >= 2
    q = P.copy()
    q[3] += (0.0, 1.5)
    before, after = make(P), make(q)
    return sum(not np.allclose(before(np.linspace(a, b, 30)), after(np.linspace(a, b, 30)))
               for a, b in zip(bounds, bounds[1:]))


quarters = np.linspace(0, 1, 5)
row = "local control"
entry(row, "power", "no", moved_pieces(lambda q: sl.PowerCurve(q[:4]), quarters) == 4,
      "one coefficient moves every quarter")
entry(row, "Hermite", "2 segments",
      moved_pieces(lambda q: sl.HermiteSpline(q, tangents), np.arange(7.0)) == 2
      and moved_pieces(sl.CubicSpline, np.arange(7.0)) == 6,
      "tangents held fixed; the natural spline moves all 6")
entry(row, "Bézier", "no", moved_pieces(sl.Bezier, np.linspace(0, 1, 7)) == 6)
entry(row, "B-spline", "degree + 1 spans", moved_pieces(lambda q: sl.BSpline.clamped(q, 3), quarters)
      == 4 and moved_pieces(lambda q: sl.BSpline.clamped(np.vstack([q, q[-1] + 1]), 3),
                            np.linspace(0, 1, 6)) == 4,
      "degree + 1 spans; with a longer polygon the rest stays put")
entry(row, "Catmull–Rom", "4 segments",
      moved_pieces(sl.CatmullRom, np.arange(5.0)) == 4
      and moved_pieces(lambda q: sl.CatmullRom(np.vstack([q, q[-1] + 1])), np.arange(6.0)) == 4)
longer = lambda q: np.vstack([q, q[-1] + (1, 0), q[-1] + (2, 1), q[-1] + (3, 0)])  # 10 points
entry(row, "NURBS", "degree + 1 spans", moved_pieces(
    lambda q: sl.NURBS(sl.BSpline.clamped(longer(q), 3).knots, longer(q),
                       [1, 2, 0.5, 1, 3, 1, 1, 2, 1, 1], 3), np.linspace(0, 1, 8)) == 4,
      "10 points, 7 spans: moving P₃ changes 4 of them");

# %% slideshow={"slide_type": "skip"} tags=["check"]
A, b = np.array([[1.5, 0.7], [-0.3, 0.8]]), np.array([2.0, -1.0])
Pm = P @ A.T + b
mapped = curves(Pm)
row = "affine invariant"
power_as_points = sl.PowerCurve(P[:4] @ A.T + b)
power_rule = sl.PowerCurve(np.vstack([P[:3] @ A.T, P[3] @ A.T + b]))
entry(row, "power", "only with its own rule",
      not np.allclose(power_as_points(u), C["power"](u) @ A.T + b)
      and np.allclose(power_rule(u), C["power"](u) @ A.T + b),
      "b goes to the constant coefficient only")
entry(row, "Hermite", "yes (tangents by A)", np.allclose(
    sl.HermiteSpline(Pm, tangents @ A.T)(np.linspace(0, 6, 60)),
    C["Hermite"](np.linspace(0, 6, 60)) @ A.T + b))
for fam in ("Bézier", "B-spline", "NURBS"):
    lo, hi = C[fam].domain
    tt = np.linspace(lo, hi, 60)
    entry(row, fam, "yes", np.allclose(mapped[fam](tt), C[fam](tt) @ A.T + b))
tt = np.linspace(0, 4, 200)
defect = {par: np.abs(sl.CatmullRom(Pm, parametrization=par)(tt)
                      - sl.CatmullRom(P, parametrization=par)(tt) @ A.T - b).max()
          for par in ("uniform", "centripetal", "chordal")}
entry(row, "Catmull–Rom", "uniform only", defect["uniform"] < 1e-12 and min(
    defect["centripetal"], defect["chordal"]) > 0.01, "centripetal off by "
    f"{defect['centripetal']:.3f}, chordal by {defect['chordal']:.3f}: their parameters "
    "depend on distances, which the map changes")

# %% slideshow={"slide_type": "skip"} tags=["check"]
H = np.array([[1.0, 0.2, 0.5], [0.1, 1.0, 0.0], [0.15, 0.05, 1.0]])   # a perspective map


def perspective(q):
    hq = np.column_stack([q, np.ones(len(q))]) @ H.T
    assert np.all(hq[:, 2] > 0), "no point goes behind the camera"
    return hq[:, :2] / hq[:, 2:]


row = "projective invariant"
for fam in ("power", "Hermite", "Bézier", "B-spline", "Catmull–Rom"):
    made = curves(perspective(P))[fam] if fam not in ("power", "Hermite") else None
    if fam == "power":
        ok = not np.allclose(sl.PowerCurve(perspective(P[:4]))(u), perspective(C["power"](u)))
    elif fam == "Hermite":
        ok = not np.allclose(sl.HermiteSpline(perspective(P), tangents)(np.linspace(0, 6, 60)),
                             perspective(C["Hermite"](np.linspace(0, 6, 60))), atol=1e-3)
    else:
        lo, hi = C[fam].domain
        tt = np.linspace(lo, hi, 60)
        ok = not np.allclose(made(tt), perspective(C[fam](tt)), atol=1e-3)
    entry(row, fam, "no", ok, "mapping the points does not map the curve")
entry(row, "NURBS", "yes", np.allclose(C["NURBS"].transform(H)(u), perspective(C["NURBS"](u))),
      "the weights absorb the perspective division");

# %% slideshow={"slide_type": "skip"}
from IPython.display import Markdown


def table_markdown(rows):
    head = "| | " + " | ".join(FAMILIES) + " |\n|---|" + "---|" * len(FAMILIES) + "\n"
    return Markdown(head + "\n".join(f"| **{r}** | " + " | ".join(TABLE[r][f] for f in FAMILIES)
                                     + " |" for r in rows))


FOLLOWING = ["interpolates", "convex hull", "exact subdivision", "continuity (cubic)"]
FREEDOM = ["degree", "local control", "affine invariant", "projective invariant"]
assert len(TABLE) == 8 and all(len(v) == 6 for v in TABLE.values())
assert set(FOLLOWING + FREEDOM) == set(TABLE)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The table (1): following the points

# %% slideshow={"slide_type": "-"}
table_markdown(FOLLOWING)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The table (2): freedom and invariance

# %% slideshow={"slide_type": "-"}
table_markdown(FREEDOM)

# %% [markdown] slideshow={"slide_type": "notes"}
# Reading the table: Bézier and B-spline share convex hull and affine invariance (their weights
# are nonnegative and sum to one); B-splines add local control and free degree; NURBS add
# projective invariance (exact conics). Interpolating families (Hermite, Catmull–Rom) give up the
# hull. Power form is the evaluation workhorse and nothing more.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## How strong is each entry? (1) Theorems
#
# A **theorem** holds for every input, so one example proves nothing: the checks sample 200
# random polygons, and the reason fits in a line.
#
# * *Convex hull* (Bézier, B-spline, NURBS with weights $> 0$): each point is
#   $\sum_i w_i P_i$ with $w_i \ge 0$, $\sum_i w_i = 1$; a B-spline span uses only $p + 1$ of them.
# * *Affine invariance* (the same, and uniform Catmull–Rom): $\sum_i w_i = 1$ gives
#   $A\sum_i w_i P_i + b = \sum_i w_i (AP_i + b)$.
# * *Local control* (B-spline): $N_{i,p}$ is zero outside $p + 1$ spans.
# * *Projective invariance* (NURBS): a polynomial B-spline in homogeneous coordinates, and a
#   perspective map is linear there.
# * *Exact subdivision* (the same polynomials, rewritten) and *$C^2$ at simple cubic knots*
#   ($C^{p-m}$ at multiplicity $m$, lessons 10 and 11).
# * *Variation diminishing*: a knot insertion cuts corners, which cannot add crossings with a
#   line; repeated, the polygons converge to the curve.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## How strong is each entry? (2) Weaker statements
#
# * **Sufficient condition**: it guarantees the property, which can hold without it. Collinear
#   Bézier points *between the ends* give the segment, and so does $x = (0, 1.2, 0.5, 1)$
#   (lesson 04); a *common ratio* along a patch edge gives $G^1$, and so can varying ratios
#   (lesson 15). "Aligned" Bézier legs: equal legs are necessary and sufficient for $C^1$,
#   collinear legs of any lengths for $G^1$.
# * **Counterexample**: every "no" needs only one computed case, such as the Catmull–Rom
#   bulge on a square or the sheared centripetal curve.
# * **Tendency**: often true, not always. *A lower degree keeps the curve closer to its
#   polygon* (the CAD chapter says "in general") fails for a few of 100 random polygons
#   (measured below), so it is stated with its frequency, never as a property.

# %% slideshow={"slide_type": "skip"} tags=["check"]
x_mono = sl.Bezier([[0.0], [1.2], [0.5], [1.0]])(np.linspace(0, 1, 501))[:, 0]
check(np.all(np.diff(x_mono) > 0) and x_mono[0] == 0 and np.isclose(x_mono[-1], 1),
      "x = (0, 1.2, 0.5, 1): P₁ beyond the end, and still the segment from 0 to 1, once: "
      "'between the ends' is sufficient, not necessary")
collinear = [sl.Bezier(P[:4]), sl.Bezier(np.vstack([P[3], P[3] + 2 * (P[3] - P[2]), P[5:7]]))]
check(sl.continuity.junction(*collinear).G >= 1 and sl.continuity.junction(*collinear).C == 0,
      "collinear legs of lengths 1 : 2 at the joint: G1, not C1");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Where the lecture notes get this table wrong
#
# Four statements in the notes the course started from contradict the checks above:
#
# * "Both the cubic spline and Bezier curves have the first-order continuity and the B-spline
#   curve has a second-order continuity" (CAD chapter): the chapter's own spline imposes
#   curvature continuity at every point, so it is **$C^2$** (row *continuity*, Hermite column:
#   the natural spline);
# * "A nonperiodic B-spline curve passes through the first and last control points P0 and
#   Pn+1" (CAD chapter): it ends at **$P_n$**, the last point;
# * the number of times a line meets a B-spline curve "is equal to the time it intersects the
#   curve's control polygon" (CAD chapter): **at most** as often (next slides);
# * the Skidmore slides print the second row of the Bézier matrix as 3 6 3 0: it is
#   **3 −6 3 0** (derived next).

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(min(joints(sl.CubicSpline(P))) >= 2 and np.allclose(
      sl.CubicSpline(P)(np.arange(7.0)), P),
      "a cubic spline through the points with curvature continuity is C2, not only C1")
check(np.allclose(C["B-spline"](1.0), P[-1]) and len(P) - 1 == 6,
      "the clamped B-spline of P_0 … P_6 ends at P_6 = P_n");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Why: the blending functions, derived
#
# Every row comes from the blending functions. SymPy gives the cubic ones; the Bézier matrix's
# second row is $(3, -6, 3, 0)$: with a $+6$ (as one set of lecture slides prints it) the
# functions would not sum to one and the curve would not be affine invariant.

# %% slideshow={"slide_type": "fragment"}
T = sp.Matrix([[t**3, t**2, t, 1]])
bernstein = [sp.binomial(3, i) * t**i * (1 - t) ** (3 - i) for i in range(4)]
coeff = lambda r, i: sp.Poly(bernstein[i], t).coeff_monomial(t ** (3 - r))
M_B = sp.Matrix(4, 4, coeff)
M_B

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(M_B[1, :], sp.Matrix([[3, -6, 3, 0]]), "the Bézier matrix's second row is (3, −6, 3, 0)")
misprint = M_B.copy()
misprint[1, 1] = 6
check(sp.expand(sum(T * misprint)) != 1 and sp.expand(sum(T * M_B)) == 1,
      "with +6 the blending functions do not sum to 1; with −6 they do")
check_equal(sp.Matrix(sl.basis.BEZIER), M_B, "splinelab's Bézier matrix is the derived one")
hermite = T * sp.Matrix(sl.basis.HERMITE).applyfunc(sp.nsimplify)
check_equal(sp.expand(hermite[0] + hermite[1]), 1,
            "Hermite: the two point weights sum to 1, so points move as points")
power_weights = sum(T)
check(sp.expand(power_weights - 1) != 0, "power basis: t³ + t² + t + 1 ≠ 1, so a translation "
      "cannot be applied to every coefficient")
cr = T * sp.Matrix(sl.basis.CATMULL_ROM).applyfunc(sp.nsimplify)
check_equal(cr[0].subs(t, sp.Rational(1, 2)), sp.Rational(-1, 16),
            "Catmull–Rom: a weight is −1/16 at t = 1/2, negative, so no convex hull")
n_cubic = T * sp.Matrix(sl.basis.BSPLINE).applyfunc(sp.nsimplify)
in_bernstein = M_B.inv() * sp.Matrix(sl.basis.BSPLINE).applyfunc(sp.nsimplify)
check(all(c >= 0 for c in in_bernstein) and sp.expand(sum(n_cubic)) == 1,
      "B-spline: in the Bernstein basis (M_B⁻¹·M_BS) every cubic weight has coefficients ≥ 0, "
      "so no weight is negative anywhere on [0, 1]; and they sum to 1 (hull, affine)");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Two properties measured: variation diminishing and lower degree
#
# A straight line crosses a B-spline (or Bézier) curve **at most** as often as it crosses the
# control polygon, a theorem (not equally often, as the CAD chapter says: a line can cut a
# corner of the polygon and miss the curve). And a lower degree *tends to* keep the curve
# closer to its polygon: a tendency, true for these seven points, false for a few polygons.

# %% slideshow={"slide_type": "skip"} tags=["check"]
def crossings(q, point, normal):
    assert np.linalg.norm(normal) > 0
    side = np.sign((q - point) @ normal)
    side = side[side != 0]
    return int(np.count_nonzero(side[1:] != side[:-1]))


lines = [(rng.uniform(0, 7, 2) * (1, 0.4), np.array([np.cos(a), np.sin(a)]))
         for a in rng.uniform(0, np.pi, 300)]
curve_samples = samples(C["B-spline"], 3000)
counts = np.array([(crossings(curve_samples, p0, nv), crossings(P, p0, nv)) for p0, nv in lines])
check(np.all(counts[:, 0] <= counts[:, 1]), "300 random lines: never more crossings of the curve "
      "than of the polygon")
check(np.any(counts[:, 0] < counts[:, 1]), f"and {np.sum(counts[:, 0] < counts[:, 1])} of them "
      "cross the curve strictly less often: the CAD chapter's 'equal' is wrong")
mean_gap = np.array([np.linalg.norm(sl.BSpline.clamped(P, d)(np.linspace(0, 1, 2000))[:, None]
                                     - P[None], axis=2).min(axis=0)[1:-1].mean()
                      for d in range(1, 7)])
check(mean_gap[0] < 1e-2 and np.all(np.diff(mean_gap) > 0), "for these 7 points a lower degree "
      "is closer to the inner control points: mean gap " + ", ".join(f"{g:.2f}" for g in mean_gap)
      + " for degree 1 … 6")


t_gap = np.linspace(0, 1, 800)
basis_of = {d: sl.basis.bspline_basis(sl.BSpline.clamped(P, d).knots, d, t_gap) for d in range(1, 7)}
check(all(np.allclose(basis_of[d] @ P, sl.BSpline.clamped(P, d)(t_gap), atol=1e-12)
          for d in range(1, 7)), "N(t)·P is the clamped B-spline of 7 points, degrees 1 … 6")


def gaps(q):
    """Mean distance of the inner control points to the clamped B-spline, degree 1 … 6."""
    return np.array([np.linalg.norm((basis_of[d] @ q)[:, None] - q[None], axis=2)
                     .min(axis=0)[1:-1].mean() for d in range(1, 7)])


polygons = np.random.default_rng(2121)
exceptions = sum(not np.all(np.diff(gaps(polygons.normal(size=(7, 2)))) > 0) for _ in range(100))
check(0 < exceptions < 50, f"a tendency, not a theorem: for {exceptions} of 100 random 7-point "
      "polygons the mean gap does not grow at every degree step")
pulled = sl.BSpline.clamped(np.insert(P, 3, P[3], axis=0), 3)
check(np.linalg.norm(pulled(np.linspace(0, 1, 2000)) - P[3], axis=1).min()
      < np.linalg.norm(samples(C["B-spline"], 2000) - P[3], axis=1).min(),
      "for these points, doubling P₃ pulls the curve towards it");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Same points, three families
#
# Drag the points: the B-spline (blue, changed spans in orange, and in grey where it was before
# the drag), the single Bézier curve of all seven points (dashed) and the Catmull–Rom spline
# through the inner points (dotted). Watch which curves move everywhere and which only nearby.

# %% slideshow={"slide_type": "skip"}
from splinelab.plot import set_line_data
from splinelab.widgets import LocalControlExplorer


class FamiliesExplorer(LocalControlExplorer):
    """The B-spline local-control explorer with the Bézier and Catmull–Rom curves of the same
    points drawn on top."""

    def __init__(self, points):
        super().__init__(points, knots="clamped", figsize=(6.5, 3.2),
                         title="same points: B-spline, Bézier, Catmull–Rom")

    def recompute(self):
        super().recompute()
        if not hasattr(self, "others"):
            self.others = {"Bézier": self.ax.plot([], [], "--", color="C4", lw=1.5)[0],
                           "Catmull–Rom": self.ax.plot([], [], ":", color="C2", lw=2)[0]}
            for line, label in [(self.curve_line, "B-spline"),
                                (self.changed_line, "changed spans"),
                                (self.ghost_line, "B-spline before the drag"),
                                (self.polygon_line, "control polygon"),
                                (self.others["Bézier"], "Bézier"),
                                (self.others["Catmull–Rom"], "Catmull–Rom")]:
                line.set_label(label)
            self.ax.legend(fontsize="x-small", loc="lower center", ncols=3)   # below the curves
        pts = self.values("points")
        self.bezier, self.catmull_rom = sl.Bezier(pts), sl.CatmullRom(pts)
        set_line_data(self.others["Bézier"], self.bezier(np.linspace(0, 1, 300)))
        set_line_data(self.others["Catmull–Rom"],
                      self.catmull_rom(np.linspace(0, len(pts) - 3, 300)))

# %% slideshow={"slide_type": "-"}
families = FamiliesExplorer(P)
families

# %% slideshow={"slide_type": "skip"} tags=["check"]
f = families
with f.restoring():
    f.drag("points", 3, P[3] + (0.0, 1.0))
    q = f.values("points")
    check(np.allclose(f.others["Bézier"].get_xydata(), sl.Bezier(q)(np.linspace(0, 1, 300))),
          "after a drag the dashed curve is the Bézier curve of the moved points")
    check(np.allclose(f.catmull_rom(np.arange(5.0)), q[1:-1]), "the dotted curve still passes "
          "through the inner points")
    check([t.get_text() for t in f.ax.get_legend().get_texts()]
          == ["control polygon", "B-spline before the drag", "B-spline", "changed spans", "Bézier",
              "Catmull–Rom"] and len(f.ghost_line.get_xydata()) > 0,
          "after the drag the grey curve (the B-spline before it) is drawn, and the legend names "
          "all 6 curves")
    check(f.changed_segments == f.support_segments(3) == [0, 1, 2, 3]
          and "P3 is in segments 0, 1, 2, 3" in f.readout_text,
          "moving P₃ changed the 4 spans it belongs to (all 4 of this short curve), as the readout "
          "lists")
    f.drag("points", 3, P[3])
    f.drag("points", 0, P[0] + (0.0, 1.0))
    check(f.changed_segments == f.support_segments(0) == [0] and "P0 is in segment 0" in f.readout_text,
          "moving P₀ changed span 0 only, of 4: local control")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. Which families keep the curve inside the convex hull of its points, and why those?
# 2. You need a curve through 50 measured points, $C^2$, that a perspective camera maps
#    exactly. Which family, and which construction?
# 3. Why does moving one Bézier point move the whole curve, but one B-spline point only
#    $p + 1$ spans?
#
# <details><summary>Answers</summary>
#
# 1. Bézier, B-spline and NURBS with positive weights: their weights are nonnegative and sum to
#    one, so every curve point is a convex combination of control points.
# 2. A NURBS curve (weights 1 to start): interpolate with a cubic B-spline (lesson 20's
#    averaging knots give $C^2$), then treat it as NURBS, whose projective images are exact.
# 3. Every Bernstein polynomial is positive on the whole open interval; a B-spline basis
#    function is zero outside $p + 1$ spans (local support).
#
# </details>

# %% slideshow={"slide_type": "skip"} tags=["check"] jupyter={"outputs_hidden": true}
check(np.all(sl.basis.bernstein(6, np.linspace(0.01, 0.99, 50)) > 0),
      "answer 3: every Bernstein polynomial of degree 6 is positive inside (0, 1)")
N = sl.basis.bspline_basis(C["B-spline"].knots, 3, np.linspace(0, 1, 401))
check(all(np.count_nonzero(np.diff(np.r_[0, N[:, i] > 0, 0])) == 2 for i in range(7)),
      "answer 3: each B-spline basis function is nonzero on one stretch only");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Practice, and a page for instructors
#
# Exercises that use these properties: `knot_vectors` (lesson 11), `catmull_rom_bezier`
# (lesson 12), `nurbs_circle` (lesson 13) and `curve_fitting` (lesson 20).
#
# **Instructors** who hand out the original lecture notes alongside the course: every place
# where those notes are wrong, what is right, and which lesson derives it, is listed in one
# table in `lessons/ERRATA.md` (37 entries, with the notes as references).
