"""The course's command line as the tests start it (``make`` starts the same)."""

import sys

COURSE_CLI = [sys.executable, "-m", "splinelab_course"]
