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
# # Exercise: join Bézier curves with $C^1$, $G^1$ and $C^2$
#
# Lesson 08 derives where the first control points of the next Bézier curve must go. Here you
# write the join builders yourself, for any degrees and any dimension.
#
# A Bézier curve of degree $n$ with points $p_0..p_n$ on $[0, 1]$ has
# $$P'(1) = n\,(p_n - p_{n-1}), \qquad P''(1) = n(n-1)\,(p_n - 2p_{n-1} + p_{n-2}),$$
# and the next curve (degree $m$, points $q_0..q_m$) has
# $Q'(0) = m\,(q_1 - q_0)$ and $Q''(0) = m(m-1)\,(q_2 - 2q_1 + q_0)$.
# Convention: $G^1$ with ratio $k$ means $P'(1) = k\,Q'(0)$, $k > 0$.
#
# (The notes print the cubic $C^1$ condition as "$p_3 - p_2 = q_1 - q_3$": a typo for
# $q_1 - q_0$.)
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. Return **new** arrays: never modify the arguments. Run
# *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np

import splinelab as sl


def end_derivatives(points, at, order):
    """[Q(at), Q'(at), ..., Q^(order)(at)] of the Bézier curve with these control points."""
    c = sl.Bezier(points)
    return [np.asarray(c.derivative(j)(at), dtype=float) for j in range(order + 1)]


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: $C^1$ (3 points)
#
# Write `c1_join(p, q)`: `p` has shape `(n + 1, d)`, `q` shape `(m + 1, d)` (with $m \ge 1$).
# Return a copy of `q` with $q_0$ and $q_1$ moved so that the joint $P(1) \to Q(0)$ is $C^1$;
# every other point of `q` stays.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "c1_join", "schema_version": 3}
def c1_join(p, q):
    """q0 = p_n, q1 = q0 + (n/m)(p_n - p_{n-1}); the rest of q unchanged (a copy)."""
    ### BEGIN SOLUTION
    p = np.asarray(p, dtype=float)
    out = np.array(q, dtype=float)
    n, m = len(p) - 1, len(out) - 1
    out[0] = p[-1]
    out[1] = out[0] + n / m * (p[-1] - p[-2])
    return out
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_c1_cubic", "schema_version": 3, "points": 1}
_p = np.array([(0, 0), (1, 2), (3, 2), (4, 0)], float)
_q = np.array([(5, 0), (6, 1), (7, 3), (9, 0)], float)
_r = c1_join(_p, _q)
assert np.allclose(_r[0], _p[3]), "q0 = p3"
### BEGIN HIDDEN TESTS
assert np.allclose(_r[1], 2 * _p[3] - _p[2]), "q1 = 2 p3 - p2"
assert np.allclose(_r[2:], _q[2:]), "q2, q3 stay"
_q0 = _q.copy()
c1_join(_p, _q)
assert np.array_equal(_q, _q0), "do not modify q"
_da, _db = end_derivatives(_p, 1.0, 1), end_derivatives(_r, 0.0, 1)
assert np.allclose(_da, _db)
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_c1_degrees", "schema_version": 3, "points": 2}
_p = np.array([(0, 0, 0), (1, 1, 0), (2, 0, 1)], float)          # quadratic, 3D
_q = np.array([(3, 0, 0), (4, 1, 1), (5, 2, 0), (6, 0, 0), (7, 1, 2)], float)   # quartic
_r = c1_join(_p, _q)
assert _r.shape == _q.shape
### BEGIN HIDDEN TESTS
assert np.allclose(end_derivatives(_p, 1.0, 1), end_derivatives(_r, 0.0, 1))
assert np.allclose(_r[2:], _q[2:])
_p = np.array([(0, 0), (1, 3), (2, 3), (3, 1), (4, 0)], float)   # quartic then a line
_q = np.array([(9, 9), (8, 8)], float)
assert np.allclose(end_derivatives(_p, 1.0, 1), end_derivatives(c1_join(_p, _q), 0.0, 1))
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: $G^1$ with ratio $k$ (2 points)
#
# Write `g1_join(p, q, k)`: like `c1_join` but with $P'(1) = k\,Q'(0)$. Raise `ValueError` if
# $k \le 0$ (no $G^1$ join exists then).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "g1_join", "schema_version": 3}
def g1_join(p, q, k):
    """q0 = p_n, q1 = q0 + (n/m)(p_n - p_{n-1})/k, k > 0."""
    ### BEGIN SOLUTION
    if not k > 0:
        raise ValueError(f"k must be positive, got {k}")
    p = np.asarray(p, dtype=float)
    out = np.array(q, dtype=float)
    n, m = len(p) - 1, len(out) - 1
    out[0] = p[-1]
    out[1] = out[0] + n / m * (p[-1] - p[-2]) / k
    return out
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_g1", "schema_version": 3, "points": 2}
_p = np.array([(0, 0), (1, 2), (3, 2), (4, 0)], float)
_q = np.array([(5, 0), (6, 1), (7, 3), (9, 0)], float)
_r = g1_join(_p, _q, 2.0)
assert np.allclose(_r[0], _p[3]) and np.allclose(_r[2:], _q[2:])
### BEGIN HIDDEN TESTS
for _k in (0.25, 2.0, 3.0):
    _r = g1_join(_p, _q, _k)
    _da, _db = end_derivatives(_p, 1.0, 1), end_derivatives(_r, 0.0, 1)
    assert np.allclose(_da[1], _k * _db[1]), f"P'(1) = k Q'(0) for k = {_k}"
_p3 = np.array([(0, 0, 0), (1, 1, 0), (2, 0, 1)], float)
_q3 = np.array([(3, 0, 0), (4, 1, 1), (5, 2, 0), (6, 0, 0), (7, 1, 2)], float)
_r = g1_join(_p3, _q3, 0.5)
assert np.allclose(end_derivatives(_p3, 1.0, 1)[1], 0.5 * end_derivatives(_r, 0.0, 1)[1])
for _bad in (0.0, -1.0):
    try:
        g1_join(_p, _q, _bad)
    except ValueError:
        pass
    else:
        raise AssertionError(f"k = {_bad} must raise ValueError")
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: $C^2$ (2 points)
#
# Write `c2_join(p, q)` for $n, m \ge 2$: a copy of `q` with $q_0, q_1, q_2$ moved so that the
# values, first and second derivatives agree at the joint. (You may call `c1_join`.)

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "c2_join", "schema_version": 3}
def c2_join(p, q):
    """C1 join, then q2 = 2 q1 - q0 + n(n-1)/(m(m-1)) (p_n - 2 p_{n-1} + p_{n-2})."""
    ### BEGIN SOLUTION
    p = np.asarray(p, dtype=float)
    out = c1_join(p, q)
    n, m = len(p) - 1, len(out) - 1
    second = p[-1] - 2 * p[-2] + p[-3]
    out[2] = 2 * out[1] - out[0] + n * (n - 1) / (m * (m - 1)) * second
    return out
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_c2", "schema_version": 3, "points": 2}
_p = np.array([(0, 0), (1, 2), (3, 2), (4, 0)], float)
_q = np.array([(5, 0), (6, 1), (7, 3), (9, 0)], float)
_r = c2_join(_p, _q)
assert np.allclose(_r[3], _q[3]), "q3 stays"
### BEGIN HIDDEN TESTS
assert np.allclose(_r[2], _p[1] - 4 * _p[2] + 4 * _p[3]), "cubics: q2 = p1 - 4 p2 + 4 p3"
assert np.allclose(end_derivatives(_p, 1.0, 2), end_derivatives(_r, 0.0, 2))
_q0 = _q.copy()
c2_join(_p, _q)
assert np.array_equal(_q, _q0), "do not modify q"
_p3 = np.array([(0, 0, 0), (1, 1, 0), (2, 0, 1)], float)
_q3 = np.array([(3, 0, 0), (4, 1, 1), (5, 2, 0), (6, 0, 0), (7, 1, 2)], float)
_r = c2_join(_p3, _q3)
assert np.allclose(end_derivatives(_p3, 1.0, 2), end_derivatives(_r, 0.0, 2))
assert np.allclose(_r[3:], _q3[3:])
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * For two cubics, why are $p_2$, $p_3 = q_0$ and $q_1$ collinear at a $G^1$ joint?
# * Compare your builders with `splinelab.continuity.join_c1`, `join_g1` and `join_c2`.
