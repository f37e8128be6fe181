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

# %% [markdown] slideshow={"slide_type": "slide"}
# # 17 · Polygon meshes and how to store them
#
# **Objectives.** After this lesson you can
#
# 1. state what makes a collection of polygons a mesh, and check it (every edge on at most two
#    faces, every vertex on at least two edges, connected, manifold, consistently oriented);
# 2. store one mesh, the notes' *box-cylinder*, in seven ways: polygon lists, face-vertex,
#    edge lists, vertex-vertex, winged-edge, render-dynamic and half-edge;
# 3. say exactly what each scheme keeps and loses when you convert into it and back;
# 4. derive each scheme's storage as a formula in V, E, F and check it against the bytes of
#    real arrays;
# 5. predict which of the notes' queries are cheap or expensive in each scheme, and confirm it
#    by *counting* the elements each query reads on a small and a large mesh;
# 6. compute the Euler characteristic V − E + F and the genus.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: the whole lecture is one trade-off. Every scheme stores the same surface;
# they differ in which relations between vertices, edges and faces are written down and
# which must be searched for. Writing a relation down costs bytes and makes a query cheap.
# The measurements at the end make the notes' qualitative claims quantitative, and correct
# one of them.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import io

import numpy as np
import sympy as sp

import splinelab as sl
from splinelab.lesson import check, check_close, check_equal
from splinelab.mesh import Mesh, validate
from splinelab.mesh.examples import box_cylinder, torus_grid
from splinelab.mesh.measure import comparison_table, growth
from splinelab.mesh.representations import (QUERIES, REPRESENTATIONS, EdgeList, FaceVertex,
                                            HalfEdge, PolygonList, RenderDynamic, VertexVertex,
                                            WingedEdge, convert, renumber_by_first_appearance)

rng = np.random.default_rng(17)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## What counts as a mesh
#
# A polygon mesh is a set of vertices, edges and polygons (faces) glued along common edges
# into one surface. The notes ask for three things: the pieces are **connected**, every edge
# lies on **at most two** polygons, and every vertex lies on **at least two** edges. Two more
# conditions make a surface something you can walk around in a pointer structure:
#
# * **manifold**: the faces around each vertex form a single fan (no two cones touching at a tip);
# * **consistently oriented**: each face lists its vertices counter-clockwise seen from outside,
#   so two neighbouring faces walk their shared edge in *opposite* directions.
#
# `sl.mesh.validate` checks all of them and says where each one fails.

# %% slideshow={"slide_type": "fragment"}
box = box_cylinder()
report = validate(box)
report

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(report.ok and report.closed and report.manifold and report.oriented,
      "the box-cylinder is a closed, manifold, consistently oriented mesh")
check_equal((box.n_vertices, box.n_edges, box.n_faces), (10, 24, 16), "V = 10, E = 24, F = 16")
check(report.euler_characteristic == 2 and report.genus == 0, "χ = 2, genus 0");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The box-cylinder, reconstructed
#
# The notes show a "four-sided box" with vertices 0–9 in which "The last two vertices, 8 and 9
# at the top and bottom center of the "box-cylinder", have four connected vertices rather than
# five". That fixes
# the mesh: the caps are fans of four triangles around 8 and 9; the other vertices have five
# neighbours only if each side square is cut by one diagonal and all four diagonals turn the
# same way (two ring neighbours + one vertical + one diagonal + one centre = 5). So V = 10,
# E = 4·6 = 24 (top and bottom rings, verticals, diagonals, two sets of spokes), F = 16.

# %% slideshow={"slide_type": "subslide"}
vv = VertexVertex.from_mesh(box)
print("neighbours of each vertex (counter-clockwise from outside):")
for v in range(10):
    print(
        f"  {v}:",
        [
            int(w)
            for w in vv.neighbours[vv.offsets[v] : vv.offsets[v + 1]]
        ],
    )

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal([len(vv.vertex_edges(v)) for v in range(10)], [5] * 8 + [4, 4],
            "vertices 0–7 have five neighbours, the centres 8 and 9 four (as the notes say)")
tri = box.triangles()
volume = np.einsum("ij,ij->i", box.vertices[tri[:, 0]],
                   np.cross(box.vertices[tri[:, 1]], box.vertices[tri[:, 2]])).sum() / 6
check_close(volume, 1.0, "the outward faces enclose the unit box (divergence theorem)");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Seven ways to store it
#
# | scheme | what is written down |
# | --- | --- |
# | polygon list | each polygon as the coordinates of its corners |
# | face-vertex | one vertex list; faces as index lists; each vertex's face list |
# | edge list | vertex list; edges with 2 vertices and 1–2 faces; faces as edge lists |
# | vertex-vertex | each vertex's neighbours, in rotation order; faces *implicit* |
# | winged-edge | per edge: 2 vertices, 2 faces, 4 *wing* edges; vertex and face edge lists |
# | render-dynamic | face→vertices, vertex→faces, edge→(vertices, faces); no wings |
# | half-edge | per directed half: start vertex, face on its left, next half; twin = h xor 1 |
#
# All seven share one interface (`vertex_edges`, `edge_faces`, `vertex_faces`,
# `edge_vertices`, `face_edges`, `face_vertices`, `move_vertex`) and count the elements
# each query reads in `touched`.

# %% slideshow={"slide_type": "subslide"}
reps = {cls.name: cls.from_mesh(box) for cls in REPRESENTATIONS}
for name, rep in reps.items():
    arrays = ", ".join(
        f"{k} {tuple(a.shape)}" for k, a in rep.arrays().items()
    )
    print(f"{name:15s} {rep.nbytes:5d} bytes: {arrays}")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### One edge in winged-edge and half-edge form
#
# Edge 0 of the box-cylinder runs from vertex 4 to vertex 5 along the bottom. In winged-edge
# form it carries its two faces (left of 4→5 and right of it) and the four edges that meet it
# in those faces, its "wings"; in half-edge form it is two directed halves 0 and 1.

# %% slideshow={"slide_type": "subslide"}
we, he = reps["winged-edge"], reps["half-edge"]
print(
    "vertices",
    we.edge_vertex[0],
    "faces (left, right)",
    we.edge_face[0],
    "wings (left prev, left next, right prev, right next)",
    we.wings[0],
)
print(
    "half 0: from",
    he.origin[0],
    "face",
    he.face[0],
    "next",
    he.next[0],
    "| half 1: from",
    he.origin[1],
    "face",
    he.face[1],
    "next",
    he.next[1],
)
# %% slideshow={"slide_type": "skip"} tags=["check"]
left, right = (box.faces[f] for f in we.edge_face[0])
check((4, 5) in [(left[i], left[(i + 1) % 3]) for i in range(3)]
      and (5, 4) in [(right[i], right[(i + 1) % 3]) for i in range(3)],
      "the left face walks 4 → 5, the right face 5 → 4")
lp, ln, rp, rn = (set(box.edges[w].tolist()) for w in we.wings[0])
check(4 in lp and 5 in ln and 5 in rp and 4 in rn, "the four wings meet edge 0 at the right ends")
check(he.origin[he.next[0]] == he.origin[1], "the next half starts where half 0 ends");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Lossless, precisely
#
# Converting a mesh into a scheme and back must give the same mesh, *as far as the scheme can
# store it*:
#
# * **face-vertex, edge list, winged-edge, render-dynamic, half-edge**: exactly the same
#   vertices, faces, face order and starting corners.
# * **polygon list**: there are no vertex numbers, only coordinates. Vertices come back
#   numbered in the order the faces first use them (unused vertices vanish, and two vertices
#   at the same position cannot be told apart).
# * **vertex-vertex**: faces are not stored; traversal finds them in its own order, each
#   starting at its own corner. The *canonical form* (each face rotated to its smallest vertex,
#   faces sorted) is the same.

# %% slideshow={"slide_type": "subslide"}
shuffled = Mesh(
    box.vertices,
    [
        f[k:] + f[:k]
        for f, k in zip(box.faces[::-1], rng.integers(0, 3, 16))
    ],
)
back = {
    cls.name: cls.from_mesh(shuffled).to_mesh()
    for cls in REPRESENTATIONS
}
print({name: m == shuffled for name, m in back.items()})

# %% slideshow={"slide_type": "skip"} tags=["check"]
exact = [c.name for c in REPRESENTATIONS if c not in (PolygonList, VertexVertex)]
check(all(back[name] == shuffled for name in exact),
      "face-vertex, edge list, winged-edge, render-dynamic, half-edge: the very same mesh")
check(back["polygon list"] == renumber_by_first_appearance(shuffled),
      "polygon list: the same mesh, renumbered by first appearance")
check(back["vertex-vertex"].canonical() == shuffled.canonical()
      and back["vertex-vertex"] != shuffled,
      "vertex-vertex: the same canonical form, not the same face order")
check(convert(convert(reps["half-edge"], WingedEdge), EdgeList).to_mesh() == box,
      "half-edge → winged-edge → edge list gives the box-cylinder back");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Storage, derived
#
# Count what each scheme stores: 8 bytes per coordinate (3 per vertex), 4 per index. Let C be
# the number of corners (the sum of the face sizes) and B the number of boundary edges; a list
# of lists costs its entries plus one offset per list plus one. On a closed triangle mesh
# every face has 3 corners and every edge 2 faces, so C = 3F = 2E; with V − E + F = χ:

# %% slideshow={"slide_type": "subslide"}
V, E, F, C, B, chi = sp.symbols("V E F C B chi", integer=True)
coords = 24 * V
formula = {
    "polygon list": 24 * C + 4 * (F + 1),
    "face-vertex": coords + 4 * ((F + 1) + C + (V + 1) + C),
    "edge list": coords + 4 * (2 * E + 2 * E + (F + 1) + C),
    "vertex-vertex": coords + 4 * ((V + 1) + 2 * E + B),
    "winged-edge": coords
    + 4 * (8 * E + (V + 1) + 2 * E + (F + 1) + C),
    "render-dynamic": coords
    + 4 * ((F + 1) + C + (V + 1) + C + 4 * E),
    "half-edge": coords + 4 * (6 * E + V + F),
}

# %% slideshow={"slide_type": "subslide"}
closed_tri = sp.solve([sp.Eq(3 * F, 2 * E), sp.Eq(V - E + F, chi)],
                      [E, F], dict=True)[0]
print(closed_tri)
in_V = {k: sp.expand(f.subs({C: 2 * E, B: 0}).subs(closed_tri))
        for k, f in formula.items()}
for k, f in in_V.items():
    print(f"{k:15s} {f}")

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(closed_tri, {E: 3 * V - 3 * chi, F: 2 * V - 2 * chi},
            "closed triangle mesh: E = 3(V − χ), F = 2(V − χ)")
torus = torus_grid(10, 8, triangles=True)
check(all(cls.from_mesh(mesh).nbytes == in_V[cls.name].subs({V: mesh.n_vertices, chi: x})
          for mesh, x in [(box, 2), (torus, 0)] for cls in REPRESENTATIONS),
      "each formula is the byte count of the real arrays (box-cylinder χ = 2, torus χ = 0)")
holed = Mesh(torus.vertices, torus.faces[2:])                # a torus with two faces removed
hv = {V: holed.n_vertices, E: holed.n_edges, F: holed.n_faces,
      C: sum(map(len, holed.faces)), B: validate(holed).boundary_edges}
check(all(cls.from_mesh(holed).nbytes == formula[cls.name].subs(hv) for cls in REPRESENTATIONS),
      "the general formulas hold with a boundary too");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The notes' storage claims, checked
#
# "VV meshes benefit from small storage space": for every closed triangle mesh
# (V ≥ 4) vertex-vertex is the smallest. "Render dynamic meshes require slightly less storage
# space than standard winged-edge meshes": against the winged-edge of the notes' figure
# (vertices and faces list *all* their edges) render-dynamic is smaller by 48V − 96 bytes,
# about 27 %, which is more than "slightly". But Baumgart's minimal winged-edge keeps only
# *one* edge per vertex and per face (the wings give the rest); then it needs
# 132V − 208 bytes, and render-dynamic (132V − 200) is **not** smaller: the two are the same
# size up to two list offsets. The claim depends on which winged-edge you mean.

# %% slideshow={"slide_type": "subslide"}
Vn = sp.Symbol("V", integer=True, positive=True)
sizes = {k: f.subs({chi: 2, V: Vn}) for k, f in in_V.items()}
saving = sp.expand(sizes["winged-edge"] - sizes["render-dynamic"])
ratio = sp.limit(
    sizes["render-dynamic"] / sizes["winged-edge"], Vn, sp.oo
)
print(
    "winged-edge minus render-dynamic:",
    saving,
    "| ratio as V grows:",
    ratio,
)
baumgart = (
    (coords + 4 * (8 * E + V + F))
    .subs(closed_tri)
    .subs({chi: 2, V: Vn})
)
print("minimal winged-edge:", sp.expand(baumgart))
print("render-dynamic:", sizes["render-dynamic"])

# %% slideshow={"slide_type": "skip"} tags=["check"]
diffs = {k: sp.Poly(f - sizes["vertex-vertex"], Vn) for k, f in sizes.items()
         if k != "vertex-vertex"}                # every size is linear in V
check(all(d.all_coeffs()[0] > 0 and d.as_expr().subs(Vn, 4) > 0 for d in diffs.values()),
      "vertex-vertex is the smallest scheme for every closed triangle mesh (V ≥ 4)")
check_equal(saving, 48 * Vn - 96, "render-dynamic saves 48V − 96 bytes on the notes' winged-edge")
check_equal(ratio, sp.Rational(11, 15), "… about 27 % for large meshes: more than 'slightly'")
check_equal(sizes["render-dynamic"] - baumgart, 8,
            "against the minimal winged-edge, render-dynamic is 8 bytes larger, not smaller");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The queries, measured
#
# The notes list the operations a mesh must support (the edges of a vertex, the faces of an
# edge or a vertex, the vertices of an edge, the edges of a polygon) and say which schemes make
# them easy. Instead of arguing, count: every query records how many stored elements it reads.
# Run each query on the same random sample of elements of a small and a 4× larger torus: work
# that stays the same is **constant**; work that grows with the mesh means the scheme had to
# search.

# %% slideshow={"slide_type": "subslide"} tags=["hide-input"]
small_mesh = torus_grid(12, 12, triangles=True)
large_mesh = torus_grid(24, 24, triangles=True)
small = comparison_table(small_mesh, n_samples=6, seed=1)
large = comparison_table(large_mesh, n_samples=6, seed=1)
kind = growth(small, large, large_mesh.n_faces / small_mesh.n_faces)
short = {
    "vertex_edges": "v→E",
    "edge_faces": "e→F",
    "vertex_faces": "v→F",
    "edge_vertices": "e→V",
    "face_edges": "f→E",
    "face_vertices": "f→V",
    "move_vertex": "move",
}
print(
    f"elements read per query, torus with F = {large_mesh.n_faces}"
    " (* = grows with the mesh)"
)
print(
    f"{'scheme':15s} {'bytes':>7s} "
    + " ".join(f"{short[q]:>8s}" for q in QUERIES)
)
for row in large:
    cells = [
        f"{row[q]:7.0f}{'*' if kind[(row['representation'], q)] == 'grows' else ' '}"
        for q in QUERIES
    ]
    print(
        f"{row['representation']:15s} {row['nbytes']:7d} "
        + " ".join(cells)
    )


# %% slideshow={"slide_type": "skip"} tags=["check"]
def cheap(scheme, query):
    return kind[(scheme, query)] != "grows"


check(not cheap("polygon list", "move_vertex") and cheap("face-vertex", "move_vertex"),
      "polygon list: moving a vertex costs time growing with the mesh (a search of the "
      "polygons); face-vertex: it does not")
check(cheap("face-vertex", "vertex_faces") and cheap("face-vertex", "face_vertices")
      and not cheap("face-vertex", "edge_faces"),
      "face-vertex: v→F and f→V direct, edges 'still hard'")
check(cheap("edge list", "edge_faces") and cheap("edge list", "face_edges"),
      "edge list: the faces of an edge and the edges of a face are direct")
check(all(not cheap(s, "vertex_edges") for s in ("polygon list", "face-vertex", "edge list")),
      "in each of these 3 schemes, the edges of a vertex still need a search")
check(cheap("vertex-vertex", "move_vertex") and not cheap("vertex-vertex", "vertex_faces")
      and not cheap("vertex-vertex", "face_vertices"),
      "vertex-vertex: moving is cheap, faces need a traversal")
check(all(cheap(s, q) for s in ("winged-edge", "half-edge", "render-dynamic") for q in QUERIES),
      f"winged-edge, half-edge, render-dynamic: all {len(QUERIES)} queries stay local");

# %% [markdown] slideshow={"slide_type": "notes"}
# Point at the render-dynamic row: vertex_edges and face_edges read a few dozen elements and
# grow only like log E, because without wing pointers it finds each edge by binary search in
# its sorted edge list: "edge to face, then face to neighbouring edge". Times are printed
# in the table data (`_us` keys) but the element counts are the stable measure.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Explore: pick an element, see every query
#
# Click a vertex (or choose an element and its index), switch the representation and compare
# the answers and their cost. Numbers are each scheme's own: the polygon list renumbers the
# vertices by first appearance, render-dynamic numbers edges in sorted order. Drag a
# vertex to move it with `move_vertex`; turn the view with the sliders.

# %% slideshow={"slide_type": "subslide"}
from splinelab.widgets.mesh import QueryExplorer

explorer = QueryExplorer(box, "half-edge")
explorer

# %% slideshow={"slide_type": "skip"} tags=["check"]
# the explorer driven from the kernel, then put back as it was
e = explorer
with e.restoring():
    start = {k: e.controls[k].value for k in ("kind", "index", "representation")}
    e.controls["kind"].value = "edge"
    e.controls["index"].value = 0
    check("edge_faces(0) = " in e.readout_text and "[2 elements read]" in e.readout_text,
          "half-edge: the faces of edge 0 in 2 reads")
    reads, right = {}, []
    bottom = box.vertices[[4, 5]]                                    # the edge from 4 to 5
    for name in reps:
        e.controls["representation"].value = name
        a, b = (next(v for v in range(10) if np.array_equal(e.rep.position(v), p)) for p in bottom)
        e.select("edge", e.rep.find_edge(a, b))                      # each scheme's own numbers
        answer, work = e.answers()["edge_faces"]
        right.append(len(answer) == 2 and all({a, b} <= set(e.rep.face_vertices(f)) for f in answer))
        reads[name] = work
    check(all(right), "every scheme finds the same two faces on the edge 4–5")
    check(reads["edge list"] == reads["half-edge"] == 2 < reads["face-vertex"],
          f"edge list and half-edge read 2 elements, face-vertex {reads['face-vertex']}")
    for k, value in start.items():
        e.controls[k].value = value
    check(e.controls["representation"].value == "half-edge", "explorer back as it was");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Euler characteristic and genus
#
# For a connected closed orientable surface, V − E + F = 2 − 2g, where g is the number of
# handles (0 for a sphere, 1 for a torus); each hole (boundary loop) subtracts one more. Why it
# is invariant: splitting an edge adds one vertex and one edge; cutting a face by a diagonal
# adds one edge and one face; either way V − E + F does not change, and any two meshes of the
# same surface are connected by such steps (and their reverses).

# %% slideshow={"slide_type": "fragment"}
n, m = sp.symbols("n m", integer=True, positive=True)
# quads: V = nm, E = 2nm, F = nm
chi_torus = (n * m) - (2 * n * m) + (n * m)
g = sp.Symbol("g")
print(
    "torus grid: χ =",
    chi_torus,
    " genus",
    sp.solve(sp.Eq(chi_torus, 2 - 2 * g), g),
)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(sp.solve(sp.Eq(chi_torus, 2 - 2 * g), g), [1], "an n × m torus grid: χ = 0, genus 1")
check(all(validate(mesh).genus == genus and validate(mesh).euler_characteristic == 2 - 2 * genus
          for mesh, genus in [(box, 0), (torus_grid(7, 5), 1),
                              (torus_grid(6, 4, triangles=True), 1)]),
      "validate finds genus 0 for the box-cylinder and 1 for the tori");

# %% slideshow={"slide_type": "subslide"}
# split edge 4–5: a new vertex, its two faces cut in two
a, b = 4, 5
mid = box.vertices[[a, b]].mean(axis=0)
faces = []
for f in box.faces:
    i = [(f[k], f[(k + 1) % 3]) for k in range(3)]
    if (a, b) in i or (b, a) in i:
        k = i.index((a, b)) if (a, b) in i else i.index((b, a))
        u, w, x = f[k], f[(k + 1) % 3], f[(k + 2) % 3]
        faces += [(u, 10, x), (10, w, x)]
    else:
        faces.append(f)
split = Mesh(np.vstack([box.vertices, mid]), faces)
print(split, "χ =", split.euler_characteristic())

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal((split.n_vertices, split.n_edges, split.n_faces), (11, 27, 18),
            "split: V + 1, E + 3, F + 2")
check(split.euler_characteristic() == 2 and validate(split).ok, "χ is still 2, the mesh still valid");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Broken meshes get a report that says where

# %% slideshow={"slide_type": "subslide"}
bad_faces = list(box.faces)
bad_faces[0] = bad_faces[0][::-1]            # one face turned inside out
bad_faces.append((0, 1, 10))                 # a third face on edge (0, 1)
extra = [[0.5, -1.0, 1.0], [3.0, 3.0, 3.0]]  # vertex 10, and 11 used by nothing
broken = validate(Mesh(np.vstack([box.vertices, extra]), bad_faces))

# %% slideshow={"slide_type": "subslide"}
broken

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(broken.kinds(), {"inconsistent orientation", "edge on more than two faces",
                             "isolated vertex"}, "three kinds of problem are reported")
check(any(p.where.get("edge") == (0, 1) and p.kind == "edge on more than two faces"
          for p in broken.problems), "… the third face on edge (0, 1), by its edge")
check(any(p.where == {"vertex": 11} for p in broken.problems), "… and the unused vertex 11");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Files: OBJ
#
# Meshes travel as Wavefront OBJ: `v x y z` lines, then `f i j k ...` lines with 1-based
# indices. `sl.mesh.write_obj` writes every coordinate in its shortest exact form, so reading
# it back gives the same mesh bit for bit; `read_obj` rejects a malformed file with the line
# number and the reason.

# %% slideshow={"slide_type": "subslide"}
buf = io.StringIO()
sl.mesh.write_obj(box, buf)
print(buf.getvalue()[:160], "...")
try:
    sl.mesh.loads_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")
except ValueError as err:
    print("ValueError:", err)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(sl.mesh.loads_obj(buf.getvalue()) == box, "write, read back: the same mesh bit for bit")
try:
    sl.mesh.loads_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")
    message = ""
except ValueError as err:
    message = str(err)
check("line 4" in message, "a face naming vertex 4 of 3 is rejected with its line number");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. Why is a polygon list wasteful for a mesh, and what does moving one vertex cost?
# 2. In face-vertex form, how do you find the faces on both sides of an edge, and why does
#    that need the whole mesh here?
# 3. Why can't a vertex-vertex mesh tell you the face order, and what *can* it recover?
# 4. Which scheme would you pick for an editor that splits and collapses edges? For the GPU?
# 5. A closed triangle mesh has V = 1000 vertices and genus 3. How many edges and faces?

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Check yourself: answers
#
# <details><summary>Answers</summary>
#
# 1. Every shared vertex is stored once per polygon that uses it (6 times on a typical
#    triangle mesh), and moving it means comparing coordinates across every polygon.
# 2. Walk all faces to enumerate the edges and their faces (or intersect the face lists of the
#    two vertices, if edges are identified by vertex pairs); nothing edge-shaped is stored.
# 3. The faces are cycles of the rotation system, found by traversal; their order and starting
#    corners were never stored. It recovers the faces themselves (their canonical form).
# 4. Winged-edge or half-edge (every neighbour is one pointer away); face-vertex or
#    render-dynamic for the GPU (face lists go to the hardware as they are).
# 5. χ = 2 − 2·3 = −4, E = 3(V − χ) = 3012, F = 2(V − χ) = 2008.
#
# </details>

# %% slideshow={"slide_type": "skip"} tags=["check"] jupyter={"outputs_hidden": true}
check_equal((closed_tri[E].subs({V: 1000, chi: -4}), closed_tri[F].subs({V: 1000, chi: -4})),
            (3012, 2008), "answer 5: E = 3012, F = 2008")
r = validate(box)
check(closed_tri[E].subs({V: r.n_vertices, chi: r.euler_characteristic}) == r.n_edges,
      "the same formula gives the box-cylinder's 24 edges");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# Two exercises go with this lesson:
#
# * `exercises/mesh_edge_list/mesh_edge_list.ipynb`: convert a face-vertex mesh to an edge
#   list (edges numbered by first appearance, each pointing to its one or two faces).
# * `exercises/mesh_euler/mesh_euler.ipynb`: validate a mesh (the notes' two rules,
#   orientation) and compute its Euler characteristic and genus.
#
# Before you hand one in, run `nbgrader validate` on it in its folder.
