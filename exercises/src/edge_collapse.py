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
# # Exercise: links, the link condition and edge collapse
#
# Lesson 18 collapses an edge $ab$ of a triangle mesh by merging $b$ into $a$: the two
# triangles on the edge disappear, and $V$, $E$, $F$ drop by 1, 3 and 2. The collapse keeps the
# surface a surface exactly when the **link condition** holds,
# $$Lk(a) \cap Lk(b) = Lk(ab),$$
# where the link $Lk(a)$ of a vertex is the ring around it (the vertices of the triangles at
# $a$ other than $a$, and the edges of those triangles opposite $a$), and the link $Lk(ab)$ of an
# edge is the set of tips: the third corners of the triangles on $ab$. Vertices **and** edges
# are compared.
#
# A mesh is a list `faces` of triangles, each a tuple of three vertex indices
# (counter-clockwise seen from outside). Write edges as `frozenset({u, v})`.
#
# **How this is graded.** Fill in every cell that says `YOUR CODE HERE` (delete the
# `raise NotImplementedError()` line). Each test cell is worth its own points; more tests than
# the ones you see run at grading time. Do not use `splinelab` in your answers (the tests compare
# against it). Every cell must finish within 20 seconds. Run *Kernel → Restart and run all*
# before you hand in.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "setup", "schema_version": 3}
import numpy as np

TET = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]
# the octahedron: 0, 1, 3, 4 around the equator, 2 on top, 5 below
OCTA = [(0, 1, 2), (1, 3, 2), (3, 4, 2), (4, 0, 2),
        (1, 0, 5), (3, 1, 5), (4, 3, 5), (0, 4, 5)]


# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task1", "schema_version": 3}
# ## Task 1: the link of a vertex (2 points)
#
# Write `vertex_link(faces, a)` returning `(vertices, edges)`: the set of vertices of the
# triangles at `a` other than `a`, and the set of their edges opposite `a` (as frozensets).
# On the tetrahedron, `vertex_link(TET, 0)` is `({1, 2, 3}, {frozenset({1, 2}), ...})`.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "vertex_link", "schema_version": 3}
def vertex_link(faces, a):
    """Lk(a): (vertices, edges) of the ring of triangles around vertex a."""
    ### BEGIN SOLUTION
    ring = [frozenset(f) - {a} for f in faces if a in f]
    return set().union(*ring), set(ring)
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_vertex_link", "schema_version": 3, "points": 2}
_v, _e = vertex_link(TET, 0)
assert _v == {1, 2, 3}, "the other three vertices"
assert _e == {frozenset({1, 2}), frozenset({1, 3}), frozenset({2, 3})}, "the opposite edges"
### BEGIN HIDDEN TESTS
_v, _e = vertex_link(OCTA, 2)
assert _v == {0, 1, 3, 4}
assert _e == {frozenset(p) for p in [(0, 1), (1, 3), (3, 4), (4, 0)]}
import splinelab as _sl

_ico = [tuple(map(int, f)) for f in _sl.mesh.icosphere(1).faces]
for _a in (0, 5, 17, 41):
    _v, _e = vertex_link(_ico, _a)
    _ring = [f for f in _ico if _a in f]
    assert len(_v) == len(_ring) == len(_e)          # a closed ring: as many vertices as edges
    assert all(len(_x) == 2 and _a not in _x for _x in _e)
    assert set().union(*_e) == _v
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task2", "schema_version": 3}
# ## Task 2: the link of an edge (1 point)
#
# Write `edge_link(faces, a, b)` returning the set of tips: for every triangle that contains
# both `a` and `b`, its third vertex. Raise `ValueError` if no triangle contains both.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "edge_link", "schema_version": 3}
def edge_link(faces, a, b):
    """Lk(ab): the third corners of the triangles on the edge ab."""
    ### BEGIN SOLUTION
    tips = {v for f in faces if a in f and b in f for v in f} - {a, b}
    if not tips:
        raise ValueError(f"({a}, {b}) is not an edge of any triangle")
    return tips
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_edge_link", "schema_version": 3, "points": 1}
assert edge_link(TET, 0, 1) == {2, 3}
assert edge_link(OCTA, 0, 2) == {1, 4}
### BEGIN HIDDEN TESTS
# the triangular bipyramid: apexes 0 and 4, equator 1, 2, 3
_BIPY = [(0, 1, 2), (0, 2, 3), (0, 3, 1), (4, 2, 1), (4, 3, 2), (4, 1, 3)]
assert edge_link(_BIPY, 1, 2) == {0, 4}              # 3 is a common neighbour, not a tip
assert edge_link(_BIPY, 0, 1) == {2, 3}
_raised = False
try:
    edge_link(OCTA, 2, 5)                            # the two poles: not an edge
except ValueError:
    _raised = True
assert _raised, "a pair that is not an edge raises ValueError"
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task3", "schema_version": 3}
# ## Task 3: the link condition (2 points)
#
# Write `link_condition(faces, a, b)`: `True` exactly when $Lk(a) \cap Lk(b) = Lk(ab)$. The
# link of an edge has no edges, so this means: the shared vertices of the two vertex links are
# the tips, **and** the two vertex links share no edge.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "link_condition", "schema_version": 3}
def link_condition(faces, a, b):
    """Lk(a) ∩ Lk(b) = Lk(ab), vertices and edges compared."""
    ### BEGIN SOLUTION
    (va, ea), (vb, eb) = vertex_link(faces, a), vertex_link(faces, b)
    return va & vb == edge_link(faces, a, b) and not (ea & eb)
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_link_condition", "schema_version": 3, "points": 2}
assert link_condition(OCTA, 0, 2), "an octahedron edge may collapse"
assert not link_condition(TET, 0, 1), "the links of 0 and 1 share the edge {2, 3}"
### BEGIN HIDDEN TESTS
import splinelab as _sl

_ico = [tuple(map(int, f)) for f in _sl.mesh.icosphere(1).faces]
_edges = {frozenset(e) for f in _ico for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0]))}
assert all(link_condition(_ico, *sorted(e)) for e in _edges)
assert not any(link_condition(TET, a, b) for a in range(4) for b in range(a + 1, 4))
_BIPY = [(0, 1, 2), (0, 2, 3), (0, 3, 1), (4, 2, 1), (4, 3, 2), (4, 1, 3)]
assert not link_condition(_BIPY, 1, 2)               # a common neighbour that is not a tip
assert link_condition(_BIPY, 0, 1)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task4", "schema_version": 3}
# ## Task 4: collapse an edge (2 points)
#
# Write `collapse(faces, a, b)` returning the new face list after merging `b` into `a`:
#
# * raise `ValueError` if the link condition fails;
# * replace `b` by `a` in every triangle and drop the triangles that now hold `a` twice
#   (the two on the edge); keep every other triangle, with its corners in the same order;
# * vertex `b` disappears: every index above `b` goes down by one.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "collapse", "schema_version": 3}
def collapse(faces, a, b):
    """The face list after merging vertex b into vertex a (indices above b shift down)."""
    ### BEGIN SOLUTION
    if not link_condition(faces, a, b):
        raise ValueError(f"collapsing ({a}, {b}) breaks the link condition")
    out = []
    for f in faces:
        g = [a if v == b else v for v in f]
        if len(set(g)) < 3:
            continue
        out.append(tuple(v - (v > b) for v in g))
    return out
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_collapse", "schema_version": 3, "points": 2}
_new = collapse(OCTA, 0, 2)
assert len(_new) == 6, "two triangles fewer"
assert max(max(f) for f in _new) == 4 and {v for f in _new for v in f} == set(range(5)), \
    "five vertices, numbered 0 to 4"
_raised = False
try:
    collapse(TET, 0, 1)
except ValueError:
    _raised = True
assert _raised, "the tetrahedron refuses"
### BEGIN HIDDEN TESTS
import splinelab as _sl


def _norm(f):
    _k = f.index(min(f))
    return tuple(f[_k:]) + tuple(f[:_k])             # same cycle, smallest index first


_mesh = _sl.mesh.icosphere(1)
_ico = [tuple(map(int, f)) for f in _mesh.faces]
_pairs = [tuple(map(int, e)) for e in _mesh.edges[::40]]
for _a, _b in _pairs + [(b, a) for a, b in _pairs]:
    _want = _sl.mesh.collapse_edge(_mesh, _a, _b)
    assert sorted(map(_norm, collapse(_ico, _a, _b))) == \
        sorted(_norm(tuple(map(int, f))) for f in _want.faces)
assert sorted(map(_norm, collapse(OCTA, 2, 0))) == sorted(
    _norm(tuple(map(int, f))) for f in _sl.mesh.collapse_edge(
        _sl.mesh.Mesh(np.vstack([np.eye(3), -np.eye(3)]), OCTA), 2, 0).faces)
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "task5", "schema_version": 3}
# ## Task 5: the counts (1 point)
#
# Write `counts(faces)` returning `(V, E, F)`: the number of distinct vertices used, of distinct
# (undirected) edges and of faces. Then confirm on the octahedron that a collapse lowers them by
# 1, 3 and 2 and keeps $V - E + F$.

# %% slideshow={"slide_type": "-"} nbgrader={"grade": false, "solution": true, "locked": false, "grade_id": "counts", "schema_version": 3}
def counts(faces):
    """(V, E, F) of a face list."""
    ### BEGIN SOLUTION
    edges = {frozenset((f[i], f[(i + 1) % len(f)])) for f in faces for i in range(len(f))}
    return len({v for f in faces for v in f}), len(edges), len(faces)
    ### END SOLUTION


# %% slideshow={"slide_type": "-"} nbgrader={"grade": true, "solution": false, "locked": true, "grade_id": "test_counts", "schema_version": 3, "points": 1}
assert counts(TET) == (4, 6, 4)
assert counts(OCTA) == (6, 12, 8)
### BEGIN HIDDEN TESTS
import splinelab as _sl

for _lv in (0, 1, 2):
    _m = _sl.mesh.icosphere(_lv)
    assert counts([tuple(map(int, f)) for f in _m.faces]) == (_m.n_vertices, _m.n_edges,
                                                              _m.n_faces)
assert counts([(0, 1, 2), (0, 2, 3, 4)]) == (5, 6, 2)   # mixed polygons, one shared edge
assert counts([(7, 8, 9)]) == (3, 3, 1)                 # only the vertices that are used
### END HIDDEN TESTS

# %% [markdown] slideshow={"slide_type": "slide"} nbgrader={"grade": false, "solution": false, "locked": true, "grade_id": "check", "schema_version": 3}
# ## Check yourself
#
# * The octahedron's edge $\{0, 2\}$ collapses to a solid with 5 vertices. Which solid is it, and
#   does every one of its edges satisfy the link condition?
# * Why is "the two ends share no neighbour other than the tips" not enough on a tetrahedron?
