"""Real browser: what a student sees after `make lab`.

The student course root is built with splinelab_course.editions into a temp folder and served the
way `make lab` serves it: JupyterLab rooted there with the project's etc/student
configuration (JUPYTER_CONFIG_PATH) and no test-side settings, so the absence of the news
pop-up is the shipped override's doing. Checks: the file browser shows the lessons and the
exercises folder and nothing from the sources; no "Jupyter news" prompt; nbgrader's
formgrader and create-assignment tools are off, its validate button's extension is on; a
lesson opens with its check cells collapsed and no speaker notes; in a lab terminal (the
terminal websocket JupyterLab's terminal panel uses) `nbgrader validate` on a released
exercise runs and reports the unsolved stub. Screenshots go to build/ui/.
"""

from __future__ import annotations

import json
import secrets
import time
import urllib.error
import urllib.request

import pytest

from splinelab_course import editions, lessons
from splinelab_course.browser import (
    ROOT,
    JupyterLab,
    accept_kernel_dialog,
    open_notebook,
    run_all,
    save_and_read,
    wait_until_done,
)

LESSON = "03_hermite.ipynb"


@pytest.fixture(scope="module")
def student_lab(tmp_path_factory):
    work = tmp_path_factory.mktemp("student-lab")
    course = work / "course"
    editions.build_student(course)
    server = JupyterLab(
        course, work, secrets.token_hex(16),
        lab_settings={"@jupyterlab/notebook-extension/tracker.jupyterlab-settings":
                      {"windowingMode": "none"}},
        extra_env={"JUPYTER_CONFIG_PATH": str(ROOT / "etc" / "student")})
    yield server, course
    server.stop()


def test_student_lab(browser, student_lab, artifacts):
    lab, course = student_lab
    # the shipped settings override: never ask about or fetch news
    notification = lab.api("/lab/api/settings/@jupyterlab/apputils-extension:notification")
    assert notification["schema"]["properties"]["fetchNews"]["default"] == "false"
    assert notification["schema"]["properties"]["checkForUpdates"]["default"] is False
    # the instructor's nbgrader tools are not there
    with pytest.raises(urllib.error.HTTPError) as err:
        lab.api("/formgrader")
    assert err.value.code == 404

    context = browser.new_context(viewport={"width": 1280, "height": 800})
    context.set_default_timeout(60_000)
    page = context.new_page()
    try:
        page.goto(f"{lab.base}/lab/tree/{LESSON}?token={lab.token}&reset",
                  wait_until="domcontentloaded")
        page.wait_for_selector(".jp-NotebookPanel .jp-Notebook .jp-Cell")
        accept_kernel_dialog(page)
        page.wait_for_selector(".jp-NotebookPanel .jp-Notebook-ExecutionIndicator"
                               "[data-status='idle']", timeout=120_000)
        page.wait_for_timeout(3000)  # the news prompt, if any, appears a moment after load
        page.screenshot(path=str(artifacts / "student-lab-lesson.png"))

        page_config = json.loads(page.locator("#jupyter-config-data").text_content())
        disabled = set(page_config.get("disabledExtensions", []))
        assert {"@jupyter/nbgrader:formgrader", "@jupyter/nbgrader:create-assignment"} <= disabled
        assert "@jupyter/nbgrader:validate-assignment" not in disabled
        assert "Jupyter news" not in page.locator("body").inner_text()
        # opened and untouched, the lesson is not marked modified (nor autosaved)
        assert page.locator(".lm-TabBar-tab.jp-mod-dirty").count() == 0

        listing = page.locator(".jp-DirListing-content .jp-DirListing-itemText").all_inner_texts()
        names = sorted(f"{p.stem}.ipynb" for p in lessons.sources())
        assert sorted(listing) == sorted(["exercises", *names]), listing

        nb = json.loads((course / LESSON).read_text())
        n_checks = sum("check" in c["metadata"].get("tags", []) for c in nb["cells"])
        cells = page.locator(".jp-NotebookPanel .jp-Notebook .jp-Cell")
        assert cells.count() == len(nb["cells"])
        assert page.locator(".jp-NotebookPanel .jp-InputPlaceholder").count() == n_checks
    finally:
        context.close()
        lab.shutdown_kernels()


def terminal_run(lab: JupyterLab, command: str, timeout: float = 300.0) -> str:
    """Type a command into a new lab terminal and return what it printed."""
    import websocket  # websocket-client, a dependency of jupyter_server

    req = urllib.request.Request(f"{lab.base}/api/terminals", method="POST",
                                 headers={"Authorization": f"token {lab.token}"})
    with urllib.request.urlopen(req, timeout=30) as r:
        name = json.load(r)["name"]
    ws = websocket.create_connection(
        f"ws://127.0.0.1:{lab.port}/terminals/websocket/{name}?token={lab.token}", timeout=5)
    out, deadline = "", time.monotonic() + timeout
    try:
        ws.send(json.dumps(["stdin", f"{command}; echo END-$((40+2))\r"]))
        while "END-42" not in out and time.monotonic() < deadline:
            try:
                msg = json.loads(ws.recv())
            except websocket.WebSocketTimeoutException:
                continue
            if msg[0] == "stdout":
                out += msg[1]
    finally:
        ws.close()
        lab.api(f"/api/terminals/{name}", method="DELETE")
    return out


def test_nbgrader_validate_in_the_lab_terminal(student_lab):
    lab, course = student_lab
    name = "hermite_basis" if (course / "exercises" / "hermite_basis").is_dir() else \
        sorted(p.name for p in (course / "exercises").iterdir())[0]
    out = terminal_run(lab, f"pwd; nbgrader validate exercises/{name}/{name}.ipynb 2>&1 | tail -5")
    assert "END-42" in out, f"the terminal did not finish:\n{out[-2000:]}"
    assert str(course) in out, out[-2000:]               # it starts in the course root
    assert "command not found" not in out, out[-2000:]
    assert "NotImplementedError" in out, out[-2000:]     # validate ran the unsolved stub
    assert "WARNING" not in out, out[-2000:]             # only what the student needs


def test_run_all_reports_every_task_of_an_exercise(browser, student_lab):
    """A released exercise as the student gets it (every task a stub): Run All goes on past the
    first failed check, so every test cell shows its result (each fails, none is left unrun)."""
    lab, course = student_lab
    name = "hermite_basis"
    rel = f"exercises/{name}/{name}.ipynb"
    tests = [i for i, c in enumerate(json.loads((course / rel).read_text())["cells"])
             if c["metadata"].get("nbgrader", {}).get("grade")
             and not c["metadata"]["nbgrader"].get("solution")]
    assert len(tests) >= 3
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    context.set_default_timeout(60_000)
    page = context.new_page()
    try:
        open_notebook(page, lab, rel)
        run_all(page)
        wait_until_done(page, timeout_s=180)
        saved = save_and_read(page, course / rel)
    finally:
        context.close()
        lab.shutdown_kernels()
    unrun = [i for i in tests if saved["cells"][i].get("execution_count") is None]
    failed = [i for i in tests if any(o.get("output_type") == "error"
                                      for o in saved["cells"][i].get("outputs", []))]
    assert unrun == [] and failed == tests, (unrun, failed, tests)
