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
# # Exercise: the Bézier basis matrix of any degree
#
# Lesson 04 writes a Bézier curve of degree $n$ as $Q(t) = T\,M_n\,P$ with
# $T = [t^n, \dots, t, 1]$, $P$ the $n + 1$ control points (one row each) and column $j$ of $M_n$
# the power coefficients of the Bernstein polynomial $B_{j,n}(t) = \binom{n}{j}t^j(1-t)^{n-j}$.
# Here you build them exactly with SymPy.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each task is checked by its own test cell, so a correct task
# earns its points even if another one is unfinished. The test cells you see are a sample: more
# tests run when the exercise is graded. Keep results **exact** (SymPy integers and rationals, no
# floats), and do not use `splinelab` in your answers. Run *Kernel → Restart and run all* before
# you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import sympy as sp

t = sp.symbols("t")


def power_row(n):
    """T = [t^n, ..., t, 1] as a 1 x (n + 1) sympy Matrix."""
    return sp.Matrix([[t**(n - r) for r in range(n + 1)]])


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: Bernstein polynomials (1 point)
#
# Write `bernstein(n, i)` returning $B_{i,n}(t)$ as a SymPy expression in `t`.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "bernstein", "schema_version": 3}
def bernstein(n, i):
    """B_{i,n}(t) = C(n, i) t^i (1 - t)^(n - i)."""
    ### BEGIN SOLUTION
    return sp.binomial(n, i) * t**i * (1 - t) ** (n - i)
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_bernstein", "schema_version": 3, "points": 1}
import sympy as _sp

_t = _sp.Symbol("t")
assert _sp.expand(bernstein(3, 1) - 3 * _t * (1 - _t) ** 2) == 0
### BEGIN HIDDEN TESTS
for _n in range(0, 8):
    assert _sp.expand(sum(bernstein(_n, _i) for _i in range(_n + 1))) == 1
    for _i in range(_n + 1):
        _b = bernstein(_n, _i)
        assert _sp.expand(_b.subs(_t, _sp.Rational(1, 3)) * 3**_n - _sp.binomial(_n, _i) * 2**(_n - _i)) == 0
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: the basis matrix $M_n$ (3 points)
#
# Write `bezier_matrix(n)` returning the exact $(n+1) \times (n+1)$ matrix with
# $T\,M_n = [B_{0,n}, \dots, B_{n,n}]$: row $r$ holds the coefficients of $t^{n-r}$
# (hint: `sp.Poly(expr, t).coeff_monomial(t**k)`).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "bezier_matrix", "schema_version": 3}
def bezier_matrix(n):
    """Column j: the power coefficients of B_{j,n}, highest power first."""
    ### BEGIN SOLUTION
    return sp.Matrix(n + 1, n + 1, lambda r, j: sp.Poly(bernstein(n, j), t).coeff_monomial(t**(n - r)))
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_matrix_cubic", "schema_version": 3, "points": 1}
import sympy as _sp

_M = bezier_matrix(3)
assert isinstance(_M, _sp.MatrixBase) and _M.shape == (4, 4), "M_3 is a 4x4 sympy Matrix"
assert _M[3, :] == _sp.Matrix([[1, 0, 0, 0]]), "the constant row: only P0 contributes at t = 0"
### BEGIN HIDDEN TESTS
assert _M == _sp.Matrix([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]])
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_matrix_any_degree", "schema_version": 3, "points": 2}
import sympy as _sp
from math import comb as _comb

_t = _sp.Symbol("t")
assert bezier_matrix(1) == _sp.Matrix([[-1, 1], [1, 0]]), "a line: (1 - t) P0 + t P1"
### BEGIN HIDDEN TESTS
for _n in range(1, 8):
    _M = bezier_matrix(_n)
    assert _M.shape == (_n + 1, _n + 1)
    assert all(isinstance(_x, _sp.Integer) for _x in _M)
    _T = _sp.Matrix([[_t**(_n - _r) for _r in range(_n + 1)]])
    _row = _sp.expand(_T * _M)
    for _j in range(_n + 1):
        assert _sp.expand(_row[_j] - _comb(_n, _j) * _t**_j * (1 - _t) ** (_n - _j)) == 0
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: Hermite to Bézier (2 points)
#
# A cubic has Hermite data $G_H = [Q(0); Q(1); Q'(0); Q'(1)]$ and Bézier points
# $G_B = [P_0; P_1; P_2; P_3]$. Write `hermite_to_bezier()` returning the exact $4\times4$ matrix
# $C$ with $G_B = C\,G_H$. Derive it: the Hermite matrix `M_H` is given below; the same curve
# satisfies $T\,M_H\,G_H = T\,M_3\,G_B$ for every $t$.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "hermite", "schema_version": 3}
M_H = sp.Matrix([[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]])


# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "hermite_to_bezier", "schema_version": 3}
def hermite_to_bezier():
    """C with G_B = C G_H: C = M_3^-1 M_H."""
    ### BEGIN SOLUTION
    return bezier_matrix(3).inv() * M_H
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_hermite_to_bezier", "schema_version": 3, "points": 2}
import sympy as _sp

_C = hermite_to_bezier()
assert isinstance(_C, _sp.MatrixBase) and _C.shape == (4, 4)
assert _C[0, :] == _sp.Matrix([[1, 0, 0, 0]]), "P0 = Q(0)"
### BEGIN HIDDEN TESTS
# independent: the Bezier points of the cubic with this Hermite data reproduce it
_t = _sp.Symbol("t")
_p = 2 * _t**3 - 5 * _t**2 + _t + 4
_GH = _sp.Matrix([_p.subs(_t, 0), _p.subs(_t, 1), _p.diff(_t).subs(_t, 0), _p.diff(_t).subs(_t, 1)])
_GB = _C * _GH
_q = sum(_sp.binomial(3, _i) * _t**_i * (1 - _t) ** (3 - _i) * _GB[_i] for _i in range(4))
assert _sp.expand(_q - _p) == 0
assert _C[1, :] == _sp.Matrix([[1, 0, _sp.Rational(1, 3), 0]])
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * $M_3$ is symmetric. Is $M_n$ symmetric for every $n$? (Write its entries as multinomial
#   coefficients.)
# * Why is the last row of $M_n$ always $[1, 0, \dots, 0]$?
