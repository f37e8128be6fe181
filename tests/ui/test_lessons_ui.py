"""Real browser: the lessons run in JupyterLab and lesson 03's explorer reacts to the mouse.

Headless Debian chromium (Playwright) against ``jupyter lab --allow-root`` on 127.0.0.1:

* lesson 03 (Hermite curves): Run -> Run All Cells, wait for the kernel to go idle and the
  canvas of ``explorer`` (a HermiteExplorer) to show a figure, drag the point P1 with
  the mouse, and check that the kernel saw the new position: its readout widget (written by
  the kernel) shows P1 at the data coordinates under the mouse, and the figure was redrawn and
  is not blank.
* every lessons/NN_*.ipynb: Run All Cells to the end with no error output; then, in the same
  page, axe-core (WCAG 2.0/2.1 A and AA rules) over the student edition's content (every
  output and rendered markdown cell, minus the speaker notes and instructor cells the student
  edition drops): no serious or critical violation; and every picture in an output has a
  non-empty alt text.

Screenshots and the browser console go to build/ui/.
"""

from __future__ import annotations

import json
import math
import re
import time

import nbformat
import pytest
from axe_audit import LAB_CONTENT, LAB_NOT_CONTENT, audit, failing, report

from splinelab_course import notebooks
from splinelab_course.browser import (
    ERROR_SELECTOR,
    LESSONS,
    STDERR_SELECTOR,
    is_blank,
    open_notebook,
    outputs,
    pixel_difference,
    run_all,
    save_and_read,
    saved_errors,
    wait_until_done,
    widget_errors,
)

HERMITE_HANDLES = {"P0", "P1", "R0", "R1"}
POINT = re.compile(r"^\s*(\w+) = \(\s*(-?[\d.]+),\s*(-?[\d.]+)\)")
DRAG_PX = (-45.0, -45.0)  # move P1 left and up, in CSS pixels (inside the axes: a drag past
#                           their edge is held 6% inside it, so the handle stays visible)


def lesson_files():
    return sorted(p.name for p in LESSONS.glob("[0-9][0-9]_*.ipynb"))


def lesson_03():
    names = [n for n in lesson_files() if n.startswith("03_")]
    return "03_hermite.ipynb" if "03_hermite.ipynb" in names else (names[0] if names else None)


def run_to_end(page, name: str, artifacts) -> dict:
    """Open a lesson, run all cells, fail with the error text if any cell errors."""
    t0 = time.monotonic()
    open_notebook(page, page.lab, name)
    run_all(page)
    progress = wait_until_done(page)
    elapsed = time.monotonic() - t0
    page.screenshot(path=str(artifacts / f"{name[:-6]}-run-all.png"), full_page=True)
    # JupyterLab draws an error with the stderr renderer, so the DOM alone cannot tell an
    # error from a warning: save the notebook from the browser and read its outputs.
    errors = saved_errors(save_and_read(page, page.lab.root_dir / name))
    errors += [f"cell {e['cell']}: {e['text']}" for e in outputs(page, ERROR_SELECTOR)]
    assert not errors, f"{name}: error output in the browser:\n" + "\n---\n".join(errors)
    broken = widget_errors(page)
    assert not broken, f"{name}: widgets failed to display: {broken}"
    assert progress["done"] == progress["total"], f"{name}: not every cell ran: {progress}"
    progress["seconds"] = elapsed
    progress["stderr"] = outputs(page, STDERR_SELECTOR)
    return progress


@pytest.fixture
def lab_page(page, lab):
    page.lab = lab
    return page


MARK_INSTRUCTOR_JS = """
(indices) => {
  const panel = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');
  const cells = [...panel.querySelectorAll('.jp-Notebook .jp-Cell')];
  for (const i of indices) cells[i].setAttribute('data-instructor-only', '');
  return cells.length;
}
"""

PICTURES_JS = """
() => {
  const panel = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');
  const cells = [...panel.querySelectorAll('.jp-Notebook .jp-Cell')];
  const where = n => cells.indexOf(n.closest('.jp-Cell'));
  const imgs = [...panel.querySelectorAll('.jp-OutputArea-output img')];
  return {
    pictures: imgs.length,
    without_alt: imgs.filter(i => !(i.getAttribute('alt') || '').trim()).map(where),
    bare_images: [...panel.querySelectorAll('.jp-OutputArea-output[data-mime-type^="image/"]')]
        .map(where),
  };
}
"""


def audit_student_content(page, name: str) -> tuple[list[dict], dict]:
    """axe over the lesson's outputs and rendered markdown, minus the cells the student edition
    drops (speaker notes, instructor cells); and the pictures in its outputs."""
    nb = nbformat.read(page.lab.root_dir / name, as_version=4)
    dropped = [i for i, c in enumerate(nb.cells) if notebooks.is_instructor_only(c)]
    assert page.evaluate(MARK_INSTRUCTOR_JS, dropped) == len(nb.cells)
    violations = audit(page, LAB_CONTENT, ["[data-instructor-only]", *LAB_NOT_CONTENT])
    return violations, page.evaluate(PICTURES_JS)


@pytest.mark.parametrize("name", lesson_files())
def test_lesson_runs_in_the_browser_without_errors(lab_page, name, artifacts):
    progress = run_to_end(lab_page, name, artifacts)
    print(f"{name}: {progress['total']} code cells ran in {progress['seconds']:.1f} s "
          f"(open + run all)")
    for s in progress["stderr"]:
        print(f"{name}: stderr in cell {s['cell']}: {s['text'][:300]}")
    t0 = time.monotonic()
    violations, pictures = audit_student_content(lab_page, name)
    if violations:
        print(report(name, violations))
    print(f"{name}: axe-core: {len(violations)} violation(s), {pictures['pictures']} "
          f"picture(s), audited in {time.monotonic() - t0:.1f} s")
    bad = failing(violations)
    assert not bad, f"{name}: serious or critical axe-core violations:\n" + report(name, bad)
    assert not pictures["without_alt"] and not pictures["bare_images"], (
        f"{name}: pictures without alt text in cells {pictures['without_alt']}, images "
        f"rendered without any in cells {pictures['bare_images']}")


FIND_EXPLORER_JS = """
(handles) => {
  const panel = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');
  for (const r of panel.querySelectorAll('.splinelab-readout-text')) {
    let keys = [];
    try { keys = Object.keys(JSON.parse(r.getAttribute('data-pixels'))); } catch (e) {}
    if (keys.length === handles.length && handles.every(h => keys.includes(h))) {
      const out = r.closest('.jp-OutputArea-output');
      if (out && out.querySelector('.splinelab-figure canvas')) {
        out.setAttribute('data-uitest', 'hermite-explorer');
        return true;
      }
    }
  }
  return false;
}
"""


def readout_state(box) -> tuple[str, dict[str, tuple[float, float]], dict[str, list[float]]]:
    """(active line, {label: data point}, {label: canvas pixel}) from the explorer readout."""
    el = box.locator(".splinelab-readout-text").first
    pixels = json.loads(el.get_attribute("data-pixels"))
    active = el.locator(".splinelab-active").inner_text().strip()
    points = {}
    for part in el.inner_text().replace("\n", ";").split(";"):
        m = POINT.match(part)
        if m:
            points.setdefault(m.group(1), (float(m.group(2)), float(m.group(3))))
    return active, points, pixels


def wait_not_blank(canvas, timeout_s: float = 60.0) -> bytes:
    deadline = time.monotonic() + timeout_s
    why = "never captured"
    while time.monotonic() < deadline:
        png = canvas.screenshot()
        blank, why = is_blank(png)
        if not blank:
            return png
        time.sleep(0.5)
    raise AssertionError(f"the explorer canvas stayed blank ({why})")


@pytest.mark.skipif(lesson_03() is None,
                    reason="lessons/03_hermite.ipynb is not in the checkout yet")
def test_lesson_03_drag_a_point_and_the_kernel_sees_it(lab_page, artifacts):
    page, name = lab_page, lesson_03()
    run_to_end(page, name, artifacts)

    assert page.evaluate(FIND_EXPLORER_JS, sorted(HERMITE_HANDLES)), (
        f"{name}: no HermiteExplorer output (explorer canvas + readout with handles "
        f"{sorted(HERMITE_HANDLES)}) found after Run All")
    box = page.locator("[data-uitest='hermite-explorer']")
    canvas = box.locator(".splinelab-figure canvas").last
    canvas.scroll_into_view_if_needed()
    before = wait_not_blank(canvas)
    (artifacts / "03-canvas-before.png").write_bytes(before)

    _, points, pixels = readout_state(box)
    assert {"P0", "P1"} <= set(points), f"readout does not list P0 and P1: {points}"
    # CSS pixels per data unit (equal aspect), from P0 and P1 as the kernel placed them
    (x0, y0), (x1, y1) = points["P0"], points["P1"]
    (u0, v0), (u1, v1) = pixels["P0"], pixels["P1"]
    scale = math.hypot(u1 - u0, v1 - v0) / math.hypot(x1 - x0, y1 - y0)
    assert scale > 1, f"P0 and P1 are drawn {scale:.3g} px per unit apart: bad pixels {pixels}"

    rect = canvas.bounding_box()
    css_w = page.evaluate("(c) => c.width / window.devicePixelRatio", canvas.element_handle())
    zoom = rect["width"] / css_w  # the canvas may be displayed scaled
    sx, sy = rect["x"] + u1 * zoom, rect["y"] + v1 * zoom
    dx, dy = DRAG_PX
    page.mouse.move(sx, sy)
    page.mouse.down()
    for k in range(1, 11):
        page.mouse.move(sx + dx * k / 10, sy + dy * k / 10)
        page.wait_for_timeout(40)
    page.wait_for_timeout(300)
    page.mouse.move(sx + dx, sy + dy)
    page.mouse.up()

    expected = (x1 + dx / (scale * zoom), y1 - dy / (scale * zoom))
    tol = 4.0 / (scale * zoom)  # a few pixels
    deadline = time.monotonic() + 30
    while True:
        active, now, _ = readout_state(box)
        got = now.get("P1")
        if got and math.dist(got, expected) <= tol and active.startswith("P1"):
            break
        if time.monotonic() > deadline:
            raise AssertionError(
                f"the kernel did not see the drag: readout says {active!r}, P1 = {got}, "
                f"expected P1 near ({expected[0]:.3f}, {expected[1]:.3f}) +- {tol:.3f} "
                f"(was ({x1:.3f}, {y1:.3f}))")
        page.wait_for_timeout(250)
    assert now["P0"] == points["P0"], "dragging P1 moved P0"

    page.wait_for_timeout(1000)  # let draw_idle's new image reach the canvas
    after = wait_not_blank(canvas)
    (artifacts / "03-canvas-after.png").write_bytes(after)
    changed = pixel_difference(before, after)
    assert changed > 0.002, f"the figure was not redrawn after the drag ({changed:.2%} changed)"
    errors = saved_errors(save_and_read(page, page.lab.root_dir / name))
    assert not errors, "errors after the drag:\n" + "\n".join(errors)
