"""Explorer for lesson 13: drag NURBS control points and change their weights.

C(t) = sum N_i w_i P_i / sum N_i w_i: raising w_i pulls the curve towards P_i, lowering it
pushes the curve away; with every weight equal the curve is the plain B-spline (shown as
a grey ghost for comparison).
"""

from __future__ import annotations

import numpy as np

from .. import palette as pal
from ..curves.bspline import BSpline
from ..curves.nurbs import NURBS
from ..plot import set_line_data
from .base import Explorer

__all__ = ["WeightsExplorer"]


class WeightsExplorer(Explorer):
    """Handle set ``"points"``; dropdown ``point`` picks a control point, slider ``weight``
    sets its weight (the selection follows the last dragged point).

    ``curve`` is the current `NURBS` (default: `NURBS.circle((0, 0), 1)`), ``polynomial``
    the B-spline with the same knots and control points (all weights 1).
    """

    follow_handles = True  # a drag that pushes a handle out of view refits the view
    model_attrs = ("_weights",)

    def __init__(self, curve: NURBS | None = None, *, n_samples: int = 400,
                 figsize=(5.5, 5.0), title="NURBS weights"):
        if curve is None:
            curve = NURBS.circle((0.0, 0.0), 1.0)
        if not isinstance(curve, NURBS) or curve.dim != 2:
            raise TypeError("curve must be a 2-D NURBS")
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        self._knots, self._degree = curve.knots, curve.degree
        self._weights = np.array(curve.weights, dtype=float)
        self.samples_t = np.linspace(*curve.domain, self.n_samples)
        (self.polygon_line,) = self.ax.plot([], [], ls="--", lw=1, color=pal.CONTROL_POINTS,
                                            zorder=2)
        # the comparison curve: grey and dotted (the polygon is dashed, the NURBS solid)
        (self.ghost_line,) = self.ax.plot([], [], lw=1.5, ls=":", color=pal.GHOST, zorder=2,
                                          label="all weights 1")
        (self.curve_line,) = self.ax.plot([], [], lw=2.5, color=pal.CURVE, zorder=3, label="NURBS")
        self.add_points("points", curve.control_points)
        labels = self.handle_set("points").labels
        self.add_dropdown("point", "point", labels, labels[0], callback=self._on_select)
        self.add_slider("weight", "weight", 0.05, 5.0, float(self._weights[0]), 0.01,
                        callback=self._on_weight, readout_format=".3f")
        self.finish(margin=0.2)

    @property
    def weights(self) -> np.ndarray:
        return self._weights.copy()

    @property
    def selected(self) -> int:
        return self.handle_set("points").labels.index(self.controls["point"].value)

    def _on_select(self, label):
        with self.syncing():
            self.controls["weight"].value = float(self._weights[self.selected])
        self.active = ("points", self.selected)
        self.refresh_readout()

    def _on_weight(self, w):
        self.set_weight(self.selected, w)

    def set_weight(self, index: int, weight: float) -> None:
        """Set w_index (> 0) and update."""
        s = self.handle_set("points")
        i = self._index(s, index)
        w = float(weight)
        if not (np.isfinite(w) and w > 0):
            raise ValueError(f"weight must be finite and positive, got {weight}")
        self._weights[i] = w
        self.active = ("points", i)
        with self.syncing():
            self.controls["point"].value = s.labels[i]
        self.update()

    def drag(self, name, index, xy):
        super().drag(name, index, xy)
        label = self.handle_set(name).labels[self._index(self.handle_set(name), index)]
        if self.controls["point"].value != label:
            self.controls["point"].value = label  # fires _on_select

    def sync_controls(self):
        with self.syncing():
            self.controls["weight"].value = float(self._weights[self.selected])

    def recompute(self):
        pts = self.values("points")
        self.curve = NURBS(self._knots, pts, self._weights, self._degree)
        self.polynomial = BSpline(self._knots, pts, self._degree)
        set_line_data(self.curve_line, self.curve(self.samples_t))
        set_line_data(self.ghost_line, self.polynomial(self.samples_t))
        set_line_data(self.polygon_line, pts)

    def radius_error(self, center=(0.0, 0.0), radius: float = 1.0) -> float:
        """max | |C(t) - center| - radius | over the samples (0 for an exact circle)."""
        d = np.linalg.norm(self.curve(self.samples_t) - np.asarray(center, float), axis=1)
        return float(np.max(np.abs(d - radius)))

    def state_lines(self):
        i = self.selected
        return [f"selected P{i}: w = {self._weights[i]:.3f}",
                "weights = [" + ", ".join(f"{w:.3f}" for w in self._weights) + "]"]
