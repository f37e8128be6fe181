"""Lessons 00-02 have the sections every lesson needs, and their explorers do what they show.

Structure (docs/architecture.md, Lessons): objectives, a SymPy derivation (topic lessons), check
cells (no bare asserts), an interactive widget exercised from the kernel, a "check yourself"
block with
answers in <details>, a pointer to the exercise, speaker notes and meaningful slide types.
The widget tests compare against independent computations (closed-form analytic curves,
de Casteljau via `sl.Bezier`, hand-expanded Bernstein coefficients).
"""

from __future__ import annotations

import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import lesson_sources  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import splinelab as sl  # noqa: E402
from splinelab.widgets.analytic import KINDS, AnalyticExplorer, make_curve  # noqa: E402
from splinelab.widgets.polynomial import PowerBasisExplorer  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "lessons" / "src"
MINE = ["00_course", "01_representations", "02_polynomial_curves"]
TOPIC = MINE[1:]  # lessons that derive mathematics (00 is about the course itself)


CHECKS = re.compile(r"\bcheck(?:_close|_equal)?\(")


def cells(name):
    """[(is_markdown, slide_type, text)] of a lesson source."""
    return lesson_sources.cells(SRC / f"{name}.py")


def markdown(name):
    return "\n".join(t for md, _, t in cells(name) if md)


def code(name):
    return "\n".join(t for md, _, t in cells(name) if not md)


@pytest.mark.parametrize("name", MINE)
def test_lesson_has_required_sections(name):
    md, src = markdown(name), code(name)
    assert "**Objectives.**" in md
    assert re.search(r"^## Check yourself", md, re.M)
    assert "<details>" in md and "</details>" in md
    assert re.search(r"^## Exercise", md, re.M)
    assert re.search(r"exercises/(\w+)/\1\.ipynb", md), "points to a released exercise"
    assert "exercises/source" not in md + src, "students get released exercises, not source/"
    assert "forthcoming" not in md
    assert "%matplotlib widget" in src
    assert "splinelab.widgets" in src
    assert len(CHECKS.findall(src)) >= 5
    assert not re.search(r"^\s*assert ", src, re.M), "claims read as check lines, not asserts"


@pytest.mark.parametrize("name", TOPIC)
def test_topic_lesson_derives_with_sympy_and_mirrors_numerically(name):
    src = code(name)
    assert "import sympy as sp" in src
    assert "splinelab" in src and "check_close(" in src
    assert len(CHECKS.findall(src)) >= 30  # every derived result checked


@pytest.mark.parametrize("name", MINE)
def test_slide_structure_is_meaningful(name):
    kinds = [s for _, s, _ in cells(name)]
    assert kinds[0] == "slide"
    assert kinds.count("slide") >= 5
    assert "notes" in kinds and "fragment" in kinds
    for md, slide, text in cells(name):
        if slide in ("slide", "subslide") and md:
            assert re.search(r"^#{1,3} ", text.strip(), re.M), f"untitled {slide}: {text[:60]!r}"


@pytest.mark.parametrize("name", MINE)
def test_widget_is_exercised_from_the_kernel(name):
    src = code(name)
    assert re.search(r"\.controls\[\"\w+\"\]\.value = ", src) or ".value = " in src
    assert "readout" in src


def test_lesson_01_names_the_corrected_formulas():
    md = markdown("01_representations")
    for eq in ("2.18", "2.21", "2.23"):
        assert eq in md + code("01_representations")
    assert "a = 1" in md and "0 \\le t \\le 1" in md


# -- AnalyticExplorer ------------------------------------------------------------------

def closed_form(kind, c, a, b, rot, t):
    """Independent formulas of the notes (Eqs. 2.9, 2.16, 2.20, 2.22, 2.24), rotated by rot."""
    r = np.array([[np.cos(rot), -np.sin(rot)], [np.sin(rot), np.cos(rot)]])
    local = {
        "line": np.column_stack([a * t, 0 * t]),
        "circle": a * np.column_stack([np.cos(t), np.sin(t)]),
        "ellipse": np.column_stack([a * np.cos(t), b * np.sin(t)]),
        "parabola": np.column_stack([a * t**2, 2 * a * t]),
        "hyperbola": np.column_stack([a * np.cosh(t), b * np.sinh(t)]),
    }[kind]
    if kind == "circle":
        return c + local
    return c + local @ r.T


@pytest.mark.parametrize("kind", KINDS)
def test_explorer_points_match_closed_form_and_incremental(kind):
    e = AnalyticExplorer()
    e.controls["kind"].value = kind
    e.controls["a"].value = 1.5
    e.controls["b"].value = 0.75
    e.controls["rotation"].value = 30.0
    e.drag("center", 0, (1.0, -2.0))
    ts = e.curve.parameters(int(e.controls["n"].value))
    rot = np.radians(30.0)
    expected = closed_form(kind, np.array([1.0, -2.0]), 1.5, 0.75, rot, ts)
    assert np.allclose(e.direct, expected)
    assert np.allclose(e.incremental, expected, atol=1e-12)
    assert e.state["max_gap"] < 1e-12
    xs, ys = e.direct_dots.get_data()
    assert np.allclose(np.column_stack([xs, ys]), expected)
    e.close()


def test_explorer_tangent_and_readout_follow_t_slider():
    e = AnalyticExplorer(kind="circle", a=2.0)
    e.controls["t"].value = 0.25                      # t = pi/2 on [0, 2 pi]
    assert np.isclose(e.t, np.pi / 2)
    assert np.allclose(e.state["point"], (0.0, 2.0))
    assert np.allclose(e.state["direction"], (-1.0, 0.0))
    assert np.isclose(e.state["speed"], 2.0)
    assert np.isclose(e.state["slope"], 0.0, atol=1e-12)
    e.controls["t"].value = 0.0                       # vertical tangent at (2, 0)
    assert np.isinf(e.state["slope"])
    assert "vertical" in e.readout_text
    tip = e.tangent_line.get_xydata()[1]
    assert tip[0] == pytest.approx(2.0) and tip[1] > 0
    n = int(e.controls["n"].value)
    assert e.state["trig_saved"] == 2 * n - 4
    e.close()


def test_explorer_kind_switch_resets_range_and_view():
    e = AnalyticExplorer(kind="circle")
    e.controls["kind"].value = "parabola"
    assert (e.controls["start"].value, e.controls["end"].value) == (-1.5, 1.5)
    x0, x1 = e.ax.get_xlim()
    pts = e.curve.sample(50)
    assert x0 <= pts[:, 0].min() and pts[:, 0].max() <= x1
    with pytest.raises(ValueError, match="kind"):
        make_curve("spiral", (0, 0), 1, 1, 0, 0, 1)
    e.close()


# -- PowerBasisExplorer ----------------------------------------------------------------

def hand_coefficients(p):
    """Bernstein expanded by hand: a = -P0+3P1-3P2+P3, b = 3P0-6P1+3P2, c = -3P0+3P1, d = P0."""
    p0, p1, p2, p3 = p
    return np.array([-p0 + 3 * p1 - 3 * p2 + p3, 3 * p0 - 6 * p1 + 3 * p2, -3 * p0 + 3 * p1, p0])


def test_power_explorer_sliders_hold_bernstein_coefficients():
    e = PowerBasisExplorer()
    c = hand_coefficients(e.values("points"))
    for r, row in enumerate("abcd"):
        for k, axis in enumerate("xy"):
            assert np.isclose(e.controls[f"{row}_{axis}"].value, c[r, k])
    e.close()


@pytest.mark.parametrize("seed", range(5))
def test_power_explorer_slider_change_keeps_curve_equal_to_bezier(seed):
    rng = np.random.default_rng(seed)
    e = PowerBasisExplorer()
    row, axis = rng.choice(list("abcd")), rng.choice(list("xy"))
    e.controls[f"{row}_{axis}"].value = float(rng.uniform(-5, 5))
    ts = np.linspace(0, 1, 33)
    assert np.allclose(e.curve(ts), sl.Bezier(e.values("points"))(ts))
    assert np.allclose(hand_coefficients(e.values("points")), e.coefficients)
    e.close()


def test_power_explorer_drag_syncs_sliders_and_ghost():
    e = PowerBasisExplorer()
    ts = e.samples_t
    before = e.curve(ts)
    e.drag("points", 0, (0.5, -0.5))
    c = hand_coefficients(e.values("points"))
    assert np.isclose(e.controls["d_x"].value, 0.5) and np.isclose(e.controls["c_y"].value, c[2, 1])
    assert np.allclose(e.ghost_line.get_xydata(), before)
    e.controls["d_y"].value = e.controls["d_y"].value + 10.0    # a pure translation
    assert np.allclose(e.curve(ts) - e.previous(ts), [0.0, 10.0])
    y0, y1 = e.ax.get_ylim()
    assert y1 >= e.curve(ts)[:, 1].max()                          # the view followed
    e.close()


def test_power_explorer_ignores_slider_echo_within_half_a_step():
    e = PowerBasisExplorer()
    e.drag("points", 1, (1.2345, 2.0))                          # coefficients off the step grid
    pts = e.values("points")
    s = e.controls["c_x"]
    s.value = round(s.value / e.STEP) * e.STEP                    # what the browser sends back
    assert np.allclose(e.values("points"), pts)                   # the drag result stands
    s.value = s.value + 1.0                                       # a real change still applies
    assert np.isclose(e.coefficients[2, 0], s.value)
    e.close()


# -- every lesson: answers stay hidden until opened ---------------------------------------

ALL = sorted(p.stem for p in SRC.glob("[0-9][0-9]_*.py"))


@pytest.mark.parametrize("name", ALL)
def test_answer_checks_keep_their_output_collapsed(name):
    """A check cell that verifies "Check yourself" answers prints them, so its output starts
    collapsed (``jupyter.outputs_hidden``), like the <details> block above it."""
    nb = lesson_sources.notebooks.read_source(SRC / f"{name}.py")
    for cell in nb.cells:
        if cell.cell_type == "code" and re.search(r"[\"']answer \d", cell.source):
            assert cell.metadata.get("jupyter", {}).get("outputs_hidden") is True, cell.source[:80]


def test_the_collapse_rule_finds_an_open_answer_cell():
    nb = lesson_sources.notebooks.reads('# %% slideshow={"slide_type": "skip"} tags=["check"]\n'
                                        'check(True, "answer 1: 14 knots")\n')
    cell = nb.cells[0]
    assert re.search(r"[\"']answer \d", cell.source)
    assert cell.metadata.get("jupyter", {}).get("outputs_hidden") is not True
