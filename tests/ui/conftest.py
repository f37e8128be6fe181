"""Fixtures for the real-browser tests (``make test-ui``; ``make test`` ignores tests/ui).

One JupyterLab server per session on a free 127.0.0.1 port with a random token, rooted at a
temporary copy of lessons/ (exercises/ copied beside it as in the checkout, so the repo
stays clean); one headless Debian chromium driven
by the Playwright PyPI package (no ``playwright install``). Screenshots go to build/ui/.
``SPLINELAB_UI_LESSONS=DIR`` points the tests at another folder of NN_*.ipynb notebooks.
"""

from __future__ import annotations

import secrets
import shutil
from pathlib import Path

import pytest

from splinelab_course.browser import (
    ARTIFACTS,
    CHROMIUM,
    CHROMIUM_ARGS,
    LESSONS,
    JupyterLab,
    copy_checkout,
)

HERE = Path(__file__).resolve().parent


def pytest_collection_modifyitems(items):
    for item in items:
        if HERE in Path(str(item.fspath)).resolve().parents:
            item.add_marker(pytest.mark.ui)


@pytest.fixture(scope="session")
def artifacts() -> Path:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS


@pytest.fixture(scope="session")
def lesson_names() -> list[str]:
    return sorted(p.name for p in LESSONS.glob("[0-9][0-9]_*.ipynb"))


@pytest.fixture(scope="session")
def lab(tmp_path_factory):
    work = tmp_path_factory.mktemp("jupyterlab")
    if not list(LESSONS.glob("[0-9][0-9]_*.ipynb")):
        pytest.fail(f"no NN_*.ipynb lessons in {LESSONS}")
    root = copy_checkout(LESSONS, work / "checkout")
    server = JupyterLab(root, work, secrets.token_hex(16))
    yield server
    server.stop()
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    shutil.copy2(server.log_path, ARTIFACTS / "jupyter-lab.log")


@pytest.fixture(scope="session")
def browser():
    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} is missing: apt-get install -y chromium (Debian's build)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        yield b
        b.close()


@pytest.fixture
def page(browser, lab, artifacts, request):
    context = browser.new_context(viewport={"width": 1400, "height": 1000},
                                  device_scale_factor=1)
    context.set_default_timeout(60_000)
    pg = context.new_page()
    console: list[str] = []
    pg.on("console", lambda m: console.append(f"{m.type}: {m.text}")
          if m.type in ("error", "warning") else None)
    pg.on("pageerror", lambda e: console.append(f"pageerror: {e}"))
    pg.console_messages = console
    yield pg
    name = request.node.name.replace("/", "_").replace("[", "-").replace("]", "")
    try:
        pg.screenshot(path=str(artifacts / f"{name}-final.png"), full_page=True)
    except Exception:  # noqa: BLE001 - a screenshot must never hide the real failure
        pass
    (artifacts / f"{name}-console.log").write_text("\n".join(console) + "\n")
    context.close()
    lab.shutdown_kernels()
