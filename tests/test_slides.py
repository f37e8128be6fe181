"""`make slides` decks work offline and keep fragments and speaker notes.

Builds decks with `python -m splinelab_course slides` (the command line `make slides` runs)
into a temporary folder: a small executed notebook made for the test (math, a fragment,
speaker notes, a skipped cell, an ipympl figure inside a widget box) and the first real lesson
(not executed, to stay quick; nbval runs the lessons). The HTML is parsed; every
script/link/img/... reference must be a relative path to a file that exists, with no CDN
anywhere, also not inside the local CSS (@import) or the require.js module list.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import nbformat
import pytest
from course_cli import COURSE_CLI

from splinelab_course import notebooks

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.skipif(
    shutil.which("npm") is None and not (ROOT / "node_modules" / "reveal.js").exists(),
    reason="npm is not installed: the offline decks need reveal.js/MathJax from the npm registry")

PLAY = """\
# %% [markdown] slideshow={"slide_type": "slide"}
# # Deck under test
# Inline $Q(t) = T\\,M\\,G$ and display math $$\\int_0^1 t^2\\,dt = \\tfrac13$$

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import matplotlib.pyplot as plt
import ipywidgets as widgets
SKIPPED_MARKER = "skipped-cell-marker"

# %% [markdown] slideshow={"slide_type": "fragment"}
# fragment-marker-one appears on a click

# %% [markdown] slideshow={"slide_type": "notes"}
# notes-marker for the speaker only

# %% slideshow={"slide_type": "subslide"}
fig, ax = plt.subplots(figsize=(3, 2))
fig.canvas.toolbar_visible = False
ax.plot([0, 1, 2], [0, 1, 0], "o-")
widgets.VBox([fig.canvas, widgets.HTML("readout")])

# %% slideshow={"slide_type": "fragment"}
print("fragment-marker-" + "two")

# %% slideshow={"slide_type": "subslide"} tags=["hide-input"]
hidden_code_marker = "output-of-a-" + "hide-input-cell"
print(hidden_code_marker)
"""

URL_ATTRS = {"src", "href", "data", "poster", "srcset"}
REMOTE = re.compile(r"^(?:[a-z][a-z0-9+.-]*:)?//", re.I)  # http://, https://, //host, ...


class Deck(HTMLParser):
    """Collects references, classes and the text inside fragments, notes and scripts."""

    VOID = {"meta", "link", "img", "br", "hr", "input", "source", "area", "base", "col",
            "embed", "param", "track", "wbr"}

    def __init__(self, text: str):
        super().__init__(convert_charrefs=True)
        self.refs: list[tuple[str, str, str]] = []   # (tag, attribute, value)
        self.fragments: list[str] = []
        self.notes: list[str] = []
        self.scripts: list[str] = []
        self.styles: list[str] = []
        self.outside: list[str] = []                 # text outside fragments and notes
        self._stack: list[tuple[str, str | None]] = []
        self._open: dict[str, list[list[str]]] = {"fragment": [], "notes": []}
        self.feed(text)
        self.close()

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        for name, value in attrs.items():
            if name in URL_ATTRS and value is not None:
                self.refs.append((tag, name, value))
        classes = (attrs.get("class") or "").split()
        kind = ("fragment" if tag == "div" and "fragment" in classes else
                "notes" if tag == "aside" and "notes" in classes else
                "script" if tag == "script" else "style" if tag == "style" else None)
        if tag in self.VOID:
            return
        self._stack.append((tag, kind))
        if kind in self._open:
            self._open[kind].append([])
        elif kind in ("script", "style"):
            (self.scripts if kind == "script" else self.styles).append("")

    def handle_endtag(self, tag):
        while self._stack:
            open_tag, kind = self._stack.pop()
            if kind in self._open:
                target = self.fragments if kind == "fragment" else self.notes
                target.append(" ".join(self._open[kind].pop()))
            if open_tag == tag:
                break

    def handle_data(self, data):
        kinds = [k for _, k in self._stack]
        if "script" in kinds:
            self.scripts[-1] += data
        elif "style" in kinds:
            self.styles[-1] += data
        for frames in self._open.values():
            for frame in frames:
                frame.append(data)
        if not any(self._open.values()) and "script" not in kinds and "style" not in kinds:
            self.outside.append(data)


def build(out: Path, *notebooks: Path, execute: bool = True) -> subprocess.CompletedProcess:
    cmd = [*COURSE_CLI, "slides", "--out", str(out), *map(str, notebooks)]
    if not execute:
        cmd.append("--no-execute")
    return subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=ROOT)


def first_lesson() -> Path | None:
    found = sorted(p for p in (ROOT / "lessons").glob("[0-9][0-9]_*.ipynb"))
    return found[0] if found else None


@pytest.fixture(scope="module")
def decks(tmp_path_factory):
    work = tmp_path_factory.mktemp("slides")
    play = work / "99_deck_under_test.ipynb"
    nbformat.write(notebooks.reads(PLAY), play)
    out = work / "out"
    proc = build(out, play)
    assert proc.returncode == 0, f"build_slides failed:\n{proc.stdout}\n{proc.stderr}"
    built = {"play": (play, out / "99_deck_under_test.slides.html")}
    lesson = first_lesson()
    if lesson is not None:
        proc = build(out, lesson, execute=False)
        assert proc.returncode == 0, f"build_slides failed:\n{proc.stdout}\n{proc.stderr}"
        built["lesson"] = (lesson, out / f"{lesson.stem}.slides.html")
    return out, built


def local_path(deck: Path, ref: str) -> Path:
    return (deck.parent / unquote(urlsplit(ref).path)).resolve()


def deck_params():
    return ["play", pytest.param("lesson", marks=pytest.mark.skipif(
        first_lesson() is None, reason="no lessons/NN_*.ipynb committed yet"))]


@pytest.mark.parametrize("which", deck_params())
def test_references_are_local_files_that_exist(decks, which):
    _, built = decks
    deck = built[which][1]
    parsed = Deck(deck.read_text(encoding="utf-8"))
    assert parsed.refs, "the deck references no assets at all?"
    kinds = {tag for tag, _, _ in parsed.refs}
    assert {"script", "link"} <= kinds
    remote = [r for r in parsed.refs if REMOTE.match(r[2])]
    assert not remote, f"{deck.name} loads from the network: {remote}"
    missing = []
    for tag, attr, ref in parsed.refs:
        if ref.startswith(("data:", "#")) or (tag == "a" and attr == "href"):
            continue  # inline data and in-page links need no file
        if not local_path(deck, ref).is_file():
            missing.append(ref)
    assert not missing, f"{deck.name} references files that do not exist: {missing}"
    # the four libraries come from vendor/, the npm copies
    srcs = " ".join(ref for _, _, ref in parsed.refs)
    for lib in ("vendor/reveal.js/", "vendor/requirejs/require.js", "vendor/mathjax/MathJax.js",
                "vendor/jquery/"):
        assert lib in srcs, f"{deck.name} does not load {lib}"


@pytest.mark.parametrize("which", deck_params())
def test_no_network_in_scripts_and_styles(decks, which):
    _, built = decks
    deck = built[which][1]
    parsed = Deck(deck.read_text(encoding="utf-8"))
    for body in parsed.scripts:
        assert not re.search(r"""(?:import|require|src|url)[^\n;]*['"](?:https?:)?//""", body), \
            f"inline script fetches from the network:\n{body[:400]}"
        # the require.js module list (reveal.js and its notes plugin) must exist on disk
        for module in re.findall(r"""["']([\w./-]+\.js)["']""", body):
            assert local_path(deck, module).is_file(), f"require()d {module} is missing"
    for body in parsed.styles:
        assert not re.search(r"@import\s+url\(\s*['\"]?(?:https?:)?//", body)
    for _, _, ref in parsed.refs:
        if ref.endswith(".css") or ".css?" in ref:
            css = local_path(deck, ref).read_text(encoding="utf-8", errors="replace")
            assert not re.search(r"@import\s+url\(\s*['\"]?(?:https?:)?//", css), \
                f"{ref} imports remote CSS (e.g. Google Fonts)"


def test_fragments_notes_and_skip_survive(decks):
    _, built = decks
    parsed = Deck(built["play"][1].read_text(encoding="utf-8"))
    assert len(parsed.fragments) == 2, parsed.fragments
    assert "fragment-marker-one" in parsed.fragments[0]
    assert "fragment-marker-two" in parsed.fragments[1]   # the executed output, in the fragment
    assert len(parsed.notes) == 1 and "notes-marker" in parsed.notes[0]
    outside = " ".join(parsed.outside)
    assert "notes-marker" not in outside and "fragment-marker" not in outside
    text = built["play"][1].read_text(encoding="utf-8")
    assert "skipped-cell-marker" not in text, "a skip cell reached the deck"


def test_executed_figure_is_a_static_picture(decks):
    """ipympl figures become PNGs; no live-widget output or widget state needing a CDN."""
    _, built = decks
    text = built["play"][1].read_text(encoding="utf-8")
    assert 'src="data:image/png;base64,' in text
    assert "application/vnd.jupyter.widget-view+json" not in text
    assert "application/vnd.jupyter.widget-state+json" not in text
    assert "VBox(children" not in text   # the widget's text/plain stand-in is dropped too
    assert "$Q(t) = T\\,M\\,G$" in text  # math is left for the local MathJax to typeset


@pytest.mark.skipif(first_lesson() is None, reason="no lessons/NN_*.ipynb committed yet")
def test_lesson_deck_keeps_every_fragment_and_note(decks):
    _, built = decks
    lesson, deck = built["lesson"]
    cells = nbformat.read(lesson, as_version=4).cells
    types = [c.metadata.get("slideshow", {}).get("slide_type", "-") for c in cells]
    first_visible = next(i for i, t in enumerate(types) if t not in ("notes", "skip"))
    n_fragments = sum(t == "fragment" for i, t in enumerate(types) if i != first_visible)
    parsed = Deck(deck.read_text(encoding="utf-8"))
    assert len(parsed.fragments) == n_fragments
    assert len(parsed.notes) == types.count("notes")


def test_failing_lesson_fails_the_build_and_leaves_no_deck(tmp_path):
    bad = tmp_path / "98_broken.ipynb"
    nbformat.write(notebooks.reads('# %% slideshow={"slide_type": "slide"}\nx = 1\n\n'
                                   '# %% slideshow={"slide_type": "-"}\n'
                                   "raise ValueError('boom-marker')\n"),
                   bad)
    out = tmp_path / "out"
    out.mkdir()
    stale = out / "98_broken.slides.html"
    stale.write_text("stale deck from an earlier build")
    proc = build(out, bad)
    assert proc.returncode == 1
    assert "98_broken" in proc.stderr and "boom-marker" in proc.stderr
    assert not stale.exists(), "a failed lesson left a (stale) deck behind"


def test_build_is_quiet_and_a_lesson_writing_stderr_fails_by_name(tmp_path):
    """No "IPKernelApp ... TCP without encryption" noise; a warning in a lesson fails its deck
    (a deck would show it as a red box), and the index lists the lesson as failed."""
    good = tmp_path / "95_quiet.ipynb"
    nbformat.write(notebooks.reads('# %% slideshow={"slide_type": "slide"}\nprint("hi")\n'), good)
    noisy = tmp_path / "94_noisy.ipynb"
    nbformat.write(notebooks.reads('# %% slideshow={"slide_type": "slide"}\nimport warnings\n'
                                   'warnings.warn("noise-marker", DeprecationWarning)\n'), noisy)
    out = tmp_path / "out"
    proc = build(out, good, noisy)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "IPKernelApp" not in proc.stdout + proc.stderr  # no TCP or "parent exited" noise
    assert "94_noisy" in proc.stderr and "noise-marker" in proc.stderr
    assert (out / "95_quiet.slides.html").exists()
    assert not (out / "94_noisy.slides.html").exists()
    index = (out / "index.html").read_text()
    assert 'href="95_quiet.slides.html"' in index
    assert "94_noisy: <strong>failed to build</strong>" in index


def test_a_check_cell_shown_in_the_deck_fails_the_build(tmp_path):
    nb = notebooks.reads('# %% slideshow={"slide_type": "slide"}\nx = 1\n\n'
                         '# %% slideshow={"slide_type": "skip"} tags=["check"]\nassert x\n')
    nb.cells[1].metadata.slideshow.slide_type = "fragment"  # a hand-edited notebook
    path = tmp_path / "93_shown_check.ipynb"
    nbformat.write(nb, path)
    proc = build(tmp_path / "out", path, execute=False)
    assert proc.returncode == 1
    assert "93_shown_check" in proc.stderr and "check cells [1]" in proc.stderr


def test_decks_hide_prompts(decks):
    _, built = decks
    text = built["play"][1].read_text(encoding="utf-8")
    assert ".jp-InputPrompt, .jp-OutputPrompt { display: none; }" in text
    assert ".reveal .jp-OutputArea-child { overflow: visible !important; }" in text
    assert ".reveal .MathJax_Preview { display: none !important; }" in text


def test_hide_input_cell_shows_only_its_output(decks):
    _, built = decks
    text = built["play"][1].read_text(encoding="utf-8")
    assert "output-of-a-hide-input-cell" in text
    assert "hidden_code_marker" not in text, "the code of a hide-input cell reached the deck"
