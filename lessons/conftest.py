"""pytest plugin for the lessons (``pytest --nbval-lax lessons``): no cell may write to stderr.

nbval in lax mode checks that every cell runs; a lesson must also run quietly, since a
warning or any other stderr text is what a student (and a deck) would show. After each
notebook cell runs, its outputs are read and any stderr stream fails the cell.
"""

import pytest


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
    return result
