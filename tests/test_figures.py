"""Figures carry text alternatives: what the helpers drew, else what the axes show; the
notebook display is an <img> with that alt text (WCAG 1.1.1)."""

import base64
import html
import re

import matplotlib
import matplotlib.figure

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import splinelab as sl  # noqa: E402
from splinelab import figures, plot  # noqa: E402


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def alt_of(html_text: str) -> str:
    m = re.search(r'<img [^>]*alt="([^"]*)"', html_text)
    assert m, html_text[:200]
    return html.unescape(m.group(1))


def test_helpers_describe_the_curve_its_control_points_and_the_polygon():
    pts = [[0, 0], [1, 2], [3, 2.5], [4, 0]]
    ax = plt.figure().add_subplot()
    plot.plot_control_polygon(pts, ax)
    plot.plot_curve(sl.Bezier(pts), ax)
    text = figures.alt_text(ax.figure)
    assert "Bézier curve of degree 3" in text
    assert "(0, 0), (1, 2), (3, 2.5), (4, 0)" in text
    assert "control polygon" in text
    assert "line" not in text.split("Bézier")[0]  # nothing left over to count


def test_blending_functions_are_named_with_their_labels_and_range():
    ax = plt.figure().add_subplot()
    plot.plot_blending(sl.basis.HERMITE, ax, labels=["$H_0$", "$H_1$", "$H_2$", "$H_3$"])
    ax.set_title("Hermite blending functions $T\\,M_H$")
    text = figures.alt_text(ax.figure)
    assert "“Hermite blending functions T M_H”" in text
    assert "4 blending functions against t from 0 to 1" in text
    assert "H_0, H_1, H_2, H_3" in text and "$" not in text
    assert "horizontal: t" in text


def test_a_plain_matplotlib_figure_gets_a_fallback_from_its_axes():
    fig, (a, b) = plt.subplots(1, 2)
    a.plot([0, 1], [0, 1], label="speed")
    a.plot([0, 1], [1, 0], "o")
    a.set_title("speed")
    a.set_xlabel("time")
    a.set_ylabel("|r'|")
    a.legend()
    b.fill_between([0, 1], [0, 1])
    text = figures.alt_text(fig)
    assert text.startswith("Figure with 2 panels.")
    assert "Panel 1: axes “speed” with horizontal: time; vertical: |r'|; 1 line, 1 set of " \
           "points; legend: speed" in text
    assert "Panel 2: axes with 1 shaded region" in text


def test_a_lesson_can_say_it_in_its_own_words():
    fig = plt.figure()
    fig.add_subplot().plot([0, 1])
    fig.splinelab_alt = "The curve rises from the origin."
    assert figures.alt_text(fig) == "The curve rises from the origin."


def test_bundle_is_an_img_with_the_alt_text_and_the_png():
    ax = plt.figure(figsize=(4, 3), dpi=100).add_subplot()
    plot.plot_points([[0, 0], [1, 1]], ax, labels=["A", 'B "quoted" & <b>'])
    data, meta = figures.figure_bundle(ax.figure)
    alt = figures.alt_text(ax.figure)
    assert alt_of(data["text/html"]) == alt and alt and 'B "quoted" & <b>' in alt
    assert data["text/plain"] == alt and meta["image/png"]["alt"] == alt
    png = base64.b64decode(data["image/png"])
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    w, h = int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
    assert (w, h) == (400, 300) and 'width="400" height="300"' in data["text/html"]


@pytest.fixture
def ip(monkeypatch):
    """IPython's shell with the course's display installed (rcParams restored afterwards)."""
    from IPython.core.interactiveshell import InteractiveShell

    shell = InteractiveShell.instance()
    with matplotlib.rc_context():
        assert figures.install(shell)
        yield shell
    mime = shell.display_formatter.mimebundle_formatter
    for name in (("matplotlib.figure", "Figure"), ("ipympl.backend_nbagg", "Canvas")):
        mime.deferred_printers.pop(name, None)
    mime.type_printers.pop(matplotlib.figure.Figure, None)


def test_install_makes_ipython_display_figures_as_img_with_alt(ip):
    ax = plt.figure().add_subplot()
    plot.plot_curve(sl.CatmullRom(np.array([[0, 0], [1, 1], [2, 0], [3, 1.0]])), ax)
    data, _ = ip.display_formatter.format(ax.figure)
    assert "Catmull–Rom spline" in alt_of(data["text/html"])
    colours = matplotlib.rcParams["axes.prop_cycle"].by_key()["color"]
    assert colours == list(sl.palette.SERIES)


def test_show_displays_a_figure_once(ip, monkeypatch):
    shown = []
    monkeypatch.setattr(ip.display_pub, "publish",
                        lambda data, metadata=None, **kw: shown.append(data))
    fig = plt.figure()
    fig.add_subplot().plot([0, 1])
    assert figures.show(fig) and not figures.show(fig)
    assert len(shown) == 1 and alt_of(shown[0]["text/html"])
