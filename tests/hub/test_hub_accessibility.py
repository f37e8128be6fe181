"""axe-core (WCAG 2.0/2.1 A and AA rules) on the hub's own pages: what a student sees before
and around JupyterLab (the login page, the hub's home page; JupyterHub's templates, which
deploy/one-machine/templates/ adjusts) must have no serious or critical violation.
JupyterLab's own interface (the page a student lands on after login) and the instructor's
formgrader (nbgrader's) are audited too; their violations, upstream's, are written to
``build/hub/axe-jupyterlab.txt`` and ``axe-formgrader.txt`` and listed in
docs/accessibility.md, and the test fails only if a serious one appears that is not listed
there (a new upstream version, or something of ours).
"""

from __future__ import annotations

import re
import sys

import hub_ui
from conftest import REPO

sys.path.insert(0, str(REPO / "tests" / "ui"))
from axe_audit import audit, failing, report  # noqa: E402


def audited(page, where: str, artifacts, include=("html",)) -> list[dict]:
    violations = audit(page, list(include))
    (artifacts / f"axe-{where}.txt").write_text(report(where, violations) + "\n")
    return violations


def test_login_and_hub_home_have_no_serious_violations(hub, browser, sessions, artifacts):
    page = hub_ui.new_page(browser)
    try:
        page.goto(f"{hub.url}/hub/login", wait_until="networkidle")
        bad = failing(audited(page, "login", artifacts))
        assert not bad, report("login", bad)
    finally:
        page.context.close()
    student = hub.site.students[0]
    lab = sessions(student)
    home = lab.context.new_page()
    try:
        home.goto(f"{hub.url}/hub/home", wait_until="networkidle")
        bad = failing(audited(home, "hub-home", artifacts))
        assert not bad, report("hub-home", bad)
    finally:
        home.close()
    # the student's landing page (a fresh workspace: nothing the other tests opened), JupyterLab's
    landing = lab.context.new_page()
    try:
        landing.goto(f"{hub.url}/user/{student}/lab/tree/lessons?reset",
                     wait_until="domcontentloaded")
        landing.wait_for_selector(".jp-DirListing-item", timeout=120_000)
        landing.wait_for_timeout(1000)
        bad = {v["id"] for v in failing(audited(landing, "jupyterlab", artifacts))}
        assert bad <= upstream("JupyterLab"), bad - upstream("JupyterLab")
    finally:
        landing.close()


def upstream(project: str) -> set[str]:
    """The axe rules docs/accessibility.md lists as ``project``'s serious violations."""
    text = (REPO / "docs" / "accessibility.md").read_text()
    rows = [ln for ln in text.splitlines() if ln.startswith(f"| {project} |")]
    return {rule for ln in rows for rule in re.findall(r"`([a-z0-9-]+)`", ln.split("|")[2])}


def test_formgrader_violations_are_nbgraders_listed_ones(hub, sessions, artifacts):
    page = sessions(hub.site.instructor).context.new_page()
    try:
        page.goto(f"{hub.url}/user/{hub.site.instructor}/formgrader/manage_assignments",
                  wait_until="networkidle")
        page.wait_for_selector("#main-table tr")
        bad = {v["id"] for v in failing(audited(page, "formgrader", artifacts))}
        assert bad <= upstream("nbgrader"), bad - upstream("nbgrader")
    finally:
        page.close()
