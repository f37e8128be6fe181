"""Validate a polygon mesh: the two rules of [CS325], orientation, manifoldness, Euler and genus.

[CS325] ("Polygonal meshes") requires of a mesh that it is connected, that
every edge is shared by at most two polygons and that every vertex is shared by at least two
edges. On top of those, a surface you can store in a pointer structure (winged-edge,
half-edge, vertex-vertex) must be a *manifold*: the faces around each vertex form a single
fan, and *consistently oriented*: two faces sharing an edge walk it in opposite directions.

``validate(mesh)`` returns a `MeshReport` listing every violation with where it happens
(vertex, edge (a, b) with a < b, face indices), plus the counts V, E, F, the Euler
characteristic χ = V − E + F, the number of boundary loops b and connected components c, and
for orientable manifolds the genus from χ = 2c − 2g − b (each component of genus g_i with
b_i holes has χ_i = 2 − 2g_i − b_i; summing gives the formula).
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field
from typing import Any

from .core import Mesh, check_mesh, edge_key, face_edges

__all__ = ["MeshReport", "Problem", "validate", "PROBLEM_KINDS"]

PROBLEM_KINDS = (
    "isolated vertex",              # on fewer than two edges ([CS325] rule 2)
    "edge on more than two faces",  # [CS325] rule 1
    "inconsistent orientation",     # an edge walked in the same direction by two faces
    "non-manifold vertex",          # the faces around a vertex form several fans
    "non-orientable",               # no choice of face orientations is consistent (Möbius)
    "duplicate face",               # two faces with the same set of vertices
    "disconnected",                 # more than one connected piece ([CS325] asks: connected)
)


@dataclass(frozen=True)
class Problem:
    """One violation: its kind (one of PROBLEM_KINDS), where it is and a sentence.

    Parameters
    ----------
    kind : str
        One of ``PROBLEM_KINDS``.
    where : dict
        The place (vertex, edge or face indices).
    message : str
        A sentence for the reader.

    Examples
    --------
    A triangle and a fourth vertex that no face uses (so it is on no edge):

    >>> from splinelab.mesh import Mesh, validate
    >>> m = Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]], [[0, 1, 2]])
    >>> [(p.kind, p.where) for p in validate(m).problems]
    [('isolated vertex', {'vertex': 3})]
    """

    kind: str
    where: dict[Any, Any]
    message: str

    def __str__(self) -> str:
        return f"{self.kind}: {self.message}"


@dataclass
class MeshReport:
    """What `validate` found. ``ok`` is True when ``problems`` is empty.

    Parameters
    ----------
    n_vertices, n_edges, n_faces, euler_characteristic : int
        V, E, F and V - E + F.
    components, boundary_loops, boundary_edges : int
        Connected components, boundary cycles and boundary edges.
    manifold, oriented, orientable : bool
        Topology flags.
    genus : int or None
        For an orientable manifold.
    problems : list of Problem
        Every violation found.

    Examples
    --------
    >>> from splinelab.mesh import cube, validate
    >>> r = validate(cube())
    >>> r.ok, r.closed, r.genus
    (True, True, 0)
    """

    n_vertices: int
    n_edges: int
    n_faces: int
    euler_characteristic: int
    components: int
    boundary_loops: int
    boundary_edges: int
    manifold: bool
    oriented: bool
    orientable: bool
    genus: int | None
    problems: list[Problem] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """True when validation found no problem."""
        return not self.problems

    @property
    def closed(self) -> bool:
        """No boundary edge (every edge on exactly two faces)."""
        return self.boundary_edges == 0 and self.manifold

    def kinds(self) -> set[str]:
        """The kinds of problem found (e.g. {"non-manifold edge"}), empty when ok.

        Returns
        -------
        set of str

        Examples
        --------
        >>> from splinelab.mesh import cube, validate
        >>> validate(cube()).kinds()
        set()
        """
        return {p.kind for p in self.problems}

    def _summary(self) -> str:
        g = "n/a" if self.genus is None else str(self.genus)
        return (f"V={self.n_vertices} E={self.n_edges} F={self.n_faces} "
                f"chi={self.euler_characteristic} components={self.components} "
                f"boundary loops={self.boundary_loops} closed={self.closed} "
                f"manifold={self.manifold} oriented={self.oriented} genus={g}")

    def __repr__(self) -> str:
        head = f"<MeshReport {'OK' if self.ok else f'{len(self.problems)} problem(s)'}: " \
               f"{self._summary()}>"
        return "\n".join([head] + [f"  - {p}" for p in self.problems])

    def _repr_markdown_(self) -> str:
        lines = [f"**Mesh report: {'OK' if self.ok else f'{len(self.problems)} problem(s)'}**",
                 "", "| V | E | F | χ | components | boundary loops | closed | manifold "
                 "| oriented | genus |", "|" + "---|" * 10,
                 f"| {self.n_vertices} | {self.n_edges} | {self.n_faces} | "
                 f"{self.euler_characteristic} | {self.components} | {self.boundary_loops} | "
                 f"{self.closed} | {self.manifold} | {self.oriented} | "
                 f"{'n/a' if self.genus is None else self.genus} |", ""]
        lines += [f"- **{p.kind}**: {p.message}" for p in self.problems]
        return "\n".join(lines)


def _faces_of_edges(mesh: Mesh) -> Any:
    """{edge key: [(face, directed (a, b)), ...]} in face order."""
    use = defaultdict(list)
    for f, face in enumerate(mesh.faces):
        for a, b in face_edges(face):
            use[edge_key(a, b)].append((f, (a, b)))
    return use


def _vertex_fans(mesh: Mesh, v: int, corners: Any) -> int:
    """Number of fans of faces around v: faces joined when they share an edge at v."""
    parent = {f: f for f, _, _ in corners}

    def find(x: Any) -> Any:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    by_nbr = defaultdict(list)
    for f, u, w in corners:
        by_nbr[u].append(f)
        by_nbr[w].append(f)
    for faces in by_nbr.values():
        for g in faces[1:]:
            parent[find(g)] = find(faces[0])
    return len({find(f) for f, _, _ in corners})


def _components(n_vertices: int, mesh: Mesh) -> tuple[int, list[int]]:
    """Connected components of the used vertices (through faces); (count, one face each)."""
    parent = list(range(n_vertices))

    def find(x: Any) -> Any:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for face in mesh.faces:
        r = find(face[0])
        for v in face[1:]:
            parent[find(v)] = r
    first: dict[int, int] = {}
    for f, face in enumerate(mesh.faces):
        first.setdefault(find(face[0]), f)
    return len(first), sorted(first.values())


def _orientable(mesh: Mesh, use: Any) -> tuple[bool, tuple[Any, ...] | None]:
    """Can faces be flipped so every shared edge is walked both ways? Returns (ok, witness)."""
    adj = defaultdict(list)
    for key, lst in use.items():
        if len(lst) == 2:
            (f, d1), (g, d2) = lst
            adj[f].append((g, d1 == d2, key))  # same direction: the two need opposite flips
            adj[g].append((f, d1 == d2, key))
    flip = {}
    for start in range(mesh.n_faces):
        if start in flip:
            continue
        flip[start] = False
        stack = [start]
        while stack:
            f = stack.pop()
            for g, differ, key in adj[f]:
                want = flip[f] ^ differ
                if g not in flip:
                    flip[g] = want
                    stack.append(g)
                elif flip[g] != want:
                    return False, key
    return True, None


def validate(mesh: Mesh) -> MeshReport:
    """Check a `Mesh` and report every problem with its place (see the module docstring).

    Parameters
    ----------
    mesh : Mesh
        The mesh to check.

    Returns
    -------
    MeshReport
        Counts, topology (components, boundary loops, genus from V - E + F = 2 - 2g - b) and
        the problems found.

    Raises
    ------
    TypeError
        If ``mesh`` is not a `Mesh`.

    Examples
    --------
    A cube without its last face is an open disk: 8 - 12 + 5 = 1, one boundary loop.

    >>> from splinelab.mesh import Mesh, cube
    >>> r = validate(Mesh(cube().vertices, cube().faces[:5]))
    >>> r.ok, r.euler_characteristic, r.boundary_loops, r.genus
    (True, 1, 1, 0)
    """
    check_mesh(mesh)
    problems: list[Problem] = []
    use = _faces_of_edges(mesh)
    degree: defaultdict[int, int] = defaultdict(int)
    for a, b in use:
        degree[a] += 1
        degree[b] += 1
    for v in range(mesh.n_vertices):
        if degree[v] < 2:
            problems.append(Problem("isolated vertex", {"vertex": v},
                                    f"vertex {v} is on {degree[v]} edge(s); every vertex must "
                                    "be on at least two"))
    manifold = True
    oriented = True
    boundary = []
    for key, lst in use.items():
        faces = [f for f, _ in lst]
        if len(lst) == 1:
            boundary.append(lst[0][1])
        elif len(lst) > 2:
            manifold = False
            problems.append(Problem("edge on more than two faces", {"edge": key, "faces": faces},
                                    f"edge {key} is on {len(lst)} faces {faces}; at most two "
                                    "are allowed"))
        if len(lst) >= 2:
            dirs = defaultdict(list)
            for f, d in lst:
                dirs[d].append(f)
            for d, fs in dirs.items():
                if len(fs) > 1:
                    oriented = False
                    problems.append(Problem("inconsistent orientation",
                                            {"edge": key, "faces": fs},
                                            f"faces {fs} all walk edge {key} as {d[0]}->{d[1]}; "
                                            "neighbouring faces must walk a shared edge in "
                                            "opposite directions"))
    corners = defaultdict(list)
    for f, face in enumerate(mesh.faces):
        n = len(face)
        for i, v in enumerate(face):
            corners[v].append((f, face[i - 1], face[(i + 1) % n]))
    for v in sorted(corners):
        fans = _vertex_fans(mesh, v, corners[v])
        if fans > 1:
            manifold = False
            problems.append(Problem("non-manifold vertex", {"vertex": v, "fans": fans},
                                    f"the faces around vertex {v} form {fans} separate fans "
                                    "(surfaces touching at one point)"))
    orientable, witness = _orientable(mesh, use) if manifold else (False, None)
    if manifold and not orientable:
        problems.append(Problem("non-orientable", {"edge": witness},
                                f"no choice of face orientations is consistent (the conflict "
                                f"closes at edge {witness}, as on a Möbius strip)"))
    seen: dict[frozenset[int], int] = {}
    for f, face in enumerate(mesh.faces):
        key = frozenset(face)
        if key in seen:
            problems.append(Problem("duplicate face", {"faces": [seen[key], f]},
                                    f"faces {seen[key]} and {f} have the same vertices"))
        else:
            seen[key] = f
    comps, reps = _components(mesh.n_vertices, mesh)
    if comps > 1:
        problems.append(Problem("disconnected", {"faces": reps},
                                f"the faces form {comps} separate pieces (one face of each: "
                                f"{reps})"))
    loops = _boundary_loops(boundary) if manifold else 0
    chi = mesh.euler_characteristic()
    genus = None
    if manifold and orientable:
        twice = 2 * comps - loops - chi
        genus = twice // 2
    return MeshReport(mesh.n_vertices, mesh.n_edges, mesh.n_faces, chi, comps, loops,
                      len(boundary), manifold, oriented and manifold, orientable, genus, problems)


def _boundary_loops(directed: Any) -> int:
    """Number of cycles formed by the boundary edges (each boundary vertex of a manifold has
    exactly two boundary edges, so they close into loops)."""
    nbrs = defaultdict(list)
    for a, b in directed:
        nbrs[a].append(b)
        nbrs[b].append(a)
    seen, loops = set(), 0
    for v in nbrs:
        if v in seen:
            continue
        loops += 1
        stack = [v]
        seen.add(v)
        while stack:
            x = stack.pop()
            for y in nbrs[x]:
                if y not in seen:
                    seen.add(y)
                    stack.append(y)
    return loops
