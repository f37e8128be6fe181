"""Explorer for lesson 01: analytic curves, direct versus incremental points, the tangent.

A dropdown picks line, circle, ellipse, parabola or hyperbola (`splinelab.analytic`);
sliders set the size parameters a, b, the rotation, the parameter range [start, end], the
number of points and a parameter position. Dots are the direct points Q(t_i), rings the
incremental ones (`AnalyticCurve.incremental`, notes Eqs. 2.17-2.23); an arrow shows the
unit tangent Q'/|Q'| at the chosen t. The centre (vertex, first point) is draggable.
"""

from __future__ import annotations

import numpy as np

from .. import palette as pal
from ..curves import analytic
from ..plot import segments_to_polyline, set_line_data
from .base import Explorer

__all__ = ["AnalyticExplorer", "make_curve"]

KINDS = ("line", "circle", "ellipse", "parabola", "hyperbola")
DEFAULT_RANGE = {"line": (0.0, 1.0), "circle": (0.0, 2 * np.pi), "ellipse": (0.0, 2 * np.pi),
                 "parabola": (-1.5, 1.5), "hyperbola": (-1.5, 1.5)}


def make_curve(kind: str, center, a: float, b: float, rotation_deg: float, start: float,
               end: float) -> analytic.AnalyticCurve:
    """The `splinelab.analytic` curve the explorer shows for these control values.

    line: from ``center`` along the rotation direction, length ``a``; circle: radius ``a``;
    ellipse and hyperbola: semi-axes ``a``, ``b``; parabola: focal length ``a``.
    """
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
    c = np.asarray(center, dtype=float)
    rot = np.radians(rotation_deg)
    if kind == "line":
        end_point = c + a * np.array([np.cos(rot), np.sin(rot)])
        return analytic.Line(c, end_point, start=start, end=end)
    if kind == "circle":
        return analytic.Circle(c, a, start, end)
    if kind == "ellipse":
        return analytic.Ellipse(c, a, b, rot, start, end)
    if kind == "parabola":
        return analytic.Parabola(c, a, rot, start, end)
    return analytic.Hyperbola(c, a, b, rot, start, end)


class AnalyticExplorer(Explorer):
    """Analytic curve explorer (see the module docstring).

    Controls: ``kind``, ``a``, ``b``, ``rotation`` (degrees), ``start``, ``end``, ``n``
    (points), ``t`` (position as a fraction of [start, end]). Handle set ``"center"``.
    After each update ``curve`` is the current curve, ``direct`` / ``incremental`` the
    two (n, 2) point sets and ``state`` a dict with t, point, derivative, speed, slope,
    direction (cosines), max_gap and trig_saved.
    """

    def __init__(self, kind: str = "circle", center=(0.0, 0.0), a: float = 2.0, b: float = 1.0,
                 *, n_points: int = 16, n_samples: int = 400, figsize=(6.0, 4.5),
                 title="analytic curves: direct vs incremental"):
        if kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        (self.curve_line,) = self.ax.plot([], [], lw=1.5, color=pal.CURVE, zorder=2)
        (self.direct_dots,) = self.ax.plot([], [], "o", ms=3, color=pal.CURVE, zorder=4)
        (self.incremental_rings,) = self.ax.plot([], [], "o", ms=9, mfc="none", mew=1.2,
                                                 color=pal.VERMILLION, zorder=4)
        # the tangent dash-dot (palette series 2, bluish green), the point at t a black diamond:
        # neither is told from the curve and its dots by colour alone (WCAG 1.4.1)
        (self.tangent_line,) = self.ax.plot([], [], lw=2.5, zorder=5,
                                            **pal.series_style(2, markers=False))
        (self.marker,) = self.ax.plot([], [], "D", ms=7, color=pal.HIGHLIGHT, zorder=6)
        self.add_points("center", [center], ["C"], color=pal.CONTROL_POINTS)
        lo, hi = DEFAULT_RANGE[kind]
        self.add_dropdown("kind", "curve", KINDS, kind, callback=self._on_kind)
        self.add_slider("a", "a", 0.2, 5.0, a, 0.05, callback=self._on_shape)
        self.add_slider("b", "b", 0.2, 5.0, b, 0.05, callback=self._on_shape)
        self.add_slider("rotation", "rotation (°)", -180.0, 180.0, 0.0, 1.0,
                        callback=self._on_shape)
        # step 0.001 so that 2π and ±1.5 survive the browser's snapping to the step grid
        for name, value in (("start", lo), ("end", hi)):
            self.add_slider(name, name, -6.3, 6.3, value, 0.001, readout_format=".3f",
                            callback=self._on_shape)
        self.add_slider("n", "points", 3, 80, n_points, integer=True)
        self.add_slider("t", "t (fraction)", 0.0, 1.0, 0.125, 0.005)
        self.curve = None
        self.state: dict = {}
        self.recompute()
        self.finish()
        self.fit_view(0.15, self._view_points())

    # -- controls ----------------------------------------------------------------------
    def _value(self, name):
        return self.controls[name].value

    def _on_kind(self, kind):
        lo, hi = DEFAULT_RANGE[kind]
        with self.syncing():
            self.controls["start"].value = lo
            self.controls["end"].value = hi
        self._on_shape(None)

    def _on_shape(self, _value):
        self.update()
        self.fit_view(0.15, self._view_points())
        self.refresh_readout()

    def _view_points(self):
        return np.vstack([self.curve(self.curve.parameters(50)), self.values("center")])

    # -- model -------------------------------------------------------------------------
    @property
    def t(self) -> float:
        """The parameter value at the t slider: start + fraction·(end - start)."""
        lo, hi = self.curve.domain
        return lo + float(self._value("t")) * (hi - lo)

    def recompute(self):
        start, end = float(self._value("start")), float(self._value("end"))
        if not start < end:  # keep a valid range while the two sliders cross
            end = start + 0.05
        self.curve = make_curve(self._value("kind"), self.values("center")[0],
                                float(self._value("a")), float(self._value("b")),
                                float(self._value("rotation")), start, end)
        n = int(self._value("n"))
        self.direct = self.curve(self.curve.parameters(n))
        self.incremental, saved = self.curve.incremental(n, return_saved=True)
        set_line_data(self.curve_line, self.curve.sample(self.n_samples))
        set_line_data(self.direct_dots, self.direct)
        set_line_data(self.incremental_rings, self.incremental)
        t = self.t
        q, d = self.curve(t), self.curve.derivative()(t)
        speed = float(np.hypot(d[0], d[1]))
        direction = d / speed if speed > 0 else np.full(2, np.nan)
        size = 0.25 * float(np.max(np.ptp(self.direct, axis=0))) or 1.0
        set_line_data(self.marker, q[None])
        tip = q + size * direction
        set_line_data(self.tangent_line, segments_to_polyline(q[None], tip[None]))
        slope = d[1] / d[0] if abs(d[0]) > 1e-12 * max(speed, 1e-300) else np.inf
        self.state = {"kind": self._value("kind"), "t": t, "point": q, "derivative": d,
                      "speed": speed, "slope": float(slope), "direction": direction,
                      "max_gap": float(np.max(np.abs(self.incremental - self.direct))),
                      "trig_saved": int(saved)}

    def state_lines(self):
        s = self.state
        q, d, n = s["point"], s["derivative"], s["direction"]
        slope = "vertical (x' = 0)" if np.isinf(s["slope"]) else f"{s['slope']:.3f}"
        return [f"{s['kind']}: t = {s['t']:.3f}; Q(t) = ({q[0] + 0.0:.3f}, {q[1] + 0.0:.3f})",
                f"Q'(t) = ({d[0] + 0.0:.3f}, {d[1] + 0.0:.3f}); |Q'| = {s['speed']:.3f}; "
                f"dy/dx = {slope}",
                f"direction cosines = ({n[0] + 0.0:.3f}, {n[1] + 0.0:.3f})",
                f"incremental vs direct: max gap = {s['max_gap']:.1e}; "
                f"trig calls saved = {s['trig_saved']}"]
