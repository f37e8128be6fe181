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
# # Exercise: de Casteljau evaluation and splitting
#
# Lesson 05 builds a Bézier curve point by point from repeated linear interpolation. Here you
# write that algorithm yourself with numpy.
#
# Control points are an array `P` of shape `(n + 1, dim)`. The construction at a parameter $t$:
# $P_i^0 = P_i$, $P_i^r = (1-t)\,P_i^{r-1} + t\,P_{i+1}^{r-1}$, and $Q(t) = P_0^n$.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each task is checked by its own test cell, so a correct task
# earns its points even if another one is unfinished. The test cells you see are a sample: more
# tests run when the exercise is graded. Do not use `splinelab` in your answers (the tests compare
# against it). Run *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np

P = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: every level of the construction (2 points)
#
# Write `levels(points, t)` returning the list `[P^0, P^1, ..., P^n]` of numpy arrays; level
# `r` has shape `(n + 1 - r, dim)`, and the last one holds the single point $Q(t)$.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "levels", "schema_version": 3}
def levels(points, t):
    """[P^0, ..., P^n] of de Casteljau's construction at the scalar t."""
    ### BEGIN SOLUTION
    out = [np.asarray(points, dtype=float)]
    while len(out[-1]) > 1:
        q = out[-1]
        out.append((1 - t) * q[:-1] + t * q[1:])
    return out
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_levels", "schema_version": 3, "points": 2}
from math import comb as _comb

import numpy as _np

_L = levels(P, 0.5)
assert len(_L) == 4 and [len(x) for x in _L] == [4, 3, 2, 1], "levels P^0 .. P^3"
assert _np.allclose(_L[1], [[0.5, 1.0], [2.0, 2.0], [3.5, 1.0]]), "level 1 at t = 1/2: midpoints"
### BEGIN HIDDEN TESTS
_rng = _np.random.default_rng(1)
_Q = _rng.normal(size=(6, 3))
for _t in (0.0, 0.3, 0.8, 1.0):
    _L = levels(_Q, _t)
    assert len(_L) == 6
    for _r in range(6):   # level r, point i = the degree-r Bezier of Q_i .. Q_{i+r}
        for _i in range(6 - _r):
            _b = sum(_comb(_r, _j) * _t**_j * (1 - _t) ** (_r - _j) * _Q[_i + _j]
                     for _j in range(_r + 1))
            assert _np.allclose(_L[_r][_i], _b)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: one point (1 point)
#
# Write `point(points, t)` returning $Q(t)$ as an array of shape `(dim,)`.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "point", "schema_version": 3}
def point(points, t):
    """Q(t) = P_0^n."""
    ### BEGIN SOLUTION
    return levels(points, t)[-1][0]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_point", "schema_version": 3, "points": 1}
from math import comb as _comb

import numpy as _np

assert _np.allclose(point(P, 0.5), (P[0] + 3 * P[1] + 3 * P[2] + P[3]) / 8)
### BEGIN HIDDEN TESTS
_rng = _np.random.default_rng(2)
for _n in (1, 2, 5, 9):
    _Q = _rng.normal(size=(_n + 1, 2))
    for _t in (0.0, 0.17, 0.5, 0.71, 1.0):
        _b = sum(_comb(_n, _j) * _t**_j * (1 - _t) ** (_n - _j) * _Q[_j] for _j in range(_n + 1))
        assert _np.shape(point(_Q, _t)) == (2,) and _np.allclose(point(_Q, _t), _b)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: many parameters at once (2 points)
#
# Write `evaluate(points, ts)` for a 1-D array `ts` of $m$ parameters, returning shape
# `(m, dim)`. Vectorize over `ts`: run the construction once on arrays of shape `(m, k, dim)`
# (no Python loop over the parameters).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "evaluate", "schema_version": 3}
def evaluate(points, ts):
    """Q at every t in ts, shape (len(ts), dim)."""
    ### BEGIN SOLUTION
    q = np.broadcast_to(np.asarray(points, dtype=float), (len(ts),) + np.shape(points))
    u = np.asarray(ts, dtype=float)[:, None, None]
    while q.shape[1] > 1:
        q = (1 - u) * q[:, :-1] + u * q[:, 1:]
    return q[:, 0]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_evaluate", "schema_version": 3, "points": 2}
import numpy as _np

_ts = _np.linspace(0, 1, 11)
_V = evaluate(P, _ts)
assert _np.shape(_V) == (11, 2), "one row per parameter"
assert _np.allclose(_V[0], P[0]) and _np.allclose(_V[-1], P[-1]), "end points interpolated"
### BEGIN HIDDEN TESTS
import splinelab as _sl

_rng = _np.random.default_rng(3)
for _n in (1, 3, 7, 20):
    _Q = _rng.uniform(-1, 1, size=(_n + 1, 3))
    _ts = _rng.uniform(0, 1, 257)
    assert _np.allclose(evaluate(_Q, _ts), _sl.Bezier(_Q)(_ts), atol=1e-13)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task4", "schema_version": 3}
# ## Task 4: split (2 points)
#
# Write `split(points, t)` returning `(left, right)`, the control points of the two pieces over
# $[0, t]$ and $[t, 1]$, each reparametrized to $[0, 1]$: left$(s) = Q(ts)$ and
# right$(s) = Q(t + (1-t)s)$. (Lesson 05: the two edges of the triangle of levels; mind the order
# of the right one.)

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "split", "schema_version": 3}
def split(points, t):
    """Left and right control polygons of the split at t."""
    ### BEGIN SOLUTION
    lv = levels(points, t)
    left = np.array([x[0] for x in lv])
    right = np.array([x[-1] for x in lv[::-1]])
    return left, right
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_split", "schema_version": 3, "points": 2}
import numpy as _np

_a, _b = split(P, 0.5)
assert _np.shape(_a) == (4, 2) and _np.shape(_b) == (4, 2)
assert _np.allclose(_a[0], P[0]) and _np.allclose(_b[-1], P[-1]), "the halves keep the ends"
### BEGIN HIDDEN TESTS
import splinelab as _sl

_rng = _np.random.default_rng(4)
_s = _np.linspace(0, 1, 33)
for _n in (2, 3, 6):
    _Q = _rng.normal(size=(_n + 1, 2))
    for _t in (0.25, 0.6):
        _a, _b = split(_Q, _t)
        _c = _sl.Bezier(_Q)
        assert _np.allclose(_sl.Bezier(_a)(_s), _c(_t * _s))
        assert _np.allclose(_sl.Bezier(_b)(_s), _c(_t + (1 - _t) * _s))
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * Why do the two halves share a control point, and which one is it?
# * Splitting at $t = 1/2$ twice more gives four polygons: how close are they to the curve,
#   compared with the original polygon?
