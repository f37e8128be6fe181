# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.8
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown] slideshow={"slide_type": "slide"}
# # 00 · How to use this course
#
# **Objectives.** After this lesson you can
#
# 1. open the lessons in JupyterLab and run them top to bottom;
# 2. drive an interactive figure: drag points, move sliders, read the readout;
# 3. turn a lesson into slides, offline (`make slides`) or live (RISE);
# 4. fetch an exercise, work on it and check it with `nbgrader validate`;
# 5. read an `assert` cell and a "check yourself" block for what they are: self-checks.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: run this lesson live on the projector in the first session. Everything here
# is mechanics; the mathematics starts in lesson 01. Make sure everybody gets the
# interactive figure working before moving on; it is the one thing that depends on the
# browser.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The course in three layers
#
# * **Lessons** (`lessons/NN_topic.ipynb`): explanation, a SymPy derivation of every formula,
#   the same result computed with the numeric `splinelab` library, and an interactive figure.
# * **Exercises** (`exercises/`): graded notebooks, one per topic, automatically marked.
# * **The library** (`import splinelab as sl`): what the lessons and exercises call. Its
#   exact twin `splinelab.symbolic` derives every matrix with SymPy; tests check that the two
#   agree.
#
# The lecture notes the course grew from contain some wrong formulas. The lessons derive
# everything and say where the notes are wrong, so trust a derivation over a formula sheet.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## JupyterLab basics
#
# * Start it with `make lab` (it creates the virtual environment on first use) and open
#   `00_course.ipynb` from the file browser on the left.
# * A notebook is a list of **cells**: markdown (text) and code. **Shift+Enter** runs the
#   current cell and moves on; the number in `[ ]` on the left records the order things ran.
# * The kernel remembers what you ran, *in the order you ran it*. If things get confusing:
#   **Kernel → Restart Kernel and Run All Cells**. Each lesson runs top to bottom in well
#   under 20 seconds.
# * Run the next cell. It is the standard first cell of every lesson.

# %% slideshow={"slide_type": "fragment"}
# %matplotlib widget
import numpy as np
import splinelab as sl

print("splinelab", sl.__version__)

# %% [markdown] slideshow={"slide_type": "notes"}
# `%matplotlib widget` selects the ipympl backend: figures become live widgets in the page
# instead of static pictures. Without it nothing can be dragged.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Asserts are self-checks
#
# A cell that ends in `assert` checks a claim the lesson just made. If the claim is true the
# cell prints nothing extra; if it is false you get an `AssertionError`, loudly. The same
# cells run in the course's automatic tests (`make test` executes every lesson with nbval),
# so a lesson whose claims stop being true cannot go unnoticed.
#
# Floating-point results are compared with a tolerance (`np.isclose`, `np.allclose`), never
# with `==`:

# %% slideshow={"slide_type": "fragment"}
assert 0.1 + 0.2 != 0.3                         # binary floating point cannot hold 0.1 exactly
assert np.isclose(0.1 + 0.2, 0.3)               # so compare with a tolerance
ts = np.linspace(0.0, 1.0, 11)
weights = sl.basis.bernstein(3, ts)             # the cubic Bézier blending functions (met later)
assert np.allclose(weights.sum(axis=1), 1.0)    # they sum to one at every t

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Interactive figures: drag and slide
#
# Below is the figure you will meet in lesson 03: a cubic curve with two red end points and two
# green tangent handles. Try:
#
# * **drag** a red point or a green diamond with the mouse (the zoom/pan toolbar is hidden on
#   purpose, so dragging always moves a point);
# * **move the `t` slider**: the black dot runs along the curve;
# * read the **readout** under the sliders: it shows the values the kernel currently holds.

# %% slideshow={"slide_type": "-"}
from splinelab.widgets import HermiteExplorer

demo = HermiteExplorer(p0=(0.0, 0.0), p1=(3.0, 0.0), v0=(2.0, 4.0), v1=(2.0, -4.0))
demo

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The same figure, driven from code
#
# Everything you can do with the mouse, code can do too: setting a slider's `value` runs the
# same callback as dragging its handle. That is how the lessons test their own widgets:

# %% slideshow={"slide_type": "fragment"}
demo.controls["t"].value = 0.75                               # move the slider from the kernel
dot = demo.marker.get_xydata()[0]
assert np.allclose(dot, demo.curve(0.75))                     # the dot sits on the curve at t = 0.75
assert "t = 0.750" in demo.readout_text                        # and the readout says so

demo.drag("points", 1, (3.0, 1.0))                            # what a mouse drag of P1 does
assert np.allclose(demo.curve(1.0), (3.0, 1.0))               # the curve follows its end point
assert "P1 = (3.000, 1.000)" in demo.readout_text

# %% [markdown] slideshow={"slide_type": "notes"}
# If the figure does not appear: the notebook must be opened in JupyterLab (not the classic
# notebook) with ipympl installed; `make lab` takes care of both. A blank white figure usually
# means a browser extension is blocking the widget; reload the page with the kernel running.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Slides
#
# Every cell of a lesson carries a slide type (look at it in the right sidebar: the gear icon,
# "Slide Type"): **slide** starts a new slide, **subslide** a vertical sub-slide, **fragment**
# appears on the next key press, **notes** goes to the speaker view, **skip** is hidden.
#
# * **Offline decks**: `make slides` runs every lesson and writes
#   `build/slides/NN_topic.slides.html`. The decks load reveal.js, MathJax and their helpers
#   from `build/slides/vendor/`, so the folder works from disk with no network. Interactive
#   figures appear as pictures. Press **S** in the deck for the speaker view with the notes.
# * **Live presentation**: the `lab` extra installs *jupyterlab-rise*. In an open notebook click
#   the **RISE** button in the notebook toolbar (or run "Render as slides" from the command
#   palette, Ctrl+Shift+C). The slides are the live notebook: code runs and figures can be
#   dragged during the lecture.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercises (nbgrader)
#
# The exercises are an nbgrader course in `exercises/`.
#
# * Instructors write `exercises/source/<name>/<name>.ipynb` with the solutions in; `make release`
#   writes the student version to `exercises/release/<name>/<name>.ipynb`.
# * Students get that release version: each solution region is replaced by
#   `raise NotImplementedError()`, the visible test cells are locked, and hidden tests are
#   removed (they come back at grading time).
# * Check your work at any time with `nbgrader validate <name>.ipynb`: it runs the notebook and
#   the *visible* tests, and tells you which fail. Passing the visible tests is necessary, not
#   sufficient.
# * Hand in by placing the notebook in `exercises/submitted/<your-id>/<name>/`; `make autograde`
#   grades every hand-in (each test cell is worth points, so partial work earns partial credit)
#   and writes a CSV of grades.
#
# Here is what that release step does to the first exercise, run in memory:

# %% slideshow={"slide_type": "fragment"}
import nbformat
from pathlib import Path
from traitlets.config import Config
from nbgrader.preprocessors import ClearHiddenTests, ClearSolutions

course = next(p / "exercises" for p in [Path.cwd(), *Path.cwd().parents] if (p / "exercises").is_dir())
source = nbformat.read(course / "source" / "hermite_basis" / "hermite_basis.ipynb", as_version=4)
config = Config()
config.ClearSolutions.code_stub = {"python": "# YOUR CODE HERE\nraise NotImplementedError()"}
student, _ = ClearSolutions(config=config).preprocess(nbformat.from_dict(source), {})
student, _ = ClearHiddenTests().preprocess(student, {})
text_in = "\n".join(c.source for c in source.cells)
text_out = "\n".join(c.source for c in student.cells)
graded = [c.metadata["nbgrader"]["grade_id"] for c in source.cells
          if c.metadata.get("nbgrader", {}).get("grade")]
print("graded test cells:", graded)
assert "### BEGIN SOLUTION" in text_in and "### BEGIN SOLUTION" not in text_out
assert "raise NotImplementedError()" in text_out
assert "### BEGIN HIDDEN TESTS" not in text_out
assert len(graded) >= 2                                       # several cells: partial credit

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# Each lesson ends with questions like these. Answer them in your head (or on paper) first,
# then open the answers.
#
# 1. You ran cell 5, edited cell 3 and ran it again. Which state does the kernel hold?
# 2. Why does a lesson compare floats with `np.allclose` instead of `==`?
# 3. You want the deck for a lecture room without internet. Which command, and where is the result?
# 4. `nbgrader validate` passes. Are you guaranteed full marks?
#
# <details><summary>Answers</summary>
#
# 1. Whatever ran last: cell 3's new definitions on top of cell 5's results. Restart and run
#    all to get a state that matches the page.
# 2. Floating-point arithmetic rounds; results that are equal mathematically differ in the last bits.
# 3. `make slides`; open `build/slides/NN_topic.slides.html` (the folder is self-contained).
# 4. No: it runs only the visible tests; hidden tests run at grading time.
#
# </details>

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# Your first graded exercise comes with lesson 02: `exercises/source/hermite_basis` (student
# version under `exercises/release/hermite_basis/` after `make release`). For now, open it,
# run it, and run `nbgrader validate hermite_basis.ipynb` on the untouched release version to
# see what a failing check looks like.
