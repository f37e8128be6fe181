"""3-D mesh explorers for lessons 18 (modeling) and 19 (subdivision surfaces).

`MeshExplorer` shows the mesh that a function ``build(**values)`` returns for the current
control values (sliders, dropdowns, checkboxes), in an mplot3d view whose elevation and
azimuth are sliders too. Each face is drawn as its own polygon (no triangulation), shaded
by its Newell normal against a fixed light; an optional cage (a second mesh, e.g. the
control mesh) is drawn as wire edges, and extraordinary vertices as dots. The readout gives
V, E, F and V - E + F of the current mesh.

`SubdivisionExplorer` is a MeshExplorer over a control mesh with a ``level`` slider and a
``scheme`` dropdown (Catmull–Clark, Doo–Sabin, the Doo–Sabin rule of [UCT]); levels are
computed once and cached.
"""

from __future__ import annotations

import numpy as np

from .. import palette as pal
from ..mesh import Mesh, catmull_clark, doo_sabin, extraordinary_vertices, face_area_vectors
from .base import Explorer

__all__ = ["MeshExplorer", "SubdivisionExplorer", "SCHEMES"]

LIGHT = np.array([0.4, -0.5, 0.77]) / np.linalg.norm([0.4, -0.5, 0.77])

SCHEMES = {
    "Catmull–Clark": lambda m, k: catmull_clark(m, k),
    "Doo–Sabin": lambda m, k: doo_sabin(m, k, rule="average"),
    "Doo–Sabin (notes' rule)": lambda m, k: doo_sabin(m, k, rule="notes"),
}


def shade(mesh: Mesh, base=(0.35, 0.6, 0.9)) -> np.ndarray:
    """(F, 4) RGBA face colours: base colour times 0.3 + 0.7 |n · light|."""
    normals = face_area_vectors(mesh)           # Newell: normal times area, per face
    norm = np.linalg.norm(normals, axis=1)
    lit = np.abs(normals @ LIGHT) / np.where(norm > 0, norm, 1)
    rgb = np.clip(np.outer(0.3 + 0.7 * lit, base), 0, 1)
    return np.column_stack([rgb, np.ones(len(rgb))])


def edge_segments(mesh: Mesh) -> np.ndarray:
    """(E, 2, 3) end points of every edge."""
    return mesh.vertices[mesh.edges]


class MeshExplorer(Explorer):
    """``build(**values) -> Mesh`` shown in 3-D.

    ``controls`` maps a keyword of ``build`` to ``(min, max, value[, step])`` (a slider;
    integer when min, max and value are ints), a list of options (a dropdown, first option
    selected) or a bool (a checkbox). ``cage`` is a fixed `Mesh` or a function of the same
    keywords, drawn as wire edges. Sliders ``elev`` and ``azim`` turn the view. The view box
    is fitted once to the first mesh, the cage and the optional ``bounds`` points (n, 3).
    """

    def __init__(self, build, controls=None, *, cage=None, show_extraordinary: bool = False,
                 title: str | None = None, figsize=(6.0, 5.0), elev: float = 25.0,
                 azim: float = -60.0, bounds=None):
        if not callable(build):
            raise TypeError("build must be a function returning a Mesh")
        super().__init__(figsize=figsize, title=title)
        from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

        self.build = build
        self._cage = cage
        self._bounds = None if bounds is None else np.asarray(bounds, dtype=float).reshape(-1, 3)
        self.show_extraordinary = bool(show_extraordinary)
        self.surface = Poly3DCollection([], edgecolor="0.15", linewidth=0.4)
        self.ax.add_collection3d(self.surface, autolim=False)
        self.cage_lines = Line3DCollection([], colors=pal.CONTROL_POINTS, linewidths=1.2,
                                           linestyles="--")
        self.ax.add_collection3d(self.cage_lines, autolim=False)
        (self.extraordinary_dots,) = self.ax.plot([], [], [], "o", color=pal.BLUISH_GREEN, ms=6,
                                                  zorder=9)
        self.mesh: Mesh | None = None
        for name, spec in (controls or {}).items():
            self._add_control(name, spec)
        self.add_slider("elev", "elevation", -90.0, 90.0, float(elev), 1.0,
                        callback=self._on_view)
        self.add_slider("azim", "azimuth", -180.0, 180.0, float(azim), 1.0,
                        callback=self._on_view)
        self.ax.view_init(elev=elev, azim=azim)
        from .surfaces import tidy_axes3d

        tidy_axes3d(self.ax)
        self._keywords = [n for n in self.controls if n not in ("elev", "azim")]
        self.finish()

    def make_axes(self):
        return self.fig.add_subplot(projection="3d")

    def _add_control(self, name, spec):
        if isinstance(spec, bool):
            self.add_checkbox(name, name, spec)
        elif isinstance(spec, (list, tuple)) and spec and isinstance(spec[0], str):
            self.add_dropdown(name, name, list(spec), spec[0])
        else:
            lo, hi, value, *step = spec
            integer = all(isinstance(x, int) for x in (lo, hi, value))
            self.add_slider(name, name, lo, hi, value, step[0] if step else None,
                            integer=integer)

    # -- model ---------------------------------------------------------------------------
    @property
    def values(self) -> dict:
        """The current keyword values passed to ``build``."""
        return {n: self.controls[n].value for n in self._keywords}

    def cage(self) -> Mesh | None:
        c = self._cage
        return c(**self.values) if callable(c) else c

    def recompute(self) -> None:
        mesh = self.build(**self.values)
        if not isinstance(mesh, Mesh):
            raise TypeError(f"build must return a Mesh, got {type(mesh).__name__}")
        if mesh.vertices.shape[1] != 3:
            raise ValueError("build must return a 3-D mesh")
        self.mesh = mesh
        p = mesh.vertices
        self.surface.set_verts([p[list(f)] for f in mesh.faces])
        self.surface.set_facecolor(shade(mesh))
        cage = self.cage()
        self.cage_segments = edge_segments(cage) if cage is not None else np.zeros((0, 2, 3))
        self.cage_lines.set_segments(self.cage_segments)
        if self.show_extraordinary:
            q = p[extraordinary_vertices(mesh)]
        else:
            q = np.zeros((0, 3))
        self.extraordinary_dots.set_data_3d(q[:, 0], q[:, 1], q[:, 2])

    def fit_view(self, margin: float = 0.15, points=None):
        """Equal-scale cube around the first mesh (and cage), fixed so the view never jumps."""
        pts = [self.build(**self.values).vertices]
        if self._bounds is not None:
            pts.append(self._bounds)
        cage = self.cage()
        if cage is not None:
            pts.append(cage.vertices)
        pts = np.vstack(pts)
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        mid, half = 0.5 * (lo + hi), 0.5 * float(np.max(hi - lo)) * (1 + margin) + 1e-9
        self.ax.set_xlim(mid[0] - half, mid[0] + half)
        self.ax.set_ylim(mid[1] - half, mid[1] + half)
        self.ax.set_zlim(mid[2] - half, mid[2] + half)
        self.ax.set_box_aspect((1, 1, 1))
        self.ax.set_autoscale_on(False)

    def on_view(self, ax, elev, azim):
        """The student orbited the view in the browser: the sliders follow."""
        with self.syncing():
            self.controls["elev"].value = max(-90.0, min(90.0, float(elev)))
            self.controls["azim"].value = (float(azim) + 180.0) % 360.0 - 180.0

    def _on_view(self, _):
        self.ax.view_init(elev=self.controls["elev"].value, azim=self.controls["azim"].value)
        self.refresh_readout()
        self.canvas.draw_idle()

    # -- readout -------------------------------------------------------------------------
    def state_lines(self) -> list[str]:
        m = self.mesh
        lines = [f"V = {m.n_vertices}, E = {m.n_edges}, F = {m.n_faces}, "
                 f"V - E + F = {m.euler_characteristic()}"]
        if self.show_extraordinary:
            lines.append(f"extraordinary vertices = {len(extraordinary_vertices(m))}")
        lines += [f"{n} = {v}" for n, v in self.values.items()]
        return lines

    @property
    def readout_text(self) -> str:
        return "\n".join(self.state_lines())


class SubdivisionExplorer(MeshExplorer):
    """A control mesh (the dashed cage) and its subdivision: slider ``level`` (0..max_level),
    dropdown ``scheme`` (keys of `SCHEMES`). Extraordinary vertices are dotted."""

    def __init__(self, mesh: Mesh, *, max_level: int = 4, scheme: str = "Catmull–Clark",
                 show_cage: bool = True, **kw):
        if not isinstance(mesh, Mesh):
            raise TypeError(f"mesh must be a splinelab.mesh.Mesh, got {type(mesh).__name__}")
        if scheme not in SCHEMES:
            raise ValueError(f"scheme must be one of {list(SCHEMES)}, got {scheme!r}")
        self.control = mesh
        self._levels: dict[str, list[Mesh]] = {s: [mesh] for s in SCHEMES}
        names = [scheme] + [s for s in SCHEMES if s != scheme]
        kw.setdefault("title", "subdivision surface")
        kw.setdefault("show_extraordinary", True)
        super().__init__(self.subdivided, {"level": (0, int(max_level), 1), "scheme": names},
                         cage=mesh if show_cage else None, **kw)

    def subdivided(self, level: int, scheme: str) -> Mesh:
        """The control mesh after ``level`` steps of ``scheme`` (each level computed once)."""
        cache = self._levels[scheme]
        while len(cache) <= level:
            cache.append(SCHEMES[scheme](cache[-1], 1))
        return cache[level]
