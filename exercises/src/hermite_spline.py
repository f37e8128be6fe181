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
# # Exercise: Hermite segments and the interpolating cubic spline
#
# Lesson 03 joins Hermite segments into a spline through given points. Here you implement it with
# numpy: first one Hermite segment, evaluated at many parameters at once, then the tangents that
# make the spline through $n$ points twice continuously differentiable.
#
# A segment is $Q(t) = T\,M\,G$ with $T = [t^3, t^2, t, 1]$, the geometry rows
# $G = [P_0;\ P_1;\ V_0;\ V_1]$ (end points, then end tangents) and the Hermite basis matrix $M$
# from the previous exercise, given below.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. Every cell must finish within 20 seconds: a cell that
# runs too long is stopped and earns nothing. Run *Kernel → Restart and run all* before you hand
# in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import tracemalloc

import numpy as np

HERMITE = np.array([[2.0, -2.0, 1.0, 1.0],
                    [-3.0, 3.0, -2.0, -1.0],
                    [0.0, 0.0, 1.0, 0.0],
                    [1.0, 0.0, 0.0, 0.0]])


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: evaluate one segment (4 points)
#
# Write `hermite_segment(p0, p1, v0, v1, t)`. The four geometry arguments are points/vectors of
# the same dimension `d` (array-like of shape `(d,)`); `t` is a 1-D array of `m` parameters. Return
# the points $Q(t_i)$ as a float array of shape `(m, d)`, one row per parameter, also when `m` or
# `d` is 1.
#
# Vectorize: build the `(m, 4)` matrix whose rows are $T(t_i)$ in one numpy expression and
# multiply; no Python loop over `t` (a test passes 200 000 parameters in an array that refuses
# to be iterated over).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "hermite_segment", "schema_version": 3}
def hermite_segment(p0, p1, v0, v1, t):
    """Q(t_i) = T(t_i) M G for every t_i, shape (m, d)."""
    ### BEGIN SOLUTION
    G = np.array([p0, p1, v0, v1], dtype=float)
    t = np.asarray(t, dtype=float)
    T = t[:, None] ** np.arange(3, -1, -1)
    return T @ HERMITE @ G
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_segment_endpoints", "schema_version": 3, "points": 1}
_Q = hermite_segment([0.0, 0.0], [4.0, 1.0], [1.0, 2.0], [1.0, -1.0], np.array([0.0, 1.0]))
assert np.allclose(_Q, [[0.0, 0.0], [4.0, 1.0]]), "Q(0) = P0 and Q(1) = P1"
### BEGIN HIDDEN TESTS
# independent facts: end points and end tangents are interpolated (central differences)
_rng = np.random.default_rng(7)
_p0, _p1, _v0, _v1 = _rng.normal(size=(4, 3))
_h = 1e-4
_Q = hermite_segment(_p0, _p1, _v0, _v1, np.array([0.0, 1.0, -_h, _h, 1 - _h, 1 + _h]))
assert np.allclose(_Q[:2], [_p0, _p1], atol=1e-12)
assert np.allclose((_Q[3] - _Q[2]) / (2 * _h), _v0, atol=1e-6)
assert np.allclose((_Q[5] - _Q[4]) / (2 * _h), _v1, atol=1e-6)
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_segment_cubic", "schema_version": 3, "points": 2}
# a straight line at constant speed is a Hermite segment with both tangents equal to the chord
_Q = hermite_segment([0.0, 0.0], [3.0, 0.0], [3.0, 0.0], [3.0, 0.0], np.array([0.5]))
assert np.allclose(_Q, [[1.5, 0.0]]), "the midpoint of a uniform line"
### BEGIN HIDDEN TESTS
# independent fact: Hermite interpolation reproduces every cubic p(t) = sum c_k t^k exactly
_rng = np.random.default_rng(11)
_c = _rng.normal(size=(4, 3))                      # c[k] multiplies t^k
_tt = _rng.uniform(-0.5, 1.5, 50)
_exact = sum(np.outer(_tt**k, _c[k]) for k in range(4))
_g = (_c[0], _c.sum(axis=0), _c[1], _c[1] + 2 * _c[2] + 3 * _c[3])
assert np.allclose(hermite_segment(*_g, _tt), _exact, atol=1e-12)
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_segment_vectorized", "schema_version": 3, "points": 1}
_Q = hermite_segment(np.zeros(3), np.ones(3), np.zeros(3), np.ones(3), np.linspace(0, 1, 7))
assert isinstance(_Q, np.ndarray) and _Q.shape == (7, 3), "shape (m, d)"
### BEGIN HIDDEN TESTS
assert hermite_segment([0.0], [1.0], [0.0], [0.0], np.array([0.25])).shape == (1, 1)
assert hermite_segment([0.0], [1.0], [0.0], [0.0], [0.0, 0.5]).shape == (2, 1)
_tt = np.linspace(0.0, 1.0, 200_000)
_Q = hermite_segment([0.0, 1.0], [2.0, 0.0], [1.0, 1.0], [0.0, -1.0], _tt)
assert np.asarray(_Q).shape == (200_000, 2)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: the spline's tangents (5 points)
#
# Through points $P_0, \dots, P_{n-1}$ put one Hermite segment per pair of neighbours, segment $i$
# from $P_i$ to $P_{i+1}$ with tangents $V_i, V_{i+1}$. Positions and first derivatives then
# match automatically. Requiring equal second derivatives at every inner point gives, for
# $i = 1, \dots, n-2$,
#
# $$V_{i-1} + 4 V_i + V_{i+1} = 3\,(P_{i+1} - P_{i-1}),$$
#
# and the *natural* end conditions $Q''=0$ at both ends give $2V_0 + V_1 = 3(P_1 - P_0)$ and
# $V_{n-2} + 2V_{n-1} = 3(P_{n-1} - P_{n-2})$. (Derive these two from $Q''(t) = [6t, 2, 0, 0]\,M\,G$.)
#
# Write `spline_tangents(points)`: `points` has shape `(n, d)` with `n >= 2`; return the tangents
# $V$, shape `(n, d)`. The system is tridiagonal: solve it in $O(n)$ operations (forward
# elimination, back substitution: the Thomas algorithm), not with a dense $n \times n$ matrix
# (a test solves a 12000-point spline and measures the memory it takes).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "spline_tangents", "schema_version": 3}
def spline_tangents(points):
    """Tangents of the natural C2 cubic spline through points (Thomas algorithm)."""
    ### BEGIN SOLUTION
    p = np.asarray(points, dtype=float)
    n = len(p)
    rhs = np.empty_like(p)
    rhs[0] = 3 * (p[1] - p[0])
    rhs[-1] = 3 * (p[-1] - p[-2])
    rhs[1:-1] = 3 * (p[2:] - p[:-2])
    diag = np.full(n, 4.0)
    diag[0] = diag[-1] = 2.0
    for i in range(1, n):                 # eliminate the sub-diagonal (all ones)
        w = 1.0 / diag[i - 1]
        diag[i] -= w                      # super-diagonal entries are ones as well
        rhs[i] -= w * rhs[i - 1]
    v = np.empty_like(p)
    v[-1] = rhs[-1] / diag[-1]
    for i in range(n - 2, -1, -1):
        v[i] = (rhs[i] - v[i + 1]) / diag[i]
    return v
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_tangents_line", "schema_version": 3, "points": 1}
# equally spaced points on a line: a constant tangent equal to the spacing solves every row
_V = spline_tangents(np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 4.0], [3.0, 6.0], [4.0, 8.0]]))
assert isinstance(_V, np.ndarray) and _V.shape == (5, 2), "shape (n, d)"
assert np.allclose(_V, [[1.0, 2.0]] * 5)

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_tangents_system", "schema_version": 3, "points": 3}
# by hand: 0, 1, 0 gives 2a + b = 3, a + 4b + c = 0, b + 2c = -3, so a = 1.5, b = 0, c = -1.5
assert np.allclose(spline_tangents(np.array([[0.0], [1.0], [0.0]])), [[1.5], [0.0], [-1.5]])
### BEGIN HIDDEN TESTS
_rng = np.random.default_rng(3)
for _n in (2, 4, 13):
    _p = _rng.normal(size=(_n, 3))
    _A = np.diag(np.full(_n, 4.0)) + np.eye(_n, k=1) + np.eye(_n, k=-1)
    _A[0, 0] = _A[-1, -1] = 2.0
    _b = np.vstack([3 * (_p[1] - _p[0]), 3 * (_p[2:] - _p[:-2]), 3 * (_p[-1] - _p[-2])])
    _V = spline_tangents(_p)
    assert np.allclose(_V, np.linalg.solve(_A, _b), atol=1e-10), f"n = {_n}"
    # the resulting spline is C2 and natural: Q''(t) = [6t, 2, 0, 0] M G per segment
    _G = np.stack([_p[:-1], _p[1:], _V[:-1], _V[1:]], axis=1)          # (n-1, 4, 3)
    _d0 = np.einsum("k,kj,sjd->sd", [0.0, 2.0, 0.0, 0.0], HERMITE, _G)  # Q''(0) per segment
    _d1 = np.einsum("k,kj,sjd->sd", [6.0, 2.0, 0.0, 0.0], HERMITE, _G)  # Q''(1) per segment
    assert np.allclose(_d1[:-1], _d0[1:], atol=1e-9)
    assert np.allclose(_d0[0], 0.0, atol=1e-9) and np.allclose(_d1[-1], 0.0, atol=1e-9)
_p = np.array([[0.0, 0.0], [1.0, 1.0]])
assert np.allclose(spline_tangents(_p), [[1.0, 1.0], [1.0, 1.0]])
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_tangents_large", "schema_version": 3, "points": 1}
assert spline_tangents(np.zeros((6000, 1))).shape == (6000, 1)
### BEGIN HIDDEN TESTS
_rng = np.random.default_rng(5)
_p = np.cumsum(_rng.normal(size=(12000, 2)), axis=0)
# O(n) memory: a few arrays of n rows, far below one dense n x n matrix (1.15 GB; 576 MB
# even in single precision, several times what a submission may hold unnoticed)
tracemalloc.start()
_V = spline_tangents(_p)
_peak = tracemalloc.get_traced_memory()[1]
tracemalloc.stop()
assert _peak < 50 * _p.nbytes, f"peak memory {_peak / 1e6:.0f} MB: do not build an n x n matrix"
_res = np.vstack([2 * _V[0] + _V[1] - 3 * (_p[1] - _p[0]),
                  _V[:-2] + 4 * _V[1:-1] + _V[2:] - 3 * (_p[2:] - _p[:-2]),
                  _V[-2] + 2 * _V[-1] - 3 * (_p[-1] - _p[-2])])
assert np.abs(_res).max() < 1e-8
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * Why does the tridiagonal system never need pivoting? (Look at the diagonal: is it dominant?)
# * Clamped ends replace the first and last rows by $V_0$ and $V_{n-1}$ given. Which rows change?
# * Plot `hermite_segment` over every segment with your tangents: is the curve smooth at the
#   points? Drag one point in lesson 03's widget and watch how far the change spreads.
