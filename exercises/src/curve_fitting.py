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
# # Exercise: fitting a B-spline curve to data points
#
# Lesson 20 fits B-splines to data: parameters for the points, knots from the parameters, then
# a linear system for the control points. Here you write each step with numpy.
#
# Data points are an array `Q` of shape `(m + 1, dim)`. The setup cell gives you
# `basis_matrix(knots, degree, t)`, the matrix of B-spline basis values
# $N_{i,p}(t_k)$ (one row per parameter, one column per control point; lesson 10).
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points, so a finished
# task counts even when another is not. The test cells you see are a sample: more tests run
# when the exercise is graded. Use numpy only in your answers (no `splinelab.fit`, no scipy);
# the tests compare against them. Run *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np

from splinelab.basis import bspline_basis


def basis_matrix(knots, degree, t):
    """N[k, i] = N_{i,degree}(t[k]) for a full knot vector on [0, 1]."""
    return bspline_basis(np.asarray(knots, dtype=float), degree, np.asarray(t, dtype=float))


Q = np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0], [3.0, 14.0]])   # chords 5, 1, 9


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: parameters for the points (2 points)
#
# Write `chord_parameters(points, alpha)` returning the 1-D array $\bar u_0, \dots, \bar u_m$
# with $\bar u_0 = 0$, $\bar u_m = 1$ and steps proportional to the chord lengths to the power
# `alpha`: $\bar u_k - \bar u_{k-1} \propto |Q_k - Q_{k-1}|^\alpha$. `alpha = 0` is uniform,
# `0.5` centripetal, `1` chordal.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "parameters", "schema_version": 3}
def chord_parameters(points, alpha):
    """ū_k: cumulative |ΔQ|^alpha, scaled to end at 1."""
    ### BEGIN SOLUTION
    q = np.asarray(points, dtype=float)
    steps = np.linalg.norm(np.diff(q, axis=0), axis=1) ** alpha
    u = np.concatenate([[0.0], np.cumsum(steps)])
    return u / u[-1]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_parameters", "schema_version": 3, "points": 2}
import numpy as _np

assert _np.allclose(chord_parameters(Q, 1.0), [0, 5 / 15, 6 / 15, 1]), "chordal: 5, 1, 9 of 15"
assert _np.allclose(chord_parameters(Q, 0.0), [0, 1 / 3, 2 / 3, 1]), "uniform"
### BEGIN HIDDEN TESTS
import splinelab.fit as _fit

_rng = _np.random.default_rng(1)
for _m in (2, 5, 17):
    _P = _rng.normal(size=(_m, 3))
    for _a, _name in ((0.0, "uniform"), (0.5, "centripetal"), (1.0, "chordal")):
        _u = chord_parameters(_P, _a)
        assert _np.shape(_u) == (_m,)
        assert _np.allclose(_u, _fit.parameters(_P, _name))
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: knots by averaging (2 points)
#
# Write `averaging_knots(params, degree)` returning the full knot vector for interpolating
# $m + 1$ points: $p + 1$ zeros, then $u_{j+p} = \frac1p(\bar u_j + \dots + \bar u_{j+p-1})$
# for $j = 1, \dots, m - p$, then $p + 1$ ones ($m + p + 2$ knots in all).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "knots", "schema_version": 3}
def averaging_knots(params, degree):
    """Clamped knots whose inner values average `degree` consecutive parameters."""
    ### BEGIN SOLUTION
    u = np.asarray(params, dtype=float)
    p, m = degree, len(u) - 1
    inner = [u[j:j + p].mean() for j in range(1, m - p + 1)]
    return np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_knots", "schema_version": 3, "points": 2}
import numpy as _np

_kv = averaging_knots([0, 0.1, 0.3, 0.6, 0.8, 1.0], 3)
assert _np.shape(_kv) == (10,), "m + p + 2 = 10 knots"
assert _np.allclose(_kv[4:6], [1 / 3, 17 / 30]), "the two inner knots"
### BEGIN HIDDEN TESTS
import splinelab.fit as _fit

_rng = _np.random.default_rng(2)
for _m, _p in ((4, 1), (6, 2), (10, 3), (9, 5), (3, 3)):
    _u = _np.r_[0, _np.sort(_rng.uniform(0, 1, _m - 1)), 1]
    assert _np.allclose(averaging_knots(_u, _p), _fit.averaging_knots(_u, _p))
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: global interpolation (2 points)
#
# Write `interpolate(points, degree, alpha)` returning `(knots, control_points)` of the
# B-spline through every point: parameters from `chord_parameters`, knots from
# `averaging_knots`, and control points from the square system $N P = Q$ with
# `N = basis_matrix(knots, degree, params)`.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "interpolate", "schema_version": 3}
def interpolate(points, degree, alpha):
    """(knots, control points) of the interpolating B-spline."""
    ### BEGIN SOLUTION
    q = np.asarray(points, dtype=float)
    u = chord_parameters(q, alpha)
    kv = averaging_knots(u, degree)
    return kv, np.linalg.solve(basis_matrix(kv, degree, u), q)
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_interpolate", "schema_version": 3, "points": 2}
import numpy as _np

_W = _np.array([[0, 0], [1, 2], [3, 3], [4, 1], [6, 2], [7, 0.0]])
_kv, _P = interpolate(_W, 3, 0.5)
assert _np.shape(_P) == (6, 2), "one control point per data point"
_u = chord_parameters(_W, 0.5)
assert _np.allclose(basis_matrix(_kv, 3, _u) @ _P, _W), "the curve passes through the points"
### BEGIN HIDDEN TESTS
import splinelab.fit as _fit
from scipy.interpolate import make_interp_spline as _mis

_rng = _np.random.default_rng(3)
for _m, _p, _a, _name in ((8, 3, 1.0, "chordal"), (12, 2, 0.5, "centripetal"),
                          (7, 4, 0.0, "uniform")):
    _X = _np.cumsum(_rng.uniform(0.3, 1, (_m, 3)), axis=0)
    _kv, _P = interpolate(_X, _p, _a)
    _ref = _fit.interpolate(_X, _p, parametrization=_name)
    assert _np.allclose(_kv, _ref.knots) and _np.allclose(_P, _ref.control_points)
    _s = _mis(_fit.parameters(_X, _name), _X, k=_p, t=_kv)
    assert _np.allclose(_P, _s.c)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task4", "schema_version": 3}
# ## Task 4: least squares with fixed ends (1 + 3 points)
#
# Fewer control points than data points: write `fit_fixed_ends(points, params, knots, degree)`
# returning the `n + 1` control points (`n + 1 = len(knots) - degree - 1`) with
# $P_0 = Q_0$ and $P_n = Q_m$ that minimize $\sum_k |Q_k - C(\bar u_k)|^2$. Move the two fixed
# points to the right-hand side, $R_k = Q_k - N_0(\bar u_k) Q_0 - N_n(\bar u_k) Q_m$, and solve
# the normal equations $(N_*^\top N_*)\,P_* = N_*^\top R$ for the inner points, where $N_*$ is
# `basis_matrix(...)` without its first and last columns.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "least_squares", "schema_version": 3}
def fit_fixed_ends(points, params, knots, degree):
    """Least-squares control points with P_0 = Q_0 and P_n = Q_m."""
    ### BEGIN SOLUTION
    q = np.asarray(points, dtype=float)
    n_mat = basis_matrix(knots, degree, params)
    r = q - np.outer(n_mat[:, 0], q[0]) - np.outer(n_mat[:, -1], q[-1])
    inner = n_mat[:, 1:-1]
    ctrl = np.empty((n_mat.shape[1], q.shape[1]))
    ctrl[0], ctrl[-1] = q[0], q[-1]
    ctrl[1:-1] = np.linalg.solve(inner.T @ inner, inner.T @ r)
    return ctrl
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_ends", "schema_version": 3, "points": 1}
import numpy as _np

_x = _np.linspace(0, 6, 25)
_D = _np.column_stack([_x, _np.sin(_x)])
_u = _np.r_[0, _np.cumsum(_np.linalg.norm(_np.diff(_D, axis=0), axis=1))]
_u = _u / _u[-1]  # chord-length parameters, computed here: this task does not hang on task 1
_kv = _np.r_[0, 0, 0, 0, 0.3, 0.5, 0.7, 1, 1, 1, 1]
_P = fit_fixed_ends(_D, _u, _kv, 3)
assert _np.shape(_P) == (7, 2), "len(knots) - degree - 1 = 7 control points"
assert _np.allclose(_P[0], _D[0]) and _np.allclose(_P[-1], _D[-1]), "the ends are the data's"
### BEGIN HIDDEN TESTS
_rng = _np.random.default_rng(4)
_X = _rng.normal(size=(30, 3))
_P = fit_fixed_ends(_X, _np.linspace(0, 1, 30), _np.r_[[0] * 3, 0.4, 0.6, [1] * 3], 2)
assert _np.shape(_P) == (5, 3) and _np.allclose(_P[[0, -1]], _X[[0, -1]])
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_least_squares", "schema_version": 3, "points": 3}
import numpy as _np

_x = _np.linspace(0, 6, 25)
_D = _np.column_stack([_x, _np.sin(_x)])
_u = _np.r_[0, _np.cumsum(_np.linalg.norm(_np.diff(_D, axis=0), axis=1))]
_u = _u / _u[-1]  # chord-length parameters, computed here: this task does not hang on task 1
_kv = _np.r_[0, 0, 0, 0, 0.3, 0.5, 0.7, 1, 1, 1, 1]
_N = basis_matrix(_kv, 3, _u)
_res = _D - _N @ fit_fixed_ends(_D, _u, _kv, 3)
assert _np.abs(_N[:, 1:-1].T @ _res).max() < 1e-9, "the residual is orthogonal to N_1 ... N_5"
### BEGIN HIDDEN TESTS
import splinelab.fit as _fit

_rng = _np.random.default_rng(5)
for _m, _n, _p in ((20, 6, 3), (40, 10, 3), (15, 5, 2), (33, 9, 4)):
    _X = _np.cumsum(_rng.normal(size=(_m, 2)), axis=0)
    _u = _fit.parameters(_X, "centripetal")
    _kv = _fit.approximation_knots(_u, _n, _p)
    _ref = _fit.least_squares(_X, _n, _p, params=_u, knots=_kv)
    assert _np.allclose(fit_fixed_ends(_X, _u, _kv, _p), _ref.control_points, atol=1e-8)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * With uniform parameters, which points of `Q` above get parameters 1/3 and 2/3, and why does
#   the curve then rush through the short chord?
# * Why do the nonzeros of the matrix in Task 3 lie within `degree - 1` places of its
#   diagonal?
# * In Task 4, what goes wrong if you solve with `Q` instead of `R`?
