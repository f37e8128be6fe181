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

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "intro", "schema_version": 3}
# # Exercise: Catmull–Rom to Bézier
#
# Lesson 12 derives the cardinal spline matrix. Here you derive it yourself with SymPy and
# convert Catmull–Rom points to Bézier control points: the notes' "derive this matrix"
# exercise.
#
# The segment from $P_i$ to $P_{i+1}$ is the cubic $Q(t) = T\,M\,G$, $T = [t^3, t^2, t, 1]$,
# $G = [P_{i-1}, P_i, P_{i+1}, P_{i+2}]$, with $Q(0) = P_i$, $Q(1) = P_{i+1}$,
# $Q'(0) = \tau (P_{i+1} - P_{i-1})$ and $Q'(1) = \tau (P_{i+2} - P_i)$. The cubic Bézier matrix
# $M_B$ (with $Q = T\,M_B\,B$) is given below.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. Keep the matrices exact (SymPy). Run
# *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np
import sympy as sp

t, tau = sp.symbols("t tau")
T = sp.Matrix([[t**3, t**2, t, 1]])
M_B = sp.Matrix([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]])


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: the cardinal matrix (2 points)
#
# Write `cardinal_matrix(tension)` returning the exact $4 \times 4$ `sympy.Matrix` $M$ for the
# given tension (a number or a SymPy symbol). Derive it from the four conditions (solve for the
# coefficients, or build it as $M_H S$ from the Hermite matrix); do not type it in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "cardinal_matrix", "schema_version": 3}
def cardinal_matrix(tension):
    """M with Q(t) = T M [P_{i-1}, P_i, P_{i+1}, P_{i+2}] for tangents tension·(chord)."""
    ### BEGIN SOLUTION
    A = sp.Matrix.vstack(T.subs(t, 0), T.subs(t, 1), T.diff(t).subs(t, 0),
                         T.diff(t).subs(t, 1))
    S = sp.Matrix([[0, 1, 0, 0], [0, 0, 1, 0], [-tension, 0, tension, 0],
                   [0, -tension, 0, tension]])
    return (A.inv() * S).applyfunc(sp.expand)
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_cardinal_matrix", "schema_version": 3, "points": 2}
_t = sp.Symbol("t"); _T = sp.Matrix([[_t**3, _t**2, _t, 1]])
_M = cardinal_matrix(sp.Rational(1, 3))
assert isinstance(_M, sp.MatrixBase) and _M.shape == (4, 4)
### BEGIN HIDDEN TESTS
_G = sp.Matrix(sp.symbols("g0:4"))
for _v in (sp.Rational(1, 3), sp.Rational(1, 2), 2, sp.Symbol("s")):
    _Q = sp.expand((_T * cardinal_matrix(_v) * _G)[0])
    assert sp.expand(_Q.subs(_t, 0) - _G[1]) == 0
    assert sp.expand(_Q.subs(_t, 1) - _G[2]) == 0
    assert sp.expand(_Q.diff(_t).subs(_t, 0) - _v * (_G[2] - _G[0])) == 0
    assert sp.expand(_Q.diff(_t).subs(_t, 1) - _v * (_G[3] - _G[1])) == 0
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: the conversion matrix (2 points)
#
# Write `cr_to_bezier(tension)` returning the exact matrix $C$ with $B = C\,G$: the Bézier control
# points of the same segment. (The same curve in two bases: $T M_B B = T M G$ for every $t$.)

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "cr_to_bezier", "schema_version": 3}
def cr_to_bezier(tension):
    """C = M_B^-1 M: Bezier points from Catmull-Rom points."""
    ### BEGIN SOLUTION
    return (M_B.inv() * cardinal_matrix(tension)).applyfunc(sp.expand)
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_cr_to_bezier", "schema_version": 3, "points": 2}
_C = cr_to_bezier(sp.Rational(1, 2))
assert isinstance(_C, sp.MatrixBase) and _C.shape == (4, 4)
assert _C[0, :] == sp.Matrix([[0, 1, 0, 0]]), "the first Bezier point is P_i"
### BEGIN HIDDEN TESTS
from math import comb as _comb
_t = sp.Symbol("t")
_G = sp.Matrix(sp.symbols("g0:4"))
for _v in (sp.Rational(1, 2), sp.Rational(1, 5), sp.Symbol("s")):
    _B = cr_to_bezier(_v) * _G
    _bez = sum(_comb(3, _j) * _t**_j * (1 - _t)**(3 - _j) * _B[_j] for _j in range(4))
    # independent: that Bezier curve interpolates and has the cardinal end tangents
    assert sp.expand(_bez.subs(_t, 0) - _G[1]) == 0 and sp.expand(_bez.subs(_t, 1) - _G[2]) == 0
    assert sp.expand(_bez.diff(_t).subs(_t, 0) - _v * (_G[2] - _G[0])) == 0
    assert sp.expand(_bez.diff(_t).subs(_t, 1) - _v * (_G[3] - _G[1])) == 0
assert 6 * cr_to_bezier(sp.Rational(1, 2)) == sp.Matrix(
    [[0, 6, 0, 0], [-1, 6, 1, 0], [0, 1, 6, -1], [0, 0, 6, 0]]), "the notes' matrix"
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: a whole spline, numerically (2 points)
#
# Write `bezier_points(points, tension=0.5)` for a numpy array `points` of shape `(n, d)`,
# returning the Bézier control points of all $n - 3$ segments as a float array of shape
# `(n - 3, 4, d)`. Use numpy (vectorize over the segments if you can).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "bezier_points", "schema_version": 3}
def bezier_points(points, tension=0.5):
    """B = [P_i, P_i + tau/3 (P_{i+1} - P_{i-1}), P_{i+1} - tau/3 (P_{i+2} - P_i), P_{i+1}]."""
    ### BEGIN SOLUTION
    p = np.asarray(points, dtype=float)
    p0, p1, p2, p3 = p[:-3], p[1:-2], p[2:-1], p[3:]
    return np.stack([p1, p1 + tension / 3 * (p2 - p0), p2 - tension / 3 * (p3 - p1), p2],
                    axis=1)
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_bezier_points", "schema_version": 3, "points": 2}
_P = np.array([[0, 0], [1, 2], [3, 3], [4, 0], [6, 1.0]])
_B = np.asarray(bezier_points(_P, 0.5))
assert _B.shape == (2, 4, 2)
assert np.allclose(_B[0, 0], _P[1]) and np.allclose(_B[0, 3], _P[2])
### BEGIN HIDDEN TESTS
# independent: evaluate each Bezier segment (de Casteljau) and compare with the Hermite cubic
# that has the cardinal tangents
def _casteljau(b, s):
    b = [np.asarray(x, float) for x in b]
    while len(b) > 1:
        b = [(1 - s) * x + s * y for x, y in zip(b, b[1:])]
    return b[0]

_rng = np.random.default_rng(5)
for _v in (0.5, 0.2, 1.0):
    _P = _rng.normal(size=(7, 3))
    _B = np.asarray(bezier_points(_P, _v), dtype=float)
    assert _B.shape == (4, 4, 3)
    for _i in range(4):
        _p1, _p2 = _P[_i + 1], _P[_i + 2]
        _r1, _r2 = _v * (_P[_i + 2] - _P[_i]), _v * (_P[_i + 3] - _P[_i + 1])
        for _s in (0.0, 0.3, 0.5, 0.8, 1.0):
            _h = ((2 * _s**3 - 3 * _s**2 + 1) * _p1 + (-2 * _s**3 + 3 * _s**2) * _p2
                  + (_s**3 - 2 * _s**2 + _s) * _r1 + (_s**3 - _s**2) * _r2)
            assert np.allclose(_casteljau(_B[_i], _s), _h, atol=1e-12)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task4", "schema_version": 3}
# ## Task 4: no convex hull (1 point)
#
# Write `outside_hull_example()` returning four 2-D points $P_0 \dots P_3$ (shape `(4, 2)`) for
# which the Catmull–Rom segment from $P_1$ to $P_2$ ($\tau = \tfrac12$) leaves the convex hull of
# the four points.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "outside_hull_example", "schema_version": 3}
def outside_hull_example():
    ### BEGIN SOLUTION
    return np.array([[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]])
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_outside_hull", "schema_version": 3, "points": 1}
_P = np.asarray(outside_hull_example(), dtype=float)
assert _P.shape == (4, 2)
### BEGIN HIDDEN TESTS
from scipy.spatial import Delaunay as _Delaunay

_s = np.linspace(0, 1, 201)
_r1, _r2 = 0.5 * (_P[2] - _P[0]), 0.5 * (_P[3] - _P[1])
_Q = (np.outer(2 * _s**3 - 3 * _s**2 + 1, _P[1]) + np.outer(-2 * _s**3 + 3 * _s**2, _P[2])
      + np.outer(_s**3 - 2 * _s**2 + _s, _r1) + np.outer(_s**3 - _s**2, _r2))
try:
    _inside = _Delaunay(_P).find_simplex(_Q, tol=1e-9) >= 0   # inside or on the hull
except Exception:                                       # degenerate: all points on one line
    _d = _P[np.argmax(np.linalg.norm(_P - _P[0], axis=1))] - _P[0]
    _d = _d / np.linalg.norm(_d) if np.linalg.norm(_d) > 0 else np.array([1.0, 0.0])
    _off = np.abs((_Q - _P[0]) @ np.array([-_d[1], _d[0]])) < 1e-9
    _proj, _ends = (_Q - _P[0]) @ _d, (_P - _P[0]) @ _d
    _inside = _off & (_proj >= _ends.min() - 1e-9) & (_proj <= _ends.max() + 1e-9)
assert not np.all(_inside), "the segment stays inside the convex hull of these points"
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * The notes' hint says "in this case $\tau$ is not 1/2". Which number in your $C$ is the one
#   they mean, and how does it relate to $\tau$?
# * Which of your Bézier points lie outside the convex hull in your Task 4 example?
