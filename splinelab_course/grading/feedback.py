"""Feedback pages: feedback/<student>/<assignment>.html from what autograde recorded.

Each page shows the score of every task, the notebook as the student handed it in (their
solutions, the visible tests exactly as released, their outputs) and, under each test cell,
its result: the points, and for a failed check the judge's message in the student's terms (the
check's own message and the student's answer to the question it asked), or the tampering
that was detected. The hidden tests' code never appears: the page is built from the released
notebook, not the source, and the messages are built from values.

A page runs no script and loads nothing: it shows the same in a browser with JavaScript off,
opened from disk, and in JupyterLab's untrusted HTML viewer (no "Trust HTML"). Its math is
MathML written when the page is (:mod:`.mathml`); every output of the student's process is
rebuilt as script-free HTML (:mod:`.safe_html`), and so are the student's name and the
judge's messages (escaped). A page in which :func:`.safe_html.script_problems` finds anything
is not written.
"""

from __future__ import annotations

import html
import json
from pathlib import Path

import nbformat

from .. import accessibility
from ..layout import Course
from .cells import nbg
from .mathml import markdown_to_html
from .outputs import output_html
from .safe_html import script_problems

# nbconvert's JupyterLab page without its scripts (require.js, MathJax, mermaid, widgets);
# a cell marked feedback_html is HTML built here and goes in as it is, styled as markdown
TEMPLATE = """{%- extends 'index.html.j2' -%}
{% block markdowncell scoped %}
{%- if cell.metadata.get('feedback_html') -%}
<div class="jp-Cell jp-MarkdownCell jp-Notebook-cell"><div class="jp-Cell-inputWrapper">
<div class="jp-InputArea jp-Cell-inputArea">
<div class="jp-RenderedHTMLCommon jp-RenderedMarkdown jp-MarkdownOutput">
{{ cell.source }}
</div></div></div></div>
{%- else -%}{{ super() }}{%- endif -%}
{% endblock markdowncell %}
{%- block html_head_js -%}{%- endblock html_head_js -%}
{% block jupyter_widgets %}{% endblock jupyter_widgets %}
{%- block html_head_js_mathjax -%}{%- endblock html_head_js_mathjax -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
"""


def html_cell(source: str) -> nbformat.NotebookNode:
    """A cell the page template copies in as it is (HTML built here)."""
    return nbformat.v4.new_markdown_cell(source, metadata={"feedback_html": True})


def result_cell(gid: str, row: dict, points: float) -> nbformat.NotebookNode:
    got = row["cells"].get(gid, 0)
    flags = row["flags"].get(gid, [])
    ok = got == points and not flags
    state = "passed" if ok else "failed"
    parts = [f'<div class="feedback {state}" data-cell="{html.escape(gid)}">',
             f"<b>{'✓' if ok else '✗'} {got:g} / {points:g} points</b>"]
    if flags:
        parts.append("<p>Not counted: " + "; ".join(html.escape(f) for f in flags) + ".</p>")
    msg = row.get("messages", {}).get(gid)
    if msg and not ok:
        parts.append(f"<p>{html.escape(msg)}</p>")
    parts.append("</div>")
    return html_cell("\n".join(parts))


def student_outputs(outputs) -> list:
    """The student's outputs as one display of script-free HTML (or none)."""
    shown = "\n".join(output_html(o) for o in outputs if isinstance(o, dict))
    return [nbformat.v4.new_output("display_data", data={"text/html": shown})] if shown else []


def feedback_notebook(course: Path, student: str, assignment: str, row: dict):
    released = nbformat.read(course / "release" / assignment / f"{assignment}.ipynb",
                             as_version=4)
    graded = course / "autograded" / student / assignment / f"{assignment}.ipynb"
    handed = nbformat.read(graded, as_version=4) if graded.exists() else released
    mine = {nbg(c).get("grade_id"): c for c in handed.cells}
    points = {nbg(c)["grade_id"]: float(nbg(c)["points"]) for c in released.cells
              if nbg(c).get("grade")}
    nb = nbformat.v4.new_notebook(metadata=released.metadata)
    total = f"{row['score']:g} / {row['max_score']:g}"
    rows = "".join(
        f"<tr><td>{html.escape(g)}</td><td>{row['cells'].get(g, 0):g} / {p:g}</td>"
        f"<td>{'✓' if row['cells'].get(g, 0) == p else '✗'}</td></tr>" for g, p in points.items())
    nb.cells.append(html_cell(
        f'<h1>Feedback: {html.escape(assignment)}</h1>\n<p class="student">{html.escape(student)}'
        f' &middot; score <b id="total">{total}</b></p>\n'
        f'<table class="tasks"><tr><th>check</th><th>points</th><th>result</th></tr>{rows}'
        '</table>'))
    for c in released.cells:
        gid = nbg(c).get("grade_id")
        cell = nbformat.from_dict(json.loads(json.dumps(c)))
        if cell.cell_type == "code":
            have = mine.get(gid)
            if nbg(c).get("solution") and have is not None and isinstance(have.source, str):
                cell.source = shown_source(have.source)
            cell.outputs = student_outputs(have.get("outputs", []) if have is not None else [])
        nb.cells.append(cell)
        if gid in points:
            nb.cells.append(result_cell(gid, row, points[gid]))
    return nb


MAX_SOURCE_SHOWN = 64 * 1024  # characters of one solution cell on the page


def shown_source(source: str) -> str:
    """A solution cell's source as its page shows it: at most ``MAX_SOURCE_SHOWN``
    characters (the graded notebook keeps all of it; a page of megabytes would take the
    highlighter minutes and gigabytes)."""
    if len(source) <= MAX_SOURCE_SHOWN:
        return source
    return (source[:MAX_SOURCE_SHOWN] + f"\n# ... cut here: this cell holds {len(source):,} "
            "characters, the graded notebook all of them")


def exporter():
    from jinja2 import DictLoader
    from nbconvert import HTMLExporter

    exp = HTMLExporter(template_name="lab", template_file="feedback.html.j2",
                       extra_loaders=[DictLoader({"feedback.html.j2": TEMPLATE})],
                       filters={"markdown2html": markdown_to_html})
    exp.exclude_input_prompt = True
    exp.exclude_output_prompt = True
    return exp


def page_html(exp, course: Path, student: str, assignment: str, row: dict) -> str:
    """One feedback page; ValueError if anything on it could run a script."""
    body, _ = exp.from_notebook_node(feedback_notebook(course, student, assignment, row))
    # WCAG 2.1 AA: code colours, reduced motion (MathML is spoken by screen readers as it is)
    body = body.replace("</head>", accessibility.style_tag() + "</head>", 1)
    problems = script_problems(body)
    if problems:
        raise ValueError(f"feedback page for {student}/{assignment} is not script-free: "
                         f"{problems[:5]}")
    return body


def write_all(course: Path) -> tuple[list[Path], list[str]]:
    """One page per graded (student, assignment) under course/feedback/; returns the pages
    written and why any page was not (one bad page never stops the others)."""
    Course(course).protect()  # (pages quote a student's work: in a closed feedback/)
    out = course / "feedback"
    exp, pages, refused = exporter(), [], []
    for path in sorted((course / "autograded").glob("*/*/grading.json")):
        student, assignment = path.parent.parent.name, path.parent.name
        page = out / student / f"{assignment}.html"
        try:
            body = page_html(exp, course, student, assignment, json.loads(path.read_text()))
            page.parent.mkdir(parents=True, exist_ok=True)
            # text the student's process made may hold lone surrogates: written as escapes
            page.write_text(body, errors="backslashreplace")
        except Exception as exc:  # noqa: BLE001 (that page is not written, the others are)
            page.unlink(missing_ok=True)
            refused.append(f"{student}/{assignment}: {exc}"[:500])
            continue
        pages.append(page)
    return pages, refused
