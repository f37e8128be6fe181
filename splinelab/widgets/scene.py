"""A matplotlib figure as a scene the browser paints: what `FigureView` sends per frame.

The explorers keep building and moving ordinary matplotlib artists (their model of the
picture, and what a static export shows). Per frame only the *moving* part travels:

* 2-D axes: every artist the explorer added (``ax.lines``, ``patches``, ``collections``,
  ``texts``) in CSS pixels (x right, y down from the figure's top-left), with its style;
  the rest (frame, ticks, labels, title, legend) is the static *background*, rendered by
  Agg once and again only when its signature (limits, titles, layout) changes;
* 3-D axes: the artists' 3-D vertices and the view, so the browser projects and orbits
  itself (orthographic, matplotlib's elevation/azimuth convention) with no kernel trip.

Numbers go as one float32 buffer (``Packer``); the JSON holds offsets and styles.
"""

from __future__ import annotations

import functools
import io
import json

import numpy as np

__all__ = ["Packer", "scene", "background_png", "background_signature", "is_axes3d",
           "structure_key"]


def is_axes3d(ax) -> bool:
    return getattr(ax, "name", "") == "3d"


class Packer:
    """Concatenates float arrays into one float32 buffer; ``add`` returns the offset."""

    def __init__(self):
        self.parts: list[np.ndarray] = []
        self.size = 0

    def add(self, arr) -> int:
        a = np.ascontiguousarray(arr, dtype=np.float32).ravel()
        offset = self.size
        self.parts.append(a)
        self.size += a.size
        return offset

    def tobytes(self) -> bytes:
        if not self.parts:
            return b""
        return np.concatenate(self.parts).tobytes()


def _rgba(color, alpha=None):
    if isinstance(color, np.ndarray):
        color = tuple(color.tolist())
    try:
        return _rgba_cached(color, alpha)
    except TypeError:  # unhashable
        return _rgba_cached(tuple(np.asarray(color, float).ravel().tolist()), alpha)


@functools.lru_cache(maxsize=1024)
def _rgba_cached(color, alpha):
    from matplotlib.colors import to_rgba

    if color is None or (isinstance(color, str) and color.lower() == "none"):
        return None
    r, g, b, a = to_rgba(color, alpha)
    if a == 0:
        return None
    return f"rgba({round(r * 255)},{round(g * 255)},{round(b * 255)},{a:.3g})"


def _dash(artist, px_per_pt):
    style = artist.get_linestyle()
    if style in ("None", "none", "", " ", None):
        return None
    pattern = getattr(artist, "_dash_pattern", (0, None))
    seq = pattern[1] if isinstance(pattern, tuple) else None
    if not seq:
        return []
    return [round(float(s) * px_per_pt, 2) for s in seq]


MARKERS = {"o", "s", "D", "d", "^", "v", "<", ">", ".", ",", "x", "+", "*", "p", "h", "H",
           "|", "_", "X", "P", "8"}


def _line(line, to_px, pk, px_per_pt):
    xy = line.get_transform().transform(line.get_xydata())
    if len(xy) == 0:
        return None
    alpha = line.get_alpha()
    item = {"t": "line", "o": pk.add(to_px(xy)), "n": len(xy)}
    dash = _dash(line, px_per_pt)
    if dash is not None and line.get_linewidth() > 0:
        item.update(color=_rgba(line.get_color(), alpha), dash=dash,
                    lw=round(line.get_linewidth() * px_per_pt, 2))
    marker = line.get_marker()
    if marker not in (None, "None", "none", "", " ") and str(marker) in MARKERS:
        mfc = line.get_markerfacecolor()
        item["marker"] = {"shape": str(marker),
                          "size": round(line.get_markersize() * px_per_pt, 2),
                          "fc": _rgba(mfc, alpha), "ec": _rgba(line.get_markeredgecolor(), alpha),
                          "ew": round(line.get_markeredgewidth() * px_per_pt, 2)}
    return item


def _rings(paths_px):
    rings = [r for r in paths_px if len(r) >= 2]
    return rings


def _patch(patch, to_px, pk, px_per_pt):
    path = patch.get_transform().transform_path(patch.get_path())
    rings = _rings([to_px(r) for r in path.to_polygons(closed_only=False)])
    if not rings:
        return None
    fc = _rgba(patch.get_facecolor()) if patch.get_fill() else None
    ec = _rgba(patch.get_edgecolor()) if patch.get_linewidth() > 0 else None
    return {"t": "poly", "o": pk.add(np.vstack(rings)), "rings": [len(r) for r in rings],
            "fc": [fc], "ec": ec, "lw": round(patch.get_linewidth() * px_per_pt, 2)}


def _collection(coll, to_px, pk, px_per_pt):
    trans = coll.get_transform()
    rings, lens, owners = [], [], []
    for k, p in enumerate(coll.get_paths()):
        for r in p.to_polygons(closed_only=False):
            if len(r) >= 2:
                rings.append(to_px(trans.transform(r)))
                lens.append(len(r))
                owners.append(k)
    if not rings:
        return None
    fcs = coll.get_facecolor()
    ecs = coll.get_edgecolor()
    lws = np.atleast_1d(coll.get_linewidth())

    def pick(colors, k):
        return _rgba(colors[k % len(colors)]) if len(colors) else None

    from matplotlib.collections import LineCollection

    is_lines = isinstance(coll, LineCollection)
    return {"t": "poly", "o": pk.add(np.vstack(rings)), "rings": lens,
            "fc": [None if is_lines else pick(fcs, k) for k in owners],
            "ec": pick(ecs, 0), "lw": round(float(lws[0]) * px_per_pt, 2),
            "open": is_lines}


def _text(text, to_px, pk, px_per_pt):
    s = text.get_text()
    if not s:
        return None
    xy = to_px(text.get_transform().transform(np.atleast_2d(text.get_position())))
    # the anchor goes in the buffer with the other coordinates, so that it moves with them
    return {"t": "text", "o": pk.add(xy), "s": s,
            "size": round(text.get_fontsize() * px_per_pt, 2), "color": _rgba(text.get_color()),
            "ha": text.get_horizontalalignment(), "va": text.get_verticalalignment(),
            "rot": float(text.get_rotation())}


def dynamic_artists(ax) -> list:
    """The artists an explorer added to a 2-D axes, in matplotlib's drawing order."""
    return sorted(ax._children, key=lambda a: a.get_zorder())


def _axes2d(ax, to_px, pk, px_per_pt):
    from matplotlib.collections import Collection
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    from matplotlib.text import Text

    items = []
    for a in dynamic_artists(ax):
        if not a.get_visible():
            continue
        if isinstance(a, Line2D):
            item = _line(a, to_px, pk, px_per_pt)
        elif isinstance(a, Patch):
            item = _patch(a, to_px, pk, px_per_pt)
        elif isinstance(a, Collection):
            item = _collection(a, to_px, pk, px_per_pt)
        elif isinstance(a, Text):
            item = _text(a, to_px, pk, px_per_pt)
        else:
            item = None
        if item is not None:
            item["clip"] = bool(a.get_clip_on())
            items.append(item)
    return items


def _ticks(ax3d, axis: str):
    from matplotlib.ticker import MaxNLocator

    lo, hi = sorted(getattr(ax3d, f"get_{axis}lim")())
    locs = [float(v) for v in MaxNLocator(4).tick_values(lo, hi) if lo - 1e-9 <= v <= hi + 1e-9]
    span = hi - lo
    digits = max(0, int(-np.floor(np.log10(span / 4))) + 1) if span > 0 else 1
    return [[v, f"{v:.{min(digits, 4)}f}".rstrip("0").rstrip(".") if "." in
             f"{v:.{min(digits, 4)}f}" else f"{v:.0f}"] for v in locs]


def _axes3d(ax, pk, px_per_pt):
    from mpl_toolkits.mplot3d.art3d import Line3D, Line3DCollection, Poly3DCollection

    items = []
    for a in sorted(ax._children, key=lambda a: a.get_zorder()):
        if not a.get_visible():
            continue
        if isinstance(a, Poly3DCollection):
            faces = getattr(a, "_faces", None)
            if faces is None or len(faces) == 0:
                continue
            faces = np.asarray(faces, dtype=float)
            invalid = getattr(a, "_invalid_vertices", False)
            if faces.ndim == 3:
                if invalid is not False and np.ndim(invalid) == 2:
                    lens = (~np.asarray(invalid)).sum(axis=1)
                    rings = [f[:n] for f, n in zip(faces, lens, strict=True)]
                else:
                    rings = list(faces)
            else:
                rings = [np.asarray(f, float) for f in faces]
            fcs = getattr(a, "_facecolor3d", a.get_facecolor())
            ecs = getattr(a, "_edgecolor3d", a.get_edgecolor())
            fc = np.asarray(fcs, float).reshape(-1, 4)
            if len(fc) == 0:
                fc = np.array([[0.5, 0.5, 0.8, 1.0]])
            fc = np.broadcast_to(fc, (len(rings), 4)) if len(fc) == 1 else fc[:len(rings)]
            ec = np.asarray(ecs, float).reshape(-1, 4)
            items.append({"t": "poly3", "o": pk.add(np.vstack(rings)),
                          "rings": [len(r) for r in rings], "fc": pk.add(fc),
                          "ec": _rgba(ec[0]) if len(ec) else None,
                          "lw": round(float(np.atleast_1d(a.get_linewidth())[0]) * px_per_pt, 2)})
        elif isinstance(a, Line3DCollection):
            segs = [np.asarray(s, float) for s in getattr(a, "_segments3d", [])]
            segs = [s for s in segs if len(s) >= 2]
            if not segs:
                continue
            colors = a.get_color()
            ls = a.get_linestyle()
            dashed = bool(ls) and ls[0][1] is not None
            items.append({"t": "seg3", "o": pk.add(np.vstack(segs)),
                          "rings": [len(s) for s in segs],
                          "color": _rgba(colors[0]) if len(colors) else "black",
                          "lw": round(float(np.atleast_1d(a.get_linewidth())[0]) * px_per_pt, 2),
                          "dash": [4, 3] if dashed else []})
        elif isinstance(a, Line3D):
            xs, ys, zs = (np.asarray(v, float) for v in a.get_data_3d())
            if xs.size == 0:
                continue
            pts = np.column_stack([xs, ys, zs])
            item = {"t": "line3", "o": pk.add(pts), "n": len(pts)}
            dash = _dash(a, px_per_pt)
            if dash is not None and a.get_linewidth() > 0:
                item.update(color=_rgba(a.get_color()), dash=dash,
                            lw=round(a.get_linewidth() * px_per_pt, 2))
            marker = a.get_marker()
            if marker not in (None, "None", "none", "", " ") and str(marker) in MARKERS:
                item["marker"] = {"shape": str(marker),
                                  "size": round(a.get_markersize() * px_per_pt, 2),
                                  "fc": _rgba(a.get_markerfacecolor()),
                                  "ec": _rgba(a.get_markeredgecolor()),
                                  "ew": round(a.get_markeredgewidth() * px_per_pt, 2)}
            items.append(item)
    lims = [sorted(getattr(ax, f"get_{c}lim")()) for c in "xyz"]
    aspect = getattr(ax, "_box_aspect", None)
    aspect = [1.0, 1.0, 1.0] if aspect is None else [float(v) for v in aspect]
    return {"items": items, "lims": lims, "aspect": aspect,
            "ticks": {c: _ticks(ax, c) for c in "xyz"},
            "labels": [getattr(ax, f"get_{c}label")() or c for c in "xyz"],
            "title": ax.get_title()}


def scene(fig, views3d: dict | None = None) -> tuple[dict, bytes]:
    """(JSON-able scene, float32 buffer) of every visible axes of ``fig``.

    ``views3d`` maps a 3-D axes index to ``{"elev", "azim", "rev"}`` (the kernel's view and
    its revision; the browser adopts a view only when the revision is new).
    """
    height = fig.bbox.height
    px_per_pt = fig.dpi / 72.0

    def to_px(xy):
        xy = np.asarray(xy, dtype=float)
        return np.column_stack([xy[:, 0], height - xy[:, 1]])

    pk = Packer()
    axes = []
    for i, ax in enumerate(fig.axes):
        if not ax.get_visible():
            continue
        x0, y0, x1, y1 = ax.bbox.extents
        entry = {"i": i, "bbox": [round(x0, 2), round(height - y1, 2), round(x1, 2),
                                  round(height - y0, 2)]}
        if is_axes3d(ax):
            entry["kind"] = "3d"
            entry.update(_axes3d(ax, pk, px_per_pt))
            entry["view"] = (views3d or {}).get(i, {"elev": float(ax.elev),
                                                    "azim": float(ax.azim), "rev": 0})
        else:
            entry["kind"] = "2d"
            entry["items"] = _axes2d(ax, to_px, pk, px_per_pt)
        axes.append(entry)
    return {"size": [round(fig.bbox.width), round(height)], "axes": axes}, pk.tobytes()


def structure_key(data: dict) -> str:
    """What a frame's layout is besides its numbers: every item's kind, offsets, sizes and
    style, with texts' strings left out. Two frames with one key can be combined number by
    number (the browser's drag prediction relies on it)."""
    def strip(item):
        return {k: v for k, v in item.items() if k != "s"}

    axes = [{**{k: v for k, v in ax.items() if k not in ("items", "ticks", "view")},
             "items": [strip(it) for it in ax["items"]]} for ax in data["axes"]]
    return json.dumps([data["size"], axes], separators=(",", ":"), sort_keys=True)


def background_signature(fig) -> tuple:
    """What the static background depends on: layout, limits, titles, labels, legends."""
    sig = [tuple(np.round(fig.bbox.bounds, 3))]
    for ax in fig.axes:
        entry = [ax.get_visible(), tuple(np.round(ax.get_position().bounds, 5))]
        if not is_axes3d(ax):
            entry += [ax.get_xlim(), ax.get_ylim(), ax.get_title(), ax.get_xlabel(),
                      ax.get_ylabel(), ax.axison, ax.get_legend() is not None]
        sig.append(tuple(entry))
    if getattr(fig, "_suptitle", None) is not None:
        sig.append(fig._suptitle.get_text())
    return tuple(sig)


def background_png(fig, dpr: float = 1.0) -> bytes:
    """PNG of the static part: the figure without the explorer's 2-D artists and without
    any 3-D axes (the browser paints those), at ``fig.dpi·dpr``."""
    hidden = []
    for ax in fig.axes:
        if is_axes3d(ax):
            if ax.get_visible():
                hidden.append(ax)
            continue
        hidden += [a for a in ax._children if a.get_visible()]
    for a in hidden:
        a.set_visible(False)
    try:
        buf = io.BytesIO()
        # the whole figure, never cropped: the browser overlays pixel coordinates on it
        fig.savefig(buf, format="png", dpi=fig.dpi * float(dpr), bbox_inches=None,
                    pad_inches=0, facecolor=fig.get_facecolor(), transparent=False)
        return buf.getvalue()
    finally:
        for a in hidden:
            a.set_visible(True)
