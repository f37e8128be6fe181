"""A feedback page, opened from disk in a real browser: offline, math rendered (with assistive
MathML), no hidden code, no serious or critical axe-core violation (WCAG 2.0/2.1 A and AA).

A temporary course gets a partly wrong de_casteljau submission, is autograded and gets its
feedback pages (`python -m splinelab_course feedback`, as `make feedback` runs it). Chromium
(Playwright, Debian's /usr/bin/chromium) opens the page from file:// with every non-file request
counted and blocked; MathJax must typeset the task's formulas from the local copy, the failed
check's message must be there, and no line of the hidden tests may appear in the page.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
pytest.importorskip("nbgrader")
pytest.importorskip("playwright.sync_api")
from axe_audit import audit, failing, report  # noqa: E402
from test_grading import FIXTURES, _copy_course, grading, load_fixture, make_submission, submit  # noqa: E402

from splinelab_course.layout import Course  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
CHROMIUM = "/usr/bin/chromium"
A = "de_casteljau"


@pytest.fixture(scope="module")
def page_path(tmp_path_factory):
    if not Path(CHROMIUM).exists():
        pytest.skip("needs /usr/bin/chromium")
    course = _copy_course(tmp_path_factory.mktemp("feedback"))
    grading.release(course, [A])
    released, source = Course(course).release(A), Course(course).source(A)
    repl, _ = load_fixture(FIXTURES / A / "right_not_reversed.py")
    submit(course, "alice", A, make_submission(released, source, repl))
    env = dict(os.environ, PYTHONPATH=str(ROOT),
               PATH=os.pathsep.join([str(Path(sys.executable).parent), os.environ["PATH"]]))
    for cmd in (["autograde", "--timeout", "8"], ["feedback"]):
        proc = subprocess.run([sys.executable, "-m", "splinelab_course", *cmd,
                               "--course", str(course)], env=env, capture_output=True, text=True)
        assert proc.returncode == 0, proc.stdout + proc.stderr
    return course, course / "feedback" / "alice" / f"{A}.html"


def hidden_lines(course: Path) -> list[str]:
    nb = nbformat.read(Course(course).source(A), as_version=4)
    out = []
    for c in nb.cells:
        if "### BEGIN HIDDEN TESTS" in c.source:
            visible, rest = c.source.split("### BEGIN HIDDEN TESTS")
            hidden = rest.split("### END HIDDEN TESTS")[0]
            out += [x.strip() for x in hidden.splitlines()
                    if len(x.strip()) > 12 and x.strip() not in visible]
    return out


def test_feedback_page_offline_with_math_and_no_hidden_code(page_path, browser):
    """Uses the session's chromium (tests/ui/conftest.py): a second sync Playwright in the
    same run would collide with the first one's event loop."""
    course, path = page_path
    requests = []
    page = browser.new_page(viewport={"width": 1280, "height": 900})

    def route(r):
        if not r.request.url.startswith("file://"):
            requests.append(r.request.url)
            r.abort()
        else:
            r.continue_()

    try:
        page.route("**/*", route)
        page.goto(path.as_uri())
        page.wait_for_function("window.MathJax && MathJax.Hub && MathJax.Hub.queue.running == 0"
                               " && MathJax.Hub.queue.pending == 0", timeout=30000)
        page.wait_for_timeout(500)
        n_math = page.locator(".MathJax_CHTML, mjx-container, .MathJax").count()
        raw_dollars = page.evaluate("document.body.innerText.includes('$P_i^0')")
        text = page.inner_text("body")
        total = page.inner_text("#total")
        failed = page.locator(".feedback.failed").all_inner_texts()
        speechless = page.evaluate("""() => [...document.querySelectorAll('.MathJax_CHTML')]
            .filter(m => !m.querySelector('.MJX_Assistive_MathML math')).length""")
        violations = audit(page, ["body"])  # axe-core, WCAG 2.0/2.1 A and AA
    finally:
        page.close()
    print(report(path.name, violations) or f"{path.name}: no axe-core violations")
    assert not failing(violations), report(path.name, failing(violations))
    assert speechless == 0, f"{speechless} formulas without assistive MathML"
    assert requests == [], requests
    assert n_math > 5 and not raw_dollars, "math must be typeset by the local MathJax"
    assert total == "5 / 7"
    assert len(failed) == 1 and "your split(" in failed[0], failed
    html = path.read_text()
    for line in hidden_lines(course):
        assert line not in html and line not in text, f"hidden test code on the page: {line}"
    assert "HIDDEN TESTS" not in html
