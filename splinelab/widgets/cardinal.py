"""Explorer for lesson 12: a cardinal (Catmull–Rom) spline with tension and parametrization.

Each segment P[i] -> P[i+1] is a Hermite cubic with tangents R_i = tension·(P[i+1] - P[i-1])
(uniform parametrization), drawn together with its Bézier control points
P[i], P[i] + R_i/3, P[i+1] - R_{i+1}/3, P[i+1].
"""

from __future__ import annotations

import numpy as np

from .. import palette as pal
from ..curves.cardinal import ALPHAS, CatmullRom
from ..plot import set_line_data
from .base import Explorer

__all__ = ["CardinalExplorer"]


class CardinalExplorer(Explorer):
    """Handle set ``"points"``; slider ``tension``; dropdown ``parametrization``; checkbox
    ``bezier`` shows every segment's Bézier control points. ``curve`` is the `CatmullRom`."""

    follow_handles = True  # a drag that pushes a handle out of view refits the view

    def __init__(self, points=None, tension: float = 0.5, parametrization: str = "uniform", *,
                 n_samples: int = 400, figsize=(6.5, 4.5), title="cardinal spline"):
        if points is None:
            points = [(0, 0), (1, 2), (3, 2.5), (4, 0.5), (6, 1.5), (7, 0)]
        if parametrization not in ALPHAS:
            raise ValueError(f"parametrization must be one of {sorted(ALPHAS)}, "
                             f"got {parametrization!r}")
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        (self.polygon_line,) = self.ax.plot([], [], ls="--", lw=1, color=pal.CONTROL_POINTS,
                                            zorder=2)
        (self.bezier_line,) = self.ax.plot([], [], "s-", ms=4, lw=0.8, color=pal.BLUISH_GREEN,
                                           zorder=3)
        (self.curve_line,) = self.ax.plot([], [], lw=2.5, color=pal.CURVE, zorder=4)
        self.add_points("points", points)
        self.add_slider("tension", "tension τ", 0.0, 1.5, float(tension), 0.01)
        self.add_dropdown("parametrization", "parametrization", tuple(ALPHAS), parametrization)
        self.add_checkbox("bezier", "Bézier points", True)
        self.finish()

    @property
    def tension(self) -> float:
        return float(self.controls["tension"].value)

    def recompute(self):
        self.curve = CatmullRom(self.values("points"), self.tension,
                                parametrization=self.controls["parametrization"].value)
        set_line_data(self.curve_line, self.curve(self.curve.parameters(self.n_samples)))
        set_line_data(self.polygon_line, self.values("points"))
        bez = self.curve.bezier_control_points()  # (n_seg, 4, 2)
        nan = np.full((bez.shape[0], 1, 2), np.nan)
        set_line_data(self.bezier_line, np.concatenate([bez, nan], axis=1).reshape(-1, 2))
        self.bezier_line.set_visible(bool(self.controls["bezier"].value))

    def state_lines(self):
        n_seg = len(self.values("points")) - 3
        return [f"tension = {self.tension:.2f}; "
                f"parametrization = {self.controls['parametrization'].value}; "
                f"{n_seg} segments"]
