"""lessons/conftest.py makes nbval fail a lesson cell that writes a warning or other stderr.

A notebook with one quiet cell, one that warns and one that prints to stderr is run with the
same command `make test` uses for the lessons, next to a copy of the plugin.
"""

from __future__ import annotations

import lesson_plugin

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
    returncode, out = lesson_plugin.run(tmp_path, "97_noisy.ipynb", NOISY)
    assert returncode == 1, out
    assert "2 failed, 1 passed" in out, out
    assert "deprecated-marker" in out and "stderr-marker" in out
