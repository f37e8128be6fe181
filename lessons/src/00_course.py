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
# 3. present a lesson as slides (RISE in the notebook, or an offline deck);
# 4. open a released exercise, work on it and validate it before you hand it in;
# 5. read the "✓" result lines and the "check yourself" blocks for what they are: self-checks.

# %% [markdown] slideshow={"slide_type": "notes"}
# Run this lesson live on the projector in the first session. Everything here is mechanics; the
# mathematics starts in lesson 01. Make sure everybody gets the interactive figure working before
# moving on: it is the one thing that depends on the student's setup.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The course in three layers
#
# * **Lessons** (`NN_topic.ipynb`): explanation, a SymPy derivation of every formula, the same
#   result computed with the numeric `splinelab` library, and an interactive figure.
# * **Exercises** (the `exercises/` folder): graded notebooks, one per topic, marked automatically.
# * **The library** (`import splinelab as sl`): what the lessons and exercises call. Its exact
#   twin `splinelab.symbolic` derives every matrix with SymPy, and the two are kept in agreement.
#
# The lecture notes the course grew from contain some wrong formulas. The lessons derive
# everything and say where the notes are wrong, so trust a derivation over a formula sheet.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## JupyterLab basics
#
# * Open `00_course.ipynb` from the file browser on the left (you are reading it).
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
from splinelab.lesson import check, check_close, check_equal

print("splinelab", sl.__version__)

# %% [markdown] slideshow={"slide_type": "notes"}
# `%matplotlib widget` selects the ipympl backend: figures become live widgets in the page
# instead of static pictures. Without it nothing can be dragged.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Result lines are self-checks
#
# A lesson proves what it claims. Under a derivation you will see lines like
# "✓ the blending functions sum to one": each is a claim the cell has just computed and
# checked. If a claim were false, the cell would stop with an error starting with "✗" and say
# what differed. In later lessons the code of these cells is collapsed (click the cell to
# open it); here it is shown once. Floats are compared with a tolerance, never with `==`:

# %% slideshow={"slide_type": "fragment"}
check(0.1 + 0.2 != 0.3, "0.1 + 0.2 is not exactly 0.3 in binary floats")
check_close(0.1 + 0.2, 0.3, "0.1 + 0.2 equals 0.3 up to rounding")
weights = sl.basis.bernstein(3, np.linspace(0.0, 1.0, 11))   # lesson 04
check_close(weights.sum(axis=1), np.ones(11),
            "at 11 parameters the Bézier weights sum to 1")
check(weights >= 0, "and none of them is negative there")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### How strong is a claim?
#
# A result line says exactly what its cell computed, no more. Above, the weights were computed
# at 11 parameters, so the line says "at 11 parameters"; that they are nonnegative and sum to
# 1 for *every* $t$ is a theorem, proved in lesson 04. When a lesson states a property it says
# how strong it is:
#
# * a **theorem**: proved (often in SymPy), or checked on a wide random sample;
# * a **sufficient condition**: it guarantees the property, but the property can hold without
#   it (the lesson shows such a case);
# * a **tendency**: often true, not always, stated with its measured frequency.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### What a failing claim looks like
#
# A claim that does not hold raises an error that starts with ✗ and names the difference:

# %% slideshow={"slide_type": "fragment"}
try:
    check_close(0.1 + 0.2, 0.4, "0.1 + 0.2 = 0.4")
except AssertionError as failure:
    print(failure)

# %% slideshow={"slide_type": "skip"} tags=["check"]
failed = False
try:
    check_equal(2 + 2, 5, "2 + 2 = 5")
except AssertionError:
    failed = True
check(failed, "a false claim stops the cell instead of printing ✓")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Interactive figures: drag and slide
#
# Below is the figure you will meet in lesson 03: a cubic curve with two red end points and two
# green tangent handles. Try:
#
# * **drag** a red point or a green diamond with the mouse (the zoom/pan toolbar is hidden on
#   purpose, so dragging always moves a point);
# * **move the `t` slider**: the black dot runs along the curve;
# * or, without a mouse, **Tab** into the figure: a ring marks the picked handle, Tab and
#   Shift+Tab pick another, the arrow keys move it (with Shift, ten times farther);
# * read the **readout** under the sliders: it shows the values the kernel currently holds.

# %% slideshow={"slide_type": "subslide"}
from splinelab.widgets import HermiteExplorer

demo = HermiteExplorer(p0=(0, 0), p1=(3, 0), v0=(2, 4), v1=(2, -4),
                       figsize=(6.0, 3.2))
demo

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### The same figure, driven from code
#
# Everything you can do with the mouse, code can do too: setting a slider's `value` runs the
# same update as dragging its handle, and `drag` moves a point as the mouse would. A lesson uses
# this to prove that its figure shows what the text says:

# %% slideshow={"slide_type": "fragment"}
demo.controls["t"].value = 0.75      # move the slider from the kernel
demo.drag("points", 1, (3.0, 1.0))   # what a mouse drag of P1 does
print(demo.readout_text)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_close(demo.marker.get_xydata()[0], demo.curve(0.75), "the dot sits on the curve at t = 0.75")
check("t = 0.750" in demo.readout_text, "the readout shows t = 0.750")
check_close(demo.curve(1.0), [3.0, 1.0], "the curve follows its dragged end point: Q(1) = P1")
check_close(demo.curve(0.0), [0.0, 0.0], "the other end stays put: Q(0) = P0")
check("P1 = (3.000, 1.000)" in demo.readout_text, "the readout shows P1 = (3.000, 1.000)")

# %% [markdown] slideshow={"slide_type": "notes"}
# If the figure does not appear: the notebook must be opened in JupyterLab (not the classic
# notebook) with ipympl installed; the course's lab setup takes care of both. A blank white figure
# usually means a browser extension is blocking the widget; reload the page with the kernel
# running.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Slides
#
# Every cell of a lesson carries a slide type (open the right sidebar, the gear icon,
# "Slide Type"): **slide** starts a new slide, **subslide** a vertical sub-slide, **fragment**
# appears on the next key press, **skip** is hidden.
#
# To present a lesson live, click the **RISE** button in the notebook toolbar (or run
# "Render as slides" from the command palette, Ctrl+Shift+C). The slides are the notebook's
# cells and code runs in them, but interactive figures are not live in the slide view: show
# and drag them in the notebook itself.

# %% [markdown] slideshow={"slide_type": "notes"}
# Instructors: `make slides` runs every lesson and writes offline decks to
# `build/slides/NN_topic.slides.html` (reveal.js, MathJax and their helpers are copied into
# `build/slides/vendor/`, so the folder works from disk with no network). Interactive figures
# appear as pictures; press **Alt+S** in a deck for the speaker view with these notes. Decks skip
# the check cells. The instructor edition of the exercises, with solutions, is built with
# `make release` and never goes to students.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercises
#
# Your exercises are in the `exercises/` folder next to the lessons, one folder per exercise:
# `exercises/<name>/<name>.ipynb`, e.g. `exercises/hermite_basis/hermite_basis.ipynb`.
#
# * **Solution cells** say `# YOUR CODE HERE` above a `raise NotImplementedError()` line:
#   delete that line and write your answer.
# * Under each task a locked **grading cell** checks it and is worth points; each task is graded
#   on its own, so finished tasks count even when others are not.
# * More checks run at grading time than you see.

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Validate before you hand in
#
# 1. **Kernel → Restart Kernel and Run All Cells.** Every visible grading cell runs; a failing one
#    stops with an `AssertionError` that says what is wrong.
# 2. Click **Validate** in the notebook toolbar (nbgrader's validate button). It runs the whole
#    notebook in a fresh kernel and lists the grading cells that fail, or says it passed.
#    From a terminal in JupyterLab (File → New → Terminal) the same is
#    `nbgrader validate exercises/hermite_basis/hermite_basis.ipynb`.
# 3. Save the notebook (Ctrl+S) and hand it in the way your course tells you.

# %% [markdown] slideshow={"slide_type": "notes"}
# Try step 2 on the untouched exercise in the room: validation fails on every task, which shows
# students what a failing test looks like before they have written anything.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# Each lesson ends with questions like these. Answer them in your head (or on paper) first,
# then open the answers.
#
# 1. You ran cell 5, edited cell 3 and ran it again. Which state does the kernel hold?
# 2. Why does a lesson compare floats with a tolerance instead of `==`?
#
# <details><summary>Answers</summary>
#
# 1. Whatever ran last: cell 3's new definitions on top of cell 5's results. Restart and run
#    all to get a state that matches the page.
# 2. Floating-point arithmetic rounds; results that are equal mathematically differ in the last bits.
#
# </details>

# %% [markdown] slideshow={"slide_type": "subslide"}
# ## Check yourself (continued)
#
# 3. A result line starts with ✓. What does that tell you, and what would ✗ mean?
# 4. Validation passes. Are you guaranteed full marks?
#
# <details><summary>Answers</summary>
#
# 3. ✓: the claim was computed and holds for the values on the page. ✗: it does not hold; the
#    cell stops and says what differed.
# 4. No: validation runs only the visible checks; more run at grading time.
#
# </details>

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# There is no graded exercise for this lesson. Open the first one,
# `exercises/incremental_curves/incremental_curves.ipynb` (it goes with lesson 01), run it
# untouched and validate it, to see what failing checks look like before you start.
