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
# # Exercise: validate a mesh, compute its Euler characteristic and genus
#
# The notes require of a polygon mesh that every edge lies on **at most two** faces and every
# vertex on **at least two** edges; lesson 17 adds **consistent orientation**: two faces that
# share an edge walk it in opposite directions. You write a checker for each rule, then the
# Euler characteristic $\chi = V - E + F$ and, for a closed connected orientable surface, the
# genus $g$ from $\chi = 2 - 2g$.
#
# A mesh is given as the number of vertices `n_vertices` and a list `faces` of tuples of
# vertex indices (counter-clockwise seen from outside). Edges are unordered pairs; report an
# edge as the tuple `(a, b)` with `a < b`.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. Every cell must finish within 20 seconds. Run
# *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np

CUBE = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


def directed_edges(face):
    """The directed edges (a, b) around one face, the last one back to the start."""
    return [(face[i], face[(i + 1) % len(face)]) for i in range(len(face))]


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: the notes' two rules (2 points)
#
# Write `crowded_edges(faces)`: the sorted list of edges that lie on **more than two** faces;
# and `lonely_vertices(n_vertices, faces)`: the sorted list of vertices that lie on **fewer
# than two** edges (a vertex no face uses lies on none).

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "rules", "schema_version": 3}
def crowded_edges(faces):
    """Sorted edges (a, b), a < b, on more than two faces."""
    ### BEGIN SOLUTION
    count = {}
    for face in faces:
        for a, b in directed_edges(face):
            key = (min(a, b), max(a, b))
            count[key] = count.get(key, 0) + 1
    return sorted(k for k, c in count.items() if c > 2)
    ### END SOLUTION


def lonely_vertices(n_vertices, faces):
    """Sorted vertices on fewer than two edges."""
    ### BEGIN SOLUTION
    edges = {(min(a, b), max(a, b)) for face in faces for a, b in directed_edges(face)}
    degree = [0] * n_vertices
    for a, b in edges:
        degree[a] += 1
        degree[b] += 1
    return [v for v in range(n_vertices) if degree[v] < 2]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_crowded_edges", "schema_version": 3, "points": 1}
assert crowded_edges(CUBE) == []
assert crowded_edges([(0, 1, 2), (1, 0, 3), (0, 1, 4)]) == [(0, 1)]
### BEGIN HIDDEN TESTS
assert crowded_edges([(0, 1, 2), (1, 0, 3)]) == [], "two faces on an edge are fine"
assert crowded_edges([(0, 1, 2), (1, 0, 3), (0, 1, 4), (2, 1, 5), (1, 2, 6), (2, 1, 7)]) \
    == [(0, 1), (1, 2)]
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_lonely_vertices", "schema_version": 3, "points": 1}
assert lonely_vertices(8, CUBE) == []
assert lonely_vertices(5, [(0, 1, 2)]) == [3, 4]
### BEGIN HIDDEN TESTS
assert lonely_vertices(4, [(3, 1, 2)]) == [0]
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: orientation (2 points)
#
# Write `misoriented_edges(faces)`: the sorted list of edges that two (or more) faces walk in
# the **same** direction. On a consistently oriented mesh it is empty; turn one face of the cube
# inside out and its four edges appear.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "orientation", "schema_version": 3}
def misoriented_edges(faces):
    """Sorted edges (a, b), a < b, walked in the same direction by more than one face."""
    ### BEGIN SOLUTION
    count = {}
    for face in faces:
        for d in directed_edges(face):
            count[d] = count.get(d, 0) + 1
    return sorted({(min(d), max(d)) for d, c in count.items() if c > 1})
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_orientation", "schema_version": 3, "points": 2}
assert misoriented_edges(CUBE) == []
_flipped = CUBE[:3] + [CUBE[3][::-1]] + CUBE[4:]
assert misoriented_edges(_flipped) == [(1, 2), (1, 5), (2, 6), (5, 6)]
### BEGIN HIDDEN TESTS
import splinelab as _sl
from splinelab.mesh.examples import box_cylinder as _box, torus_grid as _torus

for _m in (_box(), _torus(5, 4)):
    _faces = [tuple(f) for f in _m.faces]
    assert misoriented_edges(_faces) == []
    _rng = np.random.default_rng(len(_faces))
    for _k in _rng.choice(len(_faces), 3, replace=False):
        _bad = list(_faces)
        _bad[_k] = _bad[_k][::-1]
        _rep = _sl.mesh.validate(_sl.mesh.Mesh(_m.vertices, _bad))
        _want = sorted({p.where["edge"] for p in _rep.problems
                        if p.kind == "inconsistent orientation"})
        assert misoriented_edges(_bad) == _want
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: Euler characteristic and genus (3 points)
#
# Write `euler_characteristic(n_vertices, faces)` $= V - E + F$ with $V$ = `n_vertices`, $E$
# the number of **distinct** edges and $F$ the number of faces; and `genus(n_vertices, faces)`
# for a closed, connected, orientable mesh: solve $\chi = 2 - 2g$ for $g$ and return an `int`.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "euler", "schema_version": 3}
def euler_characteristic(n_vertices, faces):
    """V - E + F."""
    ### BEGIN SOLUTION
    edges = {(min(a, b), max(a, b)) for face in faces for a, b in directed_edges(face)}
    return n_vertices - len(edges) + len(faces)
    ### END SOLUTION


def genus(n_vertices, faces):
    """g from V - E + F = 2 - 2g (closed, connected, orientable)."""
    ### BEGIN SOLUTION
    return (2 - euler_characteristic(n_vertices, faces)) // 2
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_euler", "schema_version": 3, "points": 2}
assert euler_characteristic(8, CUBE) == 2, "the cube: 8 - 12 + 6"
assert euler_characteristic(4, [(0, 1, 2), (0, 2, 3)]) == 1, "a square cut in two"
### BEGIN HIDDEN TESTS
from splinelab.mesh.examples import box_cylinder as _box, torus_grid as _torus

for _m in (_box(), _torus(5, 4), _torus(4, 3, triangles=True)):
    _faces = [tuple(f) for f in _m.faces]
    assert euler_characteristic(_m.n_vertices, _faces) == _m.euler_characteristic()
    _open = _m.__class__(_m.vertices, _faces[2:])             # two faces removed
    assert euler_characteristic(_m.n_vertices, _faces[2:]) == _open.euler_characteristic()
assert euler_characteristic(6, [(0, 1, 2)]) == 4, "unused vertices count"
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_genus", "schema_version": 3, "points": 1}
assert genus(8, CUBE) == 0
### BEGIN HIDDEN TESTS
from splinelab.mesh.examples import torus_grid as _torus

for _n, _m in ((3, 3), (6, 4), (5, 7)):
    _t = _torus(_n, _m, triangles=_n % 2 == 1)
    _g = genus(_t.n_vertices, [tuple(f) for f in _t.faces])
    assert _g == 1 and isinstance(_g, (int, np.integer))
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * Why does every vertex of a face-list mesh automatically lie on at least two edges, unless
#   no face uses it?
# * Split an edge of the cube (a new vertex in its middle, both faces get it): what happens to
#   $V$, $E$, $F$ and $\chi$?
# * `splinelab.mesh.validate` also reports non-manifold vertices and non-orientable surfaces.
#   Build a Möbius strip from quads and see which of your checks notice it.
