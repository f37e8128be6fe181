"""Matplotlib drawing helpers shared by the lessons and the widgets, 2D and 3D.

matplotlib is imported inside the functions, so ``import splinelab`` never loads it.
Every ``plot_*`` function takes an optional ``ax`` (a new figure is made when it is
None, with ``projection='3d'`` for 3-D data) and returns the artists it created, so a
widget can move them later with `set_line_data` / `set_arrows` (``set_data`` +
``draw_idle``, never a full redraw). A 3-D axes accepts 2-D data (z = 0); a 2-D axes
refuses 3-D data.

Colours come from `splinelab.palette` (colour-vision safe, >= 3:1 on white), and wherever
colour tells series apart they also differ in dash (`palette.series_style`). Each
helper says what it drew (`splinelab.figures.describe`), which becomes the figure's alt text.
"""

from __future__ import annotations

import weakref

import numpy as np

from . import basis as _basis
from . import figures as _figures
from . import palette as _pal
from ._validate import as_int, as_points

__all__ = [
    "axes", "is_3d", "set_line_data", "plot_curve", "plot_points", "plot_control_polygon",
    "convex_hull_2d", "plot_convex_hull", "tangent_vectors", "normal_vectors",
    "plot_tangents", "plot_normals", "set_arrows", "curvature_comb",
    "plot_curvature_comb", "plot_blending", "plot_construction", "segments_to_polyline",
]


# -- axes and line plumbing ----------------------------------------------------------

def is_3d(ax) -> bool:
    """True for an axes made with ``projection='3d'``."""
    return getattr(ax, "name", "") == "3d"


def axes(ax=None, dim: int = 2, figsize=(5.0, 4.0)):
    """Return ``ax`` or a new axes (3-D when ``dim == 3``) on a new figure."""
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=figsize)
    if dim == 3:
        return fig.add_subplot(projection="3d")
    ax = fig.add_subplot()
    ax.set_aspect("equal", adjustable="datalim")
    return ax


def _coords(points, ax, name: str = "points", allow_nan: bool = False) -> np.ndarray:
    """Points as (n, 2) for a 2-D axes or (n, 3) for a 3-D one (2-D data gets z = 0).

    ``allow_nan`` admits the NaN separators of `segments_to_polyline`.
    """
    pts = np.array(points, dtype=float) if allow_nan else as_points(points, name)
    if pts.ndim != 2:
        raise ValueError(f"{name} must have shape (n, dim), got {pts.shape}")
    d = pts.shape[1]
    if is_3d(ax):
        if d == 2:
            return np.column_stack([pts, np.zeros(len(pts))])
        if d == 3:
            return pts
    elif d == 2:
        return pts
    raise ValueError(
        f"{name} must be 2-D (or 3-D on a 3-D axes), got dimension {d} for a "
        f"{'3-D' if is_3d(ax) else '2-D'} axes"
    )


def set_line_data(line, points) -> None:
    """Move a line made by these helpers to new vertices (2-D set_data, 3-D set_data_3d)."""
    pts = np.asarray(points, dtype=float)
    if hasattr(line, "set_data_3d"):
        if pts.shape[1] == 2:
            pts = np.column_stack([pts, np.zeros(len(pts))])
        line.set_data_3d(pts[:, 0], pts[:, 1], pts[:, 2])
    else:
        line.set_data(pts[:, 0], pts[:, 1])


def _line(ax, pts, **kw):
    (line,) = ax.plot(*pts.T, **kw)
    return line


def segments_to_polyline(starts, ends) -> np.ndarray:
    """Join segments [starts[i], ends[i]] into one NaN-separated polyline, shape (3k, dim).

    One Line2D drawn from this shows k separate segments and updates with one set_data.
    """
    a = np.asarray(starts, dtype=float)
    b = np.asarray(ends, dtype=float)
    out = np.full((a.shape[0], 3, a.shape[1]), np.nan)
    out[:, 0] = a
    out[:, 1] = b
    return out.reshape(-1, a.shape[1])


# -- curves, points, polygons --------------------------------------------------------

_SERIES_DRAWN: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # axes -> curves


def plot_curve(curve, ax=None, n: int = 200, **kw):
    """Draw ``curve`` sampled at ``n`` evenly spaced parameters; returns the Line2D/Line3D.

    A 1-D curve is drawn as the graph (t, x(t)). Without a colour or dash of its own, the
    k-th curve drawn on an axes gets `palette.series_style` k (colour and dash).
    """
    n = as_int(n, "n", minimum=2)
    t = curve.parameters(n)
    pts = curve(t)
    if curve.dim == 1:
        pts = np.column_stack([t, pts[:, 0]])
    ax = axes(ax, curve.dim)
    kw.setdefault("lw", 2)
    if not {"color", "c", "ls", "linestyle"} & kw.keys():  # the next series' colour and dash
        k = _SERIES_DRAWN.get(ax, 0)
        _SERIES_DRAWN[ax] = k + 1
        kw.update(_pal.series_style(k, markers=False))
    line = _line(ax, _coords(pts, ax, "curve samples"), **kw)
    label = line.get_label()
    named = f" (“{_figures.plain(label)}”)" if label and not label.startswith("_") else ""
    _figures.describe(ax, curve_description(curve) + named, line)
    return line


_KINDS = {"Bezier": "Bézier curve", "BSpline": "B-spline curve", "NURBS": "NURBS curve",
          "CatmullRom": "Catmull–Rom spline", "HermiteSpline": "Hermite spline",
          "Hermite": "Hermite segment", "CubicSpline": "interpolating cubic spline",
          "PowerCurve": "polynomial curve in the power basis", "PiecewiseCurve": "piecewise curve",
          "Line": "straight line", "Circle": "circle", "Ellipse": "ellipse",
          "Parabola": "parabola", "Hyperbola": "hyperbola"}


def curve_description(curve) -> str:
    """A phrase for an alt text: the kind of curve, its degree, its defining points, domain."""
    kind = _KINDS.get(type(curve).__name__, f"{type(curve).__name__} curve")
    if curve.dim == 1:
        kind = f"graph of a 1-D {kind} against t"
    words = [f"a {kind}" if kind[0] not in "aeiouAEIOU" else f"an {kind}"]
    degree = getattr(curve, "degree", None)
    if isinstance(degree, (int, np.integer)):
        words.append(f"of degree {int(degree)}")
    for attr, name in (("control_points", "control points"), ("points", "through the points")):
        pts = getattr(curve, attr, None)
        if isinstance(pts, np.ndarray) and pts.ndim == 2:
            words.append(f"{'with ' * (attr == 'control_points')}{name} "
                         f"{_figures.fmt_points(pts)}")
            break
    tangents = getattr(curve, "tangents", None)
    if isinstance(tangents, np.ndarray) and tangents.ndim == 2:
        words.append(f"with tangents {_figures.fmt_points(tangents)}")
    lo, hi = curve.domain
    words.append(f"for t from {_figures._num(lo)} to {_figures._num(hi)}")
    return " ".join(words)


def plot_points(points, ax=None, labels=None, **kw):
    """Draw points as markers (no connecting line); ``labels`` adds a text next to each.

    Returns the marker line, or (line, [texts]) when labels are given.
    """
    pts = as_points(points, "points")
    ax = axes(ax, pts.shape[1])
    c = _coords(pts, ax)
    kw.setdefault("marker", "o")
    kw.setdefault("ls", "none")
    kw.setdefault("color", _pal.CONTROL_POINTS)
    if labels is not None and len(labels) != len(c):
        raise ValueError(f"labels must have one entry per point ({len(c)}), got {len(labels)}")
    line = _line(ax, c, **kw)
    names = "" if labels is None else " labelled " + ", ".join(map(str, labels))
    _figures.describe(ax, f"{len(c)} marked point{'s' * (len(c) > 1)} "
                          f"{_figures.fmt_points(c)}{names}", line)
    if labels is None:
        return line
    texts = [ax.text(*p, f" {lab}") for p, lab in zip(c, labels, strict=True)]
    return line, texts


def plot_control_polygon(points, ax=None, *, polygon_kw=None, **kw):
    """Control polygon (dashed) plus its points; returns (polygon_line, points_line)."""
    pts = as_points(points, "points")
    ax = axes(ax, pts.shape[1])
    c = _coords(pts, ax)
    pkw = {"ls": "--", "lw": 1, "color": _pal.CONTROL_POLYGON}
    pkw.update(polygon_kw or {})
    poly = _line(ax, c, **pkw)
    kw.setdefault("marker", "o")
    kw.setdefault("ls", "none")
    kw.setdefault("color", _pal.CONTROL_POINTS)
    marks = _line(ax, c, **kw)
    _figures.describe(ax, f"the dashed control polygon through {len(c)} control points "
                          f"{_figures.fmt_points(c)}", [poly, marks])
    return poly, marks


# -- convex hull -----------------------------------------------------------------------

def convex_hull_2d(points) -> np.ndarray:
    """Indices of the convex hull vertices of 2-D points, counter-clockwise.

    Andrew's monotone chain: sort by (x, y), build the lower and upper chains keeping
    only left turns (cross > 0), so collinear points on an edge are dropped. Degenerate
    input (all points equal or collinear) returns the one or two extreme points.
    """
    pts = as_points(points, "points", dim=2)
    order = np.lexsort((pts[:, 1], pts[:, 0]))
    # drop exact duplicates (they would give zero-length edges)
    keep = np.ones(len(order), bool)
    keep[1:] = np.any(np.diff(pts[order], axis=0) != 0, axis=1)
    order = order[keep]
    if len(order) <= 2:
        return order

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def chain(idx):
        out: list[int] = []
        for i in idx:
            while len(out) >= 2 and cross(pts[out[-2]], pts[out[-1]], pts[i]) <= 0:
                out.pop()
            out.append(int(i))
        return out

    lower = chain(order)
    upper = chain(order[::-1])
    return np.array(lower[:-1] + upper[:-1], dtype=int)


def plot_convex_hull(points, ax=None, **kw):
    """Shade the convex hull of the points; returns the Polygon (2-D) or Poly3DCollection (3-D).

    The 3-D hull uses scipy.spatial.ConvexHull (imported only here).
    """
    pts = as_points(points, "points")
    ax = axes(ax, pts.shape[1])
    kw.setdefault("facecolor", _pal.HULL)
    kw.setdefault("alpha", 0.15)
    what = f"the convex hull of {len(pts)} points, shaded"
    if not is_3d(ax):
        from matplotlib.colors import to_rgba
        from matplotlib.patches import Polygon

        # the fill is faint; its outline carries the 3:1 contrast
        kw.setdefault("edgecolor", to_rgba(_pal.HULL, 1.0))
        kw.setdefault("lw", 1.0)
        c = _coords(pts, ax)
        patch = Polygon(c[convex_hull_2d(c)], closed=True, **kw)
        ax.add_patch(patch)
        _figures.describe(ax, what, patch)
        return patch
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    from scipy.spatial import ConvexHull

    c = _coords(pts, ax)
    hull = ConvexHull(c)
    coll = Poly3DCollection(c[hull.simplices], **kw)
    ax.add_collection3d(coll)
    _figures.describe(ax, what, coll)
    return coll


# -- tangents, normals, curvature --------------------------------------------------

def tangent_vectors(curve, t, unit: bool = False) -> np.ndarray:
    """Q'(t) at each parameter (or the unit tangent when ``unit``), shape (m, dim)."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    return curve.tangent(t) if unit else curve.derivative(1)(t)


def normal_vectors(curve, t) -> np.ndarray:
    """Unit normals, shape (m, dim).

    2-D: the unit tangent turned +90° (left normal N = (-T_y, T_x)), so signed curvature
    > 0 means the curve bends toward N. 3-D: the principal normal, the part of Q''
    orthogonal to Q', normalized (zero where the curve is locally straight).
    """
    t = np.atleast_1d(np.asarray(t, dtype=float))
    tan = curve.tangent(t)
    if curve.dim == 2:
        return np.column_stack([-tan[:, 1], tan[:, 0]])
    d2 = curve.derivative(2)(t)
    perp = d2 - np.sum(d2 * tan, axis=1, keepdims=True) * tan
    norm = np.linalg.norm(perp, axis=1, keepdims=True)
    scale = np.linalg.norm(d2, axis=1, keepdims=True)
    ok = norm > 1e-12 * np.maximum(scale, 1.0)
    return np.where(ok, perp / np.where(ok, norm, 1.0), 0.0)


def curvature_comb(curve, t, scale: float = 1.0):
    """Comb teeth (base, tip): tip = Q(t) - scale·k(t)·N(t), pointing away from the centre
    of curvature, so each tooth is scale·|k| long.

    2-D uses the signed curvature along the left normal; 3-D uses |k| along the
    principal normal.
    """
    t = np.atleast_1d(np.asarray(t, dtype=float))
    base = curve(t)
    nrm = normal_vectors(curve, t)
    kappa = curve.signed_curvature(t) if curve.dim == 2 else curve.curvature(t)
    return base, base - float(scale) * kappa[:, None] * nrm


def _arrows(ax, base, vec, what, **kw):
    kw.setdefault("color", _pal.TANGENT)
    if is_3d(ax):
        q = ax.quiver(*base.T, *vec.T, **kw)
    else:
        q = ax.quiver(base[:, 0], base[:, 1], vec[:, 0], vec[:, 1], angles="xy",
                      scale_units="xy", scale=1, width=0.006, **kw)
    _figures.describe(ax, f"{len(base)} {what} arrow{'s' * (len(base) > 1)} at "
                          f"{_figures.fmt_points(base)}", q)
    return q


def set_arrows(quiver, base, vec) -> None:
    """Move a 2-D quiver made by `plot_tangents` / `plot_normals` to new bases and vectors."""
    quiver.set_offsets(np.asarray(base, dtype=float)[:, :2])
    vec = np.asarray(vec, dtype=float)
    quiver.set_UVC(vec[:, 0], vec[:, 1])


def plot_tangents(curve, t, ax=None, scale: float = 1.0, unit: bool = False, **kw):
    """Arrows scale·Q'(t) (or scale·T(t) when ``unit``) at parameters ``t``; returns a quiver."""
    base = curve(np.atleast_1d(np.asarray(t, dtype=float)))
    vec = float(scale) * tangent_vectors(curve, t, unit)
    ax = axes(ax, curve.dim)
    return _arrows(ax, _coords(base, ax), _coords(vec, ax, "tangents"), "tangent", **kw)


def plot_normals(curve, t, ax=None, scale: float = 1.0, **kw):
    """Arrows scale·N(t) (unit normals, see `normal_vectors`); returns the quiver."""
    base = curve(np.atleast_1d(np.asarray(t, dtype=float)))
    vec = float(scale) * normal_vectors(curve, t)
    kw.setdefault("color", _pal.NORMAL)
    ax = axes(ax, curve.dim)
    return _arrows(ax, _coords(base, ax), _coords(vec, ax, "normals"), "normal", **kw)


def plot_curvature_comb(curve, ax=None, n: int = 100, scale: float = 1.0, **kw):
    """Curvature comb: teeth (one NaN-separated line) and the envelope through the tips.

    Returns (teeth_line, envelope_line).
    """
    n = as_int(n, "n", minimum=2)
    base, tips = curvature_comb(curve, curve.parameters(n), scale)
    ax = axes(ax, curve.dim)
    kw.setdefault("color", _pal.COMB)
    kw.setdefault("lw", 0.8)
    teeth = _line(ax, _coords(segments_to_polyline(base, tips), ax, "comb", allow_nan=True), **kw)
    env = _line(ax, _coords(tips, ax, "comb"), color=kw["color"], lw=1.2)
    kappa = np.linalg.norm(tips - base, axis=1) / max(float(scale), 1e-300)
    _figures.describe(ax, f"a curvature comb of {n} teeth (curvature from "
                          f"{_figures._num(kappa.min())} to {_figures._num(kappa.max())})",
                      [teeth, env])
    return teeth, env


# -- basis functions and constructions ---------------------------------------------

def plot_blending(matrix=None, ax=None, *, values=None, t=None, labels=None, n: int = 200, **kw):
    """Plot blending functions against t; returns the list of lines, one per function.

    Either a basis ``matrix`` M (functions T(t)·M on [0, 1], see `basis.blending`) or a
    ``values`` array (m, k) sampled at ``t`` (m,) (e.g. from `basis.bernstein`).
    """
    if (matrix is None) == (values is None):
        raise ValueError("give exactly one of matrix or values")
    if matrix is not None:
        t = np.linspace(0.0, 1.0, as_int(n, "n", minimum=2)) if t is None else np.asarray(t, float)
        vals = _basis.blending(matrix, t)
    else:
        vals = np.asarray(values, dtype=float)
        if t is None:
            raise ValueError("t is required with values")
        t = np.asarray(t, dtype=float)
        if vals.ndim != 2 or vals.shape[0] != t.shape[0]:
            raise ValueError(f"values must have shape (len(t), k) = ({t.shape[0]}, k), "
                             f"got {vals.shape}")
    if labels is not None and len(labels) != vals.shape[1]:
        raise ValueError(f"labels must have {vals.shape[1]} entries, got {len(labels)}")
    if ax is None:
        import matplotlib.pyplot as plt

        ax = plt.figure(figsize=(5, 3)).add_subplot()
    lines = [ax.plot(t, vals[:, j], label=None if labels is None else labels[j],
                     **{**_pal.series_style(j, markers=False), **kw})[0]
             for j in range(vals.shape[1])]
    ax.set_xlabel("t")
    if labels is not None:
        ax.legend(loc="best", fontsize="small")
    k = vals.shape[1]
    names = "" if labels is None else ": " + ", ".join(_figures.plain(str(lab)) for lab in labels)
    _figures.describe(ax, f"{k} blending functions against t from {_figures._num(t[0])} to "
                          f"{_figures._num(t[-1])}, values from {_figures._num(vals.min())} to "
                          f"{_figures._num(vals.max())}, each with its own colour and dash"
                          f"{names}", lines)
    return lines


def plot_construction(levels, ax=None, **kw):
    """Draw construction polylines (e.g. de Casteljau levels, one (k, dim) array each).

    Level j gets `palette.series_style` j (colour, dash, marker); the last level (a single
    point) is drawn as a big marker. Returns the list of lines.
    """
    levels = [as_points(lv, f"levels[{j}]") for j, lv in enumerate(levels)]
    if not levels:
        raise ValueError("levels must contain at least one point array")
    ax = axes(ax, levels[0].shape[1])
    lines = []
    for j, lv in enumerate(levels):
        style = {**_pal.series_style(j), "ms": 4, "lw": 1, "markevery": None}
        if len(lv) == 1:
            style.update(ms=8)
        style.update(kw)
        lines.append(_line(ax, _coords(lv, ax, f"levels[{j}]"), **style))
    last = levels[-1]
    _figures.describe(ax, f"a construction of {len(levels)} levels of "
                          f"{', '.join(str(len(lv)) for lv in levels)} points, the last at "
                          f"{_figures.fmt_points(last)}", lines)
    return lines
