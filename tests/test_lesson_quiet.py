"""lessons/conftest.py makes nbval fail a lesson cell that writes a warning or other stderr.

A notebook with one quiet cell, one that warns and one that prints to stderr is run with the
same command `make test` uses for the lessons, next to a copy of the plugin.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import nbformat

from splinelab_course import notebooks

ROOT = Path(__file__).resolve().parents[1]

NOISY = """\
# %% slideshow={"slide_type": "slide"}
print("quiet-marker")

# %% slideshow={"slide_type": "-"}
import warnings
warnings.warn("deprecated-marker", DeprecationWarning)

# %% slideshow={"slide_type": "-"}
import sys
print("stderr-marker", file=sys.stderr)
"""


def test_a_cell_writing_to_stderr_fails(tmp_path):
    shutil.copy2(ROOT / "lessons" / "conftest.py", tmp_path / "conftest.py")
    nbformat.write(notebooks.reads(NOISY), tmp_path / "97_noisy.ipynb")
    proc = subprocess.run([sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-current-env",
                           "-p", "no:randomly", "-q", "-p", "no:cacheprovider", "--rootdir",
                           str(tmp_path), "97_noisy.ipynb"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=300)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, out
    assert "2 failed, 1 passed" in out, out
    assert "deprecated-marker" in out and "stderr-marker" in out
