"""``python -m splinelab_course.hub <command>``: the same as ``splinelab-course hub``."""

import sys

from .commands import main

sys.exit(main(sys.argv[1:]))
