"""lessons/conftest.py makes nbval fail a lesson cell that shows a picture without alt text.

A notebook with a matplotlib figure under the inline backend and one under ipympl (both shown
by splinelab.figures once splinelab.lesson is imported) and a bare IPython Image is run with the
command `make test` uses for the lessons, next to a copy of the plugin: only the bare image
fails.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import nbformat

from splinelab_course import notebooks

ROOT = Path(__file__).resolve().parents[1]

PICTURES = """\
# %% slideshow={"slide_type": "slide"}
# %matplotlib inline
import matplotlib.pyplot as plt
import splinelab.lesson
plt.plot([0, 1], [0, 1])

# %% slideshow={"slide_type": "-"}
import io
from IPython.display import Image, display
buf = io.BytesIO()
plt.figure().savefig(buf, format="png")
display(Image(buf.getvalue()))
plt.close("all")

# %% slideshow={"slide_type": "-"}
# %matplotlib widget
fig, ax = plt.subplots()
ax.set_title("widget-marker")
"""


def test_a_picture_without_alt_text_fails(tmp_path):
    shutil.copy2(ROOT / "lessons" / "conftest.py", tmp_path / "conftest.py")
    nbformat.write(notebooks.reads(PICTURES), tmp_path / "97_pictures.ipynb")
    proc = subprocess.run([sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-current-env",
                           "-p", "no:randomly", "-q", "-p", "no:cacheprovider", "--rootdir",
                           str(tmp_path), "97_pictures.ipynb"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=300)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, out
    assert "1 failed, 2 passed" in out, out
    assert "Cell 1" in out and "without alt text" in out, out
