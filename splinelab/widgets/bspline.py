"""Explorers for lessons 10 and 11: a knot-vector editor and B-spline local control.

`KnotVectorEditor` shows every B-spline basis function N_{i,p} of a knot vector; the knots
are handles on a line below the plot. Dragging a knot onto a neighbour stacks it there
(multiplicity + 1, drawn one row lower); a slider sets the degree p.

`LocalControlExplorer` is a B-spline curve with draggable control points; after a drag the
segments that moved are highlighted, and `support_segments(i)` says which ones theory
predicts: N_{i,p} is nonzero only on the spans [u_i, u_{i+p+1}) (local support), so P_i
moves at most p + 1 segments.
"""

from __future__ import annotations

import numpy as np

from .. import palette as pal
from ..basis import padded_basis, stack_ranks
from ..curves.bspline import BSpline
from ..plot import set_line_data
from .base import Explorer

__all__ = ["KnotVectorEditor", "LocalControlExplorer"]


class KnotVectorEditor(Explorer):
    """Drag knots along a line; stack them to raise the multiplicity; slider ``degree``.

    Handle set ``"knots"`` (labels u0, u1, ...): x is the knot value, y its row in a stack.
    ``knots`` is the current vector, ``basis_values`` the (n_samples, n_functions) values on
    ``samples_t``; the shaded band is the domain [u_p, u_{n}] where the functions sum to 1.
    """

    ROW = 0.09  # vertical spacing of stacked knots (data units)

    def __init__(self, knots=(0, 1, 2, 3, 4, 5, 6, 7, 8, 9), degree: int = 2, *, snap: float = 0.12,
                 n_samples: int = 400, figsize=(7.0, 4.0), title="B-spline basis functions"):
        kv = np.array(knots, dtype=float)
        if kv.ndim != 1 or kv.size < 3 or np.any(np.diff(kv) < 0) or not np.all(np.isfinite(kv)):
            raise ValueError("knots must be a finite nondecreasing 1-D sequence of >= 3 values")
        if not kv[0] < kv[-1]:
            raise ValueError("knots must not all be equal")
        self.snap = float(snap)
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        self.samples_t = np.linspace(kv[0], kv[-1], self.n_samples)
        self.lo, self.hi = float(kv[0]), float(kv[-1])
        self.domain_band = self.ax.axvspan(kv[0], kv[-1], color="0.92", zorder=0)
        (self.sum_line,) = self.ax.plot([], [], ls=":", color="k", lw=1.2, zorder=2,
                                        label="sum")
        # basis function j: series j's colour, dash and marker (colour is never the only cue)
        self.basis_lines = [self.ax.plot([], [], lw=2, zorder=3, **pal.series_style(j))[0]
                            for j in range(kv.size - 1)]
        self.ax.axhline(0.0, color="0.5", lw=0.8, zorder=1)
        self.add_points("knots", np.column_stack([kv, np.zeros_like(kv)]),
                        [f"u{i}" for i in range(kv.size)], label_text=False,
                        marker="^", color="k", ms=9)
        self.add_slider("degree", "degree p", 0, self.max_degree, int(degree), 1, integer=True)
        self.finish()

    # -- view ------------------------------------------------------------------------
    def fit_view(self, margin: float = 0.15, points=None):
        """Fixed view: the knot range plus a margin in x, basis values and stacks in y."""
        pad = margin * (self.hi - self.lo)
        self.ax.set_xlim(self.lo - pad, self.hi + pad)
        self.ax.set_ylim(-self.ROW * (self.max_degree + 2.5), 1.15)
        self.ax.set_autoscale_on(False)

    # -- model -------------------------------------------------------------------------
    @property
    def max_degree(self) -> int:
        return min(5, (len(self.handle_set("knots").values) - 2) // 2)

    @property
    def degree(self) -> int:
        return int(self.controls["degree"].value)

    @property
    def knots(self) -> np.ndarray:
        return self.values("knots")[:, 0]

    @property
    def n_functions(self) -> int:
        return self.knots.size - self.degree - 1

    @property
    def domain(self) -> tuple[float, float]:
        kv, p = self.knots, self.degree
        return float(kv[p]), float(kv[kv.size - p - 1])

    def multiplicity(self, value) -> int:
        return int(np.count_nonzero(self.knots == float(value)))

    def drag(self, name, index, xy):
        """Move knot ``index`` to x (kept between its neighbours; snapped onto a neighbour
        closer than ``snap``, which stacks it there). y is ignored."""
        if name != "knots":
            return super().drag(name, index, xy)
        s = self.handle_set(name)
        i = self._index(s, index)
        x = float(np.asarray(xy, dtype=float).reshape(-1)[0])
        if not np.isfinite(x):
            raise ValueError(f"xy must be a finite 2-D point, got {xy}")
        kv = s.values[:, 0]
        left = kv[i - 1] if i > 0 else self.ax.get_xlim()[0]
        right = kv[i + 1] if i < kv.size - 1 else self.ax.get_xlim()[1]
        x = min(max(x, left), right)
        if i > 0 and x - left < self.snap:
            x = left
        elif i < kv.size - 1 and right - x < self.snap:
            x = right
        super().drag(name, i, (x, s.values[i, 1]))

    def set_knots(self, knots) -> None:
        """Replace every knot value at once (same count, nondecreasing)."""
        kv = np.array(knots, dtype=float)
        s = self.handle_set("knots")
        if kv.shape != (len(s.values),) or np.any(np.diff(kv) < 0):
            raise ValueError(f"knots must be {len(s.values)} nondecreasing values, got {kv}")
        s.values[:, 0] = kv
        self.update()

    def recompute(self):
        s = self.handle_set("knots")
        kv = s.values[:, 0]
        s.values[:, 1] = -self.ROW * (1 + stack_ranks(kv))
        p = self.degree
        t = self.samples_t
        self.basis_values = padded_basis(kv, p, t)
        # each N_{j,p} drawn over its support [u_j, u_{j+p+1}] only: outside it is 0 on the
        # axis line, and eight dashed copies of that zero cost the browser most of a frame
        n = self.basis_values.shape[1]
        outside = (t[:, None] < kv[None, :n]) | (t[:, None] > kv[None, p + 1:p + 1 + n])
        drawn = np.where(outside, np.nan, self.basis_values)
        for j, line in enumerate(self.basis_lines):
            if j < n:
                line.set_data(t, drawn[:, j])
                line.set_visible(True)
            else:
                line.set_data([], [])
                line.set_visible(False)
        lo, hi = self.domain
        inside = (t >= lo) & (t <= hi)
        total = np.where(inside, self.basis_values.sum(axis=1), np.nan)
        self.sum_line.set_data(t, total)
        self.domain_band.set_x(lo)
        self.domain_band.set_width(max(hi - lo, 0.0))

    def continuity(self) -> dict[float, int]:
        """{interior knot value: C^k order p - multiplicity} (-1 means a jump)."""
        kv, p = self.knots, self.degree
        lo, hi = self.domain
        return {float(u): p - self.multiplicity(u) for u in np.unique(kv) if lo < u < hi}

    def state_lines(self):
        kv = self.knots
        lo, hi = self.domain
        cont = ", ".join(f"C{c} at {u:g}" for u, c in self.continuity().items())
        return [f"degree = {self.degree}; {self.n_functions} basis functions",
                "knots = [" + ", ".join(f"{u:.2f}" for u in kv) + "]",
                f"domain = [{lo:.2f}, {hi:.2f}]; " + (cont or "no interior knots")]


class LocalControlExplorer(Explorer):
    """Drag a control point of a B-spline: the segments that changed are highlighted.

    Controls: ``degree`` slider and ``knots`` dropdown ("uniform" | "clamped").
    ``curve`` is the current `BSpline`; ``changed_segments`` lists the segments (knot span
    order, 0-based) that moved in the last drag (a mouse drag: since the press);
    ``support_segments(i)`` the ones N_i
    touches. Knot positions on the curve are marked with small black dots.
    """

    follow_handles = True  # a drag that pushes a handle out of view refits the view
    model_attrs = ("curve", "changed_segments", "ghost_line")

    KNOTS = ("uniform", "clamped")

    def __init__(self, points=None, degree: int = 3, knots: str = "uniform", *,
                 n_samples: int = 400, figsize=(6.5, 4.5), title="B-spline local control"):
        if points is None:
            points = [(0, 0), (1, 2), (2.5, 2.5), (4, 1), (5, 2.5), (6.5, 2), (7, 0), (8, 1)]
        if knots not in self.KNOTS:
            raise ValueError(f"knots must be one of {self.KNOTS}, got {knots!r}")
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        (self.polygon_line,) = self.ax.plot([], [], ls="--", lw=1, color=pal.CONTROL_POINTS,
                                            zorder=2)
        # the curve before the change: grey and dotted (the polygon is dashed, the curve solid)
        (self.ghost_line,) = self.ax.plot([], [], lw=1.5, ls=":", color=pal.GHOST, zorder=2)
        (self.curve_line,) = self.ax.plot([], [], lw=2, color=pal.CURVE,
                                          zorder=3)
        (self.changed_line,) = self.ax.plot([], [], lw=4, color=pal.REDDISH_PURPLE, alpha=0.8,
                                            zorder=4)
        (self.knot_marks,) = self.ax.plot([], [], "o", ms=4, color="k", zorder=4)
        self.add_points("points", points)
        n = len(self.values("points"))
        if not 1 <= int(degree) <= n - 1:
            raise ValueError(f"degree must be in 1..{n - 1} for {n} points, got {degree}")
        self.add_slider("degree", "degree p", 1, min(5, n - 1), int(degree), 1, integer=True,
                        callback=lambda v: self._restructure())
        self.add_dropdown("knots", "knots", self.KNOTS, knots,
                          callback=lambda v: self._restructure())
        self.changed_segments: list[int] = []
        self.curve = None
        self._drag_start = None   # during a mouse drag: the curve at the press
        self.finish()

    def on_press(self, event) -> None:
        """A mouse drag compares with the curve at the press: the grey ghost stays the shape
        before the drag and the highlight the segments the whole drag changed."""
        super().on_press(event)
        self._drag_start = self.curve if self._dragging is not None else None

    def on_release(self, event) -> None:
        self._drag_start = None
        super().on_release(event)

    # -- model -------------------------------------------------------------------------
    @property
    def degree(self) -> int:
        return int(self.controls["degree"].value)

    def build(self) -> BSpline:
        pts = self.values("points")
        if self.controls["knots"].value == "uniform":
            return BSpline.uniform(pts, self.degree)
        return BSpline.clamped(pts, self.degree)

    def segment_parameters(self, curve: BSpline | None = None) -> list[np.ndarray]:
        """Sample parameters of every nonempty knot span of ``curve`` (default: current)."""
        c = self.curve if curve is None else curve
        kv, p = c.knots, c.degree
        m = max(2, self.n_samples // max(1, c.n_ctrl - p))
        return [np.linspace(kv[k], kv[k + 1], m) for k in range(p, c.n_ctrl) if kv[k] < kv[k + 1]]

    def support_segments(self, i: int) -> list[int]:
        """Segments (0-based) on which N_{i,p} is not identically zero: spans i .. i + p
        that lie in the domain."""
        c = self.curve
        kv, p = c.knots, c.degree
        spans = [k for k in range(p, c.n_ctrl) if kv[k] < kv[k + 1]]
        return [j for j, k in enumerate(spans) if i <= k <= i + p]

    def _restructure(self):
        self.changed_segments = []
        self.curve = None
        self.update()

    def recompute(self):
        old = self.curve if self._drag_start is None else self._drag_start
        self.curve = self.build()
        params = self.segment_parameters()
        samples = [self.curve(t) for t in params]
        if old is not None and old.n_ctrl == self.curve.n_ctrl and \
                np.array_equal(old.knots, self.curve.knots):
            before = [old(t) for t in params]
            self.changed_segments = [j for j, (a, b) in enumerate(zip(before, samples,
                                                                      strict=True))
                                     if np.max(np.abs(a - b)) > 1e-12]
            if self.changed_segments or self._drag_start is not None:
                set_line_data(self.ghost_line, np.vstack(before))
        else:
            set_line_data(self.ghost_line, np.empty((0, 2)))
        nan = np.full((1, 2), np.nan)
        set_line_data(self.curve_line, np.vstack(samples))
        shown = self.changed_segments
        if self._drag_start is not None and self._dragging is not None:
            # a mouse drag highlights from the press on what it can change: the support of
            # the grabbed point (the same picture all drag long)
            shown = self.support_segments(self._dragging[1])
        hl = [x for j in shown for x in (samples[j], nan)]
        set_line_data(self.changed_line, np.vstack(hl) if hl else np.empty((0, 2)))
        set_line_data(self.knot_marks, np.vstack([s[[0, -1]] for s in samples]))
        set_line_data(self.polygon_line, self.values("points"))

    def state_lines(self):
        c = self.curve
        n_seg = len(self.segment_parameters())
        lines = [f"degree = {c.degree}; {c.n_ctrl} points; {c.knots.size} knots; "
                 f"{n_seg} segments",
                 "changed segments = " + (", ".join(map(str, self.changed_segments)) or "none")]
        if self.active is not None:
            i = self.active[1]
            segs = self.support_segments(i)
            lines.append(f"P{i} is in segment{'s' if len(segs) != 1 else ''} "
                         + ", ".join(map(str, segs)))
        return lines
