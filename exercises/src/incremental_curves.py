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
# # Exercise: incremental curves and the conic through five points
#
# Lesson 01 generates points on a circle or an ellipse by stepping the angle by a fixed
# $\Delta t$: the next point comes from the current one by the addition theorems, so only
# $\cos\Delta t$ and $\sin\Delta t$ are ever computed. It also finds the conic through five
# points as the null space of a $5 \times 6$ linear system. Here you write both with numpy.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each task is checked by its own test cell, so a correct task
# earns its points even if another one is unfinished. The test cells you see are a sample: more
# tests run when the exercise is graded. Do not use `splinelab` in your answers (the tests compare
# against it). Run *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: a circular arc by rotation (2 points)
#
# Write `circle_points(center, radius, start, end, n)` returning an array of shape `(n, 2)`:
# the points $c + r(\cos t_i, \sin t_i)$ at the $n$ equally spaced angles $t_i$ from `start` to
# `end` (both included). Compute only the first point directly; every further point comes from
# the previous one by the rotation recurrence
# $x_{i+1} = x_c + (x_i - x_c)\cos\Delta t - (y_i - y_c)\sin\Delta t$,
# $y_{i+1} = y_c + (y_i - y_c)\cos\Delta t + (x_i - x_c)\sin\Delta t$
# (mind the sign of the second line: the lecture notes print it wrong).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "circle_points", "schema_version": 3}
def circle_points(center, radius, start, end, n):
    """n points of the arc, each from the previous one by a rotation through Δt."""
    ### BEGIN SOLUTION
    center = np.asarray(center, dtype=float)
    step = (end - start) / (n - 1)
    c, s = np.cos(step), np.sin(step)
    out = np.empty((n, 2))
    out[0] = center + radius * np.array([np.cos(start), np.sin(start)])
    for i in range(1, n):
        dx, dy = out[i - 1] - center
        out[i] = center + (dx * c - dy * s, dy * c + dx * s)
    return out
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_circle_points", "schema_version": 3, "points": 2}
import numpy as _np

_pts = circle_points((0.0, 0.0), 1.0, 0.0, _np.pi / 2, 3)
assert _np.shape(_pts) == (3, 2), "one row per point"
assert _np.allclose(_pts, [[1, 0], [_np.sqrt(0.5), _np.sqrt(0.5)], [0, 1]]), \
    "a quarter of the unit circle in two steps"
### BEGIN HIDDEN TESTS
for _c, _r, _a, _b, _n in [((1.0, -0.5), 2.0, 0.0, 2 * _np.pi, 400),
                           ((-3.0, 2.0), 0.5, 0.25, 2.0, 50), ((0.0, 0.0), 3.0, 1.0, -2.0, 7)]:
    _t = _np.linspace(_a, _b, _n)
    _direct = _np.asarray(_c) + _r * _np.column_stack([_np.cos(_t), _np.sin(_t)])
    assert _np.allclose(circle_points(_c, _r, _a, _b, _n), _direct, atol=1e-10)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: a full ellipse, incrementally (2 points)
#
# Write `ellipse_points(center, a, b, n)` returning the `(n, 2)` points
# $c + (a\cos t_i, b\sin t_i)$ at $n$ equally spaced $t_i$ over the full turn $[0, 2\pi]$ (both
# ends included), again by a recurrence from the previous point. Derive it from the addition
# theorems first: the two cross terms carry the factors $a/b$ and $b/a$ (the notes' Eq. 2.21
# gets the second one wrong).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "ellipse_points", "schema_version": 3}
def ellipse_points(center, a, b, n):
    """n points of the full ellipse with semi-axes a (along x) and b (along y)."""
    ### BEGIN SOLUTION
    center = np.asarray(center, dtype=float)
    step = 2 * np.pi / (n - 1)
    c, s = np.cos(step), np.sin(step)
    out = np.empty((n, 2))
    out[0] = center + (a, 0.0)
    for i in range(1, n):
        dx, dy = out[i - 1] - center
        out[i] = center + (dx * c - (a / b) * dy * s, dy * c + (b / a) * dx * s)
    return out
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_ellipse_points", "schema_version": 3, "points": 2}
import numpy as _np

_pts = ellipse_points((0.0, 0.0), 2.0, 1.0, 5)
assert _np.shape(_pts) == (5, 2), "one row per point"
assert _np.allclose(_pts, [[2, 0], [0, 1], [-2, 0], [0, -1], [2, 0]]), "quarter turns of a 2 × 1 ellipse"
### BEGIN HIDDEN TESTS
for _c, _a, _b, _n in [((1.0, -0.5), 3.0, 1.0, 300), ((2.0, 2.0), 0.5, 4.0, 33)]:
    _t = _np.linspace(0, 2 * _np.pi, _n)
    _direct = _np.asarray(_c) + _np.column_stack([_a * _np.cos(_t), _b * _np.sin(_t)])
    assert _np.allclose(ellipse_points(_c, _a, _b, _n), _direct, atol=1e-10)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: what the recurrence costs (1 point)
#
# Write `operation_counts(n, centred)` returning a dict `{"trig": ..., "mul": ..., "add": ...}`:
# how many trigonometric calls, multiplications and additions (a subtraction counts as an
# addition) the circle recurrence of task 1 spends on $n$ points with the radius already folded
# into the first point. `centred=False` means the centre is the origin, so no shift is needed;
# `centred=True` means every step shifts the point to the centre and back. Count the first point
# as free (it is given).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "operation_counts", "schema_version": 3}
def operation_counts(n, centred):
    """Trig calls, multiplications and additions for n points by the rotation recurrence."""
    ### BEGIN SOLUTION
    steps = n - 1
    return {"trig": 2, "mul": 4 * steps, "add": (6 if centred else 2) * steps}
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_operation_counts", "schema_version": 3, "points": 1}
_k = operation_counts(2, centred=False)
assert set(_k) == {"trig", "mul", "add"}, "three counts"
assert _k["trig"] == 2, "cos Δt and sin Δt, once each"
### BEGIN HIDDEN TESTS
for _n in (2, 10, 361):
    assert operation_counts(_n, False) == {"trig": 2, "mul": 4 * (_n - 1), "add": 2 * (_n - 1)}
    assert operation_counts(_n, True) == {"trig": 2, "mul": 4 * (_n - 1), "add": 6 * (_n - 1)}
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task4", "schema_version": 3}
# ## Task 4: the conic through five points (2 points)
#
# A conic is $A x^2 + B xy + C y^2 + D x + E y + F = 0$. Write `conic_through(points)` for an
# array of five points (shape `(5, 2)`, no four on a line) returning the coefficients
# `(A, B, C, D, E, F)` as an array of shape `(6,)` with unit length (`np.linalg.norm(...) == 1`):
# a vector spanning the null space of the $5 \times 6$ system (one row per point). Do not assume
# $A = 1$ as the notes do: some conics have no $x^2$ term.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "conic_through", "schema_version": 3}
def conic_through(points):
    """Unit coefficient vector (A, B, C, D, E, F) of the conic through five points."""
    ### BEGIN SOLUTION
    p = np.asarray(points, dtype=float)
    x, y = p[:, 0], p[:, 1]
    system = np.column_stack([x**2, x * y, y**2, x, y, np.ones_like(x)])
    return np.linalg.svd(system)[2][-1]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_conic_through", "schema_version": 3, "points": 2}
import numpy as _np

_c = _np.asarray(conic_through([(1, 0), (0, 1), (-1, 0), (0, -1), (0.6, 0.8)]), dtype=float)
assert _np.shape(_c) == (6,) and _np.isclose(_np.linalg.norm(_c), 1.0), "a unit 6-vector"
assert _np.allclose(_c / _c[0], [1, 0, 1, 0, 0, -1]), "the unit circle x² + y² − 1 = 0"
### BEGIN HIDDEN TESTS
for _pts, _ref in [([(0, 0), (1, 1), (1, -1), (4, 2), (4, -2)], [0, 0, 1, -1, 0, 0]),    # x = y²
                   ([(1, 1), (1, -1), (-1, 1), (-1, -1), (0, 0.5)], [3, 0, -4, 0, 0, 1]),
                   ([(0, 0), (2, 0), (0, 2), (2, 2), (3, 1)], None)]:
    _c = _np.asarray(conic_through(_pts), dtype=float)
    assert _np.shape(_c) == (6,) and _np.isclose(_np.linalg.norm(_c), 1.0)
    _rows = _np.array([[x * x, x * y, y * y, x, y, 1.0] for x, y in _pts])
    assert _np.allclose(_rows @ _c, 0, atol=1e-10)
    if _ref is not None:
        _ref = _np.asarray(_ref, dtype=float) / _np.linalg.norm(_ref)
        assert _np.isclose(abs(_c @ _ref), 1.0)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task5", "schema_version": 3}
# ## Task 5: which conic? (1 point)
#
# Write `conic_kind(coefficients)` returning `"ellipse"`, `"parabola"` or `"hyperbola"` from the
# discriminant $B^2 - 4AC$ (negative, zero, positive). The coefficients may come from a
# computation and be scaled arbitrarily: treat $|B^2 - 4AC| \le 10^{-9}\,(B^2 + 4|AC|)$ as zero.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "conic_kind", "schema_version": 3}
def conic_kind(coefficients):
    """'ellipse', 'parabola' or 'hyperbola' by the sign of B² − 4AC."""
    ### BEGIN SOLUTION
    A, B, C = (float(v) for v in coefficients[:3])
    disc = B * B - 4 * A * C
    if abs(disc) <= 1e-9 * (B * B + 4 * abs(A * C)):
        return "parabola"
    return "ellipse" if disc < 0 else "hyperbola"
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_conic_kind", "schema_version": 3, "points": 1}
assert conic_kind([1, 0, 1, 0, 0, -1]) == "ellipse", "the unit circle"
assert conic_kind([1, 0, -1, 0, 0, -1]) == "hyperbola", "x² − y² = 1"
### BEGIN HIDDEN TESTS
assert conic_kind([1, 0, 0, 0, -1, 0]) == "parabola"                 # y = x²
assert conic_kind([0, 0, 1e-3, -1e-3, 0, 0]) == "parabola"           # x = y², scaled small
assert conic_kind([-2e-4, 0, -3e-4, 0, 0, 1e-4]) == "ellipse"        # scaled, negative A and C
assert conic_kind([1, 2.0 + 1e-13, 1, 0, 0, -1]) == "parabola"       # rounding of B² − 4AC = 0
assert conic_kind([0, 1, 0, 0, 0, -1]) == "hyperbola"                # xy = 1
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * Run your `circle_points` for 10 000 points over a full turn: how far is the last point from
#   the first? Where does the difference come from?
# * The hyperbola $x = x_c + a\cosh t$, $y = y_c + b\sinh t$ has a recurrence of the same shape.
#   Which sign changes?
