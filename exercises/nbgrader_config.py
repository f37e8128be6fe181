"""nbgrader configuration of the splinelab course (this directory is the course root).

Layout: source/<assignment>/<assignment>.ipynb (instructor versions, built from
the jupytext source src/<assignment>.py by `python -m splinelab_course build`), release/ (student versions,
`make release`), submitted/<student>/<assignment>/ (hand-ins), autograded/ and
gradebook.db (written by `make autograde`, together with grades.csv).
"""

import os

c = get_config()  # noqa: F821  (provided by traitlets when nbgrader loads this file)

_here = os.path.dirname(os.path.abspath(__file__))

c.CourseDirectory.course_id = "splinelab"
c.CourseDirectory.root = _here
c.CourseDirectory.db_url = "sqlite:///" + os.path.join(_here, "gradebook.db")

# Every cell of a submission gets at most this many seconds; a cell that runs longer is
# interrupted, recorded as an error (its test earns 0) and grading moves on.
c.Execute.timeout = 20
c.Execute.interrupt_on_timeout = True

# Student versions: solutions become "raise NotImplementedError()", hidden tests vanish.
c.ClearSolutions.code_stub = {"python": "# YOUR CODE HERE\nraise NotImplementedError()"}
c.ClearSolutions.text_stub = "YOUR ANSWER HERE"
