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
# # Exercise: bicubic patches, normals and the two-patch cylinder
#
# Lessons 14 and 15 build surfaces from a $4 \times 4$ geometry net. Here you implement three
# pieces with numpy: the matrix form of a bicubic patch, the unit normal of a Bézier patch, and
# the control points of the notes' open cylinder made of two patches.
#
# A bicubic patch is, coordinate by coordinate, $Q(u, v) = U\,M\,G\,M^T\,V^T$ with
# $U = [u^3, u^2, u, 1]$, $V = [v^3, v^2, v, 1]$, a cubic basis matrix $M$ and the $4 \times 4$
# matrix $G$ of that coordinate. The Bézier and Hermite basis matrices are given below.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. Every cell must finish within 20 seconds. Run
# *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np

BEZIER = np.array([[-1.0, 3.0, -3.0, 1.0],
                   [3.0, -6.0, 3.0, 0.0],
                   [-3.0, 3.0, 0.0, 0.0],
                   [1.0, 0.0, 0.0, 0.0]])
HERMITE = np.array([[2.0, -2.0, 1.0, 1.0],
                    [-3.0, 3.0, -2.0, -1.0],
                    [0.0, 0.0, 1.0, 0.0],
                    [1.0, 0.0, 0.0, 0.0]])


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: a bicubic patch in matrix form (3 points)
#
# Write `bicubic_point(M, G, u, v)`: `M` is a $4 \times 4$ basis matrix, `G` a geometry net of
# shape `(4, 4, d)` (`G[i, j]` is the entry in row $i$, column $j$ of every coordinate's matrix),
# `u` and `v` are numbers in $[0, 1]$. Return $Q(u, v)$ as a float array of shape `(d,)`.
# Row index $i$ goes with $u$, column index $j$ with $v$.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "bicubic_point", "schema_version": 3}
def bicubic_point(M, G, u, v):
    """Q(u, v) = U M G M^T V^T for every coordinate, shape (d,)."""
    ### BEGIN SOLUTION
    G = np.asarray(G, dtype=float)
    U = np.array([u**3, u**2, u, 1.0])
    V = np.array([v**3, v**2, v, 1.0])
    a, b = U @ M, V @ M
    return np.einsum("i,ijd,j->d", a, G, b)
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_bicubic_corners", "schema_version": 3, "points": 1}
_rng = np.random.default_rng(1)
_G = _rng.normal(size=(4, 4, 3))
for (_i, _j), (_u, _v) in {(0, 0): (0, 0), (3, 0): (1, 0), (0, 3): (0, 1), (3, 3): (1, 1)}.items():
    assert np.allclose(bicubic_point(BEZIER, _G, _u, _v), _G[_i, _j]), "a Bézier patch interpolates its corners"
assert np.asarray(bicubic_point(BEZIER, _G, 0.5, 0.5)).shape == (3,)
### BEGIN HIDDEN TESTS
# Hermite: G = [[P00, P01, Pv00, Pv01], [P10, P11, Pv10, Pv11], [Pu.., ...], [twists]]
_H = _rng.normal(size=(4, 4, 2))
for (_i, _j), (_u, _v) in {(0, 0): (0, 0), (1, 0): (1, 0), (0, 1): (0, 1), (1, 1): (1, 1)}.items():
    assert np.allclose(bicubic_point(HERMITE, _H, _u, _v), _H[_i, _j])
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_bicubic_matrix_form", "schema_version": 3, "points": 2}
# a flat net with G[i, j] = (i/3, j/3, 0) is the identity map Q(u, v) = (u, v, 0)
_flat = np.zeros((4, 4, 3))
_flat[..., 0], _flat[..., 1] = np.meshgrid(np.arange(4) / 3, np.arange(4) / 3, indexing="ij")
assert np.allclose(bicubic_point(BEZIER, _flat, 0.3, 0.8), [0.3, 0.8, 0.0])
### BEGIN HIDDEN TESTS
# independent: the Bernstein double sum sum_i sum_j B_i(u) B_j(v) G_ij
from math import comb

def _bern(t):
    return np.array([comb(3, i) * t**i * (1 - t) ** (3 - i) for i in range(4)])

for _ in range(20):
    _G = _rng.normal(size=(4, 4, 3))
    _u, _v = _rng.uniform(0, 1, 2)
    _want = np.einsum("i,ijd,j->d", _bern(_u), _G, _bern(_v))
    assert np.allclose(bicubic_point(BEZIER, _G, _u, _v), _want, atol=1e-12)
# Hermite: the u-derivative at (0, 0) is G[2, 0] (finite differences)
_H = _rng.normal(size=(4, 4, 3))
_e = 1e-6
_du = (bicubic_point(HERMITE, _H, _e, 0.0) - bicubic_point(HERMITE, _H, 0.0, 0.0)) / _e
assert np.allclose(_du, _H[2, 0], atol=1e-4)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: the unit normal of a Bézier patch (3 points)
#
# Write `patch_normal(net, u, v)` for a bicubic Bézier net of shape `(4, 4, 3)`: return the unit
# normal $n = (Q_u \times Q_v)/|Q_u \times Q_v|$ at $(u, v)$, shape `(3,)`. Get the partials from
# the matrix form: $Q_u = U'\,M\,G\,M^T V^T$ with $U' = [3u^2, 2u, 1, 0]$ (and likewise $Q_v$).
# You may assume $Q_u \times Q_v \ne 0$ at the points tested.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "patch_normal", "schema_version": 3}
def patch_normal(net, u, v):
    """(Q_u x Q_v) / |Q_u x Q_v| of a bicubic Bézier patch."""
    ### BEGIN SOLUTION
    G = np.asarray(net, dtype=float)
    U, dU = np.array([u**3, u**2, u, 1.0]), np.array([3 * u**2, 2 * u, 1.0, 0.0])
    V, dV = np.array([v**3, v**2, v, 1.0]), np.array([3 * v**2, 2 * v, 1.0, 0.0])
    qu = np.einsum("i,ijd,j->d", dU @ BEZIER, G, V @ BEZIER)
    qv = np.einsum("i,ijd,j->d", U @ BEZIER, G, dV @ BEZIER)
    n = np.cross(qu, qv)
    return n / np.linalg.norm(n)
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_normal_flat", "schema_version": 3, "points": 1}
# the plane z = 0 with x growing along i and y along j: the normal is +z
_plane = np.zeros((4, 4, 3))
_plane[..., 0], _plane[..., 1] = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
assert np.allclose(patch_normal(_plane, 0.4, 0.7), [0.0, 0.0, 1.0])

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_normal_curved", "schema_version": 3, "points": 2}
_bowl = _plane.copy()
_bowl[..., 2] = (_bowl[..., 0] - 1.5) ** 2 + (_bowl[..., 1] - 1.5) ** 2   # a bowl
_n = patch_normal(_bowl, 0.5, 0.5)
assert np.allclose(_n, [0.0, 0.0, 1.0]), "the bottom of a symmetric bowl"
### BEGIN HIDDEN TESTS
_rng = np.random.default_rng(2)
for _ in range(10):
    _G = _rng.normal(size=(4, 4, 3))
    _u, _v = _rng.uniform(0.1, 0.9, 2)
    _n = np.asarray(patch_normal(_G, _u, _v))
    assert np.isclose(np.linalg.norm(_n), 1.0)
    _h = 1e-6
    _q = lambda a, b: np.einsum("i,ijd,j->d",
                                np.array([a**3, a**2, a, 1]) @ BEZIER, _G,
                                np.array([b**3, b**2, b, 1]) @ BEZIER)
    _qu = (_q(_u + _h, _v) - _q(_u - _h, _v)) / (2 * _h)
    _qv = (_q(_u, _v + _h) - _q(_u, _v - _h)) / (2 * _h)
    _want = np.cross(_qu, _qv)
    assert np.allclose(_n, _want / np.linalg.norm(_want), atol=1e-6)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: the two-patch cylinder (3 points)
#
# The notes' exercise: an open cylinder of radius $r$ and height $h$ about the $z$ axis, from two
# bicubic Bézier patches. Write
#
# * `cylinder_half(r, h)`: the `(4, 4, 3)` net of the half $y \ge 0$. Row index $i$ runs along
#   the arc from $(r, 0)$ to $(-r, 0)$: use the cubic half-circle with control points
#   $(r, 0), (r, kr), (-r, kr), (-r, 0)$ and choose $k$ so that the middle of the arc,
#   $u = 1/2$, lies on the circle. Column index $j$ runs up the height: $z = 0, h/3, 2h/3, h$.
# * `other_half(net)`: the net of the other half, obtained from any half's net by the
#   half-turn about the $z$ axis.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "cylinder", "schema_version": 3}
def cylinder_half(r, h):
    """Bicubic Bézier net of the half cylinder y >= 0 (arc in u, height in v)."""
    ### BEGIN SOLUTION
    k = 4.0 / 3.0                       # y(1/2) = (3/4) k r = r
    ring = np.array([[r, 0.0], [r, k * r], [-r, k * r], [-r, 0.0]])
    net = np.empty((4, 4, 3))
    net[..., :2] = ring[:, None, :]
    net[..., 2] = np.linspace(0.0, h, 4)[None, :]
    return net
    ### END SOLUTION


def other_half(net):
    """The half-turn (x, y, z) -> (-x, -y, z) of a net."""
    ### BEGIN SOLUTION
    out = np.array(net, dtype=float)
    out[..., :2] *= -1.0
    return out
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_cylinder_corners", "schema_version": 3, "points": 1}
_c = np.asarray(cylinder_half(2.0, 5.0))
assert _c.shape == (4, 4, 3)
assert np.allclose([_c[0, 0], _c[3, 0], _c[0, 3], _c[3, 3]],
                   [[2, 0, 0], [-2, 0, 0], [2, 0, 5], [-2, 0, 5]])


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_cylinder_midpoint", "schema_version": 3, "points": 1}
def _bez(net, a, b):   # the tests' own evaluation (independent of your bicubic_point)
    return np.einsum("i,ijd,j->d", np.array([a**3, a**2, a, 1]) @ BEZIER, np.asarray(net),
                     np.array([b**3, b**2, b, 1]) @ BEZIER)


_q = _bez(cylinder_half(1.0, 1.0), 0.5, 0.0)
assert np.allclose(_q, [0.0, 1.0, 0.0]), "the arc's middle lies on the circle"
### BEGIN HIDDEN TESTS
_q = _bez(cylinder_half(3.0, 2.0), 0.5, 1.0)
assert np.allclose(_q, [0.0, 3.0, 2.0])
_net = cylinder_half(1.5, 1.0)
for _u in np.linspace(0, 1, 21):
    _p = _bez(_net, _u, 0.5)
    assert abs(np.hypot(_p[0], _p[1]) / 1.5 - 1) < 0.02, "within 2 % of the radius"
    assert np.isclose(_p[2], 0.5)
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_cylinder_other_half", "schema_version": 3, "points": 1}
_rng = np.random.default_rng(3)
_g = _rng.normal(size=(4, 4, 3))
_g0 = _g.copy()
_o = np.asarray(other_half(_g))
assert np.allclose(_o[..., 0], -_g[..., 0]) and np.allclose(_o[..., 1], -_g[..., 1])
assert np.allclose(_o[..., 2], _g[..., 2])
### BEGIN HIDDEN TESTS
assert np.array_equal(_g, _g0), "other_half must not modify its input"
_a = np.asarray(cylinder_half(1.0, 2.0))
_b = np.asarray(other_half(_a))
assert np.allclose(_a[-1], _b[0]) and np.allclose(_b[-1], _a[0]), "the halves meet at both seams"
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * Your cylinder bulges: by how much, at most? (Sample `bicubic_point` densely, or derive
#   $x(t)^2 + y(t)^2$ in SymPy.) Is the join of the two halves C1?
# * Where on a patch can $Q_u \times Q_v$ vanish? What does lesson 14 do there?
# * With the Hermite matrix, which entries of $G$ hold the corners, the tangents and the twists?
