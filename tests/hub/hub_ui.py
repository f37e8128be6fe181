"""Driving the hub with Playwright: log in, nbgrader's Assignment List, edit and save cells.

Selectors: JupyterHub's login form (``#username_input``, ``#password_input``,
``#login_submit``); JupyterLab 4's menu bar and notebook; nbgrader 0.9's Assignment List panel
(``#released_assignments_list``, ``#fetched_assignments_list``, ``#submitted_assignments_list``,
whose rows are ``.list_item`` with a Fetch / Submit / Fetch Feedback button).
"""

from __future__ import annotations

import re
import time

LIST_IDS = {"released": "#released_assignments_list", "fetched": "#fetched_assignments_list",
            "submitted": "#submitted_assignments_list"}


def new_page(browser, timeout_ms: float = 90_000):
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    context.set_default_timeout(timeout_ms)
    page = context.new_page()
    page.console_errors = []
    page.on("pageerror", lambda e: page.console_errors.append(str(e)))
    return page


def submit_login(page, hub_url: str, user: str, password: str) -> None:
    page.goto(f"{hub_url}/hub/login", wait_until="domcontentloaded")
    page.fill("#username_input", user)
    page.fill("#password_input", password)
    page.click("#login_submit")


def login(browser, hub, user: str):
    """A fresh browser context logged in as user, on their JupyterLab (server started)."""
    page = new_page(browser)
    submit_login(page, hub.url, user, hub.passwords[user])
    lab = re.compile(rf"/user/{re.escape(user)}/lab")
    deadline = time.monotonic() + 180
    while not lab.search(page.url):
        # JupyterHub's error page (a spawn that failed) ends the wait with its message
        if page.locator(".error, #error-message, .spawn-error-msg").count():
            raise AssertionError(f"{user}'s server did not start: {page.url}\n"
                                 f"{page.locator('body').inner_text()[:2000]}")
        if time.monotonic() > deadline:
            raise TimeoutError(f"{user}'s JupyterLab did not open: {page.url}")
        page.wait_for_timeout(500)
    page.wait_for_selector("#jp-main-dock-panel", timeout=120_000)
    page.wait_for_selector(".lm-MenuBar-item", timeout=120_000)
    page.user = user
    return page


def menu(page, top: str) -> list[str]:
    """Open a top-level menu and return its item labels (the menu is closed again)."""
    page.locator(".lm-MenuBar-item", has_text=re.compile(rf"^{re.escape(top)}$")).first.click()
    items = page.locator(".lm-Menu-content .lm-Menu-itemLabel")
    items.first.wait_for()
    labels = [t.strip() for t in items.all_inner_texts()]
    page.keyboard.press("Escape")
    return labels


def open_assignment_list(page) -> None:
    """Nbgrader -> Assignment List, and wait until the three lists have loaded."""
    page.locator(".lm-MenuBar-item", has_text=re.compile(r"^Nbgrader$")).first.click()
    page.get_by_role("menuitem", name=re.compile(r"^Assignment List")).first.click()
    page.wait_for_selector(LIST_IDS["released"])
    wait_lists_loaded(page)


def wait_lists_loaded(page, timeout_s: float = 90.0) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        loading = page.evaluate("""() => [...document.querySelectorAll('.list_loading')]
            .some(e => !e.hidden && e.offsetParent !== null)""")
        if not loading:
            return
        page.wait_for_timeout(300)
    raise TimeoutError("the assignment list kept loading")


def refresh_assignment_list(page) -> None:
    page.click("#refresh_assignments_list")
    page.wait_for_timeout(300)
    wait_lists_loaded(page)


def row(page, which: str, assignment: str):
    return page.locator(f"{LIST_IDS[which]} > .list_item", has_text=assignment)


def click_and_wait(page, which: str, assignment: str, button: str, then: str,
                   timeout_ms: float = 120_000) -> None:
    """Click the row's button (Fetch / Submit / Fetch Feedback) and wait until the row appears
    in the list ``then``; an nbgrader error dialog or error text fails with its message."""
    r = row(page, which, assignment)
    r.wait_for(timeout=timeout_ms)
    r.locator("button", has_text=re.compile(rf"^{re.escape(button)}$")).click()
    deadline = time.monotonic() + timeout_ms / 1000
    while time.monotonic() < deadline:
        dialog = page.locator(".jp-Dialog")
        if dialog.count():
            raise AssertionError(f"{button}: {dialog.first.inner_text()}")
        text = page.locator("#assignments").inner_text()
        if "Error " in text and ("Error fetching" in text or "Error submitting" in text):
            raise AssertionError(f"{button}: {text}")
        if row(page, then, assignment).count() and not page.locator(
                "#assignments button[disabled]").count():
            return
        page.wait_for_timeout(300)
    raise TimeoutError(f"{button} {assignment}: no row in {then} after "
                       f"{timeout_ms / 1000:g} s:\n{page.locator('#assignments').inner_text()}")


def open_fetched_notebook(page, assignment: str, notebook: str) -> None:
    """Expand the downloaded assignment and open its notebook from the list."""
    r = row(page, "fetched", assignment)
    r.locator("a.assignment-notebooks-link").click()
    r.locator(".nested_list_item a", has_text=notebook).click()
    page.wait_for_selector(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook .jp-Cell")
    dialog = page.locator(".jp-Dialog .jp-Dialog-button.jp-mod-accept")
    try:  # a kernel choice, if JupyterLab asks: take its default
        dialog.wait_for(timeout=1500)
        dialog.first.click()
    except Exception:  # noqa: BLE001 - no dialog is the usual case
        pass


def replace_cell(page, function: str, source: str) -> None:
    """Replace the solution cell that defines ``function`` by ``source``, typed into its
    editor (select all, then insert the text as one input, as a paste would)."""
    panel = page.locator(".jp-NotebookPanel:not(.lm-mod-hidden)")
    cell = panel.locator(".jp-CodeCell", has_text=f"def {function}(")
    cell = cell.filter(has_text="NotImplementedError")
    assert cell.count() == 1, f"{cell.count()} stub cells define {function}"
    editor = cell.locator(".cm-content")
    editor.click()
    page.keyboard.press("Control+a")
    page.keyboard.insert_text(source)
    page.keyboard.press("Escape")  # command mode


def save_notebook(page) -> None:
    page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook").click(
        position={"x": 5, "y": 5})
    page.keyboard.press("Control+s")
    page.wait_for_timeout(500)


def view_feedback(page, assignment: str, notebook: str) -> str:
    """Click the submitted row's "(view feedback)" link (the file browser goes to the
    feedback folder), open the notebook's feedback HTML and return its text."""
    r = row(page, "submitted", assignment)
    r.locator("a", has_text="view feedback").first.click()
    item = page.locator(".jp-DirListing-item", has_text=f"{notebook}.html")
    item.first.wait_for(timeout=60_000)
    item.first.dblclick()
    frame = page.frame_locator(".jp-HTMLViewer:not(.lm-mod-hidden) iframe").first
    heading = frame.locator("h4", has_text="Score:").first
    heading.wait_for(timeout=60_000)
    return frame.locator("body").inner_text()
