"""pytest plugin for the lessons (``pytest --nbval-lax lessons``): no cell may write to stderr,
and every picture a cell shows has a text alternative.

nbval in lax mode checks that every cell runs; a lesson must also run quietly, since a
warning or any other stderr text is what a student (and a deck) would show. After each
notebook cell runs, its outputs are read and any stderr stream fails the cell, and so does
a picture (``image/*`` output) without an ``<img alt>`` that is not empty in its HTML, the
form JupyterLab and the decks show (splinelab.figures).
"""

import re

import pytest

ALT = re.compile(r'<img\b[^>]*\balt="([^"]+)"')


def pictures_without_alt(outputs) -> list[str]:
    """The MIME bundles among ``outputs`` that show an image but give it no alt text."""
    bad = []
    for o in outputs or []:
        data = o.get("data", {})
        if not any(k.startswith("image/") for k in data):
            continue
        page = data.get("text/html", "")
        page = "".join(page) if isinstance(page, list) else page
        alt = ALT.search(page)
        if not (alt and alt.group(1).strip()):
            bad.append(str(data.get("text/plain", sorted(data)))[:200])
    return bad


@pytest.hookimpl(wrapper=True)
def pytest_runtest_call(item):
    result = yield
    nbval_cell = type(item).__name__ in ("IPyNbCell", "NbCellItem")
    outputs = getattr(item, "test_outputs", None) if nbval_cell else None
    noisy = [o.get("text", "") for o in outputs or []
             if o.get("output_type") == "stream" and o.get("name") == "stderr"]
    if noisy:
        raise AssertionError(f"{item.name} wrote warnings or other stderr output:\n"
                             + "".join(noisy)[:2000])
    bare = pictures_without_alt(outputs)
    if bare:
        raise AssertionError(f"{item.name} shows {len(bare)} picture(s) without alt text: {bare}")
    return result
