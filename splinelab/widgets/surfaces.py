"""3D explorers for surfaces: a generating-curve explorer and a control-net explorer.

Both keep `Explorer`'s 2D hit-testing: the draggable handles live on a 2D axes (``self.ax``)
and a second, 3D axes (``self.ax3d``) shows the surface as a wireframe of isoparametric lines
(a `Line3DCollection`, updated by ``set_segments``; no artist is rebuilt on the drag path).
The view turns with the ``elev`` / ``azim`` sliders.

* `SurfaceExplorer(build, points, params)`: drag the generating curve's control points
  (2D) or move the parameter sliders; ``build(points, **params)`` returns the Surface.
* `ControlNetExplorer(net)`: a Bézier patch's control net. Pick P_ij with the i, j sliders and
  move it with x, y, z sliders, or drag it in the projected view (``self.ax``), which shows
  the net projected on the plane of the 3D view: a drag moves the point parallel to that
  plane (the projection step: screen axes e1, e2 of the current elev/azim).
"""

from __future__ import annotations

import numpy as np

from .. import palette as pal
from ..surfaces.patches import BezierPatch
from .base import Explorer, fmt_point

__all__ = ["SurfaceExplorer", "ControlNetExplorer", "TessellationExplorer", "view_axes",
           "wireframe_segments", "tidy_axes3d"]


def tidy_axes3d(ax, n_ticks: int = 4, labelsize: float = 7.0) -> None:
    """At most ``n_ticks`` ticks per axis in small type, so the labels of a 3-D axes do
    not run into each other (matplotlib's default puts up to 9 on each)."""
    from matplotlib.ticker import MaxNLocator

    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(n_ticks))
    ax.tick_params(labelsize=labelsize, pad=1)


def view_axes(elev: float, azim: float):
    """Unit screen axes (right e1, up e2) and the view direction e3 (toward the viewer) of a
    matplotlib 3D view at elevation/azimuth in degrees."""
    el, az = np.radians(elev), np.radians(azim)
    e3 = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    e1 = np.array([-np.sin(az), np.cos(az), 0.0])
    return e1, np.cross(e3, e1), e3


def wireframe_segments(grid: np.ndarray) -> np.ndarray:
    """Polylines of an (nu, nv, 3) sample grid: the rows then the columns, as segments
    of shape (nu + nv, max(nu, nv), 3) padded by repeating the last point."""
    rows, cols = list(grid), list(grid.swapaxes(0, 1))
    n = max(grid.shape[0], grid.shape[1])
    pad = [np.vstack([ln, np.repeat(ln[-1:], n - len(ln), axis=0)]) for ln in rows + cols]
    return np.stack(pad)


class _Surface3D(Explorer):
    """Shared: a 2D handle axes on the left, a 3D axes on the right, view sliders."""

    def __init__(self, *, elev=25.0, azim=-60.0, figsize=(9.0, 4.2), title=None, nu=17, nv=17):
        self.nu, self.nv = nu, nv
        super().__init__(figsize=figsize, title=title)
        from mpl_toolkits.mplot3d.art3d import Line3DCollection

        self.ax3d = self.fig.add_subplot(1, 2, 2, projection="3d")
        self.ax3d.view_init(elev, azim)
        self.ax3d.set_proj_type("ortho")     # the projected 2D view is then this view, scaled
        self.wire = Line3DCollection([np.zeros((2, 3))], colors=pal.CURVE, linewidths=0.7)
        self.ax3d.add_collection3d(self.wire, autolim=False)
        self.add_slider("elev", "elevation", -90.0, 90.0, float(elev), 1.0,
                        callback=lambda _: self.set_view())
        self.add_slider("azim", "azimuth", -180.0, 180.0, float(azim), 1.0,
                        callback=lambda _: self.set_view())

        tidy_axes3d(self.ax3d)

    def make_axes(self):
        return self.fig.add_subplot(1, 2, 1)

    def on_view(self, ax, elev, azim):
        """The student orbited the 3-D view in the browser: the sliders follow."""
        if ax is not self.ax3d:
            return
        with self.syncing():
            self.controls["elev"].value = max(-90.0, min(90.0, float(elev)))
            self.controls["azim"].value = (float(azim) + 180.0) % 360.0 - 180.0
        self.view_changed()

    def view_changed(self):
        """Subclass hook: the 3-D view changed (default: nothing else depends on it)."""

    @property
    def view(self):
        return float(self.controls["elev"].value), float(self.controls["azim"].value)

    def set_view(self, elev=None, azim=None):
        """Turn the 3D view (degrees); the sliders follow."""
        with self.syncing():
            if elev is not None:
                self.controls["elev"].value = float(elev)
            if azim is not None:
                self.controls["azim"].value = float(azim)
        self.ax3d.view_init(*self.view)
        self.update()

    def _fit3d(self, pts):
        pts = np.asarray(pts, dtype=float).reshape(-1, 3)
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        mid, half = (lo + hi) / 2, max(float(np.max(hi - lo)) / 2, 1e-9) * 1.05
        for setter, m in zip((self.ax3d.set_xlim, self.ax3d.set_ylim, self.ax3d.set_zlim), mid,
                             strict=True):
            setter(m - half, m + half)
        self.ax3d.set_box_aspect((1, 1, 1))

    def _draw_surface(self, surface):
        self.grid = surface.sample(self.nu, self.nv)
        self.wire.set_segments(wireframe_segments(self.grid))


class SurfaceExplorer(_Surface3D):
    """A surface from a draggable 2D generating curve and parameter sliders.

    ``build(points, **params) -> Surface``; ``params`` maps a name to (min, max, value[, step]).
    ``curve(points)`` (optional) returns the generating Curve, drawn beside its points.
    """

    def __init__(self, build, points, params=None, *, curve=None, labels=None, title=None,
                 xlabel="ρ", ylabel="z", **kw):
        super().__init__(title=title, **kw)
        self.build, self.make_curve = build, curve
        self.params = dict(params or {})
        for name, spec in self.params.items():
            lo, hi, value, *step = spec
            self.add_slider(name, name, float(lo), float(hi), float(value),
                            step[0] if step else None)
        (self.polygon,) = self.ax.plot([], [], color=pal.GREY, lw=1)
        (self.curve_line,) = self.ax.plot([], [], color=pal.CONTROL_POINTS, lw=2)
        self.add_points("P", points, labels, color=pal.CONTROL_POINTS, marker="o", ls="none",
                        zorder=5)
        self.ax.set_xlabel(xlabel)
        self.ax.set_ylabel(ylabel)
        self.finish(0.3)
        self._fit3d(self.grid)

    @property
    def param_values(self):
        return {k: float(self.controls[k].value) for k in self.params}

    def set_param(self, name, value):
        self.controls[name].value = float(value)      # fires update through the slider

    def recompute(self):
        pts = self.values("P")
        self.polygon.set_data(pts[:, 0], pts[:, 1])
        if self.make_curve is not None:
            c = self.make_curve(pts.copy())
            xy = c.sample(120)
            self.curve_line.set_data(xy[:, 0], xy[:, 1])
        self.surface = self.build(pts.copy(), **self.param_values)
        self._draw_surface(self.surface)

    def state_lines(self):
        return [f"{k} = {v:.3f}" for k, v in self.param_values.items()]


class ControlNetExplorer(_Surface3D):
    """Edit a Bézier patch's control net: pick P_ij (sliders i, j), move it with x, y, z
    sliders or by dragging its projection in the left view."""

    handle_space = "projected view (2-D)"
    model_attrs = ("net", "sel", "_proj")

    def __init__(self, net, *, title="projected view (drag)", **kw):
        super().__init__(title=title, **kw)
        self.net = np.array(net, dtype=float)
        if self.net.ndim != 3 or self.net.shape[2] != 3:
            raise ValueError(f"net must have shape (n_u, n_v, 3), got {self.net.shape}")
        nu, nv = self.net.shape[:2]
        self.sel = (0, 0)
        self.add_slider("i", "i", 0, nu - 1, 0, integer=True,
                        callback=lambda v: self.select(v, None))
        self.add_slider("j", "j", 0, nv - 1, 0, integer=True,
                        callback=lambda v: self.select(None, v))
        lo, hi = self.net.min(), self.net.max()
        span = max(hi - lo, 1.0)
        for k, axis in enumerate("xyz"):
            self.add_slider(axis, axis, float(lo - span), float(hi + span),
                            float(self.net[0, 0, k]), 0.01,
                            callback=lambda v, k=k: self.move_selected(k, v))
        from mpl_toolkits.mplot3d.art3d import Line3DCollection

        self.net_lines = Line3DCollection([np.zeros((2, 3))], colors=pal.GREY, linewidths=1.0,
                                          linestyles=":")
        self.ax3d.add_collection3d(self.net_lines, autolim=False)
        (self.sel_marker,) = self.ax3d.plot([], [], [], "o", color=pal.CONTROL_POINTS)
        (self.proj_net,) = self.ax.plot([], [], color=pal.GREY, lw=0.8)
        self._proj = self.project(self.net).reshape(-1, 2)
        labels = [f"P{i}{j}" for i in range(nu) for j in range(nv)]
        self.add_points("P", self._proj.copy(), labels, label_text=False, color=pal.CONTROL_POINTS,
                        marker="o", ls="none", ms=5, zorder=5)
        self.ax.set_xticks([])
        self.ax.set_yticks([])
        r = np.linalg.norm(self.net - self.net.reshape(-1, 3).mean(0), axis=-1).max() * 1.6
        self.fit_view(0.05, points=np.array([[-r, -r], [r, r]]) + self._center2d())
        self.finish_net()

    def finish_net(self):
        # finish() would refit the 2D view to the handles; keep the fixed, rotation-safe one
        lims = self.ax.get_xlim(), self.ax.get_ylim()
        self.finish()
        self.ax.set_xlim(*lims[0])
        self.ax.set_ylim(*lims[1])
        self._fit3d(np.vstack([self.net.reshape(-1, 3), self.grid.reshape(-1, 3)]))

    def _center2d(self):
        return self.project(self.net.reshape(-1, 3).mean(0))

    def project(self, points):
        """Coordinates of 3D points on the screen axes (e1, e2) of the current view."""
        e1, e2, _ = view_axes(*self.view)
        p = np.asarray(points, dtype=float)
        return np.stack([p @ e1, p @ e2], axis=-1)

    @property
    def patch(self) -> BezierPatch:
        return BezierPatch(self.net)

    def view_changed(self):
        self.update()      # the projected view (left) is the plane of the 3-D view

    def select(self, i=None, j=None):
        i = self.sel[0] if i is None else int(i)
        j = self.sel[1] if j is None else int(j)
        self.sel = (i, j)
        self.active = ("P", i * self.net.shape[1] + j)
        self.update()

    def move_selected(self, axis, value):
        """Set one coordinate (0, 1, 2 = x, y, z) of the selected control point."""
        i, j = self.sel
        self.net[i, j, axis] = float(value)
        self.update()

    def recompute(self):
        handles = self.handle_set("P").values             # the model array itself
        moved = handles - self._proj                      # drags in the projected view
        if np.any(moved):
            e1, e2, _ = view_axes(*self.view)
            nv = self.net.shape[1]
            for k in np.flatnonzero(np.any(moved != 0, axis=1)):
                self.net[k // nv, k % nv] += moved[k, 0] * e1 + moved[k, 1] * e2
                self.sel = (int(k // nv), int(k % nv))
        self._proj = self.project(self.net).reshape(-1, 2)
        handles[:] = self._proj
        if self._dragging is not None:
            self.sel = divmod(self._dragging[1], self.net.shape[1])
        segs = [self.net[i] for i in range(self.net.shape[0])]
        segs += [self.net[:, j] for j in range(self.net.shape[1])]
        self.net_lines.set_segments(segs)
        p2 = []
        for s in segs:
            p2 += [self.project(s), np.full((1, 2), np.nan)]
        proj = np.vstack(p2)
        self.proj_net.set_data(proj[:, 0], proj[:, 1])
        p = self.net[self.sel]
        self.sel_marker.set_data_3d([p[0]], [p[1]], [p[2]])
        self._draw_surface(self.patch)

    def sync_controls(self):
        with self.syncing():
            self.controls["i"].value, self.controls["j"].value = self.sel
            for k, axis in enumerate("xyz"):
                c = self.controls[axis]
                v = float(self.net[self.sel][k])
                c.min, c.max = min(c.min, v), max(c.max, v)
                c.value = v

    def state_lines(self):
        i, j = self.sel
        return [fmt_point(f"selected P{i}{j} in 3-D", self.net[i, j]),
                fmt_point("Q(1/2, 1/2) in 3-D", self.patch(0.5, 0.5))]


class TessellationExplorer(_Surface3D):
    """Adaptive tessellation of two patches sharing an edge: a flatness tolerance slider per
    patch (log10), a stitch checkbox; left: the leaves in parameter space (patch b drawn on
    [1, 2] x [0, 1]), right: the triangle mesh. The readout counts leaves, triangles and the
    widest crack."""

    def __init__(self, patch_a, patch_b, *, tol_a=-0.5, tol_b=-2.0, stitch=False, **kw):
        super().__init__(title="leaves in (u, v)", **kw)
        from ..surfaces.tessellate import AdaptiveTessellation

        self._make = AdaptiveTessellation
        self.patches = [patch_a, patch_b]
        self.add_slider("tol_a", "log10 tol a", -3.0, 0.5, float(tol_a), 0.1)
        self.add_slider("tol_b", "log10 tol b", -3.0, 0.5, float(tol_b), 0.1)
        self.add_checkbox("stitch", "stitch T-junctions", stitch)
        (self.leaf_lines,) = self.ax.plot([], [], color=pal.CURVE, lw=0.8)
        self.ax.set_xlim(-0.05, 2.05)
        self.ax.set_ylim(-0.05, 1.05)
        self.ax.set_aspect("equal")
        self.recompute()
        self.refresh_readout()
        self._cids = []
        pts = np.vstack([p.sample(9, 9).reshape(-1, 3) for p in self.patches])
        self._fit3d(pts)

    def recompute(self):
        tol = [10 ** float(self.controls[k].value) for k in ("tol_a", "tol_b")]
        self.tess = self._make(self.patches, tol)
        xy = []
        for shift, leaves in enumerate(self.tess.leaves):
            for lf in leaves:
                xy += [[lf.u0 + shift, lf.v0], [lf.u1 + shift, lf.v0], [lf.u1 + shift, lf.v1],
                       [lf.u0 + shift, lf.v1], [lf.u0 + shift, lf.v0], [np.nan, np.nan]]
        xy = np.array(xy)
        self.leaf_lines.set_data(xy[:, 0], xy[:, 1])
        self.vertices, self.faces = self.tess.mesh(stitch=bool(self.controls["stitch"].value))
        tri = self.vertices[self.faces]
        self.wire.set_segments(np.concatenate([tri, tri[:, :1]], axis=1))
        self.crack = float(self.tess.cracks().max(initial=0.0))

    @property
    def readout_text(self) -> str:
        n = [len(leaves) for leaves in self.tess.leaves]
        stitched = bool(self.controls["stitch"].value)
        gap = 0.0 if stitched else self.crack
        return (f"leaves = {n[0]} + {n[1]}\ntriangles = {len(self.faces)}\n"
                f"widest crack = {gap:.4f}" + (" (stitched)" if stitched else ""))
