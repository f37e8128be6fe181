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
# # Exercise: classify a junction, by hand and in code
#
# Lesson 07 defines parametric continuity $C^k$ and geometric continuity $G^k$ at the joint where
# curve $a$ ends ($t = 1$) and curve $b$ starts ($t = 0$). Here you apply the definitions first by
# hand, then in code that works from the derivative values alone.
#
# Reminder (convention of the course): $G^1$ means $a'(1) = k\,b'(0)$ with $k > 0$ and both
# tangents nonzero; $G^2$ means $G^1$ and equal **curvature vectors**
# $\kappa N = \big(r'' - \tfrac{r''\cdot r'}{r'\cdot r'}\,r'\big) / (r'\cdot r')$, equivalently
# $b'' = \beta_1^2 a'' + \beta_2 a'$ with $\beta_1 = 1/k$ and any $\beta_2$. It is **not**
# second derivatives proportional.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. Run *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np


def close(u, v, tol=1e-9):
    """True when vectors u and v agree: |u - v| <= tol * max(1, |u|, |v|)."""
    u, v = np.asarray(u, dtype=float), np.asarray(v, dtype=float)
    return bool(np.linalg.norm(u - v) <= tol * max(1.0, np.linalg.norm(u), np.linalg.norm(v)))


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: by hand (2 points)
#
# $$a(t) = (2t^2 - t,\ t^3), \qquad b(t) = \big(1 + 3t + \tfrac72 t^2,\ 1 + 3t + \tfrac92 t^2\big).$$
#
# Differentiate by hand and fill in `a_derivs = [a(1), a'(1), a''(1)]` and
# `b_derivs = [b(0), b'(0), b''(0)]` (each entry a pair of numbers). Then set `hand_C` and
# `hand_G` to the highest orders of parametric and geometric continuity at the joint
# (integers, at most 2 for `hand_G`).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "hand", "schema_version": 3}
### BEGIN SOLUTION
a_derivs = [(1, 1), (3, 3), (4, 6)]
b_derivs = [(1, 1), (3, 3), (7, 9)]
hand_C = 1          # values and first derivatives agree, second do not
hand_G = 2          # b'' - a'' = (3, 3) = 1·a': beta1 = 1, beta2 = 1
### END SOLUTION

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_hand_derivatives", "schema_version": 3, "points": 1}
assert len(a_derivs) == 3 and len(b_derivs) == 3, "three entries each: value, first, second"
assert np.allclose(a_derivs[0], (1, 1)), "a(1)"
### BEGIN HIDDEN TESTS
_pa = [np.polynomial.Polynomial([0, -1, 2]), np.polynomial.Polynomial([0, 0, 0, 1])]
_pb = [np.polynomial.Polynomial([1, 3, 3.5]), np.polynomial.Polynomial([1, 3, 4.5])]
for _j in range(3):
    assert np.allclose(a_derivs[_j], [p.deriv(_j)(1.0) for p in _pa]), f"a derivative {_j}"
    assert np.allclose(b_derivs[_j], [p.deriv(_j)(0.0) for p in _pb]), f"b derivative {_j}"
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_hand_classification", "schema_version": 3, "points": 1}
assert isinstance(hand_C, int) and isinstance(hand_G, int), "integers"
### BEGIN HIDDEN TESTS
assert hand_C == 1, "the second derivatives differ"
assert hand_G == 2, "b'' = a'' + a': the curvature vectors agree"
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: parametric order in code (2 points)
#
# Write `parametric_order(da, db, tol=1e-9)`. `da = [a(1), a'(1), a''(1), ...]` and
# `db = [b(0), b'(0), ...]` are equally long lists of vectors (any dimension). Return the highest
# $k$ such that orders $0..k$ all agree (use `close`), or $-1$ if the points differ.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "parametric_order", "schema_version": 3}
def parametric_order(da, db, tol=1e-9):
    """Highest k with da[j] == db[j] for all j <= k (-1 if they do not meet)."""
    ### BEGIN SOLUTION
    k = -1
    for u, v in zip(da, db):
        if not close(u, v, tol):
            break
        k += 1
    return k
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_parametric_order", "schema_version": 3, "points": 2}
assert parametric_order([(0, 0), (1, 0)], [(0, 0), (1, 0)]) == 1
assert parametric_order([(0, 0), (1, 0)], [(0, 1), (1, 0)]) == -1
### BEGIN HIDDEN TESTS
assert parametric_order([(1, 1), (4, 2), (2, 2)], [(1, 1), (2, 1), (2, 0)]) == 0
assert parametric_order([(1, 1), (3, 3), (4, 6)], [(1, 1), (3, 3), (7, 9)]) == 1
assert parametric_order([(1, 2, 3), (1, 0, 0), (0, 1, 0), (5, 5, 5)],
                        [(1, 2, 3), (1, 0, 0), (0, 1, 0), (5, 5, 5)]) == 3
assert parametric_order([(0.1 + 0.2, 0.0), (1.0, 0.0)], [(0.3, 0.0), (1.0, 0.0)]) == 1
assert parametric_order([(1e6, 0), (3e6 + 1e-4, 0)], [(1e6, 0), (3e6, 0)]) == 1
assert parametric_order([(0, 0), (0, 1), (0, 0)], [(0, 0), (0, 1), (0, 1e-3)]) == 1
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: geometric order in code (4 points)
#
# Write `geometric_order(da, db, tol=1e-9)` for lists with at least three entries (value, first,
# second derivative). Return
#
# * $-1$ if the points differ, $0$ if they meet but $G^1$ fails (tangents not parallel, parallel
#   with a negative ratio, or a zero tangent on either side),
# * $1$ for $G^1$ with different curvature vectors, $2$ for $G^2$.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "geometric_order", "schema_version": 3}
def geometric_order(da, db, tol=1e-9):
    """-1 no meet, 0 meet only, 1 same unit tangent, 2 also the same curvature vector."""
    ### BEGIN SOLUTION
    p0, p1, p2 = (np.asarray(x, dtype=float) for x in da[:3])
    q0, q1, q2 = (np.asarray(x, dtype=float) for x in db[:3])
    if not close(p0, q0, tol):
        return -1
    scale = max(1.0, np.linalg.norm(p1), np.linalg.norm(q1))
    if np.linalg.norm(p1) <= tol * scale or np.linalg.norm(q1) <= tol * scale:
        return 0
    k = np.dot(p1, q1) / np.dot(q1, q1)
    if k <= 0 or not close(p1, k * q1, tol):
        return 0

    def kappa_n(d1, d2):
        s2 = np.dot(d1, d1)
        return (d2 - np.dot(d2, d1) / s2 * d1) / s2

    return 2 if close(kappa_n(p1, p2), kappa_n(q1, q2), tol) else 1
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_geometric_g1", "schema_version": 3, "points": 2}
assert geometric_order([(1, 1), (4, 2), (2, 2)], [(1, 1), (2, 1), (2, 0)]) == 1   # lesson 08
assert geometric_order([(0, 0), (1, 0), (0, 0)], [(0, 0), (0, 1), (0, 0)]) == 0   # a corner
### BEGIN HIDDEN TESTS
assert geometric_order([(0, 0), (1, 0), (0, 0)], [(0, 1), (1, 0), (0, 0)]) == -1
assert geometric_order([(0, 0), (2, 0), (0, 1)], [(0, 0), (-1, 0), (0, 1)]) == 0  # cusp: k < 0
assert geometric_order([(0, 0), (0, 0), (1, 0)], [(0, 0), (1, 0), (0, 0)]) == 0   # zero tangent
assert geometric_order([(0, 0), (1, 0), (0, 1)], [(0, 0), (0, 0), (1, 0)]) == 0
assert geometric_order([(0, 0, 0), (0, 0, 3), (1, 0, 0)], [(0, 0, 0), (0, 0, 1), (0, 0, 0)]) == 1
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_geometric_g2", "schema_version": 3, "points": 2}
assert geometric_order([(1, 1), (3, 3), (4, 6)], [(1, 1), (3, 3), (7, 9)]) == 2   # task 1
### BEGIN HIDDEN TESTS
# the trap: C1 and b'' = 2 a'' (proportional), yet twice the curvature: not G2
assert geometric_order([(1, 0.5), (1, 1), (0, 1)], [(1, 0.5), (1, 1), (0, 2)]) == 1
# G2 with k = 2: b' = a'/2, b'' = a''/4 + 0.3 a' (not proportional to a'')
_a1, _a2 = np.array([2.0, 1.0]), np.array([-1.0, 3.0])
assert geometric_order([(0, 0), _a1, _a2], [(0, 0), _a1 / 2, _a2 / 4 + 0.3 * _a1]) == 2
assert geometric_order([(0, 0), _a1, _a2], [(0, 0), _a1 / 2, _a2 / 2]) == 1
# 3D, and straight on both sides (zero curvature) with different tangential acceleration
assert geometric_order([(0, 0, 0), (1, 1, 0), (0, 0, 1)],
                       [(0, 0, 0), (2, 2, 0), (0, 0, 4)]) == 2
assert geometric_order([(0, 0), (1, 0), (5, 0)], [(0, 0), (3, 0), (-2, 0)]) == 2
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * Why may `hand_G` be larger than `hand_C`, but (with nonzero tangents) never smaller?
# * Compare your functions with `splinelab.continuity.junction` on the curves of lesson 08.
