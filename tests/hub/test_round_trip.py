"""The course on a real JupyterHub, end to end, through the hub's UI in Debian's chromium.

Students work only in the browser: log in (PAM password), Nbgrader -> Assignment List, Fetch,
open the notebook from the list, type their answers into the solution cells, save, Submit, and
later Fetch Feedback and open it. The instructor logs in through the browser too; the
instructor's nbgrader steps (generate and release) are the nbgrader CLI run as the
instructor's Unix user in the course directory (what the instructor types into the terminal of
their JupyterLab); collecting, grading and releasing feedback is ``splinelab-course hub
grade`` (as root: splinelab_course.hub.exchange collects, the grader grades in its sandbox,
which every result must confirm with ``"isolated": true``). Student A solves everything,
student B only task 1.
"""

from __future__ import annotations

import csv
import json
import re
import time

import hub_ui
import nbformat
import pytest
from conftest import REPO

from splinelab_course.hub import grade as hub_grade
from splinelab_course.hub import site as slhub

ASSIGNMENT = "hermite_basis"
# student B answers task 1 only; the other tests call hermite_matrix() etc., which still
# raise NotImplementedError, so exactly test_constraint_matrix passes
PARTIAL = ["constraint_matrix"]
PARTIAL_PASSES = ["test_constraint_matrix"]

# nbgrader's menu entries that only the instructor gets
INSTRUCTOR_TOOLS = ["Formgrader", "Formgrader (local)", "Course List", "Create assignment"]

PROBE = r"""
import json, os, sys
out = {}
for p in sys.argv[1:]:
    try:
        if os.path.isdir(p):
            os.listdir(p)
        else:
            open(p, "rb").read(1)
        out[p] = "read"
    except OSError as e:
        out[p] = type(e).__name__
print(json.dumps(out))
"""


def probe(hub, user: str, *paths) -> dict[str, str]:
    """Which of these paths ``user`` can read (list, for a directory): "read" or the error."""
    res = hub.as_user(user, f"{hub.site.venv}/bin/python", "-c", PROBE, *map(str, paths))
    return json.loads(res.stdout)


def source_cells():
    nb = nbformat.read(REPO / "exercises" / "source" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb",
                       as_version=4)
    solutions = {c.metadata["nbgrader"]["grade_id"]: c.source for c in nb.cells
                 if c.metadata.get("nbgrader", {}).get("solution")}
    points = {c.metadata["nbgrader"]["grade_id"]: c.metadata["nbgrader"]["points"]
              for c in nb.cells if c.metadata.get("nbgrader", {}).get("grade")}
    return solutions, points


def instructor(hub, *args: str, timeout: float = 600):
    """Run a command as the instructor in the course directory; fail with its output."""
    res = hub.as_user(hub.site.instructor, *args, cwd=str(hub.site.course_dir()), check=False,
                      timeout=timeout)
    assert res.returncode == 0, f"{' '.join(args)} failed:\n{res.stdout}\n{res.stderr}"
    return res.stdout + res.stderr


def nbgrader(hub, *args: str):
    return instructor(hub, f"{hub.site.venv}/bin/python", "-m", "nbgrader", *args)


def test_wrong_password_is_refused(hub, browser):
    page = hub_ui.new_page(browser)
    hub_ui.submit_login(page, hub.url, hub.site.students[0], "not-the-password")
    page.get_by_text("Invalid username or password").wait_for(timeout=30_000)
    assert "/hub/login" in page.url
    page.context.close()


def test_round_trip(hub, sessions, artifacts):
    t0 = time.monotonic()
    site = hub.site
    a, b = site.students
    solutions, points = source_cells()
    pages, sizes = sessions.pages, {}
    try:
        # -- the instructor logs in: nbgrader's instructor tools are in their menu
        # (Formgrader (local) appears once nbgrader's settings have loaded)
        deadline = time.monotonic() + 30
        while True:
            labels = hub_ui.menu(sessions(site.instructor), "Nbgrader")
            if set(INSTRUCTOR_TOOLS) <= set(labels) or time.monotonic() > deadline:
                break
            time.sleep(1)
        assert set(INSTRUCTOR_TOOLS) | {"Assignment List"} <= set(labels), labels

        # -- release (instructor, in the course directory)
        nbgrader(hub, "generate_assignment", ASSIGNMENT, "--create", "--force")
        nbgrader(hub, "release_assignment", ASSIGNMENT, "--force")

        # -- both students log in, fetch, answer in the notebook, save and submit
        for student, answer in ((a, list(solutions)), (b, PARTIAL)):
            page = sessions(student)
            # the lab opens with the lessons in its file browser, not on an empty folder
            page.locator(".jp-DirListing-item", has_text="00_course.ipynb"
                         ).first.wait_for(timeout=60_000)
            labels = hub_ui.menu(page, "Nbgrader")
            assert "Assignment List" in labels, labels
            assert not set(INSTRUCTOR_TOOLS) & set(labels), labels
            hub_ui.open_assignment_list(page)
            hub_ui.click_and_wait(page, "released", ASSIGNMENT, "Fetch", then="fetched")
            hub_ui.open_fetched_notebook(page, ASSIGNMENT, ASSIGNMENT)
            for grade_id in answer:
                function = re.search(r"def (\w+)\(", solutions[grade_id]).group(1)
                hub_ui.replace_cell(page, function, solutions[grade_id])
            hub_ui.save_notebook(page)
            # where the lessons point: exercises/<a>/<a>.ipynb in the student's home
            saved = (slhub.home(student) / slhub.STUDENT_WORK / ASSIGNMENT
                     / f"{ASSIGNMENT}.ipynb")
            deadline = time.monotonic() + 30
            while time.monotonic() < deadline:
                nb = nbformat.read(saved, as_version=4)
                got = sum("### BEGIN SOLUTION" in c.source for c in nb.cells)
                if got == len(answer):
                    break
                time.sleep(0.5)
            assert got == len(answer), f"{student}'s saved notebook has {got} answers"
            page.screenshot(path=str(artifacts / f"{student}-answered.png"))
            page.locator(".lm-TabBar-tab", has_text="Assignments").first.click()
            hub_ui.refresh_assignment_list(page)
            hub_ui.click_and_wait(page, "fetched", ASSIGNMENT, "Submit", then="submitted")

        # -- collect, grade in the sandbox, release feedback (splinelab-course hub grade, root)
        t_grade = time.monotonic()
        res = hub_grade.grade(site, [ASSIGNMENT])
        graded = res.stdout + res.stderr
        assert res.returncode == 0, graded
        sizes["grade_2_submissions_isolated_s"] = round(time.monotonic() - t_grade, 1)
        for student in (a, b):
            record = json.loads((site.grading_dir / "autograded" / student / ASSIGNMENT
                                 / "grading.json").read_text())
            assert record["isolated"] is True, record
        assert "released 2 feedback page(s)" in graded, graded
        with open(site.course_dir() / "grades.csv") as f:
            grades = {r["student"]: r for r in csv.DictReader(f) if r["assignment"] == ASSIGNMENT}
        full = sum(points.values())
        partial = sum(points[g] for g in PARTIAL_PASSES)
        assert 0 < partial < full
        expected = {a: full, b: partial}
        for student, score in expected.items():
            assert float(grades[student]["score"]) == pytest.approx(score), (grades, graded)
            assert grades[student]["status"] == "ok"

        # -- each student fetches and opens their own feedback, with their own score
        for student, score in expected.items():
            page = pages[student]
            page.locator(".lm-TabBar-tab", has_text="Assignments").first.click()
            hub_ui.refresh_assignment_list(page)
            hub_ui.click_and_wait(page, "submitted", ASSIGNMENT, "Fetch Feedback",
                                  then="submitted")
            page.wait_for_selector(f"{hub_ui.LIST_IDS['submitted']} a:has-text('view feedback')")
            text = hub_ui.view_feedback(page, ASSIGNMENT, ASSIGNMENT)
            page.screenshot(path=str(artifacts / f"{student}-feedback.png"))
            m = re.search(r"score ([\d.]+) / ([\d.]+)", text)
            assert m, text[:2000]
            assert (float(m[1]), float(m[2])) == pytest.approx((score, full)), student

        # -- nobody reads anybody else's work
        exchange = site.exchange / slhub.COURSE_ID
        b_work = slhub.home(b) / slhub.STUDENT_WORK / ASSIGNMENT / f"{ASSIGNMENT}.ipynb"
        b_feedback = next((b_work.parent / "feedback").rglob("*.html"))
        sizes["submission_kb"] = round(b_work.stat().st_size / 1024, 1)
        sizes["feedback_kb"] = round(b_feedback.stat().st_size / 1024, 1)
        source = site.course_dir() / "source" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb"
        graded_b = site.course_dir() / "autograded" / b / ASSIGNMENT / f"{ASSIGNMENT}.ipynb"
        forbidden = [slhub.home(b), b_work, b_feedback, exchange / "inbound",
                     exchange / "feedback", slhub.home(site.instructor), source, graded_b,
                     site.course_dir() / "gradebook.db", site.passwords_file, site.path("state"),
                     site.grading_dir]
        seen = probe(hub, a, *forbidden)
        assert all(v == "PermissionError" for v in seen.values()), seen
        # the same paths are readable by their owners (so the probe can tell)
        assert set(probe(hub, b, b_work, b_feedback).values()) == {"read"}
        assert set(probe(hub, site.instructor, source, graded_b,
                         site.course_dir() / "grades.csv").values()) == {"read"}
        # the instructor reads no password and no submission before root collected it
        seen = probe(hub, site.instructor, exchange / "inbound", site.passwords_file,
                     site.grading_dir)
        assert set(seen.values()) == {"PermissionError"}, seen
        # nor through the hub: B's session cannot reach A's server
        resp = pages[b].request.get(f"{hub.url}/user/{a}/api/contents", max_redirects=10)
        assert resp.status in (403, 404) or "api/contents" not in resp.url, (resp.status,
                                                                             resp.url)
        for page in pages.values():
            assert not page.console_errors, page.console_errors
    finally:
        timings = artifacts / "timings.json"
        data = json.loads(timings.read_text()) if timings.exists() else {}
        data.update(hub_startup_s=round(hub.startup_s, 1),
                    round_trip_s=round(time.monotonic() - t0, 1), **sizes)
        timings.write_text(json.dumps(data, indent=1))


def test_every_formgrader_link_the_instructor_sees_resolves(hub, sessions, artifacts):
    """After the round trip (assignments, submissions, grades in the gradebook): the
    formgrader's pages opened on their own, as the instructor does from the hub
    (``/user/<instructor>/formgrader/``), every link on them (including those its scripts
    fill in) followed. A link must stay inside the instructor's server, and answer: a
    formgrader page is crawled in turn, a file or folder of JupyterLab must exist (the
    contents API), anything else must not be 4xx/5xx. The pages of the other assignments
    (the same templates, empty) are fetched, not crawled."""
    from urllib.parse import unquote, urlparse

    from splinelab_course.layout import Course

    others = set(Course().assignments()) - {ASSIGNMENT}
    site = hub.site
    base = f"/user/{site.instructor}"
    page = sessions(site.instructor).context.new_page()
    todo, pages, links, broken = [f"{hub.url}{base}/formgrader/"], [], set(), {}
    try:
        while todo and len(pages) < 40:
            url = todo.pop(0)
            if url in pages:
                continue
            pages.append(url)
            try:
                resp = page.goto(url, wait_until="networkidle")
            except Exception as exc:  # noqa: BLE001 - playwright raises on some 4xx pages
                broken[url] = f"page failed: {str(exc).splitlines()[0]}"
                continue
            if resp is None or resp.status >= 400:
                broken[url] = f"page answered {resp and resp.status}"
                continue
            for href in page.eval_on_selector_all("a[href]", "els => els.map(e => e.href)"):
                href = href.split("#")[0]
                if not href.startswith(("http:", "https:")) or not href or href == url:
                    continue
                path = urlparse(href).path
                if (href.startswith(f"{hub.url}{base}/formgrader/")
                        and "/api/" not in path and "/static/" not in path
                        and not others & set(path.split("/"))):
                    todo.append(href)
                elif href.startswith(hub.url):
                    links.add(href)
        for href in sorted(links - set(pages)):
            path = unquote(urlparse(href).path)
            if not path.startswith(base + "/"):
                broken[href] = "outside the instructor's server"
            elif path.startswith(f"{base}/lab/tree/"):
                rel = path[len(f"{base}/lab/tree/"):]
                resp = page.request.get(f"{hub.url}{base}/api/contents/{rel}?content=0")
                if resp.status != 200:
                    broken[href] = f"no such file or folder ({resp.status})"
            else:
                resp = page.request.get(href)
                if resp.status >= 400:
                    broken[href] = f"answered {resp.status}"
    finally:
        (artifacts / "formgrader-links.json").write_text(json.dumps(
            {"pages": pages, "links": sorted(links), "broken": broken}, indent=1))
        page.close()
    # the crawl reached the pages that list the submissions and the graded notebooks
    assert any("/formgrader/manage_submissions/" in p for p in pages), pages
    assert any("/formgrader/submissions/" in p for p in pages), pages
    assert f"{hub.url}{base}/lab/terminals/1" in links, sorted(links)
    for folder in ("source", "release", "autograded"):  # folders and graded notebooks
        assert any(f"{base}/lab/tree/splinelab/{folder}/" in h for h in links), sorted(links)
    assert broken == {}, broken
