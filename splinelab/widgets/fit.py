"""Explorer for lesson 20: drag data points and watch a B-spline fit follow them.

`FitExplorer` draws data points Q_k (handle set ``"data"``), the fitted `BSpline` from
`splinelab.fit`, its control polygon, and the residuals Q_k - C(ū_k) as short segments.
Controls: ``method`` (interpolate | least squares | smoothing), ``parametrization``
(uniform | centripetal | chordal), ``n_ctrl`` (control points of the approximations) and
``log_lam`` (log10 of the smoothing weight).
"""

from __future__ import annotations

import numpy as np

from .. import fit
from .. import palette as pal
from ..plot import segments_to_polyline, set_line_data
from .base import Explorer

__all__ = ["FitExplorer", "METHODS"]

METHODS = ("interpolate", "least squares", "smoothing")


def default_data(n: int = 12, seed: int = 20) -> np.ndarray:
    """Noisy samples of a wave: a curve a designer might trace by hand."""
    rng = np.random.default_rng(seed)
    x = np.linspace(0.0, 8.0, n)
    return np.column_stack([x, 1.5 * np.sin(0.8 * x) + 0.25 * rng.normal(size=n)])


class FitExplorer(Explorer):
    """Drag the data points; the fit, its control polygon and the residuals follow.

    ``curve`` is the current `BSpline`, ``params`` the data parameters ū_k, ``errors`` the
    distances |Q_k - C(ū_k)|.
    """

    def __init__(self, points=None, method: str = "least squares", *, degree: int = 3,
                 n_ctrl: int = 6, parametrization: str = "chordal", log_lam: float = -1.0,
                 n_samples: int = 300, figsize=(6.5, 3.5), title="fitting a B-spline"):
        pts = default_data() if points is None else points
        if method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {method!r}")
        if parametrization not in fit.PARAMETRIZATIONS:
            raise ValueError(f"parametrization must be one of {fit.PARAMETRIZATIONS}, "
                             f"got {parametrization!r}")
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        self.degree = int(degree)
        (self.polygon_line,) = self.ax.plot([], [], "s--", ms=4, lw=1, color=pal.BLUISH_GREEN,
                                            zorder=2)
        # residuals dotted reddish purple (palette series 3), unlike the solid curve
        (self.residual_line,) = self.ax.plot([], [], lw=1.2, zorder=3,
                                             **pal.series_style(3, markers=False))
        (self.curve_line,) = self.ax.plot([], [], lw=2.2, color=pal.CURVE, zorder=4)
        self.add_points("data", pts, [f"Q{i}" for i in range(len(pts))], label_text=False,
                        ms=7)
        n = len(self.values("data"))
        if not self.degree + 1 <= int(n_ctrl) <= n:
            raise ValueError(f"n_ctrl must be in {self.degree + 1}..{n}, got {n_ctrl}")
        self.add_dropdown("method", "method", METHODS, method)
        self.add_dropdown("parametrization", "parameters", fit.PARAMETRIZATIONS, parametrization)
        self.add_slider("n_ctrl", "control points", self.degree + 1, n, int(n_ctrl), 1,
                        integer=True)
        self.add_slider("log_lam", "log₁₀ λ", -4.0, 4.0, float(log_lam), 0.1)
        self.finish()

    def fit_view(self, margin: float = 0.15, points=None):
        """Fix the view around the data and the first fit's control polygon (which can reach
        beyond the data), so the polygon starts inside the figure."""
        if points is None:
            q = self.values("data")
            try:
                points = np.vstack([q, self.build().control_points])
            except ValueError:
                points = q
        super().fit_view(margin, points)

    @property
    def method(self) -> str:
        return self.controls["method"].value

    @property
    def lam(self) -> float:
        return float(10.0 ** self.controls["log_lam"].value)

    def build(self):
        """The fit of the current data with the current controls."""
        q = self.values("data")
        par = self.controls["parametrization"].value
        n_ctrl = int(self.controls["n_ctrl"].value)
        if self.method == "interpolate":
            return fit.interpolate(q, self.degree, parametrization=par)
        if self.method == "least squares":
            return fit.least_squares(q, n_ctrl, self.degree, parametrization=par)
        return fit.smoothing(q, n_ctrl, self.lam, self.degree, parametrization=par,
                             interpolate_ends=False)

    def recompute(self):
        q = self.values("data")
        par = self.controls["parametrization"].value
        try:
            self.params = fit.parameters(q, par)
            self.curve = self.build()
        except ValueError as exc:  # e.g. two data points dragged onto each other
            self.curve, self.error_message = None, str(exc)
            for line in (self.curve_line, self.polygon_line, self.residual_line):
                set_line_data(line, np.empty((0, 2)))
            return
        self.error_message = ""
        on_curve = self.curve(self.params)
        self.errors = np.linalg.norm(q - on_curve, axis=1)
        set_line_data(self.curve_line, self.curve(np.linspace(0.0, 1.0, self.n_samples)))
        set_line_data(self.polygon_line, self.curve.control_points)
        set_line_data(self.residual_line, segments_to_polyline(q, on_curve))

    def state_lines(self):
        if self.curve is None:
            return [f"no fit: {self.error_message}"]
        line = f"method = {self.method}; {self.curve.n_ctrl} control points"
        if self.method == "smoothing":
            line += f"; λ = {self.lam:.3g}"
        return [line, f"largest error = {self.errors.max():.4f}; "
                      f"rms error = {np.sqrt(np.mean(self.errors ** 2)):.4f}"]
