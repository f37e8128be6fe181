"""`Explorer`: the one base every interactive figure of the course extends.

An explorer owns a matplotlib figure (ipympl in JupyterLab, any canvas in tests), named
sets of draggable handles on ``self.ax`` (`handles`: plain points, or tangent handles drawn
at P + s·R so that dragging the handle changes R), ipywidgets controls and a readout. This
module is the teaching side: handles, hit-testing, dragging, controls, the readout and the
view's limits. How the figure reaches the browser and the browser's pointer comes back
(frames, messages, buffers, sequence numbers, the drag Jacobian) is `transport`'s job,
which `Explorer` inherits.

Interaction is split so tests need no browser:

* ``on_press`` / ``on_motion`` / ``on_release`` take matplotlib mouse events (or any
  object with ``.x .y .xdata .ydata .inaxes .button``); ``hit_test(x, y)`` picks the
  nearest visible handle within ``pick_radius`` CSS pixels of the display position.
* ``drag(name, index, xy)`` moves one handle in data coordinates and calls ``update``.
* ``update()`` calls the subclass hook ``recompute()`` (recompute samples, then
  ``set_line_data``), moves the handle artists, rewrites the readout and asks for
  ``canvas.draw_idle()``, which here means: send one new frame to the browser.
  Nothing on the drag path calls ``canvas.draw()``.
* ``restoring()`` runs a block that drives the explorer (a lesson's check cell) and puts
  back what it changed.

Subclasses: build artists in ``__init__`` (after ``super().__init__``), register handles
with ``add_points`` / ``add_tangents``, controls with ``add_slider`` / ``add_dropdown`` /
``add_checkbox``, implement ``recompute()`` (and optionally ``state_lines()``), and end
with ``self.finish()``.
"""

from __future__ import annotations

import base64
import html
import json
import time
from contextlib import contextmanager

import numpy as np

from .. import palette as pal
from .handles import HandleSet, TangentSet
from .transport import _LIVE, _SERIALS, LEFT_BUTTON, FrameTransport, _watch_cells

__all__ = ["Explorer", "fmt_point"]

def fmt_point(label: str, xy) -> str:
    """The readout's stable text for a point: ``"P1 = (1.250, 0.500)"``."""
    coords = ", ".join(f"{round(float(v), 3) + 0.0:.3f}" for v in np.asarray(xy, dtype=float))
    return f"{label} = ({coords})"


class Explorer(FrameTransport):
    """Base of the course's interactive explorers (see the module docstring)."""

    pick_radius = 10.0  # CSS pixels around a handle that still grab it
    follow_handles = False  # refit the view after a drag that left a handle outside it
    # what the handles' coordinates are, said in the readout when they are not the model's
    # own (e.g. "projected view, 2-D" where the model is 3-D); "" says nothing
    handle_space = ""
    dpi = 100.0  # figure pixels per inch = CSS pixels per inch of the browser view
    # the model's state kept besides the handles and controls, which ``restoring`` puts back:
    # attribute names (values are deep-copied; a Line2D, e.g. a ghost curve, keeps its data)
    model_attrs: tuple[str, ...] = ()

    def __init__(self, *, figsize=(6.0, 4.5), title: str | None = None, n_samples: int = 400):
        import ipywidgets as w
        import matplotlib.pyplot as plt
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        from .figure_view import FigureView

        self.n_samples = int(n_samples)
        import matplotlib
        from matplotlib.figure import Figure

        if "ipympl" in matplotlib.get_backend():
            # pyplot keeps the figure (slide decks capture pyplot figures as pictures);
            # under ipympl a figure made with ioff is never shown on its own
            with plt.ioff():
                self.fig = plt.figure(figsize=figsize, dpi=self.dpi)
        else:  # e.g. the inline backend would show a pyplot figure a second time
            self.fig = Figure(figsize=figsize, dpi=self.dpi)
        # the explorer paints through its own Agg canvas, never through an ipympl canvas
        self.canvas = FigureCanvasAgg(self.fig)
        self.canvas.draw_idle = self.request_frame
        self.figure_view = FigureView(size=[round(self.fig.bbox.width),
                                            round(self.fig.bbox.height)])
        self.figure_view.on_msg(self._on_view_message)
        self._init_transport()
        self._margin = 0.15
        self._readout_at = 0.0
        self._readout_stale = False
        self._sync_at = 0.0
        self._sync_stale = False
        self._hide_toolbar()
        self.ax = self.make_axes()
        if title:
            self.ax.set_title(title)
        self.title = title
        self._sets: dict[str, HandleSet] = {}
        self.controls: dict[str, object] = {}
        self.active: tuple[str, int] | None = None  # last grabbed or dragged handle
        self._dragging: tuple[str, int] | None = None
        self._grab: tuple[str, int] | None = None  # the handle a keyboard press names
        self._syncing_depth = 0
        self.readout = w.HTML(value="")
        self.readout.add_class("splinelab-readout")
        self._widget = None
        self._cids: list[int] = []

    # -- figure ----------------------------------------------------------------------
    def make_axes(self):
        """Create and return the axes that holds the draggable handles (override for layouts)."""
        return self.fig.add_subplot()

    def _hide_toolbar(self):
        c = self.canvas
        for attr, value in (("toolbar_visible", False), ("header_visible", False),
                            ("footer_visible", False), ("resizable", False)):
            if c.has_trait(attr) if hasattr(c, "has_trait") else False:
                setattr(c, attr, value)

    def finish(self, margin: float = 0.15):
        """Fit the view, draw every handle, connect the mouse and fill the readout."""
        self._margin = margin
        self._room_for_x_labels()
        self.fit_view(margin)
        self.recompute()
        for s in self._sets.values():
            s.refresh(self)
        connect = self.canvas.mpl_connect
        self._cids = [connect("button_press_event", self.on_press),
                      connect("motion_notify_event", self.on_motion),
                      connect("button_release_event", self.on_release)]
        self.refresh_readout()

    X_LABEL_ROOM_IN = 0.6   # inches under the axes for tick labels plus an x label

    def _room_for_x_labels(self) -> None:
        """Raise the bottom of the subplots so that an x label below the tick labels is not
        cut off in a short figure (matplotlib's default leaves 11% of the height)."""
        if any(a.get_xlabel() for a in self.fig.axes if getattr(a, "name", "") != "3d"):
            bottom = self.X_LABEL_ROOM_IN / self.fig.get_figheight()
            if self.fig.subplotpars.bottom < bottom < 0.4:
                self.fig.subplots_adjust(bottom=bottom)

    def fit_view(self, margin: float = 0.15, points=None):
        """Fix equal-scale limits around ``points`` (default: all visible handles) plus a margin.

        Autoscaling is switched off so the view does not jump while dragging.
        """
        if points is None:
            visible = [s.positions(self) for s in self._sets.values() if s.visible]
            points = np.vstack(visible) if visible else np.zeros((1, 2))
        pts = np.asarray(points, dtype=float)
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        span = np.maximum(hi - lo, 1e-9) + 2 * margin * max(float(np.max(hi - lo)), 1e-9)
        # equal scale on both axes, computed here (not at draw time) so pixel positions
        # are final before the figure is ever drawn
        box = self.ax.get_position()
        w_px = box.width * self.fig.get_figwidth()
        h_px = box.height * self.fig.get_figheight()
        per_px = max(span[0] / w_px, span[1] / h_px)
        half = 0.5 * per_px * np.array([w_px, h_px])
        mid = 0.5 * (lo + hi)
        self.ax.set_aspect("auto")
        self.ax.set_xlim(mid[0] - half[0], mid[0] + half[0])
        self.ax.set_ylim(mid[1] - half[1], mid[1] + half[1])
        self.ax.set_autoscale_on(False)

    @staticmethod
    def set_ylim_sticky(ax, lo: float, hi: float, headroom: float = 0.25, *,
                        grow_only: bool = False) -> bool:
        """Keep ``ax``'s y range while [lo, hi] fits in it and fills more than a third of it
        (with ``grow_only``: while it fits); otherwise set [lo, hi] plus ``headroom`` times
        its span on each side. A limit change repaints the figure's static background, so a
        drag should not change the limits every event. Returns whether they changed."""
        lo, hi = float(lo), float(hi)
        if not (np.isfinite(lo) and np.isfinite(hi)):
            return False
        y0, y1 = ax.get_ylim()
        span = max(hi - lo, 1e-300)
        if y0 <= lo and hi <= y1 and (grow_only or span >= (y1 - y0) / 3):
            return False
        pad = headroom * span
        ax.set_ylim(lo - pad, hi + pad)
        return True

    # -- handles ---------------------------------------------------------------------
    def add_points(self, name: str, points, labels=None, *, label_text: bool = True, **style):
        """Register draggable points (n, 2) under ``name``; returns their marker artist."""
        values = self._as_xy(points, name)
        labels = self._labels(labels, "P", len(values))
        style = {"marker": "o", "ms": 9, "ls": "none", "color": pal.CONTROL_POINTS, "zorder": 5,
                 **style}
        (artist,) = self.ax.plot(values[:, 0], values[:, 1], **style)
        texts = self._texts(values, labels, label_text)
        self._sets[name] = HandleSet(name, values, labels, artist, texts)
        return artist

    def add_tangents(self, name: str, anchor: str, indices, vectors, labels=None, *,
                     scale: float = 1.0 / 3.0, label_text: bool = True, **style):
        """Register tangent handles: vector R_j at point ``anchor``[indices[j]], handle at
        P + scale·R. Dragging the handle to H sets R = (H - P) / scale."""
        if anchor not in self._sets:
            raise ValueError(f"anchor must name a registered point set, got {anchor!r}")
        idx = np.asarray(indices, dtype=int).reshape(-1)
        values = self._as_xy(vectors, name)
        if len(values) != len(idx):
            raise ValueError(f"{name} needs one vector per index ({len(idx)}), got {len(values)}")
        scale = float(scale)
        if not scale > 0:
            raise ValueError(f"scale must be positive, got {scale}")
        labels = self._labels(labels, "R", len(values))
        color = style.pop("color", pal.TANGENT)
        # stems dash-dot: told apart from a solid curve of another colour without the colour
        (stems,) = self.ax.plot([], [], color=color, lw=1.5, ls="-.", zorder=4)
        style = {"marker": "D", "ms": 7, "ls": "none", "color": color, "zorder": 6, **style}
        base = self._sets[anchor].values[idx]
        pos = base + scale * values
        (artist,) = self.ax.plot(pos[:, 0], pos[:, 1], **style)
        texts = self._texts(pos, labels, label_text)
        self._sets[name] = TangentSet(name, values, labels, artist, texts, anchor, idx,
                                       scale, stems)
        return artist

    @staticmethod
    def _as_xy(points, name):
        arr = np.array(points, dtype=float)
        if arr.ndim != 2 or arr.shape[1] != 2 or len(arr) == 0:
            raise ValueError(f"{name} must have shape (n, 2), got {arr.shape}")
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{name} contains NaN or infinite values")
        return arr

    @staticmethod
    def _labels(labels, prefix, n):
        labels = [f"{prefix}{i}" for i in range(n)] if labels is None else list(labels)
        if len(labels) != n:
            raise ValueError(f"labels must have {n} entries, got {len(labels)}")
        return labels

    def _texts(self, pos, labels, show):
        if not show:
            return []
        return [self.ax.text(p[0], p[1], f"  {lab}", fontsize=9, zorder=7, clip_on=True)
                for p, lab in zip(pos, labels, strict=True)]

    def handle_set(self, name: str) -> HandleSet:
        try:
            return self._sets[name]
        except KeyError:
            raise ValueError(f"name must be one of {sorted(self._sets)}, got {name!r}") from None

    def values(self, name: str) -> np.ndarray:
        """A copy of the model values of a set: points, or the tangent vectors R."""
        return self.handle_set(name).values.copy()

    def position(self, name: str, index: int) -> np.ndarray:
        """Where handle ``index`` of set ``name`` is drawn, in data coordinates."""
        s = self.handle_set(name)
        return s.positions(self)[self._index(s, index)].copy()

    def locate(self, label: str) -> tuple[str, int]:
        """(set name, index) of the handle labelled ``label`` (e.g. "P1", "R0")."""
        for name, s in self._sets.items():
            if label in s.labels:
                return name, s.labels.index(label)
        raise ValueError(f"label {label!r} is not a handle of this explorer")

    def set_visible(self, name: str, visible: bool) -> None:
        """Show or hide a set; hidden handles cannot be grabbed."""
        s = self.handle_set(name)
        s.visible = bool(visible)
        for artist in [s.artist, *s.texts, getattr(s, "stems", None)]:
            if artist is not None:
                artist.set_visible(s.visible)

    @staticmethod
    def _index(s: HandleSet, index) -> int:
        i = int(index)
        if not 0 <= i < len(s.values):
            raise ValueError(
                f"index must be in [0, {len(s.values) - 1}] for {s.name!r}, got {index}")
        return i

    # -- tangents in polar form --------------------------------------------------------
    def tangent_polar(self, name: str, index: int) -> tuple[float, float]:
        """(length |R|, direction in degrees) of tangent ``index`` of set ``name``."""
        r = self.handle_set(name).values[self._index(self.handle_set(name), index)]
        return float(np.hypot(r[0], r[1])), float(np.degrees(np.arctan2(r[1], r[0])))

    def set_tangent(self, name: str, index: int, *, length=None, angle=None) -> None:
        """Change a tangent's length and/or direction (degrees) separately, then update."""
        s = self.handle_set(name)
        if not isinstance(s, TangentSet):
            raise ValueError(f"name must name a tangent set, got {name!r}")
        i = self._index(s, index)
        old_len, old_ang = self.tangent_polar(name, i)
        length = old_len if length is None else float(length)
        angle = old_ang if angle is None else float(angle)
        if not (np.isfinite(length) and length >= 0 and np.isfinite(angle)):
            raise ValueError(
                f"length must be finite and >= 0 and angle finite, got {length}, {angle}")
        a = np.radians(angle)
        s.values[i] = length * np.array([np.cos(a), np.sin(a)])
        self.active = (name, i)
        self.update()

    # -- dragging ----------------------------------------------------------------------
    def _dpr(self) -> float:
        return float(getattr(self.canvas, "device_pixel_ratio", 1.0) or 1.0)

    def hit_test(self, x: float, y: float) -> tuple[str, int] | None:
        """The visible handle nearest to display pixel (x, y) within ``pick_radius``, or None."""
        best, best_d = None, self.pick_radius * self._dpr()
        for name, s in self._sets.items():
            if not s.visible:
                continue
            px = self.ax.transData.transform(s.positions(self))
            d = np.hypot(px[:, 0] - x, px[:, 1] - y)
            j = int(np.argmin(d))
            if d[j] <= best_d:
                best, best_d = (name, j), d[j]
        return best

    def _event_xy(self, event):
        if event.inaxes is self.ax and event.xdata is not None and event.ydata is not None:
            return np.array([event.xdata, event.ydata], dtype=float)
        if getattr(event, "x", None) is None or getattr(event, "y", None) is None:
            return None
        return self.ax.transData.inverted().transform((event.x, event.y))

    def on_press(self, event) -> None:
        """Grab the handle under a left-button press inside the axes."""
        if event.inaxes is not self.ax or event.button != LEFT_BUTTON:
            return
        hit = self._grab if self._grab is not None else self.hit_test(event.x, event.y)
        self._grab = None
        self._dragging = hit
        if hit is not None:
            self.active = hit
            self.refresh_readout()

    def on_motion(self, event) -> None:
        """While a handle is grabbed, move it to the pointer (the browser holds the pointer
        inside the axes, so the dragged handle never leaves the view), held back where the
        move would push a handle that rides along (a tangent handle at P + s·R, a point a
        join constraint moves) out of the view: see ``hold_in_view``."""
        if self._dragging is None:
            return
        xy = self._event_xy(event)
        if xy is not None:
            self.hold_in_view(*self._dragging, xy)

    # a dragged or riding handle stays this fraction of the view inside it (about a marker's
    # radius), and a refit happens only for a handle outside that
    HOLD_MARGIN = 0.01
    HOLD_STEPS = 10      # bisection steps of the held move (1/1024 of the move)

    def _inside(self, margin: float) -> np.ndarray:
        """Per visible handle (in ``_sets`` order): inside the view by ``margin``."""
        visible = [s.positions(self) for s in self._sets.values() if s.visible]
        if not visible:
            return np.zeros(0, dtype=bool)
        pts = np.vstack(visible)
        (x0, x1), (y0, y1) = sorted(self.ax.get_xlim()), sorted(self.ax.get_ylim())
        mx, my = margin * (x1 - x0), margin * (y1 - y0)
        return ((pts[:, 0] >= x0 + mx) & (pts[:, 0] <= x1 - mx)
                & (pts[:, 1] >= y0 + my) & (pts[:, 1] <= y1 - my))

    def hold_in_view(self, name: str, index: int, xy) -> None:
        """``drag(name, index, xy)`` of a pointer drag, shortened to the longest part of the
        move from where the handle is that keeps every other handle inside the view (by
        ``HOLD_MARGIN``) that was inside before it: a handle that rides along stops at the
        edge instead of leaving the view, so the release never has to refit the view (which
        would move the dragged handle away from the pointer). The dragged handle itself is
        held inside by the browser, which keeps the pointer of a drag inside the axes."""
        was = self._inside(self.HOLD_MARGIN)
        visible = [n for n, s in self._sets.items() if s.visible]
        if name in visible:    # the dragged handle itself: the browser holds the pointer
            offset = sum(len(self._sets[n].values) for n in visible[:visible.index(name)])
            was[offset + self._index(self._sets[name], index)] = False
        start = self.position(name, index)
        target = np.asarray(xy, dtype=float).reshape(-1)
        self.drag(name, index, target)
        if np.all(self._inside(self.HOLD_MARGIN)[was]):
            return
        lo, hi = 0.0, 1.0
        for _ in range(self.HOLD_STEPS):
            mid = 0.5 * (lo + hi)
            self.drag(name, index, start + mid * (target - start))
            if np.all(self._inside(self.HOLD_MARGIN)[was]):
                lo = mid
            else:
                hi = mid
        self.drag(name, index, start + lo * (target - start))

    def _zoom_factor(self, anchor, pts, margin: float = 0.05) -> float | None:
        """The least k >= 1 such that scaling the view by k about ``anchor`` puts every
        point ``margin`` of the view inside (None when the anchor itself is too near an
        edge for any k)."""
        k = 1.0
        for d, (lo, hi) in enumerate((self.ax.get_xlim(), self.ax.get_ylim())):
            a, pad = float(anchor[d]), margin * (hi - lo)
            if not lo + pad < a < hi - pad:
                return None
            p_lo, p_hi = float(np.min(pts[:, d])), float(np.max(pts[:, d]))
            for p, edge in ((p_lo, lo + pad), (p_hi, hi - pad)):
                if (p - a) * (p - edge) > 0 and abs(p - a) > abs(edge - a):   # p beyond edge
                    if abs(edge - a) < 1e-12 * (hi - lo):
                        return None
                    k = max(k, abs(p - a) / abs(edge - a))
        return k

    def handles_in_view(self, margin: float | None = None) -> bool:
        """Whether every visible handle lies inside the view by ``margin`` of its size
        (default ``HOLD_MARGIN``)."""
        return bool(np.all(self._inside(self.HOLD_MARGIN if margin is None else margin)))

    def on_release(self, event) -> None:
        dragged, self._dragging = self._dragging, None
        if dragged is not None and self.follow_handles:
            self.keep_handles_in_view(around=dragged)

    MAX_ZOOM_OUT = 2.5   # a refit about a dragged handle zooms out at most this much

    def keep_handles_in_view(self, around: tuple[str, int] | None = None) -> bool:
        """Refit the view to the handles if one of them left it (or sits on its edge);
        returns whether the view changed. After a drag (``around``: the handle dragged) the
        view zooms out about that handle, which keeps its pixel under the pointer, when a
        factor up to ``MAX_ZOOM_OUT`` fits everything; otherwise it is fitted afresh."""
        if self.handles_in_view():
            return False
        pts = np.vstack([s.positions(self) for s in self._sets.values() if s.visible]
                        + [self.view_points()])
        k = None if around is None else self._zoom_factor(self.position(*around), pts)
        if k is not None and k <= self.MAX_ZOOM_OUT:
            a = self.position(*around)
            (x0, x1), (y0, y1) = self.ax.get_xlim(), self.ax.get_ylim()
            self.ax.set_xlim(a[0] + k * (x0 - a[0]), a[0] + k * (x1 - a[0]))
            self.ax.set_ylim(a[1] + k * (y0 - a[1]), a[1] + k * (y1 - a[1]))
        else:
            self.fit_view(self._margin, pts)
        self.refresh_readout()
        self.request_frame()
        return True

    def view_points(self) -> np.ndarray:
        """Extra points (n, 2) a refit keeps in view besides the handles: by default the
        vertices of ``self.curve_line`` when the explorer has one."""
        line = getattr(self, "curve_line", None)
        if line is None or getattr(line, "axes", None) is not self.ax:
            return np.empty((0, 2))
        xy = np.asarray(line.get_xydata(), dtype=float).reshape(-1, 2)
        return xy[np.all(np.isfinite(xy), axis=1)]

    def drag(self, name: str, index: int, xy) -> None:
        """Move handle ``index`` of set ``name`` to data point ``xy`` and update."""
        s = self.handle_set(name)
        i = self._index(s, index)
        xy = np.asarray(xy, dtype=float).reshape(-1)
        if xy.shape != (2,) or not np.all(np.isfinite(xy)):
            raise ValueError(f"xy must be a finite 2-D point, got {xy}")
        s.set_position(self, i, xy)
        self.active = (name, i)
        self.update()

    # -- update path -------------------------------------------------------------------
    def recompute(self) -> None:
        """Subclass hook: rebuild the model from the handles and move the curve artists."""

    def state_lines(self) -> list[str]:
        """Subclass hook: extra readout lines (stable ``name = value`` text)."""
        return []

    def update(self) -> None:
        """Recompute, move handle artists, rewrite the readout, request a redraw (draw_idle)."""
        self.recompute()
        for s in self._sets.values():
            s.refresh(self)
        self._sync_controls_throttled()
        self.refresh_readout()
        self.canvas.draw_idle()

    def _sync_controls_throttled(self) -> None:
        # while the browser drags, sliders follow the model at most four times a second
        # (each slider change is one more message to the browser); the release syncs
        if self._probing:
            self._sync_stale = True
            return
        if self._handling:
            now = time.perf_counter()
            if now - self._sync_at < self.SYNC_INTERVAL_S:
                self._sync_stale = True
                return
            self._sync_at = now
        self._sync_stale = False
        self.sync_controls()

    def sync_controls(self) -> None:
        """Subclass hook: set control values from the model (inside ``self.syncing()``)."""

    @contextmanager
    def syncing(self):
        """Set control values without their callbacks firing back into the model."""
        self._syncing_depth += 1
        try:
            yield
        finally:
            self._syncing_depth -= 1

    # -- trying things out and putting them back ------------------------------------------
    @contextmanager
    def restoring(self):
        """Run a block that drives the explorer (a check cell: drags, control changes, calls
        from code) and put back what it changed: the controls (through their callbacks, so
        the model follows), every handle set's values and visibility, the active handle, the
        2-D limits and 3-D views. The block's end is one painted frame of the restored state,
        so after Run All the figure shows what the lesson text describes."""
        import copy

        from matplotlib.lines import Line2D

        controls = {name: c.value for name, c in self.controls.items()}
        sets = {name: (s.values.copy(), s.visible) for name, s in self._sets.items()}
        model = {a: getattr(self, a) for a in self.model_attrs}
        lines = {a: v.get_xydata().copy() for a, v in model.items() if isinstance(v, Line2D)}
        model = {a: copy.deepcopy(v) for a, v in model.items() if a not in lines}
        active = self.active
        views = [(ax, ax.get_xlim(), ax.get_ylim(),
                  (ax.elev, ax.azim) if getattr(ax, "name", "") == "3d" else None)
                 for ax in self.fig.axes]
        with self.step():
            try:
                yield self
            finally:
                self._dragging = self._grab = None
                for _ in range(3):          # a control's callback may move another control
                    moved = [n for n, v in controls.items() if self.controls[n].value != v]
                    for name in moved:
                        self.controls[name].value = controls[name]
                    if not moved:
                        break
                for name, (values, shown) in sets.items():
                    s = self._sets[name]
                    if s.values.shape == values.shape:
                        s.values[...] = values
                    else:
                        s.values = values
                    if s.visible != shown:
                        self.set_visible(name, shown)
                for name, value in model.items():
                    setattr(self, name, value)
                self.update()
                for name, xy in lines.items():
                    getattr(self, name).set_data(xy[:, 0], xy[:, 1])
                for ax, xlim, ylim, view in views:
                    if view is not None:
                        ax.view_init(elev=view[0], azim=view[1])
                    elif (ax.get_xlim(), ax.get_ylim()) != (xlim, ylim):
                        ax.set_xlim(xlim)
                        ax.set_ylim(ylim)
                self.active = active
                with self.syncing():
                    self.sync_controls()
                self.refresh_readout()
                self.request_frame()

    def seen_state(self) -> dict:
        """What the student sees, as data: the readout's text, every control's value and a
        CRC-32 of the figure's frame (its items and numbers, computed afresh)."""
        import zlib

        data, buf = self.scene_frame()
        items = json.dumps([a.get("items") for a in data["axes"]], separators=(",", ":"))
        return {"readout": self.readout_text,
                "controls": {n: repr(c.value) for n, c in self.controls.items()},
                "frame": zlib.crc32(items.encode() + buf) & 0xFFFFFFFF}

    # -- readout -----------------------------------------------------------------------
    def _active_label(self) -> tuple[str, int]:
        if self.active is not None:
            return self.active
        first = next(iter(self._sets))
        return first, 0

    @property
    def readout_text(self) -> str:
        """Plain-text readout: the active handle first, then every handle, then state lines."""
        name, i = self._active_label()
        s = self._sets[name]
        lines = [fmt_point(s.labels[i], s.values[i])]  # a point, or a tangent vector R
        every = []
        for t in self._sets.values():
            if t.visible:
                every += [fmt_point(lab, v) for lab, v in zip(t.labels, t.values, strict=True)]
        lines.append("; ".join(every))
        if self.handle_space:
            lines[0] += f" in the {self.handle_space}"
            lines[1] = f"{self.handle_space}: {lines[1]}"
        lines += self.state_lines()
        return "\n".join(lines)

    def pixel_position(self, name: str, index: int) -> tuple[float, float]:
        """Canvas-relative CSS pixel position (x right, y down from the canvas top-left) of a
        handle: ax.transData gives figure pixels at the figure dpi (which ipympl scales by
        the device pixel ratio), the y axis is flipped with the figure height."""
        xd, yd = self.ax.transData.transform(self.position(name, index))
        dpr = self._dpr()
        return float(xd / dpr), float((self.fig.bbox.height - yd) / dpr)

    def pixel_positions(self) -> dict[str, tuple[float, float]]:
        """{label: pixel_position} for every visible handle."""
        out = {}
        for name, s in self._sets.items():
            if s.visible:
                for i, lab in enumerate(s.labels):
                    out[lab] = self.pixel_position(name, i)
        return out

    # while the browser drags: at most five readout updates and four slider syncs a second
    # (each re-renders a widget in the browser, on the thread that paints the drag)
    READOUT_INTERVAL_S = 0.2
    SYNC_INTERVAL_S = 0.25

    def refresh_readout(self) -> None:
        """Rewrite the readout widget: the text, plus pixel positions in ``data-pixels``.

        While a browser drag is being handled the readout is rewritten at most every
        ``READOUT_INTERVAL_S`` (the release always writes the final state)."""
        if self._probing:
            self._readout_stale = True
            return
        if self._handling:
            now = time.perf_counter()
            if now - self._readout_at < self.READOUT_INTERVAL_S:
                self._readout_stale = True
                return
            self._readout_at = now
        self._readout_stale = False
        lines = self.readout_text.split("\n")
        pixels = {k: [round(x, 1), round(y, 1)] for k, (x, y) in self.pixel_positions().items()}
        body = "<br>".join(
            f'<span class="splinelab-{"active" if j == 0 else "state"}">{html.escape(t)}</span>'
            for j, t in enumerate(lines))
        value = (f"<div class=\"splinelab-readout-text\" data-pixels='"
                 f"{html.escape(json.dumps(pixels), quote=True)}' "
                 f"style=\"font-family: monospace\">{body}</div>")
        if self.readout.value != value:
            self.readout.value = value
        # the text a screen reader announces (the view's polite live region, throttled)
        self.figure_view.description = ". ".join(lines)

    @property
    def accessible_name(self) -> str:
        """The figure's name for assistive technology: its title and how to operate it."""
        import re

        name = self.title or re.sub(r"(?<=[a-z])(?=[A-Z])", " ", type(self).__name__).lower()
        how = []
        if self._sets:
            how.append("Tab selects a handle, arrow keys move it (Shift: farther)")
        if any(getattr(a, "name", "") == "3d" for a in self.fig.axes):
            how.append("on a 3-D view arrow keys turn it, + and - zoom")
        return f"{name}: interactive figure" + (". " + "; ".join(how) if how else "")

    # -- controls ----------------------------------------------------------------------
    def _register(self, name, widget, callback):
        def on_change(change):
            if self._syncing_depth:
                return
            with self.step():
                if callback is None:
                    self.update()
                else:
                    callback(change["new"])

        widget.observe(on_change, names="value")
        self.controls[name] = widget
        return widget

    def add_slider(self, name: str, description: str, min, max, value, step=None, *,
                   integer: bool = False, callback=None, readout_format=None):
        """A FloatSlider (IntSlider when ``integer``) whose changes call ``callback(new)``
        (default: ``update()``); stored in ``self.controls[name]``."""
        import ipywidgets as w

        kw = {"description": description, "min": min, "max": max, "value": value,
              "continuous_update": True, "style": {"description_width": "initial"}}
        if step is not None:
            kw["step"] = step
        if readout_format is not None:
            kw["readout_format"] = readout_format
        slider = w.IntSlider(**kw) if integer else w.FloatSlider(**kw)
        return self._register(name, slider, callback)

    def add_dropdown(self, name: str, description: str, options, value, *, callback=None):
        import ipywidgets as w

        dd = w.Dropdown(description=description, options=list(options), value=value)
        return self._register(name, dd, callback)

    def add_checkbox(self, name: str, description: str, value: bool, *, callback=None):
        import ipywidgets as w

        cb = w.Checkbox(description=description, value=bool(value), indent=False)
        return self._register(name, cb, callback)

    def keyboard_handles(self) -> list[list]:
        """[label, x, y, text] of every visible handle inside the view (CSS pixels, the
        readout's text): what Tab steps through and arrow keys move in the browser."""
        out = []
        (x0, x1), (y0, y1) = sorted(self.ax.get_xlim()), sorted(self.ax.get_ylim())
        for name, s in self._sets.items():
            if not s.visible:
                continue
            for i, (lab, p) in enumerate(zip(s.labels, s.positions(self), strict=True)):
                if x0 <= p[0] <= x1 and y0 <= p[1] <= y1:
                    x, y = self.pixel_position(name, i)
                    out.append([lab, round(x, 2), round(y, 2), fmt_point(lab, s.values[i])])
        return out

    # a drag frame is not sent when the browser's prediction is this close to it everywhere
    # -- display -----------------------------------------------------------------------
    @property
    def widget(self):
        """The whole explorer as one ipywidgets VBox: figure view, controls, readout."""
        if self._widget is None:
            import ipywidgets as w

            controls = list(self.controls.values())
            rows = [w.HBox(controls[i:i + 2]) for i in range(0, len(controls), 2)]
            self._widget = w.VBox([self.figure_view, *rows, self.readout])
            self._live = True
            self._serial = next(_SERIALS)
            _LIVE.add(self)
            self.figure_view.label = self.accessible_name
            _watch_cells()
            self.figure_view.observe(lambda _: self.request_frame(), names="dpr")
            self.push_frame()
        return self._widget

    def display(self):
        """Show the explorer in the notebook (also what the notebook does for ``explorer``)."""
        from IPython.display import display

        display(self)

    def _repr_mimebundle_(self, include=None, exclude=None, **kwargs):
        """The live widget, plus a static stand-in where widgets do not render (exported
        HTML, offline slide decks): a PNG of the figure in its current state with the
        readout below it (text/html), and the readout as text/plain."""
        bundle = dict(self.widget._repr_mimebundle_(include=include, exclude=exclude, **kwargs))
        png = self.static_png()
        text = self.readout_text
        alt = html.escape(f"{self.accessible_name.split(':')[0]}. {'. '.join(text.splitlines())}",
                          quote=True)
        readout = "<br>".join(html.escape(line) for line in text.splitlines())
        bundle["image/png"] = base64.b64encode(png).decode("ascii")
        bundle["text/html"] = (
            f'<figure class="splinelab-static" style="margin: 0">'
            f'<img src="data:image/png;base64,{bundle["image/png"]}" alt="{alt}" '
            f'width="{round(self.fig.bbox.width)}">'
            f'<figcaption style="font-family: monospace; font-size: 80%">{readout}'
            f"</figcaption></figure>")
        bundle["text/plain"] = text
        return bundle

    def static_png(self) -> bytes:
        """The whole figure as matplotlib draws it (moving artists included), as PNG."""
        import io

        buf = io.BytesIO()
        self.fig.savefig(buf, format="png", dpi=self.fig.dpi, facecolor=self.fig.get_facecolor())
        return buf.getvalue()

    def close(self) -> None:
        """Disconnect the mouse and close the figure."""
        import matplotlib.pyplot as plt

        for cid in self._cids:
            self.canvas.mpl_disconnect(cid)
        self._cids = []
        self._live = False
        _LIVE.discard(self)
        self.figure_view.close()
        plt.close(self.fig)
