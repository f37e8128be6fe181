"""The palette: WCAG 2.1 contrast, and lesson figures that stay readable with a colour-vision
deficiency.

Contrast follows WCAG 2.1's definition of relative luminance and contrast ratio (checked here
against values published with it). The colour-vision test renders real lesson figures with the
plotting helpers (Hermite blending functions H0..H3, the cubic Bernstein basis, a B-spline
basis, a control polygon against its curve), finds each series' own pixels (the pixels that
change when only that series is hidden), simulates protanopia, deuteranopia and tritanopia on
them (Machado, Oliveira and Fernandes 2009, "A physiologically-based model for simulation of
color vision deficiency", IEEE TVCG 15(6), severity 100, as implemented by colorspacious) and
asks every two series of different colours to stay at least ``MIN_DELTA_E`` apart in CAM02-UCS
(Luo, Cui and Li 2006), whose unit is about one just-noticeable difference for large patches;
thin lines need several, so the bar is 10. Series that share a colour must differ in dash
(WCAG 1.4.1). The same measurement run on matplotlib's default colours fails, which
shows the test can fail.
"""

import functools
import itertools

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

import splinelab as sl  # noqa: E402
from splinelab import palette, plot  # noqa: E402

colorspacious = pytest.importorskip("colorspacious")

MIN_DELTA_E = 10.0
CVD = ("protanomaly", "deuteranomaly", "tritanomaly")  # at severity 100: -anopia
ROLES = ("CURVE", "CONTROL_POINTS", "CONTROL_POLYGON", "TANGENT", "NORMAL", "COMB", "HULL",
         "GHOST", "HIGHLIGHT")


# -- contrast -------------------------------------------------------------------------------

@pytest.mark.parametrize(("a", "b", "published"), [
    ("#000000", "#FFFFFF", 21.0),   # the largest ratio WCAG allows
    ("#FFFFFF", "#FFFFFF", 1.0),
    ("#767676", "#FFFFFF", 4.54),   # the lightest grey that passes AA text on white
    ("#777777", "#FFFFFF", 4.48),   # one step lighter fails
])
def test_contrast_ratio_reproduces_wcag_reference_values(a, b, published):
    assert palette.contrast_ratio(a, b) == pytest.approx(published, abs=0.005)
    assert palette.contrast_ratio(b, a) == palette.contrast_ratio(a, b)


def test_every_palette_colour_has_graphical_contrast_and_text_has_text_contrast():
    bg = palette.BACKGROUND
    for c in (*palette.SERIES, *(getattr(palette, r) for r in ROLES)):
        assert palette.contrast_ratio(c, bg) >= 3.0, c            # WCAG 1.4.11
    assert palette.contrast_ratio(palette.TEXT, bg) >= 4.5        # WCAG 1.4.3
    assert palette.contrast_ratio(palette.GREY, bg) >= 4.5        # grey may also be text


def test_bad_colours_are_refused():
    with pytest.raises(ValueError, match="colour"):
        palette.contrast_ratio("#12345")
    with pytest.raises(TypeError, match="colour"):
        palette.relative_luminance((0, 0, 0))
    with pytest.raises(TypeError, match="i must"):
        palette.series_style(-1)


def test_series_styles_never_repeat_colour_and_dash_together_in_30_series():
    keys = [(s["color"], s["ls"]) for s in map(palette.series_style, range(30))]
    assert len(set(keys)) == 30
    cycle = list(palette.rc_params()["axes.prop_cycle"])
    assert [c["color"] for c in cycle] == list(palette.SERIES)


def test_curves_drawn_one_after_another_differ_in_colour_or_dash():
    ax = Figure().add_subplot()
    lines = [plot.plot_curve(sl.Bezier([[0, 0], [1, k], [2, 0]]), ax) for k in range(7)]
    styles = {(matplotlib.colors.to_hex(a.get_color()), dashes(a)) for a in lines}
    assert len(styles) == 7


# -- colour-vision deficiency on rendered figures ----------------------------------------

def render(fig) -> np.ndarray:
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3].copy()


def series_pixels(fig, artists) -> list[np.ndarray]:
    """For each artist, the RGB (0..1) of the pixels it paints: those that change when it
    alone is hidden, taken from the full picture."""
    full = render(fig)
    out = []
    for a in artists:
        a.set_visible(False)
        without = render(fig)
        a.set_visible(True)
        changed = np.abs(full.astype(int) - without.astype(int)).sum(axis=2) > 60
        assert changed.sum() > 30, f"{a} paints almost nothing"
        out.append(full[changed] / 255.0)
    return out


def dashes(line) -> tuple:
    """The dash pattern a line is stroked with (on/off lengths in points; solid: None)."""
    return line._unscaled_dash_pattern


def dominant(pixels: np.ndarray) -> np.ndarray:
    """The series' colour as painted: its most frequent pixel value (the line's core)."""
    values, counts = np.unique(np.round(pixels * 255).astype(int), axis=0, return_counts=True)
    return values[np.argmax(counts)] / 255.0


def simulate(rgb: np.ndarray, cvd: str | None) -> np.ndarray:
    if cvd is None:
        return rgb
    space = {"name": "sRGB1+CVD", "cvd_type": cvd, "severity": 100}
    return np.clip(colorspacious.cspace_convert(rgb, space, "sRGB1"), 0, 1)


def closest_pair(colours: list[np.ndarray], cvd: str | None) -> tuple[float, tuple[int, int]]:
    seen = [colorspacious.cspace_convert(simulate(c, cvd), "sRGB1", "CAM02-UCS") for c in colours]
    return min((float(np.linalg.norm(seen[i] - seen[j])), (i, j))
               for i, j in itertools.combinations(range(len(seen)), 2))


def hermite_blending(**kw):
    ax = Figure(figsize=(6, 2.8)).add_subplot()
    lines = plot.plot_blending(sl.basis.HERMITE, ax, labels=["H0", "H1", "H2", "H3"], **kw)
    return ax.figure, lines


def bernstein_basis(**kw):
    ax = Figure(figsize=(6, 2.8)).add_subplot()
    t = np.linspace(0, 1, 201)
    return ax.figure, plot.plot_blending(values=sl.basis.bernstein(3, t), t=t, ax=ax, **kw)


def bspline_basis(**kw):
    ax = Figure(figsize=(7, 2.8)).add_subplot()
    knots = np.array([0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5], float) / 5
    t = np.linspace(0, 1, 301)
    return ax.figure, plot.plot_blending(values=sl.basis.bspline_basis(knots, 3, t), t=t, ax=ax,
                                         **kw)


def polygon_and_curve(**kw):
    ax = Figure(figsize=(5, 4)).add_subplot()
    pts = [[0, 0], [1, 2], [3, 2.5], [4, 0]]
    poly, marks = plot.plot_control_polygon(pts, ax)
    curve = plot.plot_curve(sl.Bezier(pts), ax, **kw)
    return ax.figure, [poly, marks, curve]


FIGURES = {"hermite H0..H3": hermite_blending, "bernstein B0..B3": bernstein_basis,
           "b-spline N0..N7": bspline_basis, "control polygon vs curve": polygon_and_curve}


@functools.cache
def painted(name):
    """(artists, the colour each paints) of one lesson figure, rendered once."""
    fig, artists = FIGURES[name]()
    return artists, [dominant(p) for p in series_pixels(fig, artists)]


@pytest.mark.parametrize("cvd", (None, *CVD))
@pytest.mark.parametrize("name", list(FIGURES))
def test_series_stay_distinguishable_under_colour_vision_deficiency(name, cvd):
    artists, colours = painted(name)
    for a, c in zip(artists, colours, strict=True):  # as painted, each against the white
        hexa = "#" + "".join(f"{round(v * 255):02X}" for v in c)
        assert palette.contrast_ratio(hexa) >= 3.0, f"{name}: {a.get_label()} is {hexa}"
    distinct = {}
    for k, (a, c) in enumerate(zip(artists, colours, strict=True)):
        key = tuple(np.round(c, 2))
        if key in distinct:  # same colour: the dash pattern must tell them apart
            b = artists[distinct[key]]
            assert dashes(a) != dashes(b), \
                f"{name}: series {distinct[key]} and {k} share a colour and a dash"
        else:
            distinct[key] = k
    firsts = [colours[k] for k in distinct.values()]
    gap, (i, j) = closest_pair(firsts, cvd)
    assert gap >= MIN_DELTA_E, (f"{name} under {cvd or 'normal vision'}: two series are only "
                                f"ΔE' = {gap:.1f} apart in CAM02-UCS (series {i}, {j})")


def test_the_measurement_fails_matplotlibs_default_colours():
    """tab:orange against tab:green under protanopia, the pair the palette exists to avoid."""
    defaults = matplotlib.rcParamsDefault["axes.prop_cycle"].by_key()["color"]
    fig, artists = hermite_blending()
    for a, c in zip(artists, defaults, strict=False):
        a.set_color(c)
    colours = [dominant(p) for p in series_pixels(fig, artists)]
    gap, pair = closest_pair(colours, "protanomaly")
    assert gap < MIN_DELTA_E and pair == (1, 2), (gap, pair)


def test_explorers_draw_with_the_palette():
    from splinelab.widgets import HermiteExplorer

    e = HermiteExplorer(p0=(0, 0), p1=(3, 0), v0=(3, 3), v1=(3, -3))
    try:
        assert matplotlib.colors.to_hex(e.curve_line.get_color()).upper() == palette.CURVE
        handles = {matplotlib.colors.to_hex(s.artist.get_color()).upper()
                   for s in e._sets.values()}
        assert handles == {palette.CONTROL_POINTS, palette.TANGENT}
    finally:
        e.close()


# explorers: the series an explorer tells apart by colour, in its first picture as the kernel
# renders it (no browser): basis functions N_j, the de Casteljau levels, the two joined curves,
# a NURBS against its control polygon and its all-weights-1 ghost
EXPLORER_SERIES = {
    "KnotVectorEditor": lambda e: [ln for ln in e.basis_lines if ln.get_visible()],
    "BezierExplorer": lambda e: e.level_lines,
    "JunctionExplorer": lambda e: e.view.lines,
    "CoefficientExplorer": lambda e: e.view.lines,
    "WeightsExplorer": lambda e: [e.polygon_line, e.ghost_line, e.curve_line],
}


@functools.cache
def explorer_painted(name):
    from splinelab_course import explorer_cases

    e = explorer_cases.build(name)
    try:
        artists = EXPLORER_SERIES[name](e)
        return artists, [dominant(p) for p in series_pixels(e.fig, artists)]
    finally:
        e.close()


@pytest.mark.parametrize("cvd", (None, *CVD))
@pytest.mark.parametrize("name", list(EXPLORER_SERIES))
def test_explorer_series_stay_distinguishable_under_colour_vision_deficiency(name, cvd):
    """Each series differs from every other in dash or marker as well as colour, and series of
    different colours stay ΔE' >= 10 apart under each simulated deficiency."""
    artists, colours = explorer_painted(name)
    assert len(artists) >= 2, name
    for a, b in itertools.combinations(artists, 2):
        assert (dashes(a), a.get_marker()) != (dashes(b), b.get_marker()), \
            f"{name}: two series differ in colour alone"
    distinct = {tuple(np.round(c, 2)): c for c in colours}
    if len(distinct) > 1:
        gap, pair = closest_pair(list(distinct.values()), cvd)
        assert gap >= MIN_DELTA_E, (name, cvd, gap, pair)
