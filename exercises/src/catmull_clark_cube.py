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

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "intro", "schema_version": 3} grading={"forbidden": ["splinelab.mesh.catmull_clark"]}
# # Exercise: one Catmull–Clark step on a cube
#
# Lesson 19 derives the Catmull–Clark rules and works one step on the cube by hand. Here you
# implement that step for any closed quad or polygon mesh given as a vertex array and a list
# of faces (vertex indices, counter-clockwise seen from outside), with numpy only. Do not call
# `splinelab.mesh.catmull_clark`: the tests use it as their reference.
#
# One step, for a mesh with vertices $S$:
#
# * **face point** of each face: the average of its corners;
# * **edge point** of each edge $ab$ with faces 1 and 2 on either side:
#   $(a + b + f_1 + f_2) / 4$;
# * **vertex point** of each old vertex $S$ with valence $n$ (its number of edges):
#   $(Q + 2R + (n - 3) S) / n$, where $Q$ is the average of the face points of its faces and
#   $R$ the average of the *midpoints* of its edges.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. Every cell must finish within 20 seconds. Run
# *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
from collections import Counter

import numpy as np

# the cube [-1, 1]^3: vertex i has x from bit 0, y from bit 1, z from bit 2 (0 -> -1, 1 -> +1)
CUBE_VERTICES = np.array([[-1, -1, -1], [1, -1, -1], [-1, 1, -1], [1, 1, -1],
                          [-1, -1, 1], [1, -1, 1], [-1, 1, 1], [1, 1, 1]], dtype=float)
CUBE_FACES = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]


def mesh_edges(faces):
    """Undirected edges (a, b), a < b, in order of first appearance walking the faces."""
    seen = {}
    for f in faces:
        for i in range(len(f)):
            a, b = f[i], f[(i + 1) % len(f)]
            seen.setdefault((min(a, b), max(a, b)), len(seen))
    return list(seen)


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: face points (1 point)
#
# Write `face_points(vertices, faces)`: an array of shape `(len(faces), 3)`, row $k$ the
# centroid of face $k$.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "face_points", "schema_version": 3}
def face_points(vertices, faces):
    """Centroid of every face, shape (F, 3)."""
    ### BEGIN SOLUTION
    v = np.asarray(vertices, dtype=float)
    return np.array([v[list(f)].mean(axis=0) for f in faces])
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_face_points", "schema_version": 3, "points": 1}
_fp = face_points(CUBE_VERTICES, CUBE_FACES)
assert _fp.shape == (6, 3)
assert np.allclose(_fp[0], [0, 0, -1]) and np.allclose(_fp[5], [1, 0, 0])
### BEGIN HIDDEN TESTS
_v = np.array([[0, 0, 0], [2, 0, 0], [0, 3, 0], [0, 0, 6.0]])
assert np.allclose(face_points(_v, [(0, 2, 1), (1, 2, 3)]), [[2 / 3, 1, 0], [2 / 3, 1, 2]])
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: edge points (2 points)
#
# Write `edge_points(vertices, faces)`: one row per edge of `mesh_edges(faces)`, in that
# order, shape `(E, 3)`. Every edge of a closed mesh lies on exactly two faces.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "edge_points", "schema_version": 3}
def edge_points(vertices, faces):
    """(a + b + f1 + f2) / 4 for every edge of mesh_edges(faces), shape (E, 3)."""
    ### BEGIN SOLUTION
    v = np.asarray(vertices, dtype=float)
    fp = face_points(v, faces)
    edges = mesh_edges(faces)
    index = {e: i for i, e in enumerate(edges)}
    total = np.zeros((len(edges), 3))
    for k, f in enumerate(faces):
        for i in range(len(f)):
            a, b = f[i], f[(i + 1) % len(f)]
            total[index[(min(a, b), max(a, b))]] += fp[k]
    e = np.array(edges)
    return (v[e[:, 0]] + v[e[:, 1]] + total) / 4
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_edge_points", "schema_version": 3, "points": 2}
_ep = edge_points(CUBE_VERTICES, CUBE_FACES)
assert _ep.shape == (12, 3)
# worked in lesson 19: the edge from (1, 1, -1) to (1, 1, 1) goes to (3/4, 3/4, 0)
_i = mesh_edges(CUBE_FACES).index((3, 7))
assert np.allclose(_ep[_i], [0.75, 0.75, 0.0])
### BEGIN HIDDEN TESTS
# every edge point of the cube: two coordinates ±3/4, one 0
assert np.allclose(np.sort(np.abs(_ep), axis=1), [[0, 0.75, 0.75]] * 12)
import splinelab.mesh as _M

for _m in (_M.pyramid(), _M.icosphere(0), _M.cylinder(5)):
    _ref = _M.catmull_clark(_m)
    _got = edge_points(_m.vertices, [tuple(f) for f in _m.faces])
    assert np.allclose(_got, _ref.vertices[_m.n_vertices:_m.n_vertices + _m.n_edges])
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: vertex points (2 points)
#
# Write `vertex_points(vertices, faces)`: the moved position of every old vertex, shape
# `(V, 3)`. Mind that $R$ averages the edge *midpoints*, not the neighbouring vertices.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "vertex_points", "schema_version": 3}
def vertex_points(vertices, faces):
    """(Q + 2R + (n - 3) S) / n for every vertex, shape (V, 3)."""
    ### BEGIN SOLUTION
    v = np.asarray(vertices, dtype=float)
    fp = face_points(v, faces)
    q = np.zeros_like(v)
    n_faces = np.zeros(len(v))
    for k, f in enumerate(faces):
        for i in f:
            q[i] += fp[k]
            n_faces[i] += 1
    r = np.zeros_like(v)
    valence = np.zeros(len(v))
    for a, b in mesh_edges(faces):
        mid = (v[a] + v[b]) / 2
        r[a] += mid
        r[b] += mid
        valence[a] += 1
        valence[b] += 1
    q /= n_faces[:, None]
    r /= valence[:, None]
    n = valence[:, None]
    return (q + 2 * r + (n - 3) * v) / n
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_vertex_points", "schema_version": 3, "points": 2}
_vp = vertex_points(CUBE_VERTICES, CUBE_FACES)
assert _vp.shape == (8, 3)
# worked in lesson 19: the corner (1, 1, 1) moves to 5/9 (1, 1, 1)
assert np.allclose(_vp[7], [5 / 9] * 3)
### BEGIN HIDDEN TESTS
assert np.allclose(_vp, CUBE_VERTICES * 5 / 9)
import splinelab.mesh as _M

for _m in (_M.pyramid(), _M.icosphere(0), _M.cylinder(5)):
    _got = vertex_points(_m.vertices, [tuple(f) for f in _m.faces])
    assert np.allclose(_got, _M.catmull_clark(_m).vertices[:_m.n_vertices])
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task4", "schema_version": 3}
# ## Task 4: the new mesh (4 points)
#
# Write `catmull_clark_step(vertices, faces)` returning `(new_vertices, new_faces)`:
#
# * `new_vertices`: the vertex points (old order), then the edge points (order of
#   `mesh_edges`), then the face points (face order), shape `(V + E + F, 3)`;
# * `new_faces`: for each old face $(v_0, \dots, v_{k-1})$ the $k$ quads
#   $(v_i, e_i, f, e_{i-1})$, where $e_i$ is the index of the edge point of edge $v_i v_{i+1}$
#   and $f$ the index of the face point. They must stay counter-clockwise seen from outside.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "catmull_clark_step", "schema_version": 3}
def catmull_clark_step(vertices, faces):
    """One Catmull–Clark step: (new_vertices, new_faces)."""
    ### BEGIN SOLUTION
    v = np.asarray(vertices, dtype=float)
    edges = mesh_edges(faces)
    index = {e: i for i, e in enumerate(edges)}
    n_v, n_e = len(v), len(edges)
    new_vertices = np.vstack([vertex_points(v, faces), edge_points(v, faces),
                              face_points(v, faces)])
    new_faces = []
    for k, f in enumerate(faces):
        n = len(f)
        e = [n_v + index[(min(f[i], f[(i + 1) % n]), max(f[i], f[(i + 1) % n]))]
             for i in range(n)]
        new_faces += [(f[i], e[i], n_v + n_e + k, e[i - 1]) for i in range(n)]
    return new_vertices, new_faces
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_step_counts", "schema_version": 3, "points": 1}
_nv, _nf = catmull_clark_step(CUBE_VERTICES, CUBE_FACES)
assert np.asarray(_nv).shape == (26, 3), "26 vertices"
assert len(_nf) == 24 and all(len(f) == 4 for f in _nf), "24 quads"
assert len(mesh_edges(_nf)) == 48, "48 edges"

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_step_orientation", "schema_version": 3, "points": 1}
_nv, _nf = catmull_clark_step(CUBE_VERTICES, CUBE_FACES)
_d = Counter((f[i], f[(i + 1) % 4]) for f in _nf for i in range(4))
assert max(_d.values()) == 1 and all(_d[(b, a)] == 1 for a, b in _d), \
    "every edge walked once each way: closed and consistently oriented"
### BEGIN HIDDEN TESTS
# outward: the divergence-theorem volume of the new mesh is positive
_nv = np.asarray(_nv)
_vol = sum(np.linalg.det(_nv[[f[0], f[i], f[i + 1]]]) for f in _nf for i in (1, 2)) / 6
assert _vol > 0
# the same quads as the reference, on other meshes too (any starting corner)
import splinelab.mesh as _M

for _m in (_M.pyramid(), _M.cylinder(5)):
    _v1, _f1 = catmull_clark_step(_m.vertices, [tuple(f) for f in _m.faces])
    assert _M.Mesh(_v1, _f1).canonical().faces == _M.catmull_clark(_m).canonical().faces
### END HIDDEN TESTS

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_step_positions", "schema_version": 3, "points": 2}
_nv, _nf = catmull_clark_step(CUBE_VERTICES, CUBE_FACES)
_nv = np.asarray(_nv)
assert np.allclose(_nv[:8], CUBE_VERTICES * 5 / 9)
assert np.allclose(np.sort(np.abs(_nv[20:]), axis=1), [[0, 0, 1]] * 6)
### BEGIN HIDDEN TESTS
import splinelab.mesh as _M

for _m in (_M.cube(), _M.pyramid(), _M.cylinder(5)):
    _ref = _M.catmull_clark(_m, 2)
    _v1, _f1 = catmull_clark_step(_m.vertices, [tuple(f) for f in _m.faces])
    _v2, _f2 = catmull_clark_step(_v1, _f1)
    _a, _b = np.round(np.asarray(_v2), 9), np.round(_ref.vertices, 9)
    assert _a.shape == _b.shape                      # the same points, in any order
    assert np.allclose(_a[np.lexsort(_a.T)], _b[np.lexsort(_b.T)])
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * After two steps the cube has 98 vertices: check it with your function. How many of them
#   have valence 3?
# * Which of your three point rules does a boundary need to change (lesson 19, the crease
#   rules)?
# * Plot the result (lesson 18's `MeshExplorer` accepts any `splinelab.mesh.Mesh`) and compare
#   it with the limit surface's corner at $\tfrac12(1, 1, 1)$.
