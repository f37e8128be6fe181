"""Build offline reveal.js decks from the lessons: ``python -m splinelab_course slides``.

Every ``lessons/NN_topic.ipynb`` becomes ``build/slides/NN_topic.slides.html``. The decks load
reveal.js 4, require.js 2, MathJax 2 and jQuery 2 from ``build/slides/vendor/`` (copied from
the npm packages pinned in ``package.json``), never from a CDN, so ``build/slides/`` works from
disk (``file://``) and can be zipped and carried to a lecture room. This is nbconvert's
SlidesExporter with the options::

    --SlidesExporter.reveal_url_prefix=vendor/reveal.js
    --HTMLExporter.require_js_url=vendor/requirejs/require.js
    --HTMLExporter.mathjax_url=vendor/mathjax/MathJax.js?config=TeX-AMS_CHTML-full,Safe
    --SlidesExporter.jquery_url=vendor/jquery/dist/jquery.min.js

Each lesson is executed first (so the deck shows its figures and printed results), with a
per-cell timeout. Figures are pictures with alt text (``splinelab.figures``); an explorer's
figure is live in a widget that cannot run in a static page, so during execution every figure a
cell creates and nobody displayed is shown as its picture, and widget outputs (which would
need the widget manager from a CDN) are dropped in favour of that picture. A lesson that
raises or times out fails the build loudly (exit status 1) and leaves no deck behind; one that
runs longer than the 20 s lesson budget is reported. ``--no-execute`` exports the sources only.
A code cell tagged ``hide-input`` shows only its output in the deck (figures, tables whose
code the presenter does not show); ``check`` cells are never in a deck.

Usage: ``python -m splinelab_course slides [--no-execute] [--out DIR] [--timeout S] [LESSON ...]``

One lesson's deck, for a quick try, then measure whether its slides fit 1280x720::

    python -m splinelab_course slides 03_hermite.ipynb     # or lessons/03_hermite.ipynb
    python -m splinelab_course deck-fit build/slides/03_hermite.slides.html
"""

from __future__ import annotations

import argparse
import copy
import html
import os
import re
import shutil
import sys
import time
from pathlib import Path

from .. import accessibility, notebooks  # (cell roles shared with the lesson sources)
from ..assets import AssetError, vendor
from ..layout import BUILD, LESSONS

DEFAULT_OUT = BUILD / "slides"
LESSON_NAME = re.compile(r"^\d\d_\w+\.ipynb$")
BUDGET_S = 20.0  # lessons must run top to bottom in under 20 s (docs/architecture.md)

URLS = {
    "reveal_url_prefix": "vendor/reveal.js",
    "require_js_url": "vendor/requirejs/require.js",
    "mathjax_url": "vendor/mathjax/MathJax.js?config=TeX-AMS_CHTML-full,Safe",
    "jquery_url": "vendor/jquery/dist/jquery.min.js",
}

# Deck template: nbconvert's reveal template minus the mermaid.js import (a CDN ES module),
# without the "In [3]:" prompts (a deck has no use for them, and code gets the frame's width),
# and text outputs without their own scroll bars (a pretty-printed matrix's bracket glyphs
# overhang the line box by a few pixels; a line too long is still measured against the frame).
TEMPLATE = """{%- extends 'index.html.j2' -%}
{% block html_head_js_mermaidjs %}{% endblock html_head_js_mermaidjs %}
{% block html_head_js_mathjax %}
{{ super() }}
<script type="text/x-mathjax-config">
/* (run by MathJax after nbconvert's configuration above) no automatic line breaks: MathJax
   typesets the slides that are not shown at width 0 and broke every formula on them at each
   operator (a list of three equations grew to 1100 px) */
MathJax.Hub.Config({CommonHTML: {linebreaks: {automatic: false}}});
</script>
{% endblock html_head_js_mathjax %}
{% block footer_js %}
{{ super() }}
<script>
/* the right arrow (and space) walk every slide in order, vertical sub-slides included */
require(["{{ resources.reveal.url_prefix }}/dist/reveal.js"], function (Reveal) {
  var linear = function () { Reveal.configure({ navigationMode: "linear" }); };
  if (Reveal.isReady()) linear(); else Reveal.on("ready", linear);
});
</script>
{% endblock footer_js %}
{% block html_head_css %}
<style type="text/css">
.jp-InputPrompt, .jp-OutputPrompt { display: none; }
/* nothing scrolls inside a slide: a box that overflows shows it (deck_fit measures it) */
.reveal .jp-RenderedHTMLCommon, .reveal .jp-OutputArea-output,
.reveal .jp-OutputArea-output pre, .reveal .jp-InputArea, .reveal .jp-InputArea-editor,
.reveal .jp-Cell-inputArea, .reveal .jp-OutputArea,
.reveal .jp-OutputArea-child { overflow: visible !important; }
/* MathJax 2's fast preview is left behind beside the typeset math when the page typesets
   twice (at start-up and in the template's init_mathjax): every formula showed twice */
.reveal .MathJax_Preview { display: none !important; }
/* answers the presenter unfolds under "check yourself" */
.reveal details { font-size: 75%; }
/* an explorer's static picture (its state when the deck was built) and its readout: the
   picture at most 420 px tall, the readout in small type beneath */
.reveal figure.splinelab-static img { max-height: 420px; width: auto; }
.reveal figure.splinelab-static figcaption { font-size: 50% !important; line-height: 1.2; }
</style>
{% endblock html_head_css %}
"""
# WCAG 2.1 AA (splinelab_course/accessibility.py): assistive MathML, code colours with 4.5:1,
# the slide number's contrast, no motion under prefers-reduced-motion, a print view that hides
# no slide from a screen reader
_END_MATHJAX = "{% endblock html_head_js_mathjax %}"
_END_FOOTER = "{% endblock footer_js %}"
_DECK_JS = ('<script>\nrequire(["{{ resources.reveal.url_prefix }}/dist/reveal.js"], '
            + accessibility.DECK_JS + ");\n</script>\n")
TEMPLATE = (TEMPLATE.replace(_END_MATHJAX, accessibility.MATHJAX_CONFIG + _END_MATHJAX, 1)
            .replace("</style>", accessibility.CSS + "</style>", 1)
            .replace(_END_FOOTER, _DECK_JS + _END_FOOTER, 1))

# Run before the lesson (and removed afterwards): after each cell (post_run_cell, so after
# the backend's own display), show every figure the cell created and nobody displayed (an
# explorer's) as its picture with its alt text (splinelab.figures.show, once per figure).
CAPTURE = """\
def _slides_capture_figures():
    from IPython import get_ipython
    def capture(*_):
        import sys
        if "matplotlib.pyplot" not in sys.modules:
            return
        import matplotlib.pyplot as plt
        from splinelab.figures import show
        for num in plt.get_fignums():
            show(plt.figure(num))
    get_ipython().events.register("post_run_cell", capture)
_slides_capture_figures()
del _slides_capture_figures
"""
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


class BuildError(RuntimeError):
    pass


def execute(nb, path: Path, timeout: float):
    """Run a copy of nb in a fresh kernel (cwd = the lesson's folder); returns (nb, seconds).

    The kernel talks over local IPC sockets, not TCP (no "TCP without encryption" warning)."""
    import tempfile

    import nbformat
    from jupyter_client import KernelManager
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError, CellTimeoutError

    nb = copy.deepcopy(nb)
    nb.cells.insert(0, nbformat.v4.new_code_cell(CAPTURE))
    sockets = tempfile.mkdtemp(prefix="slides-kernel-")
    km = KernelManager(kernel_name="python3", transport="ipc",
                       connection_file=os.path.join(sockets, "kernel.json"))
    km.ip = os.path.join(sockets, "ipc")  # the IPC socket files' prefix
    client = NotebookClient(nb, km=km, timeout=timeout, allow_errors=False,
                            resources={"metadata": {"path": str(path.parent)}})
    start = time.perf_counter()
    try:
        client.execute()
    except CellTimeoutError as exc:
        raise BuildError(f"{path.name}: a cell ran longer than {timeout:g} s\n{exc}") from None
    except CellExecutionError as exc:
        raise BuildError(f"{path.name}: a cell raised while executing\n{exc}") from None
    finally:
        if km.has_kernel:  # the client does not own a kernel manager it was given
            km.shutdown_kernel(now=True)
        shutil.rmtree(sockets, ignore_errors=True)
    seconds = time.perf_counter() - start
    del nb.cells[0]
    noisy = []
    for i, cell in enumerate(nb.cells):  # number the lesson's cells from 1, as if the capture
        if cell.cell_type == "code" and cell.execution_count:  # cell never ran
            cell.execution_count -= 1
        for out in cell.get("outputs", []):
            if out.get("output_type") == "stream" and out.get("name") == "stderr":
                noisy.append(f"cell {i}: {out.get('text', '').strip()[:300]}")
    if noisy:
        raise BuildError(f"{path.name}: the lesson wrote warnings or other stderr output, "
                         "which would show in the deck:\n" + "\n".join(noisy))
    return nb, seconds


def check_roles(nb, path: Path) -> None:
    """Decks never show checks: every cell tagged check must be slide_type skip."""
    bad = [i for i, c in enumerate(nb.cells)
           if notebooks.CHECK_TAG in c.metadata.get("tags", [])
           and c.metadata.get("slideshow", {}).get("slide_type") != "skip"]
    if bad:
        raise BuildError(f"{path.name}: check cells {bad} are not slide_type skip "
                         "(rebuild the notebook from its source: "
                         "python -m splinelab_course lessons)")


def staticize(nb) -> None:
    """Drop live-widget outputs and widget state (they need a CDN widget manager); an
    output that carries a static stand-in besides its widget (an explorer's picture and
    readout) keeps the stand-in, and its cell shows the picture without the code that built
    it (as a ``hide-input`` cell: picture, readout and the slide's prose fit the frame)."""
    nb.metadata.pop("widgets", None)
    for cell in nb.cells:
        if cell.cell_type == "code":
            kept = []
            for o in cell.get("outputs", []):
                data = o.get("data", {})
                if WIDGET_VIEW in data and {"image/png", "text/html"} & set(data):
                    data.pop(WIDGET_VIEW)
                    tags = cell.metadata.setdefault("tags", [])
                    if notebooks.HIDE_INPUT_TAG not in tags:
                        tags.append(notebooks.HIDE_INPUT_TAG)
                if WIDGET_VIEW not in data:
                    kept.append(o)
            cell.outputs = kept


def exporter():
    from jinja2 import DictLoader
    from nbconvert import SlidesExporter
    from traitlets.config import Config

    c = Config()
    c.SlidesExporter.reveal_url_prefix = URLS["reveal_url_prefix"]
    c.SlidesExporter.jquery_url = URLS["jquery_url"]
    c.HTMLExporter.require_js_url = URLS["require_js_url"]
    c.HTMLExporter.mathjax_url = URLS["mathjax_url"]
    c.SlidesExporter.reveal_scroll = True      # long code slides scroll instead of overflowing
    c.SlidesExporter.reveal_number = "c/t"     # slide numbers, handy for questions
    c.SlidesExporter.reveal_transition = "none"
    c.SlidesExporter.reveal_theme = "white"    # bundled fonts ("simple" imports Google Fonts)
    c.SlidesExporter.template_file = "splinelab_offline.html.j2"
    c.TagRemovePreprocessor.enabled = True     # figure cells tagged hide-input: the figure only
    c.TagRemovePreprocessor.remove_input_tags = {notebooks.HIDE_INPUT_TAG}
    return SlidesExporter(config=c,
                          extra_loaders=[DictLoader({"splinelab_offline.html.j2": TEMPLATE})])


def build_one(path: Path, out: Path, run: bool, timeout: float) -> tuple[Path, float | None]:
    import nbformat

    nb = nbformat.read(path, as_version=4)
    check_roles(nb, path)
    seconds = None
    if run:
        nb, seconds = execute(nb, path, timeout)
    staticize(nb)
    body, _ = exporter().from_notebook_node(nb, resources={"metadata": {"name": path.stem}})
    target = out / f"{path.stem}.slides.html"
    target.write_text(body, encoding="utf-8")
    return target, seconds


KEYS_HELP = ("In a deck, the arrows, Space, Page Up/Down, Home and End move; reveal.js's one-key "
             "shortcuts need <kbd>Alt</kbd>: <kbd>Alt</kbd>+<kbd>S</kbd> the speaker notes, "
             "<kbd>Alt</kbd>+<kbd>F</kbd> full screen, <kbd>Alt</kbd>+<kbd>O</kbd> the overview "
             "(<code>?letterKeys=true</code> after a deck's address brings the bare keys back).")


def write_index(out: Path, decks: list[Path], failed: list[str] = ()) -> None:
    """index.html: a link to every deck; a lesson whose deck failed is listed as failed."""
    rows = {d.name[:-len(".slides.html")]:
            f'<li><a href="{html.escape(d.name)}">{html.escape(d.name[:-12])}</a></li>'
            for d in decks}
    for name in failed:
        stem = Path(name).stem
        rows[stem] = f"<li>{html.escape(stem)}: <strong>failed to build</strong></li>"
    items = "\n".join(rows[k] for k in sorted(rows))
    (out / "index.html").write_text(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
        "<title>splinelab slides</title></head>\n<body><h1>splinelab slides</h1>\n"
        f"<ul>\n{items}\n</ul>\n<p>{KEYS_HELP}</p>"
        "</body></html>\n", encoding="utf-8")


def lessons(names: list[str]) -> list[Path]:
    if names:
        paths = [Path(n) if Path(n).exists() else LESSONS / n for n in names]
        missing = [str(p) for p in paths if not p.exists()]
        if missing:
            raise BuildError(f"no such lesson: {', '.join(missing)}")
        return [p.resolve() for p in paths]
    found = sorted(p for p in LESSONS.glob("*.ipynb") if LESSON_NAME.match(p.name))
    if not found:
        raise BuildError(f"no lessons/NN_topic.ipynb found in {LESSONS}")
    return found


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("lessons", nargs="*", help="lesson notebooks (default: lessons/NN_*.ipynb)")
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output folder")
    ap.add_argument("--no-execute", dest="run", action="store_false",
                    help="export the notebooks without running them (no figures)")
    ap.add_argument("--timeout", type=float, default=60.0, help="per-cell timeout in seconds")
    args = ap.parse_args(argv)
    os.environ.setdefault("MPLBACKEND", "Agg")
    try:
        paths = lessons(args.lessons)
        out = args.out.resolve()
        out.mkdir(parents=True, exist_ok=True)
        vendor(out)
    except (BuildError, AssetError) as exc:
        print(f"slides: error: {exc}", file=sys.stderr)
        return 1
    failed, slow = [], []
    for path in paths:
        target = out / f"{path.stem}.slides.html"
        try:
            _, seconds = build_one(path, out, args.run, args.timeout)
        except BuildError as exc:
            target.unlink(missing_ok=True)  # never leave a stale or half-built deck
            print(f"slides: FAILED {exc}", file=sys.stderr, flush=True)
            failed.append(path.name)
            continue
        note = "" if seconds is None else f" (ran in {seconds:.1f} s)"
        if seconds is not None and seconds > BUDGET_S:
            slow.append(path.name)
            note += f"  WARNING: over the {BUDGET_S:g} s lesson budget"
        print(f"slides: {target.relative_to(out.parent)}{note}", flush=True)
    write_index(out, sorted(out.glob("*.slides.html")), failed)
    if slow:
        print(f"slides: slow lessons (> {BUDGET_S:g} s): {', '.join(slow)}",
              file=sys.stderr)
    if failed:
        print(f"slides: {len(failed)} lesson(s) failed, no deck written: "
              f"{', '.join(failed)}", file=sys.stderr)
        return 1
    print(f"slides: open {out / 'index.html'} (works offline, file://)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
