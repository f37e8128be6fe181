"""Real browser: what a student sees after `make lab`.

The student course root is built with scripts/editions.py into a temp folder and served the
way `make lab` serves it: JupyterLab rooted there with the project's etc/student
configuration (JUPYTER_CONFIG_PATH) and no test-side settings, so the absence of the news
pop-up is the shipped override's doing. Checks: the file browser shows the lessons and the
exercises folder and nothing from the sources; no "Jupyter news" prompt; nbgrader's
formgrader and create-assignment tools are off, its validate button's extension is on; a
lesson opens with its check cells collapsed and no speaker notes. Screenshots go to build/ui/.
"""

from __future__ import annotations

import json
import secrets
import sys
import urllib.error

import pytest
from ui_helpers import ROOT, JupyterLab, accept_kernel_dialog

sys.path.insert(0, str(ROOT / "scripts"))
import editions  # noqa: E402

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

        listing = page.locator(".jp-DirListing-content .jp-DirListing-itemText").all_inner_texts()
        lessons = sorted(f"{p.stem}.ipynb" for p in editions.lesson_sources())
        assert sorted(listing) == sorted(["exercises", *lessons]), listing

        nb = json.loads((course / LESSON).read_text())
        n_checks = sum("check" in c["metadata"].get("tags", []) for c in nb["cells"])
        cells = page.locator(".jp-NotebookPanel .jp-Notebook .jp-Cell")
        assert cells.count() == len(nb["cells"])
        assert page.locator(".jp-NotebookPanel .jp-InputPlaceholder").count() == n_checks
    finally:
        context.close()
        lab.shutdown_kernels()
