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
# # Exercise: the ratio of a $G^1$ join
#
# Lessons 08 and 09: at a $G^1$ joint the tangents satisfy $a'(\text{end}) = k\,b'(\text{start})$
# with $k > 0$. The same shape becomes $C^1$ if $b$ is run $k$ times as fast,
# $\tilde b(u) = b(t_0 + k\,u)$, because then $\tilde b'(0) = k\,b'(t_0) = a'(\text{end})$. Here you
# find $k$ and convert it to the Hermite slides' convention $[P_4, P_7, k_S R_4, R_7]$, where
# $b'(0) = k_S\,a'(1)$.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. Run *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np

import splinelab as sl


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: the ratio of two vectors (2 points)
#
# Write `tangent_ratio(u, v, tol=1e-9)`: the number $k$ with $u = k\,v$ (any sign), or `None` if
# there is none: $u$ or $v$ is (numerically) zero, or they are not parallel. Treat $u$ and $k v$
# as equal when $|u - k v| \le \text{tol}\cdot\max(1, |u|, |v|)$.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "tangent_ratio", "schema_version": 3}
def tangent_ratio(u, v, tol=1e-9):
    """k with u = k v, or None (zero vector or not parallel)."""
    ### BEGIN SOLUTION
    u, v = np.asarray(u, dtype=float), np.asarray(v, dtype=float)
    scale = max(1.0, np.linalg.norm(u), np.linalg.norm(v))
    if np.linalg.norm(u) <= tol * scale or np.linalg.norm(v) <= tol * scale:
        return None
    k = float(np.dot(u, v) / np.dot(v, v))
    return k if np.linalg.norm(u - k * v) <= tol * scale else None
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_tangent_ratio", "schema_version": 3, "points": 2}
assert np.isclose(tangent_ratio((4, 2), (2, 1)), 2.0), "lesson 08: n'(1) = 2 r'(0)"
assert tangent_ratio((1, 0), (0, 1)) is None, "not parallel"
### BEGIN HIDDEN TESTS
assert np.isclose(tangent_ratio((-3, 6), (1, -2)), -3.0)
assert tangent_ratio((0, 0), (1, 1)) is None and tangent_ratio((1, 1), (0, 0)) is None
assert np.isclose(tangent_ratio((1, 2, 3), (2, 4, 6)), 0.5)
assert tangent_ratio((1, 2, 3), (2, 4, 6.1)) is None
assert np.isclose(tangent_ratio((0.1 + 0.2, 0.6), (0.1, 0.2)), 3.0)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: is it $G^1$? (1 point)
#
# Write `is_g1(u, v)`: `True` exactly when $u = k\,v$ with $k > 0$ (both nonzero).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "is_g1", "schema_version": 3}
def is_g1(u, v):
    """Same unit tangent: u = k v with k > 0."""
    ### BEGIN SOLUTION
    k = tangent_ratio(u, v)
    return k is not None and k > 0
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_is_g1", "schema_version": 3, "points": 1}
assert is_g1((4, 2), (2, 1)) is True
### BEGIN HIDDEN TESTS
assert is_g1((-4, -2), (2, 1)) is False, "a cusp is not G1"
assert is_g1((1, 0), (0, 1)) is False and is_g1((0, 0), (1, 0)) is False
assert is_g1((1, 1, 1), (3, 3, 3)) is True
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: the re-timing that makes it $C^1$ (2 points)
#
# Write `retiming_factor(a, b)` for two splinelab curves that meet with $G^1$: return $c > 0$
# such that $\tilde b(u) = b(t_0 + c\,u)$ joins $a$ with $C^1$ ($t_0$ = `b.domain[0]`). Raise
# `ValueError` if the curves do not meet or the joint is not $G^1$. Use `curve(t)` and
# `curve.derivative()(t)` at `a.domain[1]` and `b.domain[0]`.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "retiming_factor", "schema_version": 3}
def retiming_factor(a, b):
    """c with c·b'(start) = a'(end), c > 0."""
    ### BEGIN SOLUTION
    ta, tb = a.domain[1], b.domain[0]
    pa, pb = np.asarray(a(ta)), np.asarray(b(tb))
    if np.linalg.norm(pa - pb) > 1e-9 * max(1.0, np.linalg.norm(pa)):
        raise ValueError("the curves do not meet")
    k = tangent_ratio(a.derivative()(ta), b.derivative()(tb))
    if k is None or k <= 0:
        raise ValueError("the joint is not G1")
    return k
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_retiming_factor", "schema_version": 3, "points": 2}
_n = sl.PowerCurve([[1, 1], [2, 0], [-2, 0]])     # n(t) = (t² + 2t - 2, t²)
_r = sl.PowerCurve([[1, 0], [2, 1], [1, 1]])      # r(t) = (t² + 2t + 1, t + 1)
assert np.isclose(retiming_factor(_n, _r), 2.0)
### BEGIN HIDDEN TESTS
_a = sl.Hermite((0, 0), (3, 1), (3, 3), (3, -1))
for _c in (0.5, 1.0, 4.0):
    _b = sl.Hermite((3, 1), (6, 0), np.array([3, -1]) / _c, (2, 2))
    _got = retiming_factor(_a, _b)
    assert np.isclose(_got, _c)
    assert np.allclose(_got * _b.derivative()(0.0), _a.derivative()(1.0)), "C1 after re-timing"
for _bad in (sl.Hermite((3, 1), (6, 0), (-3, 1), (2, 2)),      # cusp
             sl.Hermite((3, 1), (6, 0), (1, 3), (2, 2)),       # corner
             sl.Hermite((3, 2), (6, 0), (3, -1), (2, 2))):     # no contact
    try:
        retiming_factor(_a, _bad)
    except ValueError:
        pass
    else:
        raise AssertionError("not G1: must raise ValueError")
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task4", "schema_version": 3}
# ## Task 4: the Hermite slides' $k_S$ (1 point)
#
# The Skidmore slides continue a Hermite segment $[P_1, P_4, R_1, R_4]$ with
# $[P_4, P_7, k_S R_4, R_7]$. Write `skidmore_k(a, b)`: the $k_S$ of a $G^1$ joint between curves
# `a` and `b` (raise `ValueError` if it is not $G^1$).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "skidmore_k", "schema_version": 3}
def skidmore_k(a, b):
    """k_S with b'(start) = k_S a'(end): the reciprocal of our ratio."""
    ### BEGIN SOLUTION
    return 1.0 / retiming_factor(a, b)
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_skidmore_k", "schema_version": 3, "points": 1}
_a = sl.Hermite((0, 0), (3, 1), (3, 3), (3, -1))
_b = sl.Hermite((3, 1), (6, 0), 2 * np.array([3.0, -1.0]), (2, 2))    # k_S = 2
assert np.isclose(skidmore_k(_a, _b), 2.0)
### BEGIN HIDDEN TESTS
for _ks in (0.25, 3.0):
    _b = sl.Hermite((3, 1), (6, 0), _ks * np.array([3.0, -1.0]), (2, 2))
    assert np.isclose(skidmore_k(_a, _b), _ks)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * Why does re-timing change $C^1$ but not $G^1$?
# * Check with `splinelab.continuity.junction(a, b).ratio` that your `retiming_factor` is the
#   library's ratio $k$.
