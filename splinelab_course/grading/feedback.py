"""Feedback pages: feedback/<student>/<assignment>.html from what autograde recorded.

Each page shows the score of every task, the notebook as the student handed it in (their
solutions, the visible tests exactly as released, their outputs) and, under each test cell,
its result: the points, and for a failed check the judge's message in the student's terms (the
check's own message and the student's answer to the question it asked), or the tampering
that was detected. The hidden tests' code never appears: the page is built from the released
notebook, not the source, and the messages are built from values.

Math renders offline: MathJax 2 from the npm package the slide decks use (package.json) is
copied to feedback/vendor/, and nbconvert's HTML exporter points at it, as does require.js.
"""

from __future__ import annotations

import html
import json
from pathlib import Path

import nbformat

from .. import accessibility
from ..assets import vendor
from .cells import nbg

MATHJAX_URL = "../vendor/mathjax/MathJax.js?config=TeX-AMS_CHTML-full,Safe"
REQUIRE_URL = "../vendor/requirejs/require.js"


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
    cell = nbformat.v4.new_markdown_cell("\n".join(parts))
    return cell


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
    nb.cells.append(nbformat.v4.new_markdown_cell(
        f'<h1>Feedback: {html.escape(assignment)}</h1>\n<p class="student">{html.escape(student)}'
        f' &middot; score <b id="total">{total}</b></p>\n'
        f'<table class="tasks"><tr><th>check</th><th>points</th><th>result</th></tr>{rows}'
        '</table>'))
    for c in released.cells:
        gid = nbg(c).get("grade_id")
        cell = nbformat.from_dict(json.loads(json.dumps(c)))
        if cell.cell_type == "code":
            have = mine.get(gid)
            if nbg(c).get("solution") and have is not None:
                cell.source = have.source
            cell.outputs = list(have.outputs) if have is not None and "outputs" in have else []
        nb.cells.append(cell)
        if gid in points:
            nb.cells.append(result_cell(gid, row, points[gid]))
    return nb


def exporter():
    from nbconvert import HTMLExporter
    exp = HTMLExporter(template_name="lab")
    exp.mathjax_url = MATHJAX_URL
    exp.require_js_url = REQUIRE_URL
    exp.exclude_input_prompt = True
    exp.exclude_output_prompt = True
    return exp


def write_all(course: Path) -> list[Path]:
    """One page per graded (student, assignment) under course/feedback/."""
    out = course / "feedback"
    vendor(out, ["mathjax", "requirejs"])
    exp, pages = exporter(), []
    for path in sorted((course / "autograded").glob("*/*/grading.json")):
        student, assignment = path.parent.parent.name, path.parent.name
        row = json.loads(path.read_text())
        body, _ = exp.from_notebook_node(feedback_notebook(course, student, assignment, row))
        page = out / student / f"{assignment}.html"
        page.parent.mkdir(parents=True, exist_ok=True)
        # WCAG 2.1 AA: code colours, reduced motion, MathML a screen reader speaks
        page.write_text(body.replace("</head>", accessibility.style_tag()
                                     + accessibility.MATHJAX_CONFIG + "</head>", 1))
        pages.append(page)
    return pages
