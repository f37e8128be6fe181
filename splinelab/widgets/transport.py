"""How an explorer's figure reaches the browser and the browser's pointer comes back: frames,
messages, buffers and sequence numbers (`FrameTransport`, which `base.Explorer` inherits;
the teaching side, handles, controls and readout, is `base`).

The picture always shows the kernel's state: every kernel step that can change it (a
browser message, a control's change, a notebook cell: ``step`` and the ``post_execute``
hook ``after_cell``) ends with a numbered frame of the figure as it is then, and the
browser repaints whenever a frame's text or numbers change.

What the student sees is a `FigureView` (an anywidget canvas, see ``scene.py``): the static
part of the figure (frame, ticks, titles, legend) is rendered by matplotlib once, as a
picture, and again only when limits or titles change; the artists the explorer moves travel
as pixel coordinates (a few kB per frame) and the browser paints them. A drag in the browser
comes back through the same ``on_press`` / ``on_motion`` / ``on_release`` methods, with at
most two pointer messages in flight, one every 100 ms at most while the browser predicts
(stale positions are dropped in the browser).

The browser does not wait for the kernel to paint a drag (one kernel round trip alone is
about as long as the whole latency budget). The press frame and every frame whose structure
is new carry the *drag Jacobian* (``drag_jacobian``): how every number of the frame moves
with the pointer, measured by two probe moves of ``PROBE_PX``. Each pointer move is painted
in the browser's next animation frame as F(anchor) + J·(pointer - anchor) from the newest
kernel frame. That is exact for every artist linear in the dragged handle (curves and
patches B·P with fixed parameters, their control polygons, tangents and derivatives, handle
labels) and first order for the rest (knot and weight drags, curvature, arc length, least
squares refits, clamped or snapped handles); those are corrected as the kernel's exact frames
arrive, and the frame after the release is always the kernel's. Texts keep the kernel's
strings during a drag (they move, their numbers are at most one frame old). 3-D axes
are projected and orbited in the browser (drag rotates, the wheel zooms) and their view is
sent back (``on_view``). The matplotlib figure itself stays the static picture for exports
and slide decks.
"""

from __future__ import annotations

import itertools
import json
import time
import weakref
from contextlib import contextmanager
from types import SimpleNamespace

import numpy as np

__all__ = ["FrameTransport", "after_cell", "explorer_states"]

LEFT_BUTTON = 1

# displayed explorers; after every notebook cell each sends a frame if its figure changed
_LIVE: weakref.WeakSet = weakref.WeakSet()
_HOOKED: list = []
_SERIALS = itertools.count()   # explorers are numbered in the order they are displayed


def after_cell(*_args) -> None:
    """IPython ``post_execute`` hook: a cell that changed a displayed explorer (a call from
    code, a check cell, artists moved by hand) ends with a frame of its current state."""
    for explorer in list(_LIVE):
        explorer.flush_frame()


def explorer_states() -> dict[str, dict]:
    """{"<class> #<n>": ``seen_state()`` plus ``"sent"``: whether the last frame sent is the
    figure as it is now} of every displayed explorer, numbered in the order they were shown
    (what the lessons' test plugin compares cell by cell)."""
    out = {}
    for explorer in sorted(_LIVE, key=lambda e: e._serial):
        state = explorer.seen_state()
        state["sent"] = explorer._last_frame == explorer._frame_key(explorer.scene_frame())
        out[f"{type(explorer).__name__} #{explorer._serial}"] = state
    return out


def _watch_cells() -> None:
    try:
        from IPython import get_ipython
    except ImportError:
        return
    ip = get_ipython()
    if ip is not None and ip not in _HOOKED:
        ip.events.register("post_execute", after_cell)
        _HOOKED.append(ip)


class FrameTransport:
    """The browser side of an `Explorer`: numbered frames of its figure sent to its
    `FigureView`, and the view's pointer, view and pixel-ratio messages handled."""

    def _init_transport(self) -> None:
        self._live = False       # True once displayed: frames are sent from then on
        self._handling = False   # inside a browser message: one frame at its end
        self._dirty = False
        self._seq = 0
        self._frame = 0          # number of the last frame sent (``scene["frame"]``)
        self._last_frame = None  # what it showed (``_frame_key``)
        self._step_depth = 0     # inside ``step()``: frames wait for its end
        self._background_key = None
        self._views3d: dict[int, dict] = {}
        self.kernel_ms: list[float] = []  # time per browser pointer message (frame included)
        self._probing = False    # inside ``drag_jacobian``: no readout, no control sync
        self._anchor = None      # CSS pointer position the model's state corresponds to
        self._jac_key = None     # structure key of the last drag Jacobian sent
        self._jac = None         # its columns (float32 values, as the browser has them)
        self._sent = None        # (anchor, numbers, texts) of the last drag frame sent

    # -- frames for the browser ------------------------------------------------------
    def request_frame(self, *args, **kwargs) -> None:
        """Ask for the figure to be repainted (what ``canvas.draw_idle()`` does here): one
        frame goes to the browser now, or at the end of the kernel step under way (a browser
        message, a control change), or never when the explorer is not displayed."""
        self._dirty = True
        if self._live and not self._handling and not self._probing and not self._step_depth:
            self.push_frame()

    # The one rule of the picture: every kernel step that can change an explorer's state
    # (a browser message, a control's change, a notebook cell) ends with a frame of the
    # figure as it is then, whether or not the code that changed it asked for one (a view
    # refit after ``update``, a cell that moves artists itself).
    @contextmanager
    def step(self):
        """One kernel step: frames requested inside it become one frame at its end, and a
        figure changed without a request is sent too."""
        self._step_depth += 1
        try:
            yield
        finally:
            self._step_depth -= 1
            if not self._step_depth:
                self.flush_frame()

    def flush_frame(self) -> bool:
        """Send a frame if one was requested or the figure differs from the last frame sent
        (its numbers, items or background); returns whether one was sent."""
        if not self._live or self._probing or self._handling or self._step_depth:
            return False
        frame = self.scene_frame()
        if not self._dirty and self._last_frame == self._frame_key(frame):
            return False
        self.push_frame(frame=frame)
        return True

    def _frame_key(self, frame) -> tuple:
        from .scene import background_signature

        data, buf = frame
        return (json.dumps([data["axes"], data.get("handles")], separators=(",", ":")), buf,
                background_signature(self.fig), self.figure_view.dpr)

    def scene_frame(self) -> tuple[dict, bytes]:
        """(scene JSON, float32 buffer) of the current figure (see ``scene.scene``)."""
        from .scene import is_axes3d, scene

        for i, ax in enumerate(self.fig.axes):
            if is_axes3d(ax):
                v = self._views3d.setdefault(i, {"elev": None, "azim": None, "rev": 0})
                now = (float(ax.elev), float(ax.azim))
                if (v["elev"], v["azim"]) != now:   # changed from the kernel: a new revision
                    v.update(elev=now[0], azim=now[1], rev=v["rev"] + 1)
        data, buf = scene(self.fig, {i: dict(v) for i, v in self._views3d.items()})
        data["handles"] = self.keyboard_handles()
        data["handle_axes"] = self.fig.axes.index(self.ax)
        return data, buf

    def push_frame(self, seq: int | None = None, started: float | None = None,
                   frame: tuple[dict, bytes] | None = None) -> None:
        """Send the current frame (and a new background if its signature changed)."""
        from .scene import background_png, background_signature

        self._dirty = False
        png = None
        key = (background_signature(self.fig), self.figure_view.dpr)
        if key != self._background_key:
            # drawn first: a draw applies the layout (fixed aspects), which moves pixels
            png = background_png(self.fig, self.figure_view.dpr)
            key, frame = (background_signature(self.fig), self.figure_view.dpr), None
            self._background_key = key
        data, buf = self.scene_frame() if frame is None else frame
        self._last_frame = self._frame_key((data, buf))
        if self._dragging is not None and self._anchor is not None:
            data, buf = self._with_drag_jacobian(data, buf)
            if data is None:    # the browser's prediction already shows this state
                self.figure_view.send({"type": "ack", "seq": self._seq if seq is None
                                       else int(seq), "exact": True})
                return
        else:
            self._sent = None
        data["seq"] = self._seq if seq is None else int(seq)
        # every frame has a new number, so its scene text differs from the last one even
        # when only numbers moved (a slider, a menu, code): the browser always sees a change
        self._frame += 1
        data["frame"] = self._frame
        with self.figure_view.hold_sync():
            if png is not None:
                self.figure_view.background = png
                self.figure_view.background_id += 1
            if started is not None:
                data["kernel_ms"] = round(1e3 * (time.perf_counter() - started), 3)
            self.figure_view.scene = json.dumps(data, separators=(",", ":"))
            self.figure_view.scene_data = buf

    PROBE_PX = 4.0  # CSS pixels the pointer is moved by to measure the drag Jacobian

    # (CSS pixels in 2-D axes, data units for 3-D vertices) and its texts are the same
    PREDICTION_TOL = 0.02

    def drag_jacobian(self, anchor) -> tuple[np.ndarray, np.ndarray] | None:
        """d(frame numbers)/d(pointer), by moving the pointer of the drag under way from
        CSS pixel ``anchor`` (where the model's state is) by ``PROBE_PX`` right, then down,
        and back; None when a probe changed the frame's structure or the background.

        Every number of a frame (the pixel or 3-D coordinates of every artist and text
        anchor) is a function F(pointer). Most are linear in the dragged handle: a sampled
        curve or patch is B·P with B fixed by the parameters (Hermite, Bézier, B-splines with
        fixed knots, cardinal and power forms, surfaces, their derivatives; rational curves
        with fixed weights), so F(p) = F(a) + J·(p - a) holds exactly and the browser can
        paint the drag on the pointer event itself. Where F is not linear (a knot or weight
        drag, curvature, clamped handles) it is the first-order prediction; the kernel's
        exact frame replaces it as soon as it arrives, and the frame after the release is
        always exact."""
        from .scene import background_signature, is_axes3d, structure_key

        d0, b0 = self.scene_frame()
        key0, sig0 = structure_key(d0), background_signature(self.fig)
        base = np.frombuffer(b0, dtype=np.float32).astype(float)
        ax, ay = (float(v) for v in anchor)
        cols, h = [], self.PROBE_PX
        # probes keep the limits (an explorer's sticky limits would otherwise grow for good)
        limits = [(a, a.get_xlim(), a.get_ylim()) for a in self.fig.axes if not is_axes3d(a)]

        def keep_limits():
            for a, xl, yl in limits:
                if (a.get_xlim(), a.get_ylim()) != (xl, yl):
                    a.set_xlim(xl)
                    a.set_ylim(yl)

        self._probing = True
        try:
            for dx, dy in ((h, 0.0), (0.0, h)):
                self.on_motion(self._pointer_event(ax + dx, ay + dy))
                keep_limits()
                d, b = self.scene_frame()
                if structure_key(d) != key0 or background_signature(self.fig) != sig0:
                    cols = None
                    break
                cols.append((np.frombuffer(b, dtype=np.float32).astype(float) - base) / h)
        finally:
            self.on_motion(self._pointer_event(ax, ay))
            keep_limits()
            self._probing = False
        if cols is None or background_signature(self.fig) != sig0:
            return None
        return cols[0], cols[1]

    def _with_drag_jacobian(self, data: dict, buf: bytes) -> tuple[dict | None, bytes]:
        """The frame of a drag: its pointer ``anchor`` and structure ``key``, plus (when the
        structure is new) the drag Jacobian's two columns appended to the buffer; (None, b"")
        when the browser's prediction from the last frame sent matches this one (within
        ``PREDICTION_TOL``, same texts), so nothing needs to travel."""
        import zlib

        from .scene import background_signature, structure_key

        def key_of(d):
            text = structure_key(d) + repr(background_signature(self.fig))
            return zlib.crc32(text.encode()) & 0x7FFFFFFF

        def texts_of(d):
            return [it.get("s") for ax in d["axes"] for it in ax.get("items", [])
                    if it.get("t") == "text"]

        anchor = np.array(self._anchor, dtype=float)
        key = key_of(data)
        exact = np.frombuffer(buf, dtype=np.float32).astype(float)
        if key == self._jac_key and self._sent is not None:
            s_anchor, s_base, s_texts = self._sent
            jx, jy = self._jac
            d = anchor - s_anchor
            predicted = s_base + jx * d[0] + jy * d[1]
            same_nan = np.array_equal(np.isnan(predicted), np.isnan(exact))
            if same_nan and texts_of(data) == s_texts:
                both = ~np.isnan(exact)
                if not both.any() or np.max(np.abs(predicted[both] - exact[both])) <= \
                        self.PREDICTION_TOL:
                    return None, b""
        if key != self._jac_key:
            sig = background_signature(self.fig)
            jac = self.drag_jacobian(self._anchor)
            if background_signature(self.fig) != sig:   # a probe moved sticky limits
                data, buf = self.scene_frame()
                exact = np.frombuffer(buf, dtype=np.float32).astype(float)
                key, jac = key_of(data), None
            if jac is not None:
                data["jac"] = {"o": len(buf) // 4}
                buf = b"".join([buf, jac[0].astype(np.float32).tobytes(),
                                jac[1].astype(np.float32).tobytes()])
                self._jac = (jac[0].astype(np.float32).astype(float),
                             jac[1].astype(np.float32).astype(float))
            self._jac_key = key if jac is not None else None
        self._sent = (anchor, exact, texts_of(data))
        data["anchor"] = [round(float(v), 3) for v in self._anchor]
        data["key"] = key
        return data, buf

    def _pointer_event(self, x: float, y: float, button: int = LEFT_BUTTON):
        """A matplotlib-like mouse event at canvas CSS pixel (x right, y down)."""
        d = self._dpr()
        xd, yd = float(x) * d, float(self.fig.bbox.height - float(y) * d)
        inaxes = None
        for ax in [self.ax, *self.fig.axes]:
            if ax.get_visible() and ax.bbox.contains(xd, yd):
                inaxes = ax
                break
        xdata = ydata = None
        if inaxes is not None and getattr(inaxes, "name", "") != "3d":
            xdata, ydata = inaxes.transData.inverted().transform((xd, yd))
        return SimpleNamespace(x=xd, y=yd, xdata=xdata, ydata=ydata, inaxes=inaxes,
                               button=button)

    def _on_view_message(self, widget, content, buffers) -> None:
        """A message from the browser: press / move / release (2-D) or view (3-D)."""
        started = time.perf_counter()
        kind = content.get("type")
        seq = content.get("seq")
        if seq is not None:
            self._seq = max(self._seq, int(seq))
        self._handling = True
        try:
            if kind in ("press", "move", "release"):
                event = self._pointer_event(content["x"], content["y"])
                if kind == "press" and content.get("handle") is not None:
                    # a keyboard step: the selected handle, even where handles overlap
                    labels = [lab for t in self._sets.values() for lab in t.labels]
                    if str(content["handle"]) in labels:
                        self._grab = self.locate(str(content["handle"]))
                {"press": self.on_press, "move": self.on_motion,
                 "release": self.on_release}[kind](event)
                self._grab = None
                self._anchor = None
                if kind == "press" and self._dragging is not None:
                    # the first frame of a drag: the state at the grabbed handle, with the
                    # Jacobian the browser paints the drag with until the kernel catches up
                    self._anchor = self.pixel_position(*self._dragging)
                    # a move onto the handle itself: the model takes its dragging look
                    # (some explorers highlight what a drag affects) before the first frame
                    self.on_motion(self._pointer_event(*self._anchor))
                    self._jac_key = None
                    self._dirty = True
                elif kind == "move" and self._dragging is not None:
                    self._anchor = (float(content["x"]), float(content["y"]))
                elif kind == "release":
                    self._jac_key = None
                    self._dirty = True     # the release frame is the kernel's, always
            elif kind == "view":
                self._view_from_browser(int(content["axes"]), float(content["elev"]),
                                        float(content["azim"]))
            elif kind == "dpr":
                self._dirty = True
        finally:
            self._handling = False
            if self._sync_stale and kind != "move":
                self.sync_controls()
                self._sync_stale = False
            if self._readout_stale and kind != "move":
                self.refresh_readout()
            frame = None
            if self._live and not self._dirty and kind != "move":   # changed unasked?
                frame = self.scene_frame()
                self._dirty = self._last_frame != self._frame_key(frame)
            if self._dirty and self._live:
                self.push_frame(self._seq, started, frame)
                self.kernel_ms.append(1e3 * (time.perf_counter() - started))
            elif seq is not None:
                self.figure_view.send({"type": "ack", "seq": int(seq)})

    def _view_from_browser(self, index: int, elev: float, azim: float) -> None:
        ax = self.fig.axes[index]
        ax.view_init(elev=elev, azim=azim)
        v = self._views3d.setdefault(index, {"rev": 0})
        v.update(elev=float(ax.elev), azim=float(ax.azim))   # the browser has it: no new rev
        self.on_view(ax, float(ax.elev), float(ax.azim))

    def on_view(self, ax, elev: float, azim: float) -> None:
        """Subclass hook: the student orbited 3-D axes ``ax`` in the browser (degrees)."""
