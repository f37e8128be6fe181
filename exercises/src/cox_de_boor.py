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
# # Exercise: Cox–de Boor basis values
#
# Lesson 10 builds B-spline basis functions with the Cox–de Boor recursion. Here you implement
# it yourself, for one parameter value at a time, in plain Python.
#
# A knot vector is a nondecreasing list `knots` $= [u_0, u_1, \dots, u_m]$. The basis functions
# of degree $p$ are
#
# $$N_{i,0}(t) = \begin{cases}1 & u_i \le t < u_{i+1}\\ 0 & \text{otherwise}\end{cases},\qquad
# N_{i,p}(t) = \frac{t - u_i}{u_{i+p} - u_i}\,N_{i,p-1}(t)
#   + \frac{u_{i+p+1} - t}{u_{i+p+1} - u_{i+1}}\,N_{i+1,p-1}(t),$$
#
# where a term whose denominator is zero is dropped ($0/0 := 0$).
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. Do not use a B-spline library in your answers (the
# tests use scipy to check you). Run *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: degree 0 (1 point)
#
# Write `box(knots, i, t)` returning $N_{i,0}(t)$ as a float: 1.0 on the half-open span
# $[u_i, u_{i+1})$, else 0.0 (so an empty span, $u_i = u_{i+1}$, gives 0 everywhere).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "box", "schema_version": 3}
def box(knots, i, t):
    """N_{i,0}(t): 1 on [u_i, u_{i+1}), 0 elsewhere."""
    ### BEGIN SOLUTION
    return 1.0 if knots[i] <= t < knots[i + 1] else 0.0
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_box", "schema_version": 3, "points": 1}
assert box([0, 1, 2, 3], 1, 1.5) == 1.0
assert box([0, 1, 2, 3], 0, 1.5) == 0.0
### BEGIN HIDDEN TESTS
assert box([0, 1, 2, 3], 1, 1.0) == 1.0, "the left end belongs to the span"
assert box([0, 1, 2, 3], 1, 2.0) == 0.0, "the right end does not"
assert box([0, 1, 1, 2], 1, 1.0) == 0.0, "an empty span is zero everywhere"
assert box([0, 1, 1, 2], 2, 1.0) == 1.0
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: the recursion (4 points)
#
# Write `basis(knots, i, p, t)` returning $N_{i,p}(t)$ as a float, using `box` for degree 0 and
# the recursion above (with $0/0 := 0$) for higher degrees.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "basis", "schema_version": 3}
def basis(knots, i, p, t):
    """N_{i,p}(t) by the Cox–de Boor recursion, 0/0 := 0."""
    ### BEGIN SOLUTION
    if p == 0:
        return box(knots, i, t)
    out = 0.0
    d1 = knots[i + p] - knots[i]
    if d1 != 0:
        out += (t - knots[i]) / d1 * basis(knots, i, p - 1, t)
    d2 = knots[i + p + 1] - knots[i + 1]
    if d2 != 0:
        out += (knots[i + p + 1] - t) / d2 * basis(knots, i + 1, p - 1, t)
    return out
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_basis_uniform", "schema_version": 3, "points": 2}
import scipy.interpolate as _si

def _ref(knots, i, p, t):
    """scipy's B-spline on the p + 2 knots of N_{i,p}, 0 outside [u_i, u_{i+p+1})."""
    if not knots[i] <= t < knots[i + p + 1]:
        return 0.0
    _b = _si.BSpline.basis_element(knots[i:i + p + 2], extrapolate=False)(t)
    return 0.0 if np.isnan(_b) else float(_b)

assert abs(basis([0, 1, 2, 3], 0, 1, 0.5) - 0.5) < 1e-12, "the hat function at 0.5"
assert abs(basis([0, 1, 2, 3, 4, 5, 6], 1, 2, 2.5) - 0.75) < 1e-12
### BEGIN HIDDEN TESTS
_kv = [0, 1, 2, 3, 4, 5, 6, 7, 8]
for _p in range(0, 4):
    for _i in range(len(_kv) - _p - 1):
        for _t in (0.3, 1.0, 2.0, 2.7, 4.5, 5.0):     # also at knots
            assert abs(basis(_kv, _i, _p, _t) - _ref(_kv, _i, _p, _t)) < 1e-12, (_i, _p, _t)
_kv = [0.0, 0.5, 2.0, 2.5, 4.0, 7.0]                   # nonuniform, distinct
for _i in range(3):
    for _t in (0.2, 1.1, 2.2, 3.3, 5.0):
        assert abs(basis(_kv, _i, 2, _t) - _ref(_kv, _i, 2, _t)) < 1e-12
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_basis_repeated", "schema_version": 3, "points": 2}
from math import comb as _comb

assert abs(basis([0, 0, 1, 1], 0, 1, 0.25) - 0.75) < 1e-12, "repeated knots: 0/0 := 0"
### BEGIN HIDDEN TESTS
for _n in (2, 3, 4):                                   # no interior knots: Bernstein
    _kv = [0] * (_n + 1) + [1] * (_n + 1)
    for _i in range(_n + 1):
        for _t in (0.1, 0.45, 0.9):
            _b = _comb(_n, _i) * _t**_i * (1 - _t) ** (_n - _i)
            assert abs(basis(_kv, _i, _n, _t) - _b) < 1e-12, (_n, _i, _t)
_kv = [0, 1, 2, 2, 3, 4, 4, 4, 5]                       # double and triple knots
for _p in (1, 2, 3):
    for _i in range(len(_kv) - _p - 1):
        for _t in (0.5, 1.5, 2.5, 3.25, 4.5):
            assert abs(basis(_kv, _i, _p, _t) - _ref(_kv, _i, _p, _t)) < 1e-12, (_i, _p, _t)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: all basis functions at once (1 point)
#
# Write `all_basis(knots, p, t)` returning a numpy array of the $n = $ `len(knots) - p - 1`
# values $N_{0,p}(t), \dots, N_{n-1,p}(t)$. On the domain $[u_p, u_n)$ they must sum to one
# (partition of unity); check that yourself.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "all_basis", "schema_version": 3}
def all_basis(knots, p, t):
    """[N_{0,p}(t), ..., N_{n-1,p}(t)] with n = len(knots) - p - 1."""
    ### BEGIN SOLUTION
    return np.array([basis(knots, i, p, t) for i in range(len(knots) - p - 1)])
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_all_basis", "schema_version": 3, "points": 1}
_N = all_basis([0, 1, 2, 3, 4, 5, 6], 2, 2.5)
assert len(_N) == 4, "len(knots) - p - 1 functions"
### BEGIN HIDDEN TESTS
import scipy.interpolate as _si
_rng = np.random.default_rng(3)
for _kv, _p in [([0, 0, 0, 1, 2, 2, 3, 4, 4, 4], 2), ([0, 0.5, 1, 3, 3.5, 4, 6, 7], 3)]:
    _n = len(_kv) - _p - 1
    _ts = _rng.uniform(_kv[_p], _kv[_n], 20)
    _want = _si.BSpline.design_matrix(_ts, np.array(_kv, float), _p).toarray()
    for _t, _row in zip(_ts, _want):
        _got = np.asarray(all_basis(_kv, _p, float(_t)), dtype=float)
        assert _got.shape == (_n,) and np.allclose(_got, _row, atol=1e-12)
        assert abs(_got.sum() - 1) < 1e-12 and np.all(_got >= 0)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task4", "schema_version": 3}
# ## Task 4: local support (1 point)
#
# Write `support(knots, i, p)` returning the pair `(a, b)` with $N_{i,p} = 0$ outside $[a, b)$
# and $N_{i,p}$ not identically zero on any shorter interval that starts at $a$ or ends at $b$
# (the smallest such pair when the knots are distinct).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "support", "schema_version": 3}
def support(knots, i, p):
    """N_{i,p} vanishes outside [u_i, u_{i+p+1})."""
    ### BEGIN SOLUTION
    return knots[i], knots[i + p + 1]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_support", "schema_version": 3, "points": 1}
assert tuple(support([0, 1, 2, 3, 4, 5], 0, 1)) == (0, 2)
### BEGIN HIDDEN TESTS
_kv = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
for _p in range(4):
    for _i in range(len(_kv) - _p - 1):
        assert tuple(support(_kv, _i, _p)) == (_i, _i + _p + 1)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * Fill in the triangle of values for knots $0,1,2,3,4,5$, degree 2, at $t = 2.5$ by hand and
#   compare with `all_basis`.
# * Which of your tests would fail if the degree-0 box were closed, $[u_i, u_{i+1}]$?
# * Where on $[u_0, u_m]$ do the functions *not* sum to one, and why?
