"""Explorers for lessons 04-06: a Bézier curve of any degree, and the Bézier circle.

`BezierExplorer` shows Q(t) = sum_j P_j B_{j,n}(t) with draggable control points, the de
Casteljau construction at a ``t`` slider (and the split it produces), the convex hull, degree
elevation, adaptive flattening (tolerance slider, segment count) and, optionally, the
Bernstein basis and a draggable line for the variation-diminishing property.

`CircleExplorer` approximates the unit circle by n cubic arcs whose handles have length
k·r, k = 4/3·tan(θ/4) from the midpoint condition (θ = 2π/n), and plots the radial error
|Q| - 1 around the circle; its model is `splinelab.circle_approx` (`arc_control_points`,
`circle_error`, `minimax_k`), which the lesson checks against its own SymPy derivation.
"""

from __future__ import annotations

import numpy as np

from .. import basis
from .. import palette as pal
from ..circle_approx import arc_control_points, circle_error, midpoint_k, minimax_k
from ..curves.bezier import Bezier
from ..geometry import line_crossings
from ..plot import convex_hull_2d, set_line_data
from .base import Explorer

__all__ = ["BezierExplorer", "CircleExplorer"]


# -- Bézier explorer -----------------------------------------------------------------

class BezierExplorer(Explorer):
    """Drag the control points (handle set ``"points"``, any number ≥ 2) of a `Bezier`.

    Controls: ``t`` (de Casteljau construction at t and the point Q(t)), checkboxes
    ``construction``, ``split`` (the two control polygons of ``split(t)``), ``hull``,
    ``flatten`` (adaptive polyline of ``flatten(tol)``), slider ``log_tol`` (tol = 10^value)
    and ``elevate`` (polygon of the curve elevated that many times). ``show_basis`` adds a
    panel with the Bernstein functions and a cursor at t; ``line`` (two points) adds a
    draggable line (handle set ``"line"``) and the readout counts how often it crosses the
    curve and the control polygon. ``curve`` is the current `Bezier`.
    """

    follow_handles = True  # a drag that pushes a handle out of view refits the view

    def __init__(self, points=None, *, t: float = 0.5, construction: bool = True,
                 split: bool = False, hull: bool = False, flatten: bool = False,
                 tol: float = 1e-2, elevate: int = 0, show_basis: bool = False, line=None,
                 n_samples: int = 400, figsize=None, title="Bézier curve"):
        if points is None:
            points = [(0.0, 0.0), (1.0, 2.0), (3.0, 2.0), (4.0, 0.0)]
        self.show_basis = bool(show_basis)
        if figsize is None:
            figsize = (9.5, 4.2) if self.show_basis else (6.0, 4.5)
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        self._t = np.linspace(0.0, 1.0, self.n_samples)
        pts = self._as_xy(points, "points")
        if len(pts) < 2:
            raise ValueError(f"points must hold at least 2 control points, got {len(pts)}")
        n = len(pts) - 1
        ax = self.ax
        self.hull_patch = self._hull_artist()
        (self.polygon_line,) = ax.plot([], [], ls="--", lw=1, color=pal.CONTROL_POLYGON, zorder=2)
        (self.elevated_line,) = ax.plot([], [], ls=":", marker="s", ms=4, lw=1,
                                        color=pal.REDDISH_PURPLE,
                                        zorder=2)
        (self.curve_line,) = ax.plot([], [], lw=2.5, color=pal.CURVE, zorder=3)
        # construction level j: series j's colour, dash and marker, a marker on every point
        self.level_lines = [ax.plot([], [], lw=1, zorder=4,
                                    **pal.series_style(j, markevery=None))[0]
                            for j in range(1, n)]
        (self.left_line,) = ax.plot([], [], lw=2, marker="s", ms=5, color=pal.VERMILLION,
                                    zorder=4)
        (self.right_line,) = ax.plot([], [], lw=2, marker="s", ms=5, color=pal.BLUISH_GREEN,
                                     zorder=4)
        (self.flat_line,) = ax.plot([], [], lw=1.2, marker=".", ms=6, color="k", zorder=4)
        (self.marker,) = ax.plot([], [], "o", ms=8, color="k", zorder=6)
        (self.line_line,) = ax.plot([], [], lw=1, color=pal.BLACK, zorder=2)
        self.add_points("points", pts)
        self.has_line = line is not None
        if self.has_line:
            self.add_points("line", line, ["A", "B"], color=pal.BLACK, marker="^")
        self.add_slider("t", "t", 0.0, 1.0, float(t), 0.01)
        self.add_checkbox("construction", "de Casteljau", construction)
        self.add_checkbox("split", "split at t", split)
        self.add_checkbox("hull", "convex hull", hull)
        self.add_checkbox("flatten", "flatten", flatten)
        self.add_slider("log_tol", "log10 tol", -4.0, 0.0, float(np.log10(tol)), 0.1)
        self.add_slider("elevate", "elevate", 0, 8, int(elevate), integer=True)
        if self.show_basis:
            self._setup_basis(n)
        self.finish(margin=0.2)

    def make_axes(self):
        if not getattr(self, "show_basis", False):
            return super().make_axes()
        ax = self.fig.add_subplot(1, 2, 1)
        self.basis_ax = self.fig.add_subplot(1, 2, 2)
        return ax

    def _hull_artist(self):
        from matplotlib.patches import Polygon

        patch = Polygon(np.zeros((3, 2)), closed=True, alpha=0.15, color=pal.HULL, zorder=1)
        self.ax.add_patch(patch)
        return patch

    def _setup_basis(self, n):
        from ..plot import plot_blending

        labels = [f"B{j},{n}" for j in range(n + 1)]
        self.basis_lines = plot_blending(values=basis.bernstein(n, self._t), t=self._t,
                                         ax=self.basis_ax, labels=labels)
        self.basis_ax.plot(np.arange(n + 1) / n, np.diag(basis.bernstein(n, np.arange(n + 1) / n)),
                           "kv", ms=5, label="peak at j/n")
        self.basis_cursor = self.basis_ax.axvline(0.5, color="k", lw=0.8)
        self.basis_ax.set_title("Bernstein basis $B_{j,n}(t)$")

    # -- model -------------------------------------------------------------------------
    @property
    def t(self) -> float:
        return float(self.controls["t"].value)

    @property
    def tol(self) -> float:
        return float(10.0 ** self.controls["log_tol"].value)

    def toggle(self, name: str, value: bool = True) -> None:
        """Set a checkbox (construction, split, hull, flatten); same as clicking it."""
        if name not in ("construction", "split", "hull", "flatten"):
            raise ValueError(f"name must be a checkbox of this explorer, got {name!r}")
        self.controls[name].value = bool(value)

    def recompute(self):
        pts = self.values("points")
        self.curve = c = Bezier(pts)
        set_line_data(self.curve_line, c(self._t))
        set_line_data(self.polygon_line, pts)
        t = self.t
        self.levels = c.de_casteljau(t)
        set_line_data(self.marker, self.levels[-1])
        show = self.controls["construction"].value
        for line, lv in zip(self.level_lines, self.levels[1:-1], strict=True):
            set_line_data(line, lv)
            line.set_visible(show)
        self.split_polygons = (np.array([lv[0] for lv in self.levels]),
                               np.array([lv[-1] for lv in self.levels[::-1]]))
        for line, poly in zip((self.left_line, self.right_line), self.split_polygons,
                              strict=True):
            set_line_data(line, poly)
            line.set_visible(self.controls["split"].value)
        self.hull_patch.set_xy(pts[convex_hull_2d(pts)] if len(pts) > 2 else pts)
        self.hull_patch.set_visible(self.controls["hull"].value)
        self.elevated = c.elevate(int(self.controls["elevate"].value)).control_points
        set_line_data(self.elevated_line, self.elevated)
        self.elevated_line.set_visible(int(self.controls["elevate"].value) > 0)
        self.flat = c.flatten(self.tol)
        set_line_data(self.flat_line, self.flat)
        self.flat_line.set_visible(self.controls["flatten"].value)
        if self.has_line:
            a, b = self.values("line")
            d = b - a
            far = 1e3 * max(np.ptp(pts), 1.0) / max(np.hypot(*d), 1e-12)
            set_line_data(self.line_line, np.array([a - far * d, b + far * d]))
            self.crossings = line_crossings(c, a, d) if np.any(d) else (0, 0)
        if self.show_basis:
            self.basis_cursor.set_xdata([t, t])

    def state_lines(self):
        q = self.levels[-1][0]
        lines = [f"t = {self.t:.3f}; Q(t) = ({q[0] + 0.0:.3f}, {q[1] + 0.0:.3f})",
                 f"degree = {self.curve.degree}",
                 f"flatten: tol = {self.tol:.1e}, segments = {len(self.flat) - 1}"]
        if int(self.controls["elevate"].value):
            lines.append(f"elevated to degree {len(self.elevated) - 1}")
        if self.has_line:
            lines.append(f"line crosses curve {self.crossings[0]} times, "
                         f"polygon {self.crossings[1]} times")
        return lines


# -- circle explorer -------------------------------------------------------------------

class CircleExplorer(Explorer):
    """n cubic arcs approximating the unit circle, and their radial error around it.

    Controls: ``arcs`` (n = 2 ... 12), ``rule`` ("midpoint": k = 4/3·tan(θ/4), "minimax":
    the k of least largest error, "manual") and ``k``. The handle ``"handle"`` is the first
    arc's P1; dragging it sets k to its distance along the tangent (and the rule to manual).
    ``max_error`` and ``max_error_angle`` (degrees) describe the current error curve.
    """

    RULES = ("midpoint", "minimax", "manual")

    def __init__(self, n_arcs: int = 4, rule: str = "midpoint", k=None, *,
                 figsize=(9.5, 4.2), title="Bézier circle", n_samples: int = 400):
        if rule not in self.RULES:
            raise ValueError(f"rule must be one of {self.RULES}, got {rule!r}")
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        self._n = int(n_arcs)
        self._k = self.rule_k(rule, self._n) if k is None else float(k)
        ax = self.ax
        s = np.linspace(0, 2 * np.pi, 361)
        ax.plot(np.cos(s), np.sin(s), color=pal.GREY, lw=4,
                zorder=1)
        (self.curve_line,) = ax.plot([], [], lw=1.5, color=pal.CURVE, zorder=3)
        (self.polygon_line,) = ax.plot([], [], ls="--", lw=1, marker="o", ms=3,
                                       color=pal.CONTROL_POLYGON,
                                       zorder=2)
        self.add_points("handle", [arc_control_points(2 * np.pi / self._n, self._k)[1]],
                        ["P1"])
        self.add_slider("arcs", "arcs", 2, 12, self._n, integer=True, callback=self._on_arcs)
        self.add_dropdown("rule", "k rule", self.RULES, rule, callback=self._on_rule)
        self.add_slider("k", "k", 0.0, 1.5, self._k, 1e-5, readout_format=".5f",
                        callback=self._on_k)
        self.err_ax.axhline(0.0, color="0.6", lw=0.8)
        (self.error_line,) = self.err_ax.plot([], [], color=pal.REDDISH_PURPLE, lw=1.2)
        (self.error_marker,) = self.err_ax.plot([], [], "kv", ms=6)
        self.err_ax.set_xlim(0, 360)
        self.err_ax.set_xlabel("angle (degrees)")
        self.err_ax.set_title("radial error |Q| - 1")
        self.finish()
        self.fit_view(0.08, np.array([[-1.0, -1.0], [1.0, 1.0]]))
        self.refresh_readout()

    def make_axes(self):
        ax = self.fig.add_subplot(1, 2, 1)
        self.err_ax = self.fig.add_subplot(1, 2, 2)
        return ax

    @staticmethod
    def rule_k(rule: str, n_arcs: int) -> float:
        theta = 2 * np.pi / n_arcs
        return float(minimax_k(theta) if rule == "minimax" else midpoint_k(theta))

    @property
    def n_arcs(self) -> int:
        return self._n

    @property
    def k(self) -> float:
        return self._k

    @property
    def theta(self) -> float:
        return 2 * np.pi / self._n

    def _on_arcs(self, n):
        self._n = int(n)
        if self.controls["rule"].value != "manual":
            self._k = self.rule_k(self.controls["rule"].value, self._n)
        self._place_handle()

    def _on_rule(self, rule):
        if rule != "manual":
            self._k = self.rule_k(rule, self._n)
        self._place_handle()

    def _on_k(self, k):
        if abs(float(k) - self._k) <= 0.5e-5:  # the browser's snapping echo, not the student
            return
        self._k = float(k)
        with self.syncing():
            self.controls["rule"].value = "manual"
        self._place_handle()

    def _place_handle(self):
        self.update()

    def drag(self, name, index, xy):
        """Move the handle along the tangent at (1, 0): its height is the new k."""
        y = min(max(float(np.asarray(xy, dtype=float).reshape(-1)[1]), 0.0), 1.5)
        self._k = y
        with self.syncing():
            self.controls["rule"].value = "manual"
        super().drag(name, index, (1.0, y))

    def recompute(self):
        self.handle_set("handle").values[0] = (1.0, self._k)   # P1 of the arc starting at 0
        n, th = self._n, self.theta
        arcs = [arc_control_points(th, self._k, start=j * th) for j in range(n)]
        self.arcs = [Bezier(p) for p in arcs]
        t = np.linspace(0, 1, max(self.n_samples // n, 20))
        set_line_data(self.curve_line, np.vstack([a(t) for a in self.arcs]))
        set_line_data(self.polygon_line, np.vstack([p[:3] for p in arcs] + [arcs[0][:1]]))
        ang, err = circle_error(n, self._k)
        order = np.argsort(np.mod(ang, 2 * np.pi))
        ang, err = np.degrees(np.mod(ang, 2 * np.pi))[order], err[order]
        set_line_data(self.error_line, np.column_stack([ang, err]))
        j = int(np.argmax(np.abs(err)))
        self.max_error, self.max_error_angle = float(abs(err[j])), float(ang[j])
        set_line_data(self.error_marker, np.array([[ang[j], err[j]]]))
        span = max(float(np.max(np.abs(err))), 1e-12)
        self._fit_error_axes(span)

    def _fit_error_axes(self, span):
        # while dragging only grow (by a lot), so the limits (and the background) rarely change
        dragging = self._dragging is not None
        self.set_ylim_sticky(self.err_ax, -span, span, headroom=1.0 if dragging else 0.2,
                             grow_only=dragging)

    def on_release(self, event):
        super().on_release(event)
        self._fit_error_axes(self.max_error)
        self.request_frame()

    def sync_controls(self):
        with self.syncing():
            self.controls["arcs"].value = self._n
            self.controls["k"].value = self._k

    def state_lines(self):
        return [f"arcs = {self._n}; k = {self._k:.6f}",
                f"max radial error = {self.max_error:.3e} at {self.max_error_angle:.1f} deg"]
