"""`QueryExplorer`: pick a vertex, edge or face of a mesh and see every query's answer.

A 2-D orthographic view of a 3-D mesh (rotate with the azimuth/elevation sliders), stored in
the representation chosen in a dropdown. Click a vertex (or choose kind and index) and the
readout lists each query the element allows, its answer in the scheme's own numbering and
how many stored elements the scheme read to answer it; the answer is highlighted (edges in
orange, faces shaded). Dragging a vertex moves it in the view plane through the scheme's
``move_vertex``. Everything is a plain method, so tests drive it without a browser.
"""

from __future__ import annotations

import numpy as np

from .. import palette as pal
from ..mesh.core import Mesh
from ..mesh.representations import REPRESENTATIONS
from ..plot import segments_to_polyline, set_line_data
from .base import Explorer

__all__ = ["QueryExplorer", "KIND_QUERIES", "view_matrix"]

KIND_QUERIES = {"vertex": ("vertex_edges", "vertex_faces"),
                "edge": ("edge_vertices", "edge_faces"),
                "face": ("face_vertices", "face_edges")}


def view_matrix(azimuth: float, elevation: float) -> np.ndarray:
    """(2, 3) orthonormal rows: screen x and y of an orthographic camera turned ``azimuth``
    degrees about z and tilted ``elevation`` degrees up (points p project to P @ p)."""
    a, e = np.radians(azimuth), np.radians(elevation)
    right = np.array([np.cos(a), np.sin(a), 0.0])
    up = np.array([-np.sin(e) * np.sin(a), np.sin(e) * np.cos(a), np.cos(e)])
    return np.stack([right, up])


class QueryExplorer(Explorer):
    """Pick an element, see the queries of the chosen representation (module docstring)."""

    model_attrs = ("mesh", "rep", "kind", "index", "azimuth", "elevation")

    def __init__(self, mesh: Mesh | None = None, representation: str = "half-edge", *,
                 azimuth: float = -35.0, elevation: float = 25.0, figsize=(6.0, 4.5)):
        if mesh is None:
            from ..mesh.examples import box_cylinder

            mesh = box_cylinder()
        if not isinstance(mesh, Mesh) or mesh.vertices.shape[1] != 3:
            raise ValueError("mesh must be a 3-D splinelab.mesh.Mesh")
        self.classes = {cls.name: cls for cls in REPRESENTATIONS}
        if representation not in self.classes:
            raise ValueError(f"representation must be one of {list(self.classes)}, "
                             f"got {representation!r}")
        super().__init__(figsize=figsize, title="pick a vertex, edge or face")
        self.mesh = mesh
        self.azimuth, self.elevation = float(azimuth), float(elevation)
        self.kind, self.index = "vertex", 0
        self.rep = self.classes[representation].from_mesh(mesh)
        self.ax.set_axis_off()
        from matplotlib.collections import PolyCollection

        self.face_fill = PolyCollection([], facecolors=pal.HULL, alpha=0.3, zorder=1)
        self.ax.add_collection(self.face_fill)
        (self.wire,) = self.ax.plot([], [], color=pal.GREY, lw=1.0, zorder=2)
        (self.hot,) = self.ax.plot([], [], color=pal.HIGHLIGHT, lw=3.0, zorder=3)
        (self.hot_points,) = self.ax.plot([], [], "o", ms=13, mfc="none", mec=pal.HIGHLIGHT,
                                          mew=2.5, zorder=6)
        labels = [str(i) for i in range(mesh.n_vertices)]
        self.add_points("vertices", self.projected(), labels, ms=7, color=pal.CONTROL_POINTS)
        self.add_dropdown("representation", "representation", list(self.classes),
                          representation, callback=self.set_representation)
        self.add_dropdown("kind", "element", list(KIND_QUERIES), "vertex",
                          callback=lambda k: self.select(k, 0))
        self.add_slider("index", "index", 0, mesh.n_vertices - 1, 0, integer=True,
                        callback=lambda i: self.select(self.kind, int(i)))
        self.add_slider("azimuth", "azimuth", -180.0, 180.0, self.azimuth, 1.0,
                        callback=lambda a: self.set_view(azimuth=a))
        self.add_slider("elevation", "elevation", -90.0, 90.0, self.elevation, 1.0,
                        callback=lambda e: self.set_view(elevation=e))
        self.finish()

    # -- geometry ------------------------------------------------------------------------
    @property
    def view(self) -> np.ndarray:
        return view_matrix(self.azimuth, self.elevation)

    def positions3d(self) -> np.ndarray:
        return np.array([self.rep.position(v) for v in range(self.rep.n_vertices)])

    def projected(self) -> np.ndarray:
        return self.positions3d() @ self.view.T

    def set_view(self, azimuth=None, elevation=None) -> None:
        if azimuth is not None:
            self.azimuth = float(azimuth)
        if elevation is not None:
            self.elevation = float(elevation)
        self.handle_set("vertices").values[:] = self.projected()
        self.fit_view()
        self.update()

    # -- model changes -------------------------------------------------------------------
    def set_representation(self, name: str) -> None:
        """Store the current mesh (with any moved vertices) in scheme ``name``."""
        if name not in self.classes:
            raise ValueError(f"name must be one of {list(self.classes)}, got {name!r}")
        self.rep = self.classes[name].from_mesh(self.rep.to_mesh())
        # handles follow the scheme's own vertex numbers (a polygon list renumbers them)
        self.mesh = self.rep.to_mesh()
        self.handle_set("vertices").values[:] = self.projected()
        with self.syncing():
            self.controls["representation"].value = name
        self.select(self.kind, min(self.index, self._count(self.kind) - 1))

    def _count(self, kind):
        return {"vertex": self.rep.n_vertices, "edge": self.rep.n_edges,
                "face": self.rep.n_faces}[kind]

    def select(self, kind: str, index: int) -> None:
        """Choose the element whose queries the readout shows."""
        if kind not in KIND_QUERIES:
            raise ValueError(f"kind must be one of {list(KIND_QUERIES)}, got {kind!r}")
        n = self._count(kind)
        index = int(index)
        if not 0 <= index < n:
            raise ValueError(f"index must be in [0, {n - 1}] for a {kind}, got {index}")
        self.kind, self.index = kind, index
        with self.syncing():
            self.controls["kind"].value = kind
            self.controls["index"].max = n - 1
            self.controls["index"].value = index
        self.update()

    def on_press(self, event) -> None:
        """A click on a vertex selects it (and starts dragging it)."""
        super().on_press(event)
        if self._dragging is not None:
            self.select("vertex", self._dragging[1])

    def drag(self, name, index, xy) -> None:
        """Move vertex ``index`` in the view plane to screen point ``xy`` (move_vertex)."""
        old2 = self.projected()[int(index)]
        delta = np.asarray(xy, dtype=float) - old2
        new3 = self.rep.position(int(index)) + self.view.T @ delta
        self.rep.move_vertex(int(index), new3)
        super().drag(name, index, xy)

    # -- answers -------------------------------------------------------------------------
    def answers(self) -> dict[str, tuple[tuple[int, ...], int]]:
        """{query: (answer, elements touched)} for the selected element."""
        return {q: self.rep.measure(q, self.index) for q in KIND_QUERIES[self.kind]}

    def highlighted(self) -> tuple[list[int], list[int], list[int]]:
        """(vertices, edges, faces) to highlight: the element and its query answers."""
        ans = {q: a for q, (a, _) in self.answers().items()}
        if self.kind == "vertex":
            return [self.index], list(ans["vertex_edges"]), list(ans["vertex_faces"])
        if self.kind == "edge":
            return list(ans["edge_vertices"]), [self.index], list(ans["edge_faces"])
        return list(ans["face_vertices"]), list(ans["face_edges"]), [self.index]

    def recompute(self) -> None:
        pts2 = self.handle_set("vertices").values
        edges = self.mesh.edges
        set_line_data(self.wire, segments_to_polyline(pts2[edges[:, 0]], pts2[edges[:, 1]]))
        verts, hot_edges, faces = self.highlighted()
        pairs = np.array([self.rep.edge_key(e) for e in hot_edges], dtype=int).reshape(-1, 2)
        set_line_data(self.hot, segments_to_polyline(pts2[pairs[:, 0]], pts2[pairs[:, 1]])
                      if len(pairs) else np.full((1, 2), np.nan))
        set_line_data(self.hot_points, pts2[verts] if verts else np.full((1, 2), np.nan))
        self.face_fill.set_verts([pts2[list(self.rep.face_vertices(f))] for f in faces])
        self.rep.reset()

    def state_lines(self) -> list[str]:
        lines = [f"{self.rep.name}: {self.rep.nbytes} bytes; selected {self.kind} {self.index}"]
        for q, (ans, work) in self.answers().items():
            lines.append(f"{q}({self.index}) = {ans}  [{work} elements read]")
        return lines
