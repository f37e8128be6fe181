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
# # Exercise: knot vectors and segment counts
#
# Lesson 11 counts what a B-spline curve needs. The notes' convention: $n + 1$ control points
# $P_0 \dots P_n$, **order** $k$ (degree $k - 1$), $2 \le k \le n + 1$. In this exercise every
# function takes `n_points` $= n + 1$ and `order` $= k$.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. Return plain Python numbers and lists. Run
# *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: the counts (2 points)
#
# Write `counts(n_points, order)` returning a dict with keys `"degree"`, `"knots"` (the length of
# the knot vector) and `"segments"` (the number of polynomial pieces when all knots in the
# domain are distinct). Raise `ValueError` when the order is outside $2 \le k \le n + 1$.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "counts", "schema_version": 3}
def counts(n_points, order):
    """degree k - 1, n + k + 1 knots, n - k + 2 segments for n + 1 points of order k."""
    ### BEGIN SOLUTION
    n, k = n_points - 1, order
    if not 2 <= k <= n + 1:
        raise ValueError(f"order must be in 2..{n + 1}, got {k}")
    return {"degree": k - 1, "knots": n + k + 1, "segments": n - k + 2}
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_counts", "schema_version": 3, "points": 2}
assert counts(8, 4)["knots"] == 12, "the notes' eight-point cubic has 12 knots"
### BEGIN HIDDEN TESTS
assert counts(8, 4) == {"degree": 3, "knots": 12, "segments": 5}
for _np in range(2, 12):
    for _k in range(2, _np + 1):
        _c = counts(_np, _k)
        # independent facts: a knot vector holds n_points + degree + 1 knots, and the domain
        # [u_{k-1}, u_{n+1}] of a uniform vector spans n_points - degree unit segments
        assert _c["knots"] == _np + _k and _c["degree"] == _k - 1
        assert _c["segments"] == _np - (_k - 1)
assert counts(4, 4)["segments"] == 1, "order n + 1: one Bezier segment"
for _bad in [(5, 1), (5, 6)]:
    try:
        counts(*_bad)
    except ValueError:
        pass
    else:
        raise AssertionError(f"counts{_bad} must raise ValueError")
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: uniform and open-uniform knot vectors (3 points)
#
# Write `uniform_knots(n_points, order)` returning $[0, 1, 2, \dots]$ of the right length, and
# `open_uniform_knots(n_points, order)` following the notes' rule
# $u_i = 0$ for $i < k$, $u_i = i - k + 1$ for $k \le i \le n$, $u_i = n - k + 2$ for $i > n$.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "knot_vectors", "schema_version": 3}
def uniform_knots(n_points, order):
    ### BEGIN SOLUTION
    return list(range(n_points + order))
    ### END SOLUTION


def open_uniform_knots(n_points, order):
    ### BEGIN SOLUTION
    n, k = n_points - 1, order
    return [0 if i < k else (i - k + 1 if i <= n else n - k + 2) for i in range(n + k + 1)]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_uniform_knots", "schema_version": 3, "points": 1}
assert list(uniform_knots(8, 4)) == list(range(12))
### BEGIN HIDDEN TESTS
for _np, _k in [(3, 2), (5, 3), (10, 4), (6, 6)]:
    _u = list(uniform_knots(_np, _k))
    assert _u == list(range(_np + _k))
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_open_uniform_knots", "schema_version": 3, "points": 2}
assert list(open_uniform_knots(8, 4)) == [0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5]
### BEGIN HIDDEN TESTS
import scipy.interpolate as _si
for _np, _k in [(3, 2), (5, 3), (10, 4), (6, 6), (9, 5)]:
    _u = [float(x) for x in open_uniform_knots(_np, _k)]
    assert len(_u) == _np + _k
    assert _u[:_k] == [0.0] * _k and len(set(_u[-_k:])) == 1 and _u[-1] == _np - _k + 1
    assert all(b - a in (0.0, 1.0) for a, b in zip(_u, _u[1:]))
    # independent fact: an open-uniform (clamped) curve starts at P0 and ends at P_n
    _P = np.random.default_rng(_np).normal(size=(_np, 2))
    _b = _si.BSpline(np.array(_u), _P, _k - 1)
    assert np.allclose(_b(_u[0]), _P[0]) and np.allclose(_b(_u[-1]), _P[-1])
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: the segment table (3 points)
#
# Write `segment_table(knots, order, n_points)` returning one entry per polynomial segment, in
# order: a pair `(indices, (t0, t1))` with the list of the control point indices that shape the
# segment and its parameter range. A segment lives on a **nonempty** knot span
# $[u_j, u_{j+1}]$ inside the domain $[u_{k-1}, u_{n+1}]$ and uses the $k$ points whose basis
# functions are nonzero there. Repeated knots make empty spans: skip them.
#
# The notes' table for the eight-point cubic lists the ranges $[0,2], [2,3], [3,4], [4,5], [5,6]$;
# check it against your table for `open_uniform_knots(8, 4)`.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "segment_table", "schema_version": 3}
def segment_table(knots, order, n_points):
    """[(control point indices, (t0, t1)) for every nonempty span of the domain]."""
    ### BEGIN SOLUTION
    p = order - 1
    rows = []
    for j in range(p, n_points):
        if knots[j] < knots[j + 1]:
            rows.append((list(range(j - p, j + 1)), (knots[j], knots[j + 1])))
    return rows
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_segment_table_uniform", "schema_version": 3, "points": 1}
_tab = segment_table(list(range(12)), 4, 8)
assert len(_tab) == 5 and list(_tab[0][0]) == [0, 1, 2, 3]
### BEGIN HIDDEN TESTS
assert [tuple(r[1]) for r in _tab] == [(3 + j, 4 + j) for j in range(5)]
assert [list(r[0]) for r in _tab] == [[j, j + 1, j + 2, j + 3] for j in range(5)]
_tab = segment_table([0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5], 4, 8)
assert [tuple(r[1]) for r in _tab] == [(j, j + 1) for j in range(5)], "not the notes' ranges"
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_segment_table_repeated", "schema_version": 3, "points": 2}
_tab = segment_table([0, 0, 0, 1, 1, 2, 3, 3, 3], 3, 6)
assert len(_tab) == 3, "the empty span [1, 1] is not a segment"
### BEGIN HIDDEN TESTS
import scipy.interpolate as _si
_kv = [0, 0, 0, 1, 1, 2, 3, 3, 3]
assert [tuple(r[1]) for r in _tab] == [(0, 1), (1, 2), (2, 3)]
assert [list(r[0]) for r in _tab] == [[0, 1, 2], [2, 3, 4], [3, 4, 5]]
# independent fact: moving a point changes exactly the segments that list it
_P = np.random.default_rng(1).normal(size=(6, 2))
for _kv, _k in [(_kv, 3), ([0, 1, 2, 2, 2, 3, 4, 5, 6, 7], 4)]:
    _n = len(_kv) - _k
    _P = np.random.default_rng(2).normal(size=(_n, 2))
    _tab = segment_table(_kv, _k, _n)
    for _i in range(_n):
        _Q = _P.copy(); _Q[_i] += 1
        _a = _si.BSpline(np.array(_kv, float), _P, _k - 1)
        _b = _si.BSpline(np.array(_kv, float), _Q, _k - 1)
        for _idx, (_t0, _t1) in _tab:
            _ts = np.linspace(_t0, _t1, 5)[1:-1]
            assert (_i in list(_idx)) == (not np.allclose(_a(_ts), _b(_ts)))
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * Which knot vector would produce the notes' ranges $[0,2], [2,3], \dots, [5,6]$?
# * With `order = n_points`, what does your table contain, and which curve is that?
