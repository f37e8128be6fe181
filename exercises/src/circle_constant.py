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
# # Exercise: the circle constant $k$
#
# Lesson 06 approximates a circle by cubic Bézier arcs whose handles have length $k$ (for radius
# 1). Here you derive $k$ yourself with SymPy and measure how good the approximation is.
#
# The quarter arc from $(1, 0)$ to $(0, 1)$ has control points $P_0 = (1, 0)$,
# $P_1 = (1, k)$, $P_2 = (k, 1)$, $P_3 = (0, 1)$: the handles run along the circle's tangents at
# the two ends.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each task is checked by its own test cell, so a correct task
# earns its points even if another one is unfinished. The test cells you see are a sample: more
# tests run when the exercise is graded. Keep $k$ **exact** (a SymPy expression with square roots,
# no floats). Run *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np
import sympy as sp

t = sp.Symbol("t", real=True)
k = sp.Symbol("k", positive=True)
theta = sp.Symbol("theta", positive=True)


def cubic(points):
    """The cubic Bézier curve of four 2 x 1 sympy Matrices, as a 2 x 1 Matrix in t."""
    return sum((sp.binomial(3, i) * t**i * (1 - t) ** (3 - i) * points[i] for i in range(4)),
               sp.zeros(2, 1))


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: the control points (1 point)
#
# Write `quarter_arc(kk)` returning the list of the four control points above as `2 x 1`
# `sympy.Matrix` columns, with handle length `kk` (a symbol or a number).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "quarter_arc", "schema_version": 3}
def quarter_arc(kk):
    """[P0, P1, P2, P3] of the quarter arc with handle length kk."""
    ### BEGIN SOLUTION
    return [sp.Matrix([1, 0]), sp.Matrix([1, kk]), sp.Matrix([kk, 1]), sp.Matrix([0, 1])]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_quarter_arc", "schema_version": 3, "points": 1}
import sympy as _sp

_k = _sp.Symbol("k", positive=True)
_P = quarter_arc(_k)
assert len(_P) == 4 and _P[0] == _sp.Matrix([1, 0]) and _P[3] == _sp.Matrix([0, 1])
### BEGIN HIDDEN TESTS
assert _P[1] == _sp.Matrix([1, _k]) and _P[2] == _sp.Matrix([_k, 1])
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: $k$ from the midpoint condition (2 points)
#
# Write `midpoint_k()` returning the exact $k$ for which $Q(1/2)$ lies on the circle. Solve the
# condition with SymPy (`sp.solve`); do not type the answer in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "midpoint_k", "schema_version": 3}
def midpoint_k():
    """The k with |Q(1/2)| = 1 for the quarter arc."""
    ### BEGIN SOLUTION
    q = cubic(quarter_arc(k)).subs(t, sp.Rational(1, 2))
    return sp.solve(sp.Eq(q[0], sp.sqrt(2) / 2), k)[0]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_midpoint_k", "schema_version": 3, "points": 2}
import sympy as _sp

_km = midpoint_k()
assert abs(float(_km) - 0.55) < 0.01, "k is a bit more than a half"
### BEGIN HIDDEN TESTS
assert not _km.has(_sp.Float), "keep k exact"
assert _sp.simplify(_km - 4 * (_sp.sqrt(2) - 1) / 3) == 0
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: any angle (2 points)
#
# For an arc of angle $\theta$ centred on the $x$ axis, from angle $-\theta/2$ to $\theta/2$, the
# handles again run along the end tangents with length $k$. Write `k_for_angle()` returning $k$
# as a SymPy expression in `theta` from the same midpoint condition (by symmetry $Q(1/2)$ lies on
# the $x$ axis, so the condition is $Q_x(1/2) = 1$).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "k_for_angle", "schema_version": 3}
def k_for_angle():
    """k(theta) that puts the arc's midpoint on the unit circle."""
    ### BEGIN SOLUTION
    c, s = sp.cos(theta / 2), sp.sin(theta / 2)
    p0 = sp.Matrix([c, -s])
    p1 = p0 + k * sp.Matrix([s, c])
    p3 = sp.Matrix([c, s])
    p2 = p3 + k * sp.Matrix([s, -c])
    q = cubic([p0, p1, p2, p3]).subs(t, sp.Rational(1, 2))
    return sp.solve(sp.Eq(q[0], 1), k)[0]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_k_for_angle", "schema_version": 3, "points": 2}
import sympy as _sp

_th = _sp.Symbol("theta", positive=True)
_kt = k_for_angle()
assert isinstance(_kt, _sp.Expr) and _kt.free_symbols <= {_th}
### BEGIN HIDDEN TESTS
for _a in (_sp.pi / 2, _sp.pi / 3, _sp.pi / 6, 2 * _sp.pi / 5):
    assert abs(float(_kt.subs(_th, _a) - _sp.Rational(4, 3) * _sp.tan(_a / 4))) < 1e-12
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task4", "schema_version": 3}
# ## Task 4: the largest radial error (2 points)
#
# Write `max_radial_error(kk)` returning, as a Python float, the largest $\big||Q(t)| - 1\big|$ over
# $t \in [0, 1]$ for the quarter arc with handle length `kk` (a number). Sample densely with numpy
# (at least 2001 values of $t$), or find the extremes exactly with SymPy.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "max_radial_error", "schema_version": 3}
def max_radial_error(kk):
    """max over t of | |Q(t)| - 1 | for the quarter arc with handles kk."""
    ### BEGIN SOLUTION
    f = sp.lambdify(t, cubic(quarter_arc(kk)), "numpy")
    ts = np.linspace(0.0, 1.0, 20001)
    xy = np.array(f(ts), dtype=float).reshape(2, -1)
    return float(np.max(np.abs(np.hypot(xy[0], xy[1]) - 1.0)))
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_max_radial_error", "schema_version": 3, "points": 2}
_e = max_radial_error(0.5522847498)
assert isinstance(_e, float) and 2.6e-4 < _e < 2.8e-4, "about 2.7e-4 for the midpoint k"
### BEGIN HIDDEN TESTS
import numpy as _np


def _ref(_kk):
    _s = _np.linspace(0, 1, 20001)[:, None]
    _P = _np.array([[1, 0], [1, _kk], [_kk, 1], [0, 1]], float)
    _B = _np.hstack([(1 - _s) ** 3, 3 * _s * (1 - _s) ** 2, 3 * _s**2 * (1 - _s), _s**3])
    return _np.abs(_np.linalg.norm(_B @ _P, axis=1) - 1).max()


for _kk in (0.5, 0.551915, 0.6):
    assert abs(max_radial_error(_kk) - _ref(_kk)) <= 1e-3 * _ref(_kk)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * With the midpoint $k$, is the curve inside or outside the circle between the ends and the
#   midpoint?
# * Try $k = 0.5519$: why can the largest error get *smaller* when the midpoint leaves the circle?
