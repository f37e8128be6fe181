"""The course's command line as the tests start it (``make`` starts the same)."""

import os
import sys
from pathlib import Path

COURSE_CLI = [sys.executable, "-m", "splinelab_course"]
ROOT = Path(__file__).resolve().parents[1]


def course_env(**extra: str) -> dict:
    """Its environment: this checkout's packages first, and this Python's bin on PATH (as
    the venv's make has it), with ``extra`` variables."""
    return dict(os.environ, PYTHONPATH=str(ROOT), PATH=os.pathsep.join(
        [str(Path(sys.executable).parent), os.environ.get("PATH", "")]), **extra)
