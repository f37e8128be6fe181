"""Explorers for lesson 03: one Hermite segment, and the C2 cubic spline through points."""

from __future__ import annotations

import numpy as np

from .. import basis
from .. import palette as pal
from ..curves.hermite import CubicSpline, Hermite
from ..plot import segments_to_polyline, set_line_data
from .base import Explorer

__all__ = ["HermiteExplorer", "SplineExplorer"]


class HermiteExplorer(Explorer):
    """Drag P0, P1 and the tangent handles of Q(t) = T·M_H·[P0, P1, R0, R1].

    The handle of R_j sits at P_j + handle_scale·R_j (with the default 1/3 that is
    exactly the matching Bézier control point). Sliders set each tangent's length and
    direction separately; the ``t`` slider moves a marker along the curve and, with
    ``show_blending``, a cursor over the four blending functions T(t)·M_H.

    Handle sets: ``"points"`` (P0, P1) and ``"tangents"`` (R0, R1). ``curve`` is the
    current `Hermite`.
    """

    follow_handles = True  # a drag that pushes a handle out of view refits the view

    def __init__(self, p0=(0.0, 0.0), p1=(3.0, 0.0), v0=(3.0, 3.0), v1=(3.0, -3.0), *,
                 handle_scale: float = 1.0 / 3.0, show_blending: bool = False,
                 n_samples: int = 400, figsize=None, title="Hermite segment"):
        self.show_blending = bool(show_blending)
        if figsize is None:
            figsize = (9.0, 4.0) if self.show_blending else (6.0, 4.5)
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        self._t = np.linspace(0.0, 1.0, self.n_samples)
        (self.curve_line,) = self.ax.plot([], [], lw=2.5, color=pal.CURVE, zorder=3)
        (self.marker,) = self.ax.plot([], [], "o", ms=6, color="k", zorder=6)
        self.add_points("points", [p0, p1], ["P0", "P1"])
        self.add_tangents("tangents", "points", [0, 1], [v0, v1], ["R0", "R1"],
                          scale=handle_scale)
        self.add_slider("t", "t", 0.0, 1.0, 0.5, 0.01)
        for j in (0, 1):
            length, angle = self.tangent_polar("tangents", j)
            self.add_slider(f"length{j}", f"|R{j}|", 0.0, max(3.0 * length, 10.0), length,
                            self.LENGTH_STEP, callback=lambda v, j=j: self._slide(j, length=v))
            self.add_slider(f"angle{j}", f"angle R{j} (°)", -180.0, 180.0, angle,
                            self.ANGLE_STEP, readout_format=".1f",
                            callback=lambda v, j=j: self._slide(j, angle=v))
        if self.show_blending:
            self._setup_blending()
        self.finish()

    def make_axes(self):
        if not getattr(self, "show_blending", False):
            return super().make_axes()
        ax = self.fig.add_subplot(1, 2, 1)
        self.blend_ax = self.fig.add_subplot(1, 2, 2)
        return ax

    def _setup_blending(self):
        from ..plot import plot_blending

        labels = ["H0 (P0)", "H1 (P1)", "H2 (R0)", "H3 (R1)"]
        self.blend_lines = plot_blending(basis.HERMITE, self.blend_ax, labels=labels,
                                         t=self._t)
        self.blend_cursor = self.blend_ax.axvline(0.5, color="k", lw=0.8)
        self.blend_ax.set_title("blending functions T(t)·M_H")

    LENGTH_STEP = 0.01
    ANGLE_STEP = 0.1   # the slider shows what the readout says: 0.01 and 0.1°

    def _slide(self, j, *, length=None, angle=None):
        # the browser snaps a slider to its step and echoes the snapped value back; a change
        # smaller than half a step is that echo, not the student, and must not move R_j
        old_len, old_ang = self.tangent_polar("tangents", j)
        if length is not None and abs(length - old_len) <= 0.5 * self.LENGTH_STEP:
            return
        if angle is not None and abs(angle - old_ang) <= 0.5 * self.ANGLE_STEP:
            return
        self.set_tangent("tangents", j, length=length, angle=angle)

    # -- model -------------------------------------------------------------------------
    @property
    def geometry(self) -> np.ndarray:
        """G = [P0, P1, R0, R1], shape (4, 2) (a copy)."""
        return np.vstack([self.values("points"), self.values("tangents")])

    @property
    def t(self) -> float:
        return float(self.controls["t"].value)

    def recompute(self):
        g = self.geometry
        self.curve = Hermite(g[0], g[1], g[2], g[3])
        set_line_data(self.curve_line, self.curve(self._t))
        t = self.t
        set_line_data(self.marker, self.curve(np.array([t])))
        if self.show_blending:
            self.blend_cursor.set_xdata([t, t])

    def sync_controls(self):
        with self.syncing():
            for j in (0, 1):
                length, angle = self.tangent_polar("tangents", j)
                s = self.controls[f"length{j}"]
                s.max = max(s.max, length)
                s.value = length
                self.controls[f"angle{j}"].value = angle

    def state_lines(self):
        t = self.t
        q = self.curve(t)
        lines = [f"t = {t:.3f}; Q(t) = ({q[0] + 0.0:.3f}, {q[1] + 0.0:.3f})"]
        for j in (0, 1):
            length, angle = self.tangent_polar("tangents", j)
            lines.append(f"|R{j}| = {length:.2f}; angle R{j} = {angle + 0.0:.1f}°")
        return lines


class SplineExplorer(Explorer):
    """Drag the points of the C2 `CubicSpline`; a dropdown picks the end condition.

    With ``bc="clamped"`` the two end tangents appear as handles (set ``"end_tangents"``,
    at P + handle_scale·R). Short arrows show the solved tangents R_i at every point.
    Handle sets: ``"points"`` (P0 ... P{n-1}); ``curve`` is the current `CubicSpline`.
    """

    follow_handles = True  # a drag that pushes a handle out of view refits the view

    BCS = ("natural", "clamped", "closed")

    def __init__(self, points=None, bc: str = "natural", end_tangents=None, *,
                 handle_scale: float = 1.0 / 3.0, show_tangents: bool = True,
                 n_samples: int = 400, figsize=(6.5, 4.5), title="C2 cubic spline"):
        if points is None:
            points = [(0, 0), (1, 2), (3, 2.5), (4, 0.5), (6, 1.5)]
        if bc not in self.BCS:
            raise ValueError(f"bc must be one of {self.BCS}, got {bc!r}")
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        (self.curve_line,) = self.ax.plot([], [], lw=2.5, color=pal.CURVE, zorder=3)
        (self.tangent_lines,) = self.ax.plot([], [], color=pal.BLUISH_GREEN, lw=1, zorder=2)
        self.tangent_lines.set_visible(bool(show_tangents))
        self.handle_scale = float(handle_scale)
        self.add_points("points", points)
        n = len(self.values("points"))
        if end_tangents is None:
            pts = self.values("points")
            end_tangents = [pts[1] - pts[0], pts[-1] - pts[-2]]
        self.add_tangents("end_tangents", "points", [0, n - 1], end_tangents,
                          ["R0", f"R{n - 1}"], scale=handle_scale)
        self.add_dropdown("bc", "ends", self.BCS, bc, callback=self._on_bc)
        self.finish()
        self._on_bc(bc, redraw=False)

    @property
    def bc(self) -> str:
        return self.controls["bc"].value

    def _on_bc(self, bc, redraw: bool = True):
        self.set_visible("end_tangents", bc == "clamped")
        if self.active is not None and not self._sets[self.active[0]].visible:
            self.active = None
        if redraw:
            self.update()
        else:
            self.recompute()
            self.refresh_readout()

    def set_bc(self, bc: str) -> None:
        """Switch the end condition (same as picking it in the dropdown)."""
        if bc not in self.BCS:
            raise ValueError(f"bc must be one of {self.BCS}, got {bc!r}")
        self.controls["bc"].value = bc  # fires _on_bc

    def recompute(self):
        bc = self.bc
        ends = self.values("end_tangents") if bc == "clamped" else None
        self.curve = CubicSpline(self.values("points"), bc=bc, end_tangents=ends)
        t = self.curve.parameters(self.n_samples)
        set_line_data(self.curve_line, self.curve(t))
        pts = self.curve.points
        tips = pts + self.handle_scale * self.curve.tangents
        set_line_data(self.tangent_lines, segments_to_polyline(pts, tips))

    def state_lines(self):
        return [f"bc = {self.bc}"]
