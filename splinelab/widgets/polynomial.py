"""Explorer for lesson 02: edit a cubic through its power coefficients or its control points.

The same curve Q(t) = T·C = T·M_B·G is shown two ways: sliders hold the power
coefficients C (rows a, b, c, d for t³, t², t, 1; one slider per coordinate) and red
handles hold the Bézier control points G = M_B⁻¹·C. Changing either side rewrites the
other, so a student sees that one coefficient moves several control points and one
control point moves several coefficients.
"""

from __future__ import annotations

import numpy as np

from .. import basis
from .. import palette as pal
from ..curves.power import PowerCurve
from ..plot import set_line_data
from .base import Explorer

__all__ = ["PowerBasisExplorer"]

ROWS = ("a", "b", "c", "d")  # coefficient rows of t^3, t^2, t, 1
AXES = ("x", "y")


class PowerBasisExplorer(Explorer):
    """Power coefficients (sliders ``a_x`` ... ``d_y``) linked to Bézier control points.

    Handle set ``"points"`` holds P0..P3. ``coefficients`` is C = M_B·G (4, 2);
    ``curve`` the current `PowerCurve`; ``ghost_line`` shows the curve before the last
    change (``previous``).
    """

    model_attrs = ("curve", "_previous")

    STEP = 0.01  # slider resolution of the coefficients

    def __init__(self, control_points=((0.0, 0.0), (1.0, 2.0), (3.0, 2.0), (4.0, 0.0)), *,
                 n_samples: int = 200, figsize=(6.0, 4.0),
                 title="power coefficients vs control points"):
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        self.samples_t = np.linspace(0.0, 1.0, self.n_samples)
        self._m = np.asarray(basis.BEZIER, dtype=float)
        self._m_inv = np.linalg.inv(self._m)
        # the curve before the change dotted, like every explorer's grey comparison curve
        (self.ghost_line,) = self.ax.plot([], [], lw=1.5, ls=":", color=pal.GHOST, zorder=2)
        (self.curve_line,) = self.ax.plot([], [], lw=2.5, color=pal.CURVE, zorder=3)
        (self.polygon_line,) = self.ax.plot([], [], lw=1, ls="--", color=pal.CONTROL_POINTS,
                                            zorder=2)
        self.add_points("points", control_points)
        c = self._m @ self.values("points")
        for r, row in enumerate(ROWS):
            for k, axis in enumerate(AXES):
                bound = max(10.0, 2.0 * abs(c[r, k]))
                self.add_slider(f"{row}_{axis}", f"{row} ({axis})", -bound, bound, float(c[r, k]),
                                self.STEP, callback=lambda v, r=r, k=k: self._on_slider(r, k, v))
        self.curve = PowerCurve(c)
        self._previous = self.curve
        self.finish(margin=0.3)

    # -- model -------------------------------------------------------------------------
    @property
    def coefficients(self) -> np.ndarray:
        """C = M_B·G, shape (4, 2), rows for t³, t², t, 1 (a copy)."""
        return self._m @ self.values("points")

    def previous(self, t):
        """The curve as it was before the last change, evaluated at ``t``."""
        return self._previous(t)

    def _on_slider(self, row: int, axis: int, value: float) -> None:
        # the browser snaps a kernel-set value to the slider's step grid and sends it back;
        # such an echo (within half a step of the model) must not move the control points
        if abs(float(value) - self.coefficients[row, axis]) <= 0.5 * self.STEP + 1e-12:
            return
        self.set_coefficient(row, axis, value)

    def set_coefficient(self, row: int, axis: int, value: float) -> None:
        """Set C[row, axis] (as the slider does) and move the control points to M_B⁻¹·C."""
        c = self.coefficients
        c[int(row), int(axis)] = float(value)
        self.handle_set("points").values[:] = self._m_inv @ c
        self.update()
        self._keep_in_view()

    def _keep_in_view(self):
        """Refit the view (slider changes only) when the curve or a point leaves it."""
        pts = np.vstack([self.values("points"), self.curve(self.samples_t)])
        (x0, x1), (y0, y1) = self.ax.get_xlim(), self.ax.get_ylim()
        inside = (pts[:, 0] >= x0) & (pts[:, 0] <= x1) & (pts[:, 1] >= y0) & (pts[:, 1] <= y1)
        if not inside.all():
            self.fit_view(0.3, pts)
            self.refresh_readout()

    def recompute(self):
        c = self.coefficients
        if not np.allclose(c, self.curve.coefficients, rtol=0, atol=1e-9):
            # a no-op update (e.g. a slider echoing its value back) keeps the ghost
            self._previous = self.curve
        self.curve = PowerCurve(c)
        set_line_data(self.ghost_line, self._previous(self.samples_t))
        set_line_data(self.curve_line, self.curve(self.samples_t))
        set_line_data(self.polygon_line, self.values("points"))

    def sync_controls(self):
        c = self.coefficients
        with self.syncing():
            for r, row in enumerate(ROWS):
                for k, axis in enumerate(AXES):
                    s = self.controls[f"{row}_{axis}"]
                    v = float(c[r, k])
                    s.max = max(s.max, v)
                    s.min = min(s.min, v)
                    s.value = v

    def state_lines(self):
        c = self.coefficients
        return [f"{row}·t^{3 - r}: ({c[r, 0] + 0.0:.3f}, {c[r, 1] + 0.0:.3f})"
                for r, row in enumerate(ROWS)]
