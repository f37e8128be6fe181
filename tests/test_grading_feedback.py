"""Feedback pages run no script, load nothing and show their math as MathML.

A small course is laid out by hand (a released notebook with math, a solution cell and a test
cell; an autograded notebook whose solution cell holds every hostile output of
tests/grading_hostile.py, as nbgrader's own autograde could write it) and its page is built by
:mod:`splinelab_course.grading.feedback`. The page is read with BeautifulSoup, not with the
grader's own check. tests/ui/test_feedback_ui.py opens real pages in chromium; the real
grading path is in tests/test_grading_cheats.py (html_in_outputs).
"""

from __future__ import annotations

import json
import re
import time

import nbformat
import pytest
from bs4 import BeautifulSoup
from grading_hostile import PAYLOADS, PWNED, page_problems, rich_outputs

pytest.importorskip("nh3")
pytest.importorskip("latex2mathml")
from splinelab_course.grading import feedback  # noqa: E402
from splinelab_course.grading.mathml import markdown_to_html, to_mathml  # noqa: E402
from splinelab_course.grading.outputs import output_html  # noqa: E402
from splinelab_course.grading.safe_html import script_problems  # noqa: E402

A = "toy"
ROW = {"score": 1, "max_score": 2, "cells": {"test_f": 1}, "flags": {"test_f": [PAYLOADS[1]]},
       "messages": {"test_f": f"your f() returned '{PAYLOADS[0]}'"}}


def nbgrader(cell, **meta):
    cell.metadata["nbgrader"] = {"schema_version": 3, "locked": False, "solution": False,
                                 "grade": False, **meta}
    return cell


def lay_out(course, student="anna", outputs=(), markdown="Let $f(t) = t^2$ and "
            r"$$\frac{P_i^{r-1}}{2}$$ with `$x$` in code."):
    released = nbformat.v4.new_notebook()
    released.cells = [
        nbformat.v4.new_markdown_cell(markdown),
        nbgrader(nbformat.v4.new_code_cell("def f(t):\n    raise NotImplementedError()"),
                 grade_id="f", solution=True),
        nbgrader(nbformat.v4.new_code_cell("assert f(2) == 4"), grade_id="test_f", grade=True,
                 points=2, locked=True),
    ]
    (course / "release" / A).mkdir(parents=True)
    nbformat.write(released, course / "release" / A / f"{A}.ipynb")
    handed = nbformat.from_dict(json.loads(nbformat.writes(released)))
    handed.cells[1].source = f"def f(t):\n    '''{PAYLOADS[0]}'''\n    return t * t"
    handed.cells[1].outputs = [nbformat.from_dict(o) for o in outputs]
    folder = course / "autograded" / student / A
    folder.mkdir(parents=True)
    (folder / f"{A}.ipynb").write_text(json.dumps(handed))  # (as written, not re-validated)
    (folder / "grading.json").write_text(json.dumps(ROW))
    return folder


def build(course, student="anna"):
    return feedback.page_html(feedback.exporter(), course, student, A, ROW)


def test_no_hostile_output_survives_in_any_mimetype(tmp_path):
    page = build(tmp_path) if lay_out(tmp_path, outputs=rich_outputs()) else None
    assert page_problems(page) == []
    assert script_problems(page) == []
    soup = BeautifulSoup(page, "html.parser")
    text = soup.body.get_text()
    # the student still sees what their code printed, as text
    assert PWNED in text and "<script>" in text
    assert "a PNG that is not one" in text and "a huge formula" in text
    # the real PNG is shown, re-encoded, without the metadata's width; the SVG as an image
    srcs = [i["src"].split(",")[0] for i in soup.body.find_all("img")]
    assert srcs.count("data:image/png;base64") == 1 and "data:image/svg+xml;base64" in srcs
    assert not [i for i in soup.body.find_all("img") if i.get("width")]
    # the student's LaTeX became MathML without its \href and its markup
    assert soup.body.find_all("math")
    assert "<script" not in page.split("</head>", 1)[1]


def test_a_student_name_with_html_is_text(tmp_path):
    name = f"<img src=x onerror={PWNED}>"
    lay_out(tmp_path, student=name)
    page = build(tmp_path, student=name)
    assert page_problems(page) == []
    assert name in BeautifulSoup(page, "html.parser").select_one(".student").get_text()


def test_the_pages_math_is_mathml_and_code_keeps_its_dollars(tmp_path):
    lay_out(tmp_path)
    soup = BeautifulSoup(build(tmp_path), "html.parser")
    maths = soup.body.find_all("math")
    assert [m.get("display") for m in maths[:2]] == ["inline", "block"]
    assert maths[1].find("mfrac") and maths[1].find("msubsup")
    assert "$x$" in [c.get_text() for c in soup.body.find_all("code")]
    assert "$" not in soup.body.select_one(".jp-MarkdownOutput").get_text().replace("$x$", "")


def test_latex2mathml_output_is_cleaned():
    """latex2mathml copies \\text{...} as markup and \\href as an attribute."""
    out = to_mathml(rf"\text{{<b onclick='{PWNED}'>x</b>}} + \href{{javascript:{PWNED}}}{{y}}")
    assert out.startswith("<math") and "<b" not in out and "href" not in out
    assert "onclick" not in out and "javascript" not in out


@pytest.mark.parametrize("tex", ["x" * 2001, "{" * 999 + "x" + "}" * 999, r"\frac{" * 600,
                                 "x^" * 900 + "x", r"\left(" * 900])
def test_huge_deep_or_broken_latex_is_refused_quickly(tex):
    start = time.perf_counter()
    got = to_mathml(tex)
    assert time.perf_counter() - start < 1.0
    assert got is None or got.startswith("<math")


def test_a_failed_formula_shows_its_source():
    assert "<code>$\\frac{$</code>" in markdown_to_html(r"a $\frac{$ b")


@pytest.mark.parametrize("payload", [p for p in PAYLOADS
                                     if not re.match(r"<(style|div style|b id)", p)])
def test_the_page_check_finds_every_script_payload(payload):
    """The last line of defence (a page with any of these is not written)."""
    assert script_problems(f"<p>{payload}</p>")


def test_text_outputs_are_escaped_not_cleaned():
    out = output_html({"output_type": "stream", "name": "stdout", "text": PAYLOADS[0]})
    assert out == f'<pre class="student-output">&lt;script&gt;{PWNED}&lt;/script&gt;</pre>'


def test_a_page_with_a_script_is_not_written(tmp_path):
    """Even the instructor's own markdown cannot put a script on a page."""
    lay_out(tmp_path, markdown=f"Hello <script>{PWNED}</script>")
    pages, refused = feedback.write_all(tmp_path)
    assert pages == [] and len(refused) == 1 and "<script>" in refused[0]
    assert not (tmp_path / "feedback" / "anna" / f"{A}.html").exists()
