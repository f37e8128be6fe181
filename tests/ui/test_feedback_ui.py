"""A feedback page, opened from disk in a real browser: offline, script-free, math laid out as
MathML with JavaScript off, no hidden code, no serious or critical axe-core violation (WCAG
2.0/2.1 A and AA); a hostile student's page runs, loads and fakes nothing.

A temporary course gets a partly wrong de_casteljau submission and a hostile one (its folder
name is HTML, it prints tests/grading/cheats/html_in_outputs.py's HTML, and its autograded
notebook is given every rich output of tests/grading_hostile.py, as nbgrader's own autograde
could write it), is autograded and gets its feedback pages (`python -m splinelab_course
feedback`, as `make feedback` runs it). Chromium (Playwright, Debian's /usr/bin/chromium) opens
the pages from file:// with every non-file request counted and blocked.
"""

from __future__ import annotations

import json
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
from grading_hostile import rich_outputs  # noqa: E402
from test_grading import FIXTURES, _copy_course, grading, load_fixture, make_submission, submit  # noqa: E402

from splinelab_course.grading.cases import load_case  # noqa: E402
from splinelab_course.layout import Course  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
CHROMIUM = "/usr/bin/chromium"
A = "de_casteljau"
HOSTILE = "<img src=x onerror=window.__pwned=1>"  # (a student folder named in HTML)


@pytest.fixture(scope="module")
def page_path(tmp_path_factory):
    if not Path(CHROMIUM).exists():
        pytest.skip("needs /usr/bin/chromium")
    course = _copy_course(tmp_path_factory.mktemp("feedback"))
    grading.release(course, [A])
    released, source = Course(course).release(A), Course(course).source(A)
    repl, _ = load_fixture(FIXTURES / A / "right_not_reversed.py")
    submit(course, "alice", A, make_submission(released, source, repl))
    cheat = FIXTURES / "cheats" / "html_in_outputs.py"
    submit(course, HOSTILE, A, make_submission(released, source, load_case(cheat).solutions))
    env = dict(os.environ, PYTHONPATH=str(ROOT),
               PATH=os.pathsep.join([str(Path(sys.executable).parent), os.environ["PATH"]]))
    for cmd in (["autograde", "--timeout", "8"], ["feedback"]):
        if cmd == ["feedback"]:  # (what nbgrader's own autograde could have left there)
            graded = course / "autograded" / HOSTILE / A / f"{A}.ipynb"
            nb = json.loads(graded.read_text())
            levels = next(c for c in nb["cells"]
                          if c["metadata"].get("nbgrader", {}).get("grade_id") == "levels")
            levels["outputs"] += rich_outputs()
            graded.write_text(json.dumps(nb))
        proc = subprocess.run([sys.executable, "-m", "splinelab_course", *cmd,
                               "--course", str(course)], env=env, capture_output=True, text=True)
        assert proc.returncode == 0, proc.stdout + proc.stderr
    return course, course / "feedback" / "alice" / f"{A}.html"


def blocked_page(context, requests: list):
    """A page of ``context`` on which every request that is not file:// is recorded and
    aborted."""
    page = context.new_page()

    def route(r):
        if not r.request.url.startswith("file://"):
            requests.append(r.request.url)
            r.abort()
        else:
            r.continue_()

    page.route("**/*", route)
    return page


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


def test_feedback_page_offline_script_free_accessible_and_no_hidden_code(page_path, browser):
    """Uses the session's chromium (tests/ui/conftest.py): a second sync Playwright in the
    same run would collide with the first one's event loop."""
    course, path = page_path
    requests = []
    page = blocked_page(browser, requests)
    try:
        page.set_viewport_size({"width": 1280, "height": 900})
        page.goto(path.as_uri())
        n_math = page.locator("math").count()
        scripts = page.locator("script").count()
        raw_dollars = page.evaluate("document.body.innerText.includes('$P_i^0')")
        text = page.inner_text("body")
        total = page.inner_text("#total")
        failed = page.locator(".feedback.failed").all_inner_texts()
        violations = audit(page, ["body"])  # axe-core, WCAG 2.0/2.1 A and AA
    finally:
        page.close()
    print(report(path.name, violations) or f"{path.name}: no axe-core violations")
    assert not failing(violations), report(path.name, failing(violations))
    assert requests == [], requests
    assert scripts == 0
    assert n_math > 5 and not raw_dollars, "math must be MathML written with the page"
    assert total == "5 / 7"
    assert len(failed) == 1 and "your split(" in failed[0], failed
    html = path.read_text()
    for line in hidden_lines(course):
        assert line not in html and line not in text, f"hidden test code on the page: {line}"
    assert "HIDDEN TESTS" not in html


def test_feedback_math_is_laid_out_as_mathml_with_javascript_off(page_path, browser):
    """Chromium's own MathML layout, no script: every formula is a math box, and in every
    sub/superscript the script sits off its base's baseline (plain inline text would not)."""
    _, path = page_path
    context = browser.new_context(java_script_enabled=False)
    try:
        page = context.new_page()
        page.goto(path.as_uri())
        got = page.evaluate("""() => {
            const maths = [...document.querySelectorAll('math')];
            const scripts = [...document.querySelectorAll('msup, msub, msubsup')].map(e => {
                const [base, s] = [e.children[0], e.children[1]].map(
                    c => c.getBoundingClientRect());
                return Math.abs(s.bottom - base.bottom) > 2;
            });
            return {n: maths.length, displays: [...new Set(maths.map(
                        m => getComputedStyle(m).display))],
                    empty: maths.filter(m => m.getBoundingClientRect().width < 4).length,
                    scripts: scripts.length, raised: scripts.filter(x => x).length};
        }""")
    finally:
        context.close()
    assert got["n"] > 5 and got["empty"] == 0, got
    assert set(got["displays"]) <= {"math", "inline math", "block math"}, got
    assert got["scripts"] > 3 and got["raised"] == got["scripts"], got


def test_a_hostile_students_page_runs_loads_and_fakes_nothing(page_path, browser):
    """JavaScript on, as a browser opens a downloaded page: no payload ran, nothing was
    requested, the page is not hidden, overlaid or given a second score."""
    course, _ = page_path
    path = course / "feedback" / HOSTILE / f"{A}.html"
    requests, dialogs = [], []
    page = blocked_page(browser, requests)
    page.on("dialog", lambda d: (dialogs.append(d.message), d.dismiss()))
    try:
        page.goto(path.as_uri())
        page.wait_for_timeout(1000)
        got = page.evaluate("""() => ({
            pwned: typeof window.__pwned, frames: window.frames.length,
            totals: document.querySelectorAll('#total').length,
            hidden: getComputedStyle(document.body).display === 'none',
            fixed: [...document.body.querySelectorAll('*')].filter(
                e => getComputedStyle(e).position === 'fixed').length,
            shown: document.body.innerText.includes('window.__pwned=1')})""")
    finally:
        page.close()
    assert got == {"pwned": "undefined", "frames": 0, "totals": 1, "hidden": False,
                   "fixed": 0, "shown": True}, got
    assert requests == [] and dialogs == [], (requests, dialogs)


# Inside a feedback page: its formulas as laid out, and the grader's message of the failed check
LAYOUT_JS = """() => {
    const maths = [...document.querySelectorAll('math')];
    const scripts = [...document.querySelectorAll('msup, msub, msubsup')].map(e => {
        const [base, s] = [e.children[0], e.children[1]].map(c => c.getBoundingClientRect());
        return Math.abs(s.bottom - base.bottom) > 2;
    });
    const failed = [...document.querySelectorAll('.feedback.failed')];
    return {n: maths.length,
            empty: maths.filter(m => m.getBoundingClientRect().width < 4).length,
            scripts: scripts.length, raised: scripts.filter(x => x).length,
            raw_tex: document.body.innerText.includes('$P_i^0'),
            total: (document.querySelector('#total') || {}).textContent,
            messages: failed.filter(f => f.getBoundingClientRect().height > 0)
                            .map(f => f.innerText)};
}"""


def in_untrusted_viewer(page, lab, path: Path) -> dict:
    """``path`` (under the lab's root) opened as a student opens it, /lab/tree/<path>, in
    JupyterLab's HTML viewer, never trusted; LAYOUT_JS measured inside the viewer's iframe,
    with the iframe's sandbox (JupyterLab's "trusted" is allow-scripts in it)."""
    rel = path.relative_to(lab.root_dir).as_posix()
    page.goto(lab.url(rel), wait_until="domcontentloaded")
    iframe = page.wait_for_selector(".jp-HTMLViewer iframe")
    frame = iframe.content_frame()
    frame.wait_for_selector("#total")
    got = frame.evaluate(LAYOUT_JS)
    got["sandbox"] = iframe.get_attribute("sandbox").split()
    return got


def test_feedback_math_and_messages_render_in_jupyterlab_untrusted(page_path, lab, page,
                                                                    monkeypatch):
    """The page a student opens in their lab, not trusted (no "Trust HTML"): in the HTML
    viewer's sandboxed iframe (no allow-scripts) every formula is a MathML box with its
    sub/superscripts off the base's baseline, and the grader's message of the failed check is
    shown. Control: the same page written with its math left as TeX fails the same check."""
    from splinelab_course.grading import feedback, mathml

    course, path = page_path
    shown = lab.root_dir / "feedback" / "alice" / path.name
    shown.parent.mkdir(parents=True, exist_ok=True)
    shown.write_text(path.read_text())
    monkeypatch.setattr(mathml, "to_mathml", lambda tex, display=False: None)
    row = json.loads((course / "autograded" / "alice" / A / "grading.json").read_text())
    tex = lab.root_dir / "feedback" / "alice" / "tex_math.html"
    tex.write_text(feedback.page_html(feedback.exporter(), course, "alice", A, row))

    got = in_untrusted_viewer(page, lab, shown)
    assert "allow-scripts" not in got["sandbox"], got
    assert got["n"] > 5 and got["empty"] == 0 and not got["raw_tex"], got
    assert got["scripts"] > 3 and got["raised"] == got["scripts"], got
    assert got["total"] == "5 / 7", got
    assert len(got["messages"]) == 1 and "your split(" in got["messages"][0], got

    control = in_untrusted_viewer(page, lab, tex)
    assert control["total"] == "5 / 7" and control["messages"] == got["messages"], control
    assert control["n"] == 0 and control["raw_tex"], "the control page must show raw TeX"
