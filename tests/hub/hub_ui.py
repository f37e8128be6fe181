"""Driving the hub with Playwright: log in, nbgrader's Assignment List, edit and save cells.

Selectors: JupyterHub's login form (``#username_input``, ``#password_input``,
``#login_submit``); JupyterLab 4's menu bar and notebook; nbgrader 0.9's Assignment List panel
(``#released_assignments_list``, ``#fetched_assignments_list``, ``#submitted_assignments_list``,
whose rows are ``.list_item`` with a Fetch / Submit / Fetch Feedback button).
"""

from __future__ import annotations

import re
import time

# the notebook on screen (JupyterLab may hide background tabs without lm-mod-hidden)
PANEL = ".jp-NotebookPanel:visible"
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


def open_menu(page, top: str):
    """Open a top-level menu (clicking again if a click closed an open one); its items."""
    items = page.locator(".lm-Menu-content .lm-Menu-itemLabel")
    for _ in range(3):
        page.locator(".lm-MenuBar-item",
                     has_text=re.compile(rf"^{re.escape(top)}$")).first.click()
        try:
            items.first.wait_for(timeout=5_000)
            return items
        except Exception:  # noqa: BLE001 - the click toggled a menu closed: click again
            continue
    raise TimeoutError(f"the {top} menu does not open")


def close_menus(page, attempts: int = 3) -> None:
    """Escape, then a click outside the menu, until no menu is open (a menu re-rendered
    while open, e.g. when nbgrader's settings arrive and change an item's visibility, can
    swallow an Escape)."""
    for i in range(attempts):
        if i == 0:
            page.keyboard.press("Escape")
        else:  # a press outside every menu closes it (Lumino): the menu bar's empty right
            page.mouse.click(page.viewport_size["width"] - 300, 12)
        try:
            page.locator(".lm-Menu").first.wait_for(state="hidden", timeout=5_000)
            return
        except Exception:  # noqa: BLE001 - still open: press again
            continue
    raise TimeoutError("the menu does not close")


def menu(page, top: str) -> list[str]:
    """Open a top-level menu and return its item labels (the menu is closed again)."""
    labels = [t.strip() for t in open_menu(page, top).all_inner_texts()]
    close_menus(page)
    return labels


def menu_command(page, top: str, label: str) -> None:
    """Click the menu bar's ``top`` menu, then its item labelled exactly ``label``."""
    open_menu(page, top)
    page.locator(".lm-Menu-content .lm-Menu-item", has=page.locator(
        ".lm-Menu-itemLabel", has_text=re.compile(rf"^{re.escape(label)}$"))).first.click()


PROMPTS_JS = """() => [...document.querySelectorAll(
    '.jp-NotebookPanel .jp-Notebook .jp-CodeCell .jp-InputArea-prompt')]
    .filter(p => p.offsetParent !== null).map(p => p.textContent.trim())"""


def run_all_cells(page, attempts: int = 3) -> None:
    """Run -> Run All Cells, until the kernel has taken the first cell (a click while the
    kernel is still connecting can be lost on a loaded machine)."""
    for _ in range(attempts):
        menu_command(page, "Run", "Run All Cells")
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            if any(re.search(r"\*|\d", p) for p in page.evaluate(PROMPTS_JS)):
                return
            page.wait_for_timeout(300)
    raise TimeoutError("Run All Cells did not start the notebook")


def open_assignment_list(page) -> None:
    """Nbgrader -> Assignment List, and wait until the three lists have loaded."""
    menu_command(page, "Nbgrader", "Assignment List")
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
    wait_notebook_ready(page)


def wait_notebook_ready(page, timeout_s: float = 120.0) -> None:
    """Wait for the notebook's cells and an idle kernel; if JupyterLab asks which kernel to
    start (a notebook without kernel metadata), take its default (Python 3)."""
    page.locator(f"{PANEL} .jp-Notebook .jp-Cell").first.wait_for()
    deadline = time.monotonic() + timeout_s
    accept = page.locator(".jp-Dialog .jp-Dialog-button.jp-mod-accept")
    idle = page.locator(f"{PANEL} .jp-Notebook-ExecutionIndicator[data-status='idle']")
    quiet = None
    while time.monotonic() < deadline:
        if accept.count():
            accept.first.click()
            quiet = None
        elif idle.count():
            quiet = quiet or time.monotonic()
            if time.monotonic() - quiet > 3:  # idle and no dialog for 3 s
                return
        page.wait_for_timeout(250)
    raise TimeoutError("the notebook's kernel did not become idle")


def replace_cell(page, function: str, source: str) -> None:
    """Replace the solution cell that defines ``function`` by ``source``, typed into its
    editor (select all, then insert the text as one input, as a paste would)."""
    panel = page.locator(PANEL)
    cell = panel.locator(".jp-CodeCell", has_text=f"def {function}(")
    cell = cell.filter(has_text="NotImplementedError")
    assert cell.count() == 1, f"{cell.count()} stub cells define {function}"
    editor = cell.locator(".cm-content")
    editor.click()
    page.keyboard.press("Control+a")
    page.keyboard.insert_text(source)
    page.keyboard.press("Escape")  # command mode


def save_notebook(page) -> None:
    page.locator(f"{PANEL} .jp-Notebook").click(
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
    frame = page.frame_locator(".jp-HTMLViewer:visible iframe").first
    frame.locator("#total").first.wait_for(timeout=60_000)  # the grader's page's total
    return frame.locator("body").inner_text()
