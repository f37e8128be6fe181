"""lessons/conftest.py makes nbval fail a hidden check cell that leaves an explorer changed.

A lesson-like notebook builds a HermiteExplorer, drives it in a visible cell (allowed: the
text describes what that cell does), then in three check cells: one inside
``Explorer.restoring()`` (passes), one that drags a point and does not put it back (fails),
one that moves the t slider and puts it back by hand but leaves another handle active
(fails: the readout names another handle). It runs with the command `make test` uses for the
lessons, next to a copy of the plugin.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import nbformat

from splinelab_course import notebooks

ROOT = Path(__file__).resolve().parents[1]

LESSON = """\
# %% slideshow={"slide_type": "slide"}
from splinelab.widgets import HermiteExplorer

e = HermiteExplorer(p0=(0, 0), p1=(3, 0), v0=(3, 3), v1=(3, -3))
e

# %% slideshow={"slide_type": "-"}
e.controls["t"].value = 0.75          # visible: the text says the dot moved

# %% slideshow={"slide_type": "skip"} tags=["check"]
with e.restoring():
    e.drag("points", 1, (2.5, 1.0))
    e.controls["t"].value = 0.25
    assert "P1 = (2.500, 1.000)" in e.readout_text

# %% slideshow={"slide_type": "skip"} tags=["check"]
e.drag("points", 1, (2.5, 1.0))       # check-cell-forgets-to-restore

# %% slideshow={"slide_type": "skip"} tags=["check"]
with e.restoring():
    pass
e.drag("tangents", 0, e.position("tangents", 0))    # same place, another active handle
"""


def test_a_check_cell_that_leaves_an_explorer_changed_fails(tmp_path):
    shutil.copy2(ROOT / "lessons" / "conftest.py", tmp_path / "conftest.py")
    nbformat.write(notebooks.reads(LESSON), tmp_path / "96_explorer.ipynb")
    proc = subprocess.run([sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-current-env",
                           "-p", "no:randomly", "-q", "-p", "no:cacheprovider", "--rootdir",
                           str(tmp_path), "96_explorer.ipynb"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=300)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, out
    assert "2 failed, 3 passed" in out, out
    assert "96_explorer.ipynb::Cell 3 - " in out and "96_explorer.ipynb::Cell 4 - " in out, out
    assert "HermiteExplorer #0: this check cell left it changed" in out, out
    assert "P1 = (3.000, 0.000); R0 = (3.000, 3.000); R1 = (3.000, -3.000)' -> " \
        "'P0 = (0.000, 0.000); P1 = (2.500, 1.000);" in out, out              # what it says
    assert "'P1 = (2.500, 1.000)' -> 'R0 = (3.000, 3.000)'" in out, out
