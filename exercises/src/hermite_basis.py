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
# # Exercise: the Hermite basis matrix by inversion
#
# Lesson 03 derives the Hermite basis matrix; here you derive it yourself, exactly, with SymPy.
#
# A cubic segment is $Q(t) = T\,C$ with $T = [t^3,\ t^2,\ t,\ 1]$ and $C$ a $4\times d$ matrix of
# coefficients (one column per coordinate). The Hermite form describes the same segment by its
# geometry $G = [P(0);\ P(1);\ P'(0);\ P'(1)]$ (rows in this order) and writes
# $Q(t) = T\,M\,G$. Your job: find $M$ from the four defining constraints.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each task is checked by its own test cell, so a correct task
# earns its points even if another one is unfinished. The test cells you see are a sample: more
# tests run when the exercise is graded. Keep results **exact** (SymPy integers and rationals, no
# floats). Run *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import sympy as sp

t = sp.symbols("t")
T = sp.Matrix([[t**3, t**2, t, 1]])
T


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: the constraint matrix (1 point)
#
# Each constraint is linear in the coefficients $C$: evaluating $T$ (or its derivative $T'$) at
# $t = 0$ or $t = 1$ gives a row vector $r$ with $r\,C$ equal to that piece of geometry. Stack the
# four rows, in the order of $G$, into a $4 \times 4$ matrix $A$ such that $G = A\,C$.
#
# Write `constraint_matrix()` returning $A$ as a `sympy.Matrix`. Build it from `T` with
# `diff` and `subs`; do not type the numbers in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "constraint_matrix", "schema_version": 3}
def constraint_matrix():
    """Rows T(0), T(1), T'(0), T'(1): the matrix A with G = A C."""
    ### BEGIN SOLUTION
    dT = T.diff(t)
    return sp.Matrix.vstack(T.subs(t, 0), T.subs(t, 1), dT.subs(t, 0), dT.subs(t, 1))
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_constraint_matrix", "schema_version": 3, "points": 1}
_t = sp.Symbol("t"); _T = sp.Matrix([[_t**3, _t**2, _t, 1]])  # the test's own T
A = constraint_matrix()
assert isinstance(A, sp.MatrixBase) and A.shape == (4, 4), "A must be a 4x4 sympy Matrix"
assert A[0, :] == sp.Matrix([[0, 0, 0, 1]]), "row 0 is T at t = 0"
### BEGIN HIDDEN TESTS
# independent fact: for any cubic p(t) = T c, A c lists p(0), p(1), p'(0), p'(1)
_c = sp.Matrix([3, -5, 7, 2])
_p = (_T * _c)[0]
_g = sp.Matrix([_p.subs(_t, 0), _p.subs(_t, 1), _p.diff(_t).subs(_t, 0), _p.diff(_t).subs(_t, 1)])
assert sp.simplify(A * _c - _g) == sp.zeros(4, 1)
_c = sp.Matrix(sp.symbols("c0:4"))
_p = (_T * _c)[0]
_g = sp.Matrix([_p.subs(_t, 0), _p.subs(_t, 1), _p.diff(_t).subs(_t, 0), _p.diff(_t).subs(_t, 1)])
assert sp.expand(A * _c - _g) == sp.zeros(4, 1)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: invert it (3 points)
#
# Since $G = A\,C$, the coefficients are $C = A^{-1} G$, and $Q(t) = T\,A^{-1}\,G$: the basis
# matrix is $M = A^{-1}$. Write `hermite_matrix()` returning $M$ as an exact `sympy.Matrix`
# (compute it from `constraint_matrix()`).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "hermite_matrix", "schema_version": 3}
def hermite_matrix():
    """M = A^-1, so that Q(t) = T M G."""
    ### BEGIN SOLUTION
    return constraint_matrix().inv()
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_hermite_matrix_inverse", "schema_version": 3, "points": 2}
_t = sp.Symbol("t"); _T = sp.Matrix([[_t**3, _t**2, _t, 1]])
M = hermite_matrix()
assert isinstance(M, sp.MatrixBase) and M.shape == (4, 4), "M must be a 4x4 sympy Matrix"
assert all(isinstance(x, sp.Rational) for x in M), "keep M exact (integers/rationals)"
### BEGIN HIDDEN TESTS
# independent fact: the cubic T M[:, j] has value/derivative 1 for constraint j, 0 for the others
for _j in range(4):
    _h = sp.expand((_T * M[:, _j])[0])
    _vals = [_h.subs(_t, 0), _h.subs(_t, 1), _h.diff(_t).subs(_t, 0), _h.diff(_t).subs(_t, 1)]
    assert _vals == [int(_i == _j) for _i in range(4)], f"column {_j} of M"
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_hermite_matrix_curve", "schema_version": 3, "points": 1}
_t = sp.Symbol("t"); _T = sp.Matrix([[_t**3, _t**2, _t, 1]])
M = hermite_matrix()
_P0, _P1, _V0, _V1 = sp.symbols("P0 P1 V0 V1")
_Q = sp.expand((_T * M * sp.Matrix([_P0, _P1, _V0, _V1]))[0])
assert sp.simplify(_Q.subs(_t, 0) - _P0) == 0, "Q(0) must be P(0)"
### BEGIN HIDDEN TESTS
# independent fact: Hermite interpolation reproduces every cubic exactly
_p = 2 * _t**3 - _t + 5
_G = sp.Matrix([_p.subs(_t, 0), _p.subs(_t, 1), _p.diff(_t).subs(_t, 0), _p.diff(_t).subs(_t, 1)])
assert sp.expand((_T * M * _G)[0] - _p) == 0
_p = -_t**3 + 4 * _t**2 - 3
_G = sp.Matrix([_p.subs(_t, 0), _p.subs(_t, 1), _p.diff(_t).subs(_t, 0), _p.diff(_t).subs(_t, 1)])
assert sp.expand((_T * M * _G)[0] - _p) == 0
assert sp.expand(_Q.subs(_t, 1) - _P1) == 0
assert sp.expand(_Q.diff(_t).subs(_t, 1) - _V1) == 0
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: the derivative matrix (2 points)
#
# The tangent along the segment is $Q'(t) = \frac{dT}{dt}\,M\,G$. We want to keep the same row
# $T = [t^3, t^2, t, 1]$ and move the derivative into the matrix: find $M'$ with
# $Q'(t) = T\,M'\,G$. (Hint: write $\frac{dT}{dt} = [3t^2, 2t, 1, 0]$ as $T\,D$ for a constant
# $4 \times 4$ matrix $D$.)
#
# Write `hermite_derivative_matrix()` returning $M'$ as an exact `sympy.Matrix`.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "hermite_derivative_matrix", "schema_version": 3}
def hermite_derivative_matrix():
    """M' with Q'(t) = T M' G: M' = D M, where dT/dt = T D."""
    ### BEGIN SOLUTION
    D = sp.Matrix(4, 4, lambda i, j: 0)
    for j in range(3):            # d/dt t^(3-j) = (3-j) t^(2-j), the power one row lower
        D[j + 1, j] = 3 - j
    assert T * D == T.diff(t)
    return D * hermite_matrix()
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_hermite_derivative_matrix", "schema_version": 3, "points": 2}
_t = sp.Symbol("t"); _T = sp.Matrix([[_t**3, _t**2, _t, 1]])
Md = hermite_derivative_matrix()
assert isinstance(Md, sp.MatrixBase) and Md.shape == (4, 4), "M' must be a 4x4 sympy Matrix"
assert Md[0, :] == sp.zeros(1, 4), "Q' is quadratic: the t^3 row of M' is zero"
### BEGIN HIDDEN TESTS
# independent fact: T M' G is the derivative of the cubic with that Hermite geometry
_p = 7 * _t**3 - 2 * _t**2 + _t - 4
_G = sp.Matrix([_p.subs(_t, 0), _p.subs(_t, 1), _p.diff(_t).subs(_t, 0), _p.diff(_t).subs(_t, 1)])
assert sp.expand((_T * Md * _G)[0] - _p.diff(_t)) == 0
_p = _t**3 + _t**2 + _t + 1
_G = sp.Matrix([_p.subs(_t, 0), _p.subs(_t, 1), _p.diff(_t).subs(_t, 0), _p.diff(_t).subs(_t, 1)])
assert sp.expand((_T * Md * _G)[0] - _p.diff(_t)) == 0
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task4", "schema_version": 3}
# ## Task 4: the blending functions (1 point)
#
# Expanding $Q(t) = (T M)\,G$ shows that each geometry row is weighted by one cubic polynomial,
# the entries of the row $T M$. Write `blending_functions()` returning the list
# $[H_0(t), H_1(t), H_2(t), H_3(t)]$ of those four polynomials (SymPy expressions in `t`),
# in the order of $G$.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "blending_functions", "schema_version": 3}
def blending_functions():
    """The entries of T M: the weights of P(0), P(1), P'(0), P'(1)."""
    ### BEGIN SOLUTION
    return [sp.expand(h) for h in T * hermite_matrix()]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_blending_functions", "schema_version": 3, "points": 1}
_t = sp.Symbol("t"); _T = sp.Matrix([[_t**3, _t**2, _t, 1]])
H = blending_functions()
assert len(H) == 4, "one blending function per geometry row"
assert sp.expand(H[0] + H[1]) == 1, "the point weights sum to one"
### BEGIN HIDDEN TESTS
for _j, _h in enumerate(H):
    _h = sp.sympify(_h)
    assert sp.degree(_h, _t) <= 3
    _vals = [_h.subs(_t, 0), _h.subs(_t, 1), _h.diff(_t).subs(_t, 0), _h.diff(_t).subs(_t, 1)]
    assert _vals == [int(_i == _j) for _i in range(4)], f"H{_j}"
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * Why does $M$ have to be the inverse of $A$ and not its transpose?
# * Compare your $M$ with the notes' matrix `[2 -2 1 1; -3 3 -2 -1; 0 0 1 0; 1 0 0 0]`.
# * What would change in $M$ if the geometry were ordered $[P(0), P'(0), P(1), P'(1)]$?
