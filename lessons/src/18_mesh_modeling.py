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
# # 18 · Mesh modeling: primitives, subdivide, extrude, mirror
#
# **Objectives.** After this lesson you can
#
# 1. build the standard primitives (triangle, square, disk, cube, pyramid, cylinder, UV sphere,
#    icosphere) as face-vertex meshes whose faces all turn counter-clockwise seen from outside;
# 2. predict how each modeling tool changes the counts $V, E, F$, and prove with SymPy that
#    none of them changes $V - E + F$;
# 3. use the box-modeling tools *subdivide* and *extrude*, turn a 2-D outline into a prism
#    (extrusion modeling), and build a symmetric model from one half (mirror modeling);
# 4. explain why a mirrored face has to list its corners backwards;
# 5. split and collapse edges, state the link condition $Lk(a) \cap Lk(b) = Lk(ab)$ and use it to
#    say when a collapse would tear the surface.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: the notes list three ways modelers work — box modeling (start from a cube,
# subdivide and extrude), extrusion modeling (draw a 2-D outline and pull it up) and mirror
# modeling (build half, reflect). All of them are small index manipulations on the face list;
# the point of the lesson is that every tool keeps the mesh closed and consistently oriented,
# and that V − E + F is the bookkeeping check. Lesson 17 showed how the mesh is stored; here we
# only use the face-vertex form.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

import splinelab as sl
from splinelab import mesh as M
from splinelab.lesson import check, check_close, check_equal
from splinelab.widgets.mesh3d import MeshExplorer


def directed(m):
    """Directed edges of every face, counted."""
    from collections import Counter
    return Counter((f[i], f[(i + 1) % len(f)]) for f in m.faces for i in range(len(f)))


def oriented(m):
    return max(directed(m).values()) == 1          # no edge walked twice the same way


def closed(m):
    d = directed(m)
    return all(d.get((b, a), 0) == 1 for a, b in d)  # every edge on exactly two faces


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: a model is a face list you edit
#
# A face-vertex mesh is a vertex array and, per face, the indices of its corners in
# counter-clockwise order *seen from outside*. Then every edge of a closed surface is walked
# once in each direction, by the two faces on either side: that is what "consistently
# oriented" means, and it is what lets us compute normals that point out and volumes that
# come out positive.
#
# Every modeling tool below only appends vertices and rewrites index lists. We check three
# things after each: the counts, orientation and closedness, and the Euler characteristic
# $\chi = V - E + F$ (2 for anything shaped like a sphere).

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Primitives

# %% slideshow={"slide_type": "subslide"} tags=["hide-input"]
prims = {
    "triangle": M.triangle(),
    "square": M.square(),
    "disk(8)": M.disk(8),
    "cube": M.cube(),
    "pyramid": M.pyramid(),
    "cylinder(8)": M.cylinder(8),
    "uv_sphere(8, 4)": M.uv_sphere(8, 4),
    "icosphere(1)": M.icosphere(1),
}
print(
    f"{'primitive':16s} {'V':>4s} {'E':>4s} {'F':>4s}  χ  closed  volume"
)
for name, m in prims.items():
    vol = M.signed_volume(m) if closed(m) else float("nan")
    vef = f"{m.n_vertices:4d} {m.n_edges:4d} {m.n_faces:4d}"
    chi = m.euler_characteristic()
    print(
        f"{name:16s} {vef} {chi:2d}  {str(closed(m)):6s} {vol:7.3f}"
    )

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(all(oriented(m) for m in prims.values()),
      f"all {len(prims)} primitives are consistently oriented")
flat = {"triangle", "square", "disk(8)"}
check(all(closed(m) == (name not in flat) for name, m in prims.items()),
      "the solids are closed, the flat ones are not")
check(all(m.euler_characteristic() == (1 if name in flat else 2) for name, m in prims.items()),
      "χ = 2 for the solids, 1 for the discs")

def vef_expected(n=8, m=4, k=1):
    """V, E, F by counting: a fan, a prism, a uv sphere, a once-subdivided icosahedron."""
    return {"triangle": (3, 3, 1), "square": (4, 4, 1), "disk(8)": (n + 1, 2 * n, n),
            "cube": (8, 12, 6), "pyramid": (5, 8, 5), "cylinder(8)": (2 * n, 3 * n, n + 2),
            "uv_sphere(8, 4)": (n * (m - 1) + 2, n * (2 * m - 1), n * m),
            "icosphere(1)": (10 * 4**k + 2, 30 * 4**k, 20 * 4**k)}


check(all((m.n_vertices, m.n_edges, m.n_faces) == vef_expected()[name]
          for name, m in prims.items()),
      "the table's V, E, F: disk(n) (n+1, 2n, n), cylinder(n) (2n, 3n, n+2), "
      "uv_sphere(n, m) (n(m−1)+2, n(2m−1), nm), icosphere(k) (10·4ᵏ+2, 30·4ᵏ, 20·4ᵏ)")
check_close(M.signed_volume(M.cube()), 8.0, "the cube [−1, 1]³ has volume +8 (normals point out)")
check_close(M.signed_volume(M.pyramid(2.0, 1.0)), 4.0 / 3.0, "the pyramid: base × height / 3");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Counting the UV sphere and the icosphere with SymPy
#
# A UV sphere with $n_u$ meridians and $n_v$ bands has two poles and $n_v - 1$ rings of $n_u$
# vertices; its edges are $n_u n_v$ meridian pieces plus $n_u (n_v - 1)$ ring pieces; its faces
# are $n_u n_v$. The icosphere splits each triangle into four: every edge gets a midpoint
# ($V \mathrel{+}= E$), every edge becomes two and each triangle adds three inner edges
# ($E \to 2E + 3F$), and $F \to 4F$. Solving those recurrences from the icosahedron
# $(12, 30, 20)$:

# %% slideshow={"slide_type": "subslide"}
nu, nv, k = sp.symbols("n_u n_v k", positive=True, integer=True)
V_uv, E_uv, F_uv = (
    2 + nu * (nv - 1),
    nu * nv + nu * (nv - 1),
    nu * nv,
)
Fk = sp.Function("F")
F_ico = sp.rsolve(Fk(k + 1) - 4 * Fk(k), Fk(k), {Fk(0): 20})
E_ico = sp.rsolve(
    sp.Function("E")(k + 1) - 2 * sp.Function("E")(k) - 3 * F_ico,
    sp.Function("E")(k),
    {sp.Function("E")(0): 30},
)
V_ico = 12 + sp.summation(
    E_ico.subs(k, sp.Symbol("j")), (sp.Symbol("j"), 0, k - 1)
)
V_ico, E_ico, F_ico = (sp.simplify(x) for x in (V_ico, E_ico, F_ico))
V_ico, E_ico, F_ico

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(V_uv - E_uv + F_uv, 2, "UV sphere: V − E + F = 2 for every n_u, n_v")
check_equal(sp.Matrix([F_ico, E_ico, V_ico]), sp.Matrix([20 * 4**k, 30 * 4**k, 10 * 4**k + 2]),
            "icosphere level k: F = 20·4ᵏ, E = 30·4ᵏ, V = 10·4ᵏ + 2")
check_equal(V_ico - E_ico + F_ico, 2, "… so χ = 2 at every level")
counts = lambda m: (m.n_vertices, m.n_edges, m.n_faces)            # noqa: E731
check(all(counts(M.icosphere(lv)) == tuple(int(x.subs(k, lv)) for x in (V_ico, E_ico, F_ico))
          for lv in range(3)), "M.icosphere(0, 1, 2) has exactly these counts")
check_equal(counts(M.uv_sphere(8, 4)), tuple(int(x.subs({nu: 8, nv: 4}))
                                              for x in (V_uv, E_uv, F_uv)),
            "M.uv_sphere(8, 4) has the derived counts");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Outward orientation, measured
#
# By the divergence theorem the volume is $\frac13 \oint \mathbf{x}\cdot\mathbf{n}\,dA$; over a
# triangle fan that is $\frac16 \sum \det(a, b, c)$. It is positive exactly when the normals
# $\tfrac12 (b - a) \times (c - a)$ point out. For the cube of side $s$ SymPy gets $s^3$:

# %% slideshow={"slide_type": "fragment"}
s_ = sp.Symbol("s", positive=True)
cube = M.cube()
P = sp.Matrix(cube.vertices.tolist()) * s_ / 2
vol = sum(sp.Matrix.hstack(P[a, :].T, P[b, :].T, P[c, :].T).det()
          for a, b, c in cube.triangles().tolist()) / 6
flipped = M.Mesh(cube.vertices, [f[::-1] for f in cube.faces])
sp.simplify(vol), M.signed_volume(flipped)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(vol, s_**3, "the cube of side s: (1/6) Σ det(a, b, c) = s³")
check_close(M.signed_volume(flipped), -8.0, "inside out (faces reversed): −8");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Box modeling 1: subdivide
#
# The notes: a square is subdivided by one vertex in its centre and one on each edge, giving
# four squares. For a $k$-gon: $k$ midpoints and a centre, $k$ quads $(v_i, m_i, c, m_{i-1})$.
# A neighbour shares the midpoint of the common edge and gets it inserted into its own
# boundary, so the surface stays watertight. Counts for one $k$-gon whose edges are all
# interior: $V + k + 1$, $E + 2k$ (each edge splits, plus $k$ spokes), $F + k - 1$.

# %% slideshow={"slide_type": "fragment"}
kk = sp.Symbol("k", positive=True, integer=True)
dV, dE, dF = kk + 1, 2 * kk, kk - 1
sq = M.subdivide(M.square(2.0))
# the face x = +1
c1 = M.subdivide(M.cube(), faces=[5])
print(
    "change of χ:",
    sp.simplify(dV - dE + dF),
    "| square:",
    sq,
    "| cube, one face:",
    c1,
)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(dV - dE + dF, 0, "subdividing a k-gon leaves χ unchanged")
check((sq.n_vertices, sq.n_faces) == (9, 4)
      and np.allclose(np.linalg.norm(M.face_area_vectors(sq), axis=1), 1.0),
      "a 2 × 2 square becomes four unit squares on 9 vertices")
check_equal((c1.n_vertices - 8, c1.n_edges - 12, c1.n_faces - 6),
            tuple(int(x.subs(kk, 4)) for x in (dV, dE, dF)), "one cube face: V + 5, E + 8, F + 3")
check(closed(c1) and oriented(c1) and sorted(map(len, c1.faces)) == [4] * 5 + [5] * 4,
      "still closed and oriented; the four neighbours became pentagons");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Box modeling 2: extrude
#
# Extrude copies the rim of a face group, moves the group along its normal (the unit of the
# summed vector areas $\tfrac12 \sum p_i \times p_{i+1}$) and stitches each boundary edge
# $a \to b$ to its copy with the wall $(a, b, b', a')$. The wall's order follows from the face
# it borders: the face keeps its interior to the left of $a \to b$, so the wall, walked
# $a, b, b', a'$, has its outside on the same side as the face's rim. For a group with $m$
# rim vertices and $m$ boundary edges: $V + m$, $E + 2m$, $F + m$, so $\chi$ is unchanged again.

# %% slideshow={"slide_type": "fragment"}
grown = M.extrude(M.cube(), 5, 0.5)
# the notes: a square becomes a cube
box = M.extrude(M.square(), 0, 1.0, keep_base=True)
top4 = M.subdivide(M.cube(), faces=[1])
group = [
    i
    for i, f in enumerate(top4.faces)
    if np.allclose(top4.vertices[list(f), 2], 1)
]
# a 2 x 2 group: no walls inside it
tower = M.extrude(top4, group, 1.0)
print(grown, box, tower, sep="\n")

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(counts(grown), (8 + 4, 12 + 8, 6 + 4), "extruding one cube face: V + 4, E + 8, F + 4")
check(closed(grown) and oriented(grown) and grown.euler_characteristic() == 2,
      "closed, oriented, χ = 2")
check_close(M.signed_volume(grown), 8 + 4 * 0.5, "volume 8 + 4·0.5")
check(closed(box) and np.isclose(M.signed_volume(box), 1.0), "a square extruded is a unit cube")
check(tower.n_faces == top4.n_faces + 8 and closed(tower),
      "a 2 × 2 group gets 8 walls, none inside the group");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Extrusion modeling: an outline becomes a prism
#
# Draw the profile in the plane, pull it up: walls $(i, i+1, n+i+1, n+i)$ and two caps, the
# bottom listed backwards so it faces down. A clockwise outline is reversed first. The volume
# is the shoelace area times the height; a NURBS circle sampled finely gives (almost) $\pi r^2 h$.

# %% slideshow={"slide_type": "subslide"}
L = np.array([[0, 0], [3, 0], [3, 1], [1, 1], [1, 2], [0, 2.0]])
shoelace = sum(
    sp.Rational(1, 2)
    * (
        sp.nsimplify(a[0]) * sp.nsimplify(b[1])
        - sp.nsimplify(b[0]) * sp.nsimplify(a[1])
    )
    for a, b in zip(L, np.roll(L, -1, axis=0))
)
prism = M.extrude_outline(L, 2.0)
can = M.extrude_outline(
    sl.NURBS.circle((0.0, 0.0), 1.0), 1.0, samples=257
)
print(
    "L area",
    shoelace,
    "| L prism volume",
    M.signed_volume(prism),
    "| can volume",
    round(M.signed_volume(can), 5),
)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(shoelace == 4 and np.isclose(M.signed_volume(prism), 4 * 2.0),
      "the L outline has area 4; its prism of height 2 has volume 8")
check(closed(prism) and oriented(prism), "the prism is closed and oriented")
check_close(M.signed_volume(M.extrude_outline(L[::-1], 2.0)), 8.0,
            "a clockwise outline is reversed first: still +8")
check(abs(M.signed_volume(can) - np.pi) < 1e-3, "the sampled circle's can: π to 10⁻³");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Mirror modeling: one half, reflected and welded
#
# Reflect across the plane through $o$ with unit normal $n$: $p' = p - 2((p - o)\cdot n)\,n$, the
# matrix $R = I - 2nn^\top$. Why reverse the mirrored faces? Because $R$ has determinant $-1$,
# and for any orthogonal $R$, $(Ra)\times(Rb) = \det(R)\,R\,(a \times b)$: the mirrored corners
# in the old order give the *reflected normal turned inward*. Listing them backwards flips it
# out again. Vertices on the plane are shared by both halves (welded), closing the seam.

# %% slideshow={"slide_type": "fragment"}
n1, n2, n3 = sp.symbols("n1:4", real=True)
nvec = sp.Matrix([n1, n2, n3])
R = sp.eye(3) - 2 * nvec * nvec.T
on_unit = {n3**2: 1 - n1**2 - n2**2}
a_, b_ = sp.Matrix(sp.symbols("a1:4")), sp.Matrix(sp.symbols("b1:4"))
gap = ((R * a_).cross(R * b_) + R * a_.cross(b_)).applyfunc(
    lambda e: sp.expand(e).subs(on_unit)
)
(
    sp.simplify(sp.expand(R.det()).subs(on_unit)),
    gap.applyfunc(sp.simplify).T,
)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(sp.expand(R.det()).subs(on_unit), -1, "det(I − 2nnᵀ) = −1 for a unit n")
check_equal(gap, sp.zeros(3, 1), "(Ra) × (Rb) = −R (a × b): mirrored corners turn the normal in");

# %% slideshow={"slide_type": "subslide"}
half = M.extrude_outline(
    [[0, 0], [1.5, 0], [1.5, 1], [0.5, 2], [0, 2]], 1.0, capped=True
)
half = M.Mesh(
    half.vertices,
    [
        f
        for f in half.faces
        # open at x = 0
        if not np.allclose(half.vertices[list(f), 0], 0)
    ],
)
whole = M.mirror(half, normal=(1, 0, 0))
print(half, "->", whole)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check(not closed(half) and closed(whole) and oriented(whole),
      "the open half, mirrored and welded, is closed and oriented")
check_equal(whole.n_vertices, 2 * half.n_vertices - 4, "the 4 seam vertices are shared")
check_close(M.signed_volume(whole), 2 * (1.5 * 2 - 0.5) * 1.0, "volume: twice the half's");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Split and merge
#
# *Edge split* puts a vertex on an edge ($V+1$, $E+1$; optionally cutting the triangles on it,
# which adds one edge and one face per triangle). *Edge collapse* merges an edge's two ends:
# $V-1$, and on a triangle mesh $E-3$, $F-2$.

# %% slideshow={"slide_type": "fragment"}
ico = M.icosphere(1)
a0, b0 = (int(x) for x in ico.edges[0])
sp_ = M.split_edge(ico, a0, b0, triangles=True)
co = M.collapse_edge(ico, a0, b0)
print(ico, "split:", sp_, "collapsed:", co)

# %% slideshow={"slide_type": "skip"} tags=["check"]
delta = lambda m1, m2: tuple(x - y for x, y in zip(counts(m1), counts(m2)))   # noqa: E731
check_equal(delta(sp_, ico), (1, 3, 2), "splitting an edge with its two triangles: V + 1, E + 3, F + 2")
check_equal(delta(ico, co), (1, 3, 2), "collapsing an edge: V − 1, E − 3, F − 2")
check(all(closed(m) and oriented(m) and m.euler_characteristic() == 2 for m in (sp_, co)),
      "both stay closed, oriented, χ = 2");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### When may an edge collapse? The link condition
#
# The **link** of a vertex, $Lk(a)$, is the ring around it: the vertices of the triangles at $a$
# other than $a$, and the edges of those triangles opposite $a$. The link of the edge $ab$ is
# the two tips $c, d$ of its triangles. A collapse keeps the surface a surface exactly when
# $$Lk(a) \cap Lk(b) = Lk(ab),$$
# compared as sets of vertices **and edges**. "No shared neighbour but the tips" is only the
# vertex half. On a **tetrahedron** the shared vertices of every edge *are* its tips, but
# $Lk(a)$ and $Lk(b)$ also share the edge $cd$: the condition fails, and collapsing would glue
# the two remaining triangles $acd$ and $bcd$ onto each other.

# %% slideshow={"slide_type": "subslide"}
def link_of_vertex(faces, a):
    """Lk(a): (vertices, edges) of the triangles at a, without a."""
    ring = [set(f) - {a} for f in faces if a in f]
    return set().union(*ring), {frozenset(e) for e in ring}


def link_condition(faces, a, b):
    """Lk(a) ∩ Lk(b) = Lk(ab), vertices and edges compared."""
    (va, ea), (vb, eb) = (
        link_of_vertex(faces, a),
        link_of_vertex(faces, b),
    )
    tips = {v for f in faces if {a, b} <= set(f) for v in f} - {a, b}
    return va & vb == tips and not (ea & eb)


# %% slideshow={"slide_type": "subslide"}
tet = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]
(va, ea), (vb, eb) = link_of_vertex(tet, 0), link_of_vertex(tet, 1)
print(
    "shared vertices:",
    va & vb,
    " shared edges:",
    [tuple(e) for e in ea & eb],
)
try:
    M.collapse_edge(M.Mesh(np.eye(4)[:, :3], tet), 0, 1)
except ValueError as err:
    print("collapse_edge refuses:", err)

# %% slideshow={"slide_type": "skip"} tags=["check"]
tips01 = {v for f in tet if {0, 1} <= set(f) for v in f} - {0, 1}
check(va & vb == tips01 == {2, 3}, "tetrahedron: the shared vertices are exactly the tips 2, 3 …")
check_equal([tuple(sorted(e)) for e in ea & eb], [(2, 3)], "… but the links also share the edge 23")
check(not link_condition(tet, 0, 1), "so Lk(0) ∩ Lk(1) ≠ Lk(01): the link condition fails")
tet_mesh = M.Mesh(np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1.0]]), tet)
refused = []
for a, b in tet_mesh.edges.tolist():
    try:
        M.collapse_edge(tet_mesh, a, b)
    except ValueError:
        refused.append((a, b))
check(len(refused) == 6 and all(not link_condition(tet, a, b) for a, b in refused),
      "every one of the 6 edges fails it, and collapse_edge refuses each")
ico_faces = [tuple(f) for f in ico.faces]
check(all(link_condition(ico_faces, int(a), int(b)) for a, b in ico.edges),
      f"all {len(ico.edges)} icosphere edges satisfy it (and collapse cleanly, as above)")
octa = M.Mesh(np.vstack([np.eye(3), -np.eye(3)]),
              [(0, 1, 2), (1, 3, 2), (3, 4, 2), (4, 0, 2),
               (1, 0, 5), (3, 1, 5), (4, 3, 5), (0, 4, 5)])
check(link_condition([tuple(f) for f in octa.faces], 0, 2) and closed(M.collapse_edge(octa, 0, 2)),
      "an octahedron edge satisfies it: the collapse leaves a closed 5-vertex solid");


# %% [markdown] slideshow={"slide_type": "slide"}
# ## Try it: extrude, subdivide, mirror
#
# Sliders: how far the $x = +1$ face of a cube is pulled out, how many of the resulting faces
# are subdivided, whether the model is mirrored across $x = 0$ (it is shifted so that one face
# lies on the plane and welds). The readout gives $V, E, F$ and $\chi$; turn the view with the
# elevation and azimuth sliders.

# %% slideshow={"slide_type": "subslide"}
def model(distance, subdivide, mirror):
    # x from 0 to 2 + distance
    m = M.extrude(M.cube(center=(1, 0, 0)), 5, distance)
    if subdivide:
        m = M.subdivide(
            m, faces=range(m.n_faces - subdivide, m.n_faces)
        )
    return M.mirror(m, normal=(1, 0, 0)) if mirror else m


sliders = {
    "distance": (0.0, 2.0, 1.0, 0.1),
    "subdivide": (0, 5, 0),
    "mirror": False,
}
modeler = MeshExplorer(
    model,
    sliders,
    bounds=[[-4, -1, -1], [4, 1, 1]],
    title="box modeling",
)
modeler

# %% slideshow={"slide_type": "skip"} tags=["check"]
# the explorer driven from the kernel, then put back as it was
with modeler.restoring():
    modeler.controls["distance"].value = 1.5
    check(np.isclose(modeler.mesh.vertices[:, 0].max(), 3.5)
          and "V = 12, E = 20, F = 10, V - E + F = 2" in modeler.readout_text,
          "distance 1.5: the face reaches x = 3.5; V = 12, E = 20, F = 10")
    modeler.controls["subdivide"].value = 1                      # the cap: 4 midpoints + centre
    check(modeler.mesh.n_vertices == 12 + 5 and closed(modeler.mesh), "subdividing the cap adds 5 vertices")
    modeler.controls["mirror"].value = True                      # x = 0 face dropped, seam welded
    check(closed(modeler.mesh) and oriented(modeler.mesh)
          and np.isclose(M.signed_volume(modeler.mesh), 2 * 4 * 3.5)
          and "V - E + F = 2" in modeler.readout_text, "mirrored and welded: closed, volume 28, χ = 2")
check_equal(counts(modeler.mesh), (12, 20, 10), "explorer back as it was");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. A pentagon in the middle of a mesh is subdivided. How do $V$, $E$, $F$ change?
# 2. You extrude a group of 6 faces whose rim has 10 edges. How many new faces?
# 3. Why would a mirrored half with unreversed faces have negative volume?
# 4. On a tetrahedron, why does every edge collapse fail?
#
# <details><summary>Answers</summary>
#
# 1. $V + 6$, $E + 10$, $F + 4$ (five quads replace one face).
# 2. Ten walls (the 6 faces move; they are not new).
# 3. The reflection has determinant $-1$: the normals computed from the unreversed corners
#    point inward, so the divergence-theorem volume of that half is negative.
# 4. The link condition fails: for the edge $ab$ the shared vertices $c, d$ are the tips (so
#    the vertex half holds), but $Lk(a)$ and $Lk(b)$ also share the *edge* $cd$, which is not
#    in $Lk(ab) = \{c, d\}$. Collapsing would leave triangles $acd$ and $bcd$ on the same three
#    vertices: a flat double face, not a surface.
#
# </details>

# %% slideshow={"slide_type": "skip"} tags=["check"] jupyter={"outputs_hidden": true}
check_equal(counts(M.subdivide(M.cylinder(5), faces=[5])), (10 + 6, 15 + 10, 7 + 4),
            "answer 1: a pentagon: V + 6, E + 10, F + 4")
rim = [e for e, n in directed(M.Mesh(top4.vertices, [top4.faces[i] for i in group])).items()
       if (e[1], e[0]) not in directed(M.Mesh(top4.vertices, [top4.faces[i] for i in group]))]
check(tower.n_faces - top4.n_faces == len(rim) == 8,
      "answer 2: one new face per rim edge (8 for the 2 × 2 group's rim of 8 edges)")
R_x = np.diag([-1.0, 1.0, 1.0])                              # reflection across x = 0
check_close(M.signed_volume(M.Mesh(M.cube().vertices @ R_x.T, M.cube().faces)), -8.0,
            "answer 3: reflected but not reversed: volume −8")
check_close(M.signed_volume(M.mirror(M.cube(center=(2, 0, 0)), weld=False)), 16.0,
            "mirror reverses the faces: +16 for two cubes")
check(not link_condition(tet, 2, 3), "answer 4: the link condition fails on the tetrahedron");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/edge_collapse/edge_collapse.ipynb`: compute links of vertices and edges on small
# face lists, decide the link condition, and collapse an edge of a face list yourself
# (dropping the two triangles, renumbering the vertices), then confirm the counts
# $V - 1$, $E - 3$, $F - 2$. Before you hand it in, run `nbgrader validate edge_collapse.ipynb`
# in its folder.
