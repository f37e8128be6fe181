"""Explorers for lessons 07-09: a junction of two curves, classified live.

* `JunctionExplorer` (lesson 07): two Bézier curves a (P0...) and b (Q0...); drag any
  control point. A dropdown can enforce a join (C0, G1 with ratio k, C1, C2, G2 with k and
  β2): after every change b is rebuilt by `splinelab.continuity.join_*`, which moves only
  Q0...Q_order. The readout shows `splinelab.continuity.junction` (C, G, ratio, signed
  curvatures at the joint); curvature combs show G2 (or its absence) at a glance.
* `CoefficientExplorer` (lesson 08): two power-form curves n(t), r(t) on [0, 1], one slider
  per coefficient; the end n(1) and the start r(0) are draggable (they move the constant
  terms). The classification updates with every change.
* `MotionPlayer` (lesson 09): a `JunctionExplorer` whose joined path is travelled by a
  camera with equal parameter steps (or equal arc-length steps, constant speed); an
  ipywidgets ``Play`` drives the frame, and two panels plot speed |r'| and acceleration
  |r''| against time with a cursor.

Convention throughout (as in `splinelab.continuity`): a'(end) = k·b'(start).
"""

from __future__ import annotations

import numpy as np

from .. import palette as pal
from ..continuity import join_c0, join_c1, join_c2, join_g1, join_g2, junction
from ..curves.bezier import Bezier
from ..curves.piecewise import PiecewiseCurve
from ..curves.power import PowerCurve
from ..geometry import signed_curvature_from
from ..plot import curvature_comb, segments_to_polyline, set_line_data
from .base import Explorer

__all__ = ["JunctionExplorer", "CoefficientExplorer", "MotionPlayer", "junction_lines",
           "signed_curvature_at"]

JOINS = ("free", "C0", "G1", "C1", "C2", "G2")
MOVES = {"free": 0, "C0": 1, "G1": 2, "C1": 2, "C2": 3, "G2": 3}  # Q0..Q(n-1) set by the join


def signed_curvature_at(d1, d2) -> float | None:
    """2D signed curvature (x'y'' - y'x'') / |r'|^3 from derivative values (None if r' = 0)."""
    try:
        return float(signed_curvature_from(d1, d2))
    except ValueError:  # r' = 0
        return None


def _num(x, digits=4) -> str:
    return "none" if x is None else f"{round(float(x), digits) + 0.0:.{digits}f}"


def junction_lines(j, names=("a", "b")) -> list[str]:
    """Stable readout lines for a `Junction` of 2D curves (parsed by tests and the UI test)."""
    na, nb = names
    lines = [f"C = {j.C}; G = {j.G}", f"ratio k = {_num(j.ratio, 3)}"]
    ka = signed_curvature_at(j.derivatives_a[1], j.derivatives_a[2])
    kb = signed_curvature_at(j.derivatives_b[1], j.derivatives_b[2])
    lines.append(f"curvature {na} = {_num(ka)}; curvature {nb} = {_num(kb)}")
    if j.zero_tangent is not None:
        lines.append(f"zero tangent: {j.zero_tangent}")
    return lines


class _JoinArtists:
    """Two curves, their curvature combs and the joint marker on one axes."""

    def __init__(self, ax, n_samples):
        self.t = np.linspace(0.0, 1.0, int(n_samples))
        self.t_comb = np.linspace(0.0, 1.0, 60)
        # curve i is palette series i (a: blue, solid; b: vermillion, dashed); the teeth of a's
        # comb are solid and b's dotted (dashed teeth would read as the dashed control
        # polygons), each comb's envelope is dotted with its curve's marker (WCAG 1.4.1)
        self.lines = [ax.plot([], [], lw=2.5, zorder=3, **pal.series_style(i, markers=False))[0]
                      for i in range(2)]
        self.teeth = [ax.plot([], [], lw=0.7, alpha=0.7, zorder=2, color=pal.SERIES[i],
                              ls=("-", ":")[i])[0] for i in range(2)]
        self.envelopes = [ax.plot([], [], lw=1.0, zorder=2, **{**pal.series_style(i), "ls": ":"})[0]
                          for i in range(2)]
        (self.joint,) = ax.plot([], [], "s", ms=7, mfc="none", mec="k", zorder=6)
        self.comb_scale = 0.0

    def update(self, curves, *, show_combs: bool, size: float, span: float):
        """Redraw; comb teeth share one scale, the longest being ``size``·``span`` long."""
        for line, c in zip(self.lines, curves, strict=True):
            set_line_data(line, c(c.domain[0] + (c.domain[1] - c.domain[0]) * self.t))
        set_line_data(self.joint, curves[0](curves[0].domain[1])[None])
        combs = []
        for c in curves:
            try:
                t = c.domain[0] + (c.domain[1] - c.domain[0]) * self.t_comb
                combs.append(curvature_comb(c, t, 1.0))
            except ValueError:  # a vanishing tangent somewhere: no comb for that curve
                combs.append(None)
        kmax = max([np.max(np.linalg.norm(tip - base, axis=1)) for base, tip in
                    filter(None, combs)] + [0.0])
        self.comb_scale = size * span / kmax if kmax > 0 else 0.0
        for teeth, env, comb in zip(self.teeth, self.envelopes, combs, strict=True):
            visible = show_combs and comb is not None
            teeth.set_visible(visible)
            env.set_visible(visible)
            if comb is None:
                set_line_data(teeth, np.empty((0, 2)))
                set_line_data(env, np.empty((0, 2)))
                continue
            base, tip = comb
            tip = base + self.comb_scale * (tip - base)
            set_line_data(teeth, segments_to_polyline(base, tip))
            set_line_data(env, tip)


class JunctionExplorer(Explorer):
    """Drag the control points of Bézier curves a and b; read C, G, k and the curvatures.

    With a join chosen, the points it sets (Q0..Q_order) follow a and cannot be dragged
    away; ``b_free`` keeps where the student put them, restored when the join is "free".

    Handle sets ``"a"`` (P0...) and ``"b"`` (Q0...). Controls: ``join`` (one of `JOINS`),
    ``k`` (the ratio for G1/G2), ``beta2`` (for G2), ``combs`` and ``comb_size``.
    Attributes after every update: ``a_curve``, ``b_curve`` (`Bezier`) and ``junction``.
    """

    follow_handles = True  # a drag that pushes a handle out of view refits the view

    def __init__(self, a=((0.0, 0.0), (1.0, 1.5), (2.5, 1.5), (3.0, 0.5)),
                 b=((3.0, 0.5), (4.0, -1.0), (5.0, 1.0), (6.0, 0.5)), join: str = "free",
                 k: float = 1.0, beta2: float = 0.0, *, show_combs: bool = True,
                 joins=JOINS, n_samples: int = 300, figsize=(6.5, 4.5),
                 title="junction of two Bézier curves"):
        self.joins = tuple(joins)
        if join not in self.joins:
            raise ValueError(f"join must be one of {self.joins}, got {join!r}")
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        self.view = _JoinArtists(self.ax, self.n_samples)
        (self.polygons,) = self.ax.plot([], [], ls="--", lw=0.8, color=pal.GREY, zorder=1)
        na, nb = len(np.asarray(a)), len(np.asarray(b))
        self.add_points("a", a, [f"P{i}" for i in range(na)], color=pal.CURVE)
        self.add_points("b", b, [f"Q{i}" for i in range(nb)], color=pal.VERMILLION)
        self.b_free = self.values("b")  # b as placed by the student, before any join
        self.add_dropdown("join", "join", self.joins, join)
        self.add_slider("k", "ratio k", 0.2, 5.0, float(k), 0.01)
        self.add_slider("beta2", "β2", -5.0, 5.0, float(beta2), 0.01)
        self.add_checkbox("combs", "curvature combs", show_combs)
        self.add_slider("comb_size", "comb size", 0.0, 0.6, 0.2, 0.01)
        self.setup_extra()
        self.finish()

    def setup_extra(self):
        """Subclass hook: more artists and controls, before ``finish()``."""

    # -- model -------------------------------------------------------------------------
    @property
    def join(self) -> str:
        return self.controls["join"].value

    def set_join(self, join: str, k: float | None = None) -> None:
        """Pick the enforced join (as the dropdown does), optionally with a new ratio k."""
        if join not in self.joins:
            raise ValueError(f"join must be one of {self.joins}, got {join!r}")
        if k is not None:
            with self.syncing():
                self.controls["k"].value = float(k)
        if self.controls["join"].value == join:
            self.update()
        else:
            self.controls["join"].value = join  # fires update()

    def joined(self, a, b):
        """b rebuilt so that the joint has the chosen continuity (b itself for "free")."""
        k, beta2 = float(self.controls["k"].value), float(self.controls["beta2"].value)
        return {"free": lambda: b, "C0": lambda: join_c0(a, b), "G1": lambda: join_g1(a, b, k),
                "C1": lambda: join_c1(a, b), "C2": lambda: join_c2(a, b),
                "G2": lambda: join_g2(a, b, k, beta2)}[self.join]()

    def view_span(self) -> float:
        (x0, x1), (y0, y1) = self.ax.get_xlim(), self.ax.get_ylim()
        return float(min(x1 - x0, y1 - y0))

    def recompute(self):
        # the points a join sets (Q0..Q(moved-1)) keep their free positions; the rest follow
        # the handles. So joins do not accumulate, and "free" brings the student's b back.
        handles = self.handle_set("b").values
        shown = getattr(self, "_b_shown", handles)
        dragged = np.any(handles != shown, axis=1)
        dragged[:MOVES[self.join]] = False
        self.b_free[dragged] = handles[dragged]
        a = Bezier(self.values("a"))
        b = self.joined(a, Bezier(self.b_free))
        handles[:] = b.control_points
        self._b_shown = b.control_points.copy()
        self.a_curve, self.b_curve = a, b
        self.junction = junction(a, b)
        self.view.update([a, b], show_combs=bool(self.controls["combs"].value),
                         size=float(self.controls["comb_size"].value), span=self.view_span())
        set_line_data(self.polygons, np.vstack([a.control_points, [[np.nan, np.nan]],
                                                b.control_points]))

    def state_lines(self):
        moved = MOVES[self.join]
        how = "" if moved == 0 else f" (sets Q0..Q{moved - 1})"
        return [f"join = {self.join}{how}", *junction_lines(self.junction)]


class CoefficientExplorer(Explorer):
    """Edit the power coefficients of n(t) and r(t) on [0, 1]; the joint n(1) -> r(0) is
    classified live.

    ``coefficients["n"]`` / ``["r"]`` have shape (degree + 1, 2), highest power first (as
    `PowerCurve`). Sliders ``n_2x`` ... ``r_0y`` (curve, power, axis). Handle set ``"ends"``:
    n(1) and r(0); dragging one shifts that curve's constant term. ``n_curve``,
    ``r_curve`` and ``junction`` are current after every update.
    """

    STEP = 0.01

    def __init__(self, n=((1.0, 1.0), (2.0, 0.0), (-2.0, 0.0)),
                 r=((1.0, 0.0), (2.0, 1.0), (1.0, 1.0)), *, show_combs: bool = True,
                 n_samples: int = 200, figsize=(6.5, 4.5), title="n(t) and r(t) at n(1) = r(0)"):
        super().__init__(figsize=figsize, title=title, n_samples=n_samples)
        self.coefficients = {"n": np.array(n, dtype=float), "r": np.array(r, dtype=float)}
        for name, c in self.coefficients.items():
            if c.ndim != 2 or c.shape[1] != 2 or c.shape[0] < 1:
                raise ValueError(f"{name} must have shape (degree + 1, 2), got {c.shape}")
        self.view = _JoinArtists(self.ax, self.n_samples)
        # the tangents at the joint: black, dash-dot-dot (palette series 4), unlike the combs
        (self.tangents,) = self.ax.plot([], [], lw=1.2, zorder=4,
                                        **pal.series_style(4, markers=False))
        self.add_points("ends", self._ends(), ["n(1)", "r(0)"], color="k", marker="s")
        # the two ends coincide whenever the joint is C0: n(1) above left, r(0) below right
        n_text, r_text = self.handle_set("ends").texts
        n_text.set(text="n(1)  ", ha="right", va="bottom")
        r_text.set(text="  r(0)", ha="left", va="top")
        for name, c in self.coefficients.items():
            deg = c.shape[0] - 1
            for row in range(deg + 1):
                for axis, ax_name in enumerate("xy"):
                    p = deg - row
                    bound = max(5.0, 2.0 * abs(c[row, axis]))
                    self.add_slider(f"{name}_{p}{ax_name}", f"{name}: t^{p} ({ax_name})", -bound,
                                    bound, float(c[row, axis]), self.STEP,
                                    callback=lambda v, n_=name, r_=row, a_=axis:
                                    self._on_slider(n_, r_, a_, v))
        self.add_checkbox("combs", "curvature combs", show_combs)
        self.finish(margin=0.3)
        # the handles (two ends, often one point) do not span the view: fit the curves
        t = self.view.t
        self.fit_view(0.15, np.vstack([self.n_curve(t), self.r_curve(t)]))
        self.refresh_readout()

    def _ends(self):
        cn, cr = self.coefficients["n"], self.coefficients["r"]
        return np.vstack([cn.sum(axis=0), cr[-1]])  # n(1) = sum of coefficients, r(0) = const

    def _on_slider(self, name, row, axis, value):
        # ignore the browser's echo of a kernel-set value snapped to the slider's grid
        if abs(float(value) - self.coefficients[name][row, axis]) <= 0.5 * self.STEP + 1e-12:
            return
        self.set_coefficient(name, row, axis, value)

    def set_coefficient(self, name: str, row: int, axis: int, value: float) -> None:
        """Set coefficients[name][row, axis] (row 0 = highest power) and reclassify."""
        if name not in self.coefficients:
            raise ValueError(f"name must be 'n' or 'r', got {name!r}")
        self.coefficients[name][int(row), int(axis)] = float(value)
        self.handle_set("ends").values[:] = self._ends()
        self.update()

    def set_curve(self, name: str, coefficients) -> None:
        """Replace all coefficients of n or r at once (same shape)."""
        c = np.array(coefficients, dtype=float)
        if name not in self.coefficients or c.shape != self.coefficients[name].shape:
            raise ValueError(f"coefficients must have shape {self.coefficients['n'].shape}")
        self.coefficients[name][:] = c
        self.handle_set("ends").values[:] = self._ends()
        self.update()

    def recompute(self):
        ends, now = self.handle_set("ends").values, self._ends()
        self.coefficients["n"][-1] += ends[0] - now[0]   # a drag of n(1) moves n's constant
        self.coefficients["r"][-1] = ends[1]              # r(0) is r's constant
        self.n_curve = PowerCurve(self.coefficients["n"])
        self.r_curve = PowerCurve(self.coefficients["r"])
        self.junction = junction(self.n_curve, self.r_curve)
        span = float(np.ptp(self.n_curve(self.view.t)[:, 0])) + 1.0
        self.view.update([self.n_curve, self.r_curve], show_combs=bool(
            self.controls["combs"].value), size=0.2, span=span)
        j = self.junction
        tips = [j.derivatives_a[0] + 0.25 * j.derivatives_a[1],
                j.derivatives_b[0] + 0.25 * j.derivatives_b[1]]
        set_line_data(self.tangents, segments_to_polyline(
            np.vstack([j.derivatives_a[0], j.derivatives_b[0]]), np.vstack(tips)))

    def sync_controls(self):
        with self.syncing():
            for name, c in self.coefficients.items():
                deg = c.shape[0] - 1
                for row in range(deg + 1):
                    for axis, ax_name in enumerate("xy"):
                        s = self.controls[f"{name}_{deg - row}{ax_name}"]
                        v = float(c[row, axis])
                        s.max, s.min = max(s.max, v), min(s.min, v)
                        s.value = v

    @staticmethod
    def formula(c) -> str:
        def poly(col):
            deg = len(col) - 1
            terms = [f"{v + 0.0:.2f}" + ("" if deg - i == 0 else "t" if deg - i == 1
                                         else f"t^{deg - i}")
                     for i, v in enumerate(col)]
            return " + ".join(terms).replace("+ -", "- ")
        return f"({poly(c[:, 0])}, {poly(c[:, 1])})"

    def state_lines(self):
        return [f"n(t) = {self.formula(self.coefficients['n'])}",
                f"r(t) = {self.formula(self.coefficients['r'])}",
                *junction_lines(self.junction, ("n", "r"))]


class MotionPlayer(JunctionExplorer):
    """A camera travels the joined path a then b in ``n_frames`` equal steps of time.

    The path is `PiecewiseCurve([a, b])` on [0, 2] with the chosen join (``C0``, ``G1``
    with ratio k, ``C1``, ``C2``). Equal steps in the parameter t unless the ``arc``
    checkbox asks for the arc-length parametrization (`splinelab.ops.arc_length_parametrize`,
    constant speed). Controls ``frame`` (IntSlider) and ``play`` (ipywidgets Play, linked
    to the slider in the browser). Panels ``speed_ax`` and ``accel_ax`` plot |r'| and |r''|
    against time τ = frame / n_frames in [0, 1]. ``motion`` is the curve being travelled
    (in its own parameter), ``frame_parameters`` its parameter at every frame.
    """

    def __init__(self, a=((0.0, 0.0), (1.0, 2.0), (2.5, 2.0), (3.0, 1.0)),
                 b=((3.0, 1.0), (4.0, -0.5), (5.5, 0.5), (6.0, 2.0)), join: str = "C1",
                 k: float = 2.0, *, n_frames: int = 40, interval_ms: int = 80,
                 figsize=(10.0, 4.5), title="camera path"):
        self.n_frames = int(n_frames)
        self.interval_ms = int(interval_ms)
        super().__init__(a, b, join, k, 0.0, show_combs=False, joins=("C0", "G1", "C1", "C2"),
                         figsize=figsize, title=title)

    def make_axes(self):
        gs = self.fig.add_gridspec(2, 2, width_ratios=(1.5, 1.0), hspace=0.5, wspace=0.25)
        ax = self.fig.add_subplot(gs[:, 0])
        self.speed_ax = self.fig.add_subplot(gs[0, 1])
        self.accel_ax = self.fig.add_subplot(gs[1, 1])
        return ax

    def setup_extra(self):
        import ipywidgets as w

        for name in ("beta2", "combs", "comb_size"):  # not used for motion
            self.controls[name].layout.display = "none"
        (self.frame_dots,) = self.ax.plot([], [], "o", ms=3, color="0.3", zorder=4)
        (self.camera,) = self.ax.plot([], [], "o", ms=11, color=pal.BLUISH_GREEN, zorder=8)
        # the heading: bluish green and dash-dot (palette series 2), unlike the two curves
        (self.heading,) = self.ax.plot([], [], lw=2.5, zorder=8,
                                       **pal.series_style(2, markers=False))
        self.plots = {}
        for ax, what in ((self.speed_ax, "speed |r'|"), (self.accel_ax, "acceleration |r''|")):
            (line,) = ax.plot([], [], color=pal.CURVE, lw=1.8)
            cursor = ax.axvline(0.0, color=pal.BLUISH_GREEN, lw=1.2)
            ax.set_xlim(0.0, 1.0)
            ax.set_title(what, fontsize=9)
            ax.tick_params(labelsize=8)
            self.plots[what.split()[0]] = (ax, line, cursor)
        self.accel_ax.set_xlabel("time (fraction of the trip)", fontsize=8)
        self.add_checkbox("arc", "constant speed (arc length)", False)
        self.add_slider("frame", "frame", 0, self.n_frames, 0, integer=True,
                        callback=self._on_frame)
        play = w.Play(min=0, max=self.n_frames, step=1, value=0, interval=self.interval_ms,
                      description="play")
        # with prefers-reduced-motion the browser hides it; the frame slider steps instead
        play.add_class("splinelab-autoplay")
        self._register("play", play, self._on_frame)
        w.jslink((play, "value"), (self.controls["frame"], "value"))

    # -- model -------------------------------------------------------------------------
    @property
    def frame(self) -> int:
        return int(self.controls["frame"].value)

    def set_frame(self, i: int) -> None:
        """Move the camera to frame i (what the Play widget does, step by step)."""
        i = int(i)
        if not 0 <= i <= self.n_frames:
            raise ValueError(f"i must be in [0, {self.n_frames}], got {i}")
        self.controls["frame"].value = i  # fires _on_frame

    def _on_frame(self, value):
        i = int(value)
        with self.syncing():
            for name in ("frame", "play"):
                if self.controls[name].value != i:
                    self.controls[name].value = i
        self._place_camera()
        self.refresh_readout()
        self.canvas.draw_idle()

    def _split(self, lo, mid, hi, n=200):
        """Dense parameters on both sides of the joint, NaN-separated for plotting."""
        left = np.linspace(lo, mid, n)
        left[-1] = mid - 1e-9 * (hi - lo)
        return left, np.linspace(mid, hi, n)

    def recompute(self):
        from ..ops import arc_length_parametrize

        super().recompute()
        path = PiecewiseCurve([self.a_curve, self.b_curve])
        self.path = path
        arc = bool(self.controls["arc"].value)
        self.motion = arc_length_parametrize(path) if arc else path
        lo, hi = self.motion.domain
        mid = self.a_curve.arc_length() if arc else 1.0
        self.joint_parameter = mid
        self.frame_parameters = np.linspace(lo, hi, self.n_frames + 1)
        self.frame_points = self.motion(self.frame_parameters)
        set_line_data(self.frame_dots, self.frame_points)
        d1, d2 = self.motion.derivative(1), self.motion.derivative(2)
        halves = self._split(lo, mid, hi)
        tau = np.concatenate([(halves[0] - lo) / (hi - lo), [np.nan], (halves[1] - lo) / (hi - lo)])
        for key, d in (("speed", d1), ("acceleration", d2)):
            vals = [np.linalg.norm(d(h), axis=1) for h in halves]
            y = np.concatenate([vals[0], [np.nan], vals[1]])
            ax, line, _ = self.plots[key]
            line.set_data(tau, y)
            top = float(np.nanmax(y))
            dragging = self._dragging is not None
            self.set_ylim_sticky(ax, 0.0, top if top > 0 else 1.0,
                                 headroom=1.0 if dragging else 0.15, grow_only=dragging)
            ax.set_ylim(0.0, ax.get_ylim()[1])
        self.velocity_jump = self._jump(d1, mid)
        self.acceleration_jump = self._jump(d2, mid)
        self._place_camera()

    def on_release(self, event):
        dragged = self._dragging is not None
        super().on_release(event)
        if dragged:            # refit the speed and acceleration panels to the final path
            self.recompute()
            self.request_frame()

    def _jump(self, d, mid):
        """|d(joint+) - d(joint-)|: the jump of a derivative of the motion at the joint."""
        lo, hi = self.motion.domain
        eps = 1e-9 * (hi - lo)   # one-sided limits (the arc-length inverse may land on either side)
        return float(np.linalg.norm(d(mid + eps) - d(mid - eps)))

    def _place_camera(self):
        t = self.frame_parameters[self.frame]
        p = self.motion(t)
        set_line_data(self.camera, p[None])
        v = np.asarray(self.motion.derivative()(t), dtype=float)
        n = float(np.linalg.norm(v))
        u = v / n if n > 0 else v
        set_line_data(self.heading, np.vstack([p, p + 0.5 * u]))
        tau = self.frame / self.n_frames
        for _, _, cursor in self.plots.values():
            cursor.set_xdata([tau, tau])

    def state_lines(self):
        t = self.frame_parameters[self.frame]
        p = self.motion(t)
        speed = float(np.linalg.norm(self.motion.derivative(1)(t)))
        acc = float(np.linalg.norm(self.motion.derivative(2)(t)))
        mode = "arc length" if self.controls["arc"].value else "parameter t"
        return [f"frame = {self.frame} of {self.n_frames}; equal steps in {mode}",
                f"camera = ({p[0] + 0.0:.3f}, {p[1] + 0.0:.3f}); speed = {speed:.3f}; "
                f"acceleration = {acc:.3f}",
                f"jump at the joint: velocity {self.velocity_jump:.3f}, "
                f"acceleration {self.acceleration_jump:.3f}",
                *super().state_lines()]
