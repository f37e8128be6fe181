"""lessons/conftest.py makes nbval fail a lesson cell that shows a picture without alt text.

A notebook with a matplotlib figure under the inline backend and one under ipympl (both shown
by splinelab.figures once splinelab.lesson is imported) and a bare IPython Image is run with the
command `make test` uses for the lessons, next to a copy of the plugin: only the bare image
fails.
"""

from __future__ import annotations

import lesson_plugin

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
    returncode, out = lesson_plugin.run(tmp_path, "97_pictures.ipynb", PICTURES)
    assert returncode == 1, out
    assert "1 failed, 2 passed" in out, out
    assert "Cell 1" in out and "without alt text" in out, out
