"""WCAG 2.1 success criterion 1.4.1 (use of colour) in every explorer's first picture.

Rule: in each axes of an explorer's figure as the kernel draws it (matplotlib artists, no
browser), any two series a reader must tell apart differ in something besides colour; checked
in the first picture, with each checkbox and dropdown choice, and after a drag.

*Series* are the visible, non-empty lines and marker sets (``Line2D``) and line collections
(wireframes, nets) drawn in data coordinates. Not series: rules and cursors drawn across the
axes (``axhline``/``axvline``, in an axes-blended transform), which are read by their position;
shaded faces (``PolyCollection``), read by their shape.

*Must tell apart*: two series of different colours in one axes. Colour says they are different
things (curve, control polygon, tangent, handles, a ghost, a highlight, two joined curves), so
without colour something else must say it. Two series of one colour are the same kind of thing
as far as colour goes, and 1.4.1 does not apply to them.

*Something besides colour*, any of: a different dash pattern (a drawn line against no line
counts); a different marker (shape, or hollow against filled); line widths in a ratio of at
least 2; or a direct text label: a text anchored on one of the series' marked points (the
handles' P0, R1, ...), so the reader is told what it is. Series in a legend must differ in dash
or marker, since the legend's short sample shows the reader nothing else to match.
"""

import itertools

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.colors import to_hex  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from splinelab_course import explorer_cases  # noqa: E402

MIN_WIDTH_RATIO = 2.0
LABEL_DISTANCE_PX = 2.0


@pytest.fixture(scope="module")
def ns():
    return explorer_cases.namespace()


def _none(value) -> bool:
    return value is None or (isinstance(value, str) and value.lower() in ("none", "", " "))


class Series:
    """What a reader sees of one artist: colour, dash, marker, width, labelled or not."""

    def __init__(self, artist, labelled: bool):
        self.artist, self.labelled = artist, labelled
        if isinstance(artist, Line2D):
            self.drawn = not _none(artist.get_linestyle())
            marker = artist.get_marker()
            self.marker = None if _none(marker) else (
                str(marker), _none(artist.get_markerfacecolor()))
            paint = artist.get_color() if self.drawn else (
                artist.get_markeredgecolor() if _none(artist.get_markerfacecolor())
                else artist.get_markerfacecolor())
            self.dash = _dash(artist._unscaled_dash_pattern) if self.drawn else None
            self.width = artist.get_linewidth() if self.drawn else None
        else:  # a line collection
            self.drawn, self.marker = True, None
            paint = artist.get_edgecolor()[0]
            self.dash = _dash(artist.get_linestyle()[0])
            self.width = float(np.atleast_1d(artist.get_linewidth())[0])
        self.colour = to_hex(paint)
        self.legend = not artist.get_label().startswith("_")

    def __repr__(self):
        return (f"{self.artist.get_label()!r} {self.colour} dash={self.dash} "
                f"marker={self.marker} width={self.width}")


def _dash(pattern):
    offset, seq = pattern
    return None if seq is None else tuple(np.round(seq, 3))


def _display_points(artist) -> np.ndarray:
    if isinstance(artist, Line2D):
        path = artist.get_path()
        return artist.get_transform().transform(path.vertices) if len(path.vertices) else \
            np.empty((0, 2))
    return np.concatenate([p.vertices for p in artist.get_paths()] or [np.empty((0, 2))])


def series_of(ax) -> list[Series]:
    candidates = []
    for a in (*ax.lines, *(c for c in ax.collections if isinstance(c, LineCollection))):
        if not a.get_visible() or len(_display_points(a)) == 0:
            continue
        if isinstance(a, Line2D) and not a.get_transform().contains_branch(ax.transData):
            continue  # an axhline / axvline: a rule or a cursor, read by position
        candidates.append(a)
    anchors = [ax.transData.transform(t.get_position()) for t in ax.texts
               if t.get_visible() and t.get_text().strip()]
    out = []
    for a in candidates:
        marked = isinstance(a, Line2D) and not _none(a.get_marker())
        pts = _display_points(a)
        labelled = marked and any(
            np.min(np.linalg.norm(pts - p, axis=1)) <= LABEL_DISTANCE_PX for p in anchors)
        out.append(Series(a, labelled))
    return out


def tells_apart_without_colour(s: Series, t: Series) -> bool:
    if s.drawn != t.drawn or (s.drawn and s.dash != t.dash) or s.marker != t.marker:
        return True
    if s.drawn and max(s.width, t.width) >= MIN_WIDTH_RATIO * min(s.width, t.width):
        return True
    return s.labelled or t.labelled


def colour_only_pairs(explorer) -> list[str]:
    if any(ax.name == "3d" for ax in explorer.fig.axes):
        FigureCanvasAgg(explorer.fig).draw()  # 3-D axes project their lines when drawn
    bad = []
    for k, ax in enumerate(explorer.fig.axes):
        for s, t in itertools.combinations(series_of(ax), 2):
            if s.colour == t.colour:
                continue
            if s.legend and t.legend and (s.drawn, s.dash, s.marker) == (t.drawn, t.dash,
                                                                          t.marker):
                bad.append(f"axes {k}: legend entries {s} and {t}")
            elif not tells_apart_without_colour(s, t):
                bad.append(f"axes {k}: {s} and {t}")
    return bad


def options(control) -> list:
    """The other values of a checkbox or a dropdown (sliders only move what is drawn)."""
    if isinstance(control.value, bool):
        return [not control.value]
    values = [o[1] if isinstance(o, tuple) else o for o in getattr(control, "options", ())]
    return [v for v in values if v != control.value]


LABELS = {n: label for n, _, label, _ in explorer_cases.EXPLORERS}


@pytest.mark.parametrize("name", list(LABELS))
def test_every_explorer_tells_its_series_apart_without_colour(name, ns):
    """The rule, in the first picture; then with each checkbox flipped and each dropdown
    choice taken, one at a time (what they bring up: end tangents, hulls, combs, split
    halves ...); then after a drag of the case's handle (a ghost of the curve before, the
    changed segment)."""
    e = explorer_cases.build(name, ns)
    try:
        bad = [f"first picture: {b}" for b in colour_only_pairs(e)]
        for cname, control in e.controls.items():
            start = control.value
            for value in options(control):
                control.value = value
                bad += [f"{cname}={value!r}: {b}" for b in colour_only_pairs(e)]
            control.value = start
        if LABELS[name] is not None:
            set_name, i = e.locate(LABELS[name])
            e.drag(set_name, i, e.position(set_name, i) + 0.3)
            bad += [f"after a drag of {LABELS[name]}: {b}" for b in colour_only_pairs(e)]
    finally:
        e.close()
    assert not bad, f"{name}: series that differ in colour alone:\n  " + "\n  ".join(bad)


def test_the_rule_catches_two_curves_that_differ_in_colour_alone(ns):
    """The rule can fail: a second curve drawn like the first but in another colour."""
    e = explorer_cases.build("WeightsExplorer", ns)
    try:
        x, y = e.curve_line.get_data()
        e.ax.plot(x, y + 0.1, lw=e.curve_line.get_linewidth(), color="#D55E00")
        bad = colour_only_pairs(e)
    finally:
        e.close()
    assert len(bad) == 1 and "#d55e00" in bad[0] and "#0072b2" in bad[0], bad
