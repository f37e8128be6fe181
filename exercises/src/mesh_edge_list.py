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
# # Exercise: from face-vertex to an edge list
#
# Lesson 17 stores a mesh in several ways. The face-vertex form is what files and graphics
# hardware use: a vertex list and, for each face, its vertex indices in counter-clockwise
# order. It does not store edges, so "which faces share this edge?" needs a search through the
# whole mesh. The edge-list form of the notes fixes that: a list of edges, each with its two
# vertices and pointers to its one or two faces, and each face as a list of edges.
#
# You build the edge list from the faces, in three steps.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. Every cell must finish within 20 seconds. Run
# *Kernel → Restart and run all* before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np

# a cube: 8 vertices, 6 quads, counter-clockwise seen from outside
CUBE = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: the edges (3 points)
#
# Write `edges_of(faces)`: `faces` is a list of tuples of vertex indices. A face
# $(v_0, \dots, v_{k-1})$ has the edges $\{v_0, v_1\}, \{v_1, v_2\}, \dots, \{v_{k-1}, v_0\}$
# (do not forget the last one, back to the start). Return every edge once, as an integer
# array of shape `(E, 2)` with the smaller vertex first in each row, numbered in order of
# **first appearance**: walk the faces in order, and each face's edges in order; an edge gets
# the next number the first time you meet it.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "edges_of", "schema_version": 3}
def edges_of(faces):
    """(E, 2) undirected edges (a < b) in order of first appearance."""
    ### BEGIN SOLUTION
    seen = {}
    for face in faces:
        for i in range(len(face)):
            a, b = face[i], face[(i + 1) % len(face)]
            seen.setdefault((min(a, b), max(a, b)), len(seen))
    return np.array(list(seen), dtype=int).reshape(-1, 2)
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_edges_square", "schema_version": 3, "points": 1}
_E = edges_of([(0, 1, 2, 3)])
assert isinstance(_E, np.ndarray) and _E.shape == (4, 2), "shape (E, 2)"
assert _E.tolist() == [[0, 1], [1, 2], [2, 3], [0, 3]], "the last edge closes the face"

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_edges_order", "schema_version": 3, "points": 2}
# two triangles sharing the edge {0, 2}: it is met first in face 0, as its third edge
assert edges_of([(0, 1, 2), (0, 2, 3)]).tolist() == [[0, 1], [1, 2], [0, 2], [2, 3], [0, 3]]
assert len(edges_of(CUBE)) == 12
### BEGIN HIDDEN TESTS
from splinelab.mesh import Mesh as _Mesh
from splinelab.mesh.examples import box_cylinder as _box, torus_grid as _torus

for _m in (_box(), _torus(5, 4), _torus(4, 3, triangles=True)):
    _faces = [tuple(f) for f in _m.faces]
    assert np.array_equal(edges_of(_faces), _m.edges), "first-appearance order"
_rng = np.random.default_rng(4)
_faces = [tuple(_rng.permutation(9)[:_rng.integers(3, 6)].tolist()) for _ in range(12)]
assert np.array_equal(edges_of(_faces), _Mesh(np.zeros((9, 3)), _faces).edges)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: the faces of each edge (3 points)
#
# Write `edge_faces(faces, edges)`: for every row of `edges` (your result from task 1), the
# faces that contain that edge, as an integer array of shape `(E, 2)`: the first face (in face
# order) in column 0, the second in column 1, and **-1** where an edge has only one face (it is
# on the boundary). You may assume no edge is on more than two faces. Aim for one pass over the
# faces (a dictionary from edge to row), not a search per edge.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "edge_faces", "schema_version": 3}
def edge_faces(faces, edges):
    """(E, 2) the one or two faces of each edge, -1 where missing."""
    ### BEGIN SOLUTION
    row = {(int(a), int(b)): i for i, (a, b) in enumerate(np.asarray(edges).tolist())}
    out = np.full((len(row), 2), -1, dtype=int)
    for f, face in enumerate(faces):
        for i in range(len(face)):
            a, b = face[i], face[(i + 1) % len(face)]
            e = row[(min(a, b), max(a, b))]
            out[e, 0 if out[e, 0] < 0 else 1] = f
    return out
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_edge_faces_pair", "schema_version": 3, "points": 1}
_faces = [(0, 1, 2), (0, 2, 3)]
_E = np.array([[0, 1], [1, 2], [0, 2], [2, 3], [0, 3]])   # the edges in first-appearance order
_EF = edge_faces(_faces, _E)
assert isinstance(_EF, np.ndarray) and _EF.shape == (5, 2)
assert _EF.tolist() == [[0, -1], [0, -1], [0, 1], [1, -1], [1, -1]]

# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_edge_faces_general", "schema_version": 3, "points": 2}
from splinelab.mesh import Mesh as _Mesh

_EF = edge_faces(CUBE, _Mesh(np.zeros((8, 3)), CUBE).edges)
assert (_EF >= 0).all(), "a closed cube: every edge has two faces"
### BEGIN HIDDEN TESTS
from splinelab.mesh.examples import box_cylinder as _box, torus_grid as _torus


def _brute(faces, edges):
    out = []
    for a, b in np.asarray(edges).tolist():
        fs = [f for f, face in enumerate(faces)
              if any({face[i], face[(i + 1) % len(face)]} == {a, b} for i in range(len(face)))]
        out.append((fs + [-1, -1])[:2])
    return out


for _m in (_box(), _torus(4, 3, triangles=True)):
    _faces = [tuple(f) for f in _m.faces][3:]          # with a hole: boundary edges too
    _E = _Mesh(_m.vertices, _faces).edges
    assert edge_faces(_faces, _E).tolist() == _brute(_faces, _E)
# the rows follow the edges given, whatever their order
_E = _Mesh(np.zeros((8, 3)), CUBE).edges[::-1]
assert edge_faces(CUBE, _E).tolist() == _brute(CUBE, _E)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: each face as a list of edges (2 points)
#
# Write `face_edges(faces, edges)`: for each face a list of edge numbers (rows of `edges`), in
# order around the face: entry `i` is the edge from vertex `i` to vertex `i + 1` (the last one
# back to vertex 0). This is how the notes' edge-list scheme stores a polygon.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "face_edges", "schema_version": 3}
def face_edges(faces, edges):
    """For each face, the row numbers of its edges in order around it."""
    ### BEGIN SOLUTION
    row = {(int(a), int(b)): i for i, (a, b) in enumerate(np.asarray(edges).tolist())}
    return [[row[(min(face[i], face[(i + 1) % len(face)]), max(face[i], face[(i + 1) % len(face)]))]
             for i in range(len(face))] for face in faces]
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_face_edges", "schema_version": 3, "points": 2}
_faces = [(0, 1, 2), (0, 2, 3)]
_E = np.array([[0, 1], [1, 2], [0, 2], [2, 3], [0, 3]])
assert [list(map(int, x)) for x in face_edges(_faces, _E)] == [[0, 1, 2], [2, 3, 4]]
### BEGIN HIDDEN TESTS
from splinelab.mesh import Mesh as _Mesh
from splinelab.mesh.examples import box_cylinder as _box

for _faces in ([tuple(f) for f in _box().faces], CUBE):
    _E = _Mesh(np.zeros((10, 3)), _faces).edges[::-1]   # any numbering of the rows
    _FE = face_edges(_faces, _E)
    assert len(_FE) == len(_faces)
    for _face, _ids in zip(_faces, _FE):
        _n = len(_face)
        assert [sorted(_E[i].tolist()) for i in _ids] == \
            [sorted((_face[i], _face[(i + 1) % _n])) for i in range(_n)]
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * With your three arrays, which of the notes' queries are now one lookup (the faces of an
#   edge, the vertices of an edge, the edges of a face), and which still need a scan of the
#   whole edge list (the edges of a vertex)? Compare with `touched` in lesson 17's table.
# * A closed triangle mesh has $3F = 2E$. Check it on `splinelab.mesh.examples.box_cylinder()`.
# * What would you add so that the edges of a vertex are one lookup too?
