"""The course's one colour palette: colour-vision safe, with a shape and a dash for every colour.

The colours are the five of Okabe and Ito's eight (M. Okabe, K. Ito, *Color Universal Design
(CUD): how to make figures and presentations that are friendly to colorblind people*, 2008,
https://jfly.uni-koeln.de/color/) that reach the 3:1 contrast WCAG 2.1 asks of graphical objects
(success criterion 1.4.11) against the white figure background: black, blue, vermillion,
bluish green and reddish purple (orange, sky blue and yellow fall below 3:1 on white and are
left out). Colour is never the only difference between series (criterion 1.4.1): series ``i``
also gets ``LINESTYLES[i]`` and, where markers fit, ``MARKERS[i]`` (`series_style`). Named
roles (``CURVE``, ``CONTROL_POINTS`` ...) are what the plotting helpers and the explorers draw
with.

Contrast is WCAG 2.1's: relative luminance L = 0.2126 R + 0.7152 G + 0.0722 B of the
linearized sRGB channels (c / 12.92 if c <= 0.04045, else ((c + 0.055) / 1.055)^2.4), and the
ratio (L1 + 0.05) / (L2 + 0.05) of the lighter to the darker colour
(https://www.w3.org/TR/WCAG21/#dfn-relative-luminance). Only plain Python here: importing the
palette loads neither numpy's plotting friends nor matplotlib.
"""

from __future__ import annotations

__all__ = [
    "BACKGROUND", "TEXT", "BLACK", "BLUE", "VERMILLION", "BLUISH_GREEN", "REDDISH_PURPLE",
    "GREY", "SERIES", "MARKERS", "LINESTYLES", "CURVE", "CONTROL_POINTS", "CONTROL_POLYGON",
    "TANGENT", "NORMAL", "COMB", "HULL", "GHOST", "HIGHLIGHT", "series_style",
    "relative_luminance", "contrast_ratio", "rc_params",
]

BACKGROUND = "#FFFFFF"
TEXT = "#000000"

# Okabe & Ito (2008), the five with contrast >= 3:1 on white
BLACK = "#000000"
BLUE = "#0072B2"
VERMILLION = "#D55E00"
BLUISH_GREEN = "#009E73"
REDDISH_PURPLE = "#CC79A7"
# a neutral for secondary lines (control polygons, grids of nets): the lightest grey with
# 4.5:1 on white, so it also passes as text
GREY = "#767676"

#: colours of series 0, 1, 2, ... (repeating after five, when the dash still differs)
SERIES = (BLUE, VERMILLION, BLUISH_GREEN, REDDISH_PURPLE, BLACK)
#: matplotlib marker of series i (i modulo 7)
MARKERS = ("o", "s", "^", "D", "v", "P", "X")
#: matplotlib line style of series i (i modulo 6): solid, dashed, dash-dot, dotted,
#: dash-dot-dot, long dashes
LINESTYLES = ("-", "--", "-.", ":", (0, (3, 1, 1, 1, 1, 1)), (0, (8, 2)))

# roles: what the helpers and the explorers draw with
CURVE = BLUE
CONTROL_POINTS = VERMILLION
CONTROL_POLYGON = GREY
TANGENT = BLUISH_GREEN
NORMAL = REDDISH_PURPLE
COMB = REDDISH_PURPLE
HULL = BLUE
GHOST = GREY
HIGHLIGHT = BLACK


def series_style(i: int, *, markers: bool = True,
                 markevery: float | None = 0.1) -> dict[str, object]:
    """matplotlib line properties of series ``i``: colour, dash and (by default) a marker.

    Any two of the first 30 series differ in colour or dash (lcm(5, 6) = 30), and in the
    triple (colour, dash, marker) up to lcm(5, 6, 7) = 210. ``markevery`` (a fraction of the
    axes diagonal) spaces the markers along a sampled line; ``None`` puts one on every point
    (a polygon's vertices).
    """
    if isinstance(i, bool) or not isinstance(i, int) or i < 0:
        raise TypeError(f"i must be a non-negative int, got {i!r}")
    style: dict[str, object] = {"color": SERIES[i % len(SERIES)],
                                "ls": LINESTYLES[i % len(LINESTYLES)]}
    if markers:
        style.update(marker=MARKERS[i % len(MARKERS)], markevery=markevery, ms=5)
    return style


def _channel(c: float) -> float:
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def _rgb(colour: str) -> tuple[float, float, float]:
    if not isinstance(colour, str):
        raise TypeError(f"colour must be a '#RRGGBB' string, got {colour!r}")
    h = colour.lstrip("#")
    if not colour.startswith("#") or len(h) != 6 or any(ch not in "0123456789abcdefABCDEF"
                                                        for ch in h):
        raise ValueError(f"colour must be a '#RRGGBB' string, got {colour!r}")
    return int(h[0:2], 16) / 255.0, int(h[2:4], 16) / 255.0, int(h[4:6], 16) / 255.0


def relative_luminance(colour: str) -> float:
    """WCAG 2.1 relative luminance of a '#RRGGBB' sRGB colour, in [0, 1]."""
    r, g, b = (_channel(c) for c in _rgb(colour))
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def contrast_ratio(a: str, b: str = BACKGROUND) -> float:
    """WCAG 2.1 contrast ratio (L_lighter + 0.05) / (L_darker + 0.05), in [1, 21]."""
    la, lb = sorted((relative_luminance(a), relative_luminance(b)))
    return (lb + 0.05) / (la + 0.05)


def rc_params() -> dict:
    """matplotlib rcParams for the palette: ``SERIES`` as the colour cycle, black text on
    white. (Colours only: a line drawn with a colour of its own keeps its solid stroke; the
    helpers add the dashes, `series_style`. A dict only; the caller applies it, so this module
    never loads matplotlib.)
    """
    from cycler import cycler  # matplotlib's dependency, loaded only when styling

    return {
        "axes.prop_cycle": cycler(color=list(SERIES)),
        "figure.facecolor": BACKGROUND, "axes.facecolor": BACKGROUND,
        "savefig.facecolor": BACKGROUND,
        "text.color": TEXT, "axes.labelcolor": TEXT, "axes.edgecolor": TEXT,
        "xtick.color": TEXT, "ytick.color": TEXT,
    }
