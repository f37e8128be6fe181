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
# # Exercise: the NURBS circle
#
# Lesson 13 shows that a circle is exactly a rational quadratic B-spline. Here you find the
# weight yourself, assemble the nine-point circle, and evaluate rational curves through
# homogeneous coordinates.
#
# A NURBS curve is $C(t) = \dfrac{\sum_i N_{i,p}(t)\,w_i P_i}{\sum_i N_{i,p}(t)\,w_i}$: the
# polynomial B-spline of the lifted points $(w_i P_i, w_i)$, divided by its last coordinate.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. You may use `scipy.interpolate.BSpline` for polynomial
# B-splines, but not a NURBS library. Run *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np
import sympy as sp

t = sp.Symbol("t", real=True)

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup_scipy", "schema_version": 3}
from scipy.interpolate import BSpline  # polynomial B-splines (its own cell: a slow import)


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: the weight of a quarter circle (1 point)
#
# The rational quadratic Bézier arc with control points $(1,0), (1,1), (0,1)$ and weights
# $1, w, 1$ has $x(t) = \dfrac{(1-t)^2 + 2t(1-t)w}{(1-t)^2 + 2t(1-t)w + t^2}$ and a similar $y(t)$.
# Write `quarter_weight()` returning the exact positive $w$ (a SymPy number) for which
# $x^2 + y^2 = 1$ for every $t$. Let SymPy find it.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "quarter_weight", "schema_version": 3}
def quarter_weight():
    """The w > 0 that makes x(t)^2 + y(t)^2 - 1 vanish identically."""
    ### BEGIN SOLUTION
    w = sp.Symbol("w", positive=True)
    B = [(1 - t)**2, 2 * t * (1 - t), t**2]
    den = B[0] + w * B[1] + B[2]
    x = (B[0] + w * B[1]) / den
    y = (w * B[1] + B[2]) / den
    num = sp.numer(sp.together(x**2 + y**2 - 1))
    return sp.solve(sp.Poly(sp.expand(num), t).coeffs(), w, dict=True)[0][w]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_quarter_weight", "schema_version": 3, "points": 1}
_w = quarter_weight()
assert isinstance(_w, sp.Expr), "return a SymPy number, not a float"
### BEGIN HIDDEN TESTS
assert sp.simplify(_w - sp.sqrt(2) / 2) == 0 and not isinstance(_w, sp.Float)
_tt = sp.Symbol("tt")
_B = [(1 - _tt)**2, 2 * _tt * (1 - _tt), _tt**2]
_den = _B[0] + _w * _B[1] + _B[2]
assert sp.simplify(((_B[0] + _w * _B[1]) / _den)**2 + ((_w * _B[1] + _B[2]) / _den)**2) == 1
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: the nine-point circle (3 points)
#
# Four quarter arcs make a circle of radius `radius` about `center`: the control points run
# counter-clockwise around the square of side $2r$, starting at $(c_x + r, c_y)$, alternating
# points **on** the circle (weight 1) and **corners** of the square (weight $\tfrac{\sqrt2}{2}$),
# and ending where they started. Degree 2, the parameter on $[0, 1]$, with a double knot
# where two quarters meet.
#
# Write `circle_data(center, radius)` returning `(knots, points, weights)`: a 12-entry knot
# vector, a `(9, 2)` array of control points and 9 weights (numpy floats).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "circle_data", "schema_version": 3}
def circle_data(center, radius):
    """Knots, control points and weights of the exact NURBS circle."""
    ### BEGIN SOLUTION
    c = np.asarray(center, dtype=float)
    square = np.array([[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1],
                       [1, -1], [1, 0]], dtype=float)
    points = c + radius * square
    weights = np.ones(9)
    weights[1::2] = np.sqrt(2) / 2
    knots = np.array([0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1])
    return knots, points, weights
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_circle_data", "schema_version": 3, "points": 1}
_k, _P, _w = (np.asarray(x, dtype=float) for x in circle_data((0.0, 0.0), 1.0))
assert _k.shape == (12,) and _P.shape == (9, 2) and _w.shape == (9,)
assert np.allclose(_P[0], (1, 0)) and np.allclose(_P[0], _P[-1])
### BEGIN HIDDEN TESTS
assert np.all(np.diff(_k) >= 0) and _k[0] == 0 and _k[-1] == 1
_k2, _P2, _w2 = (np.asarray(x, dtype=float) for x in circle_data((2.0, -1.0), 3.0))
_r = np.linalg.norm(_P2 - (2, -1), axis=1)
assert np.allclose(_r[0::2], 3.0) and np.allclose(_r[1::2], 3.0 * np.sqrt(2))
assert np.allclose(_w2[0::2] / _w2[0], 1.0) and np.allclose(_w2[1::2] / _w2[0], np.sqrt(0.5))
_ang = np.unwrap(np.arctan2(_P2[:, 1] + 1, _P2[:, 0] - 2))
assert np.allclose(np.diff(_ang), np.pi / 4), "counter-clockwise, 45 degrees apart"
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_circle_exact", "schema_version": 3, "points": 2}
_k, _P, _w = (np.asarray(x, dtype=float) for x in circle_data((0.5, 0.25), 2.0))
_lift = BSpline(_k, np.column_stack([_P * _w[:, None], _w]), 2)
_ts = np.linspace(0, 1, 2001)
_h = _lift(_ts)
_C = _h[:, :2] / _h[:, 2:]
assert np.all(np.isfinite(_C))
### BEGIN HIDDEN TESTS
# the independent check: every point is at distance 2 from the centre, to rounding
_err = np.max(np.abs(np.linalg.norm(_C - (0.5, 0.25), axis=1) - 2.0))
assert _err <= 1e-14 * 2.0 * 4, f"radius error {_err:.2e}"
# and the whole circle is covered: the angle sweeps 2 pi monotonically
_ang = np.unwrap(np.arctan2(_C[:, 1] - 0.25, _C[:, 0] - 0.5))
assert np.all(np.diff(_ang) > 0) and np.isclose(_ang[-1] - _ang[0], 2 * np.pi)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: evaluate any NURBS curve (2 points)
#
# Write `nurbs_eval(knots, points, weights, degree, ts)` returning the points $C(t)$ for a 1-D
# array `ts`, shape `(len(ts), d)`, by lifting to homogeneous coordinates, evaluating the
# polynomial B-spline (scipy's `BSpline` is fine) and dividing.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "nurbs_eval", "schema_version": 3}
def nurbs_eval(knots, points, weights, degree, ts):
    """Project the B-spline of the lifted points (w P, w)."""
    ### BEGIN SOLUTION
    P = np.asarray(points, dtype=float)
    w = np.asarray(weights, dtype=float)
    h = BSpline(np.asarray(knots, float), np.column_stack([P * w[:, None], w]), degree)(ts)
    return h[:, :-1] / h[:, -1:]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_nurbs_eval", "schema_version": 3, "points": 2}
_q = np.asarray(nurbs_eval([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]],
                           [1, np.sqrt(0.5), 1], 2, np.array([0.0, 0.5, 1.0])))
assert _q.shape == (3, 2) and np.allclose(_q[0], (1, 0)) and np.allclose(_q[2], (0, 1))
### BEGIN HIDDEN TESTS
assert np.allclose(np.linalg.norm(_q, axis=1), 1.0)
# independent: direct rational Bernstein sums for a random cubic arc in 3-D
from math import comb as _comb
_rng = np.random.default_rng(4)
_P = _rng.normal(size=(4, 3)); _w = _rng.uniform(0.3, 3.0, 4)
_ts = np.linspace(0, 1, 17)
_Bs = np.array([[_comb(3, j) * s**j * (1 - s)**(3 - j) for j in range(4)] for s in _ts])
_want = (_Bs * _w) @ _P / (_Bs @ _w)[:, None]
_got = np.asarray(nurbs_eval([0, 0, 0, 0, 1, 1, 1, 1], _P, _w, 3, _ts))
assert np.allclose(_got, _want, atol=1e-12)
# scaling every weight changes nothing
assert np.allclose(nurbs_eval([0, 0, 0, 0, 1, 1, 1, 1], _P, 5 * _w, 3, _ts), _want, atol=1e-12)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * What does your circle look like with all weights 1? How far is it from a circle?
# * Why must the interior knots be double? (Hint: what would a single knot make the curve
#   share between neighbouring quarters?)
