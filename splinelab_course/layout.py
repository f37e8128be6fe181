"""Where the course lives: the checkout's folders and the nbgrader course's layout.

A course folder (``exercises/`` by default) is an nbgrader course: ``src/<a>.py`` (percent
sources), ``source/<a>/<a>.ipynb`` (built), ``release/<a>/`` (student versions),
``submitted/<student>/<a>/<a>.ipynb``, ``autograded/<student>/<a>/``, ``feedback/<student>/``,
``gradebook.db``, ``grades.csv`` and ``nbgrader_config.py``. :class:`Course` names each of them
once, so no other module spells the layout out.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

PACKAGE_ROOT = Path(__file__).resolve().parent.parent  # holds splinelab/ and splinelab_course/
REPO = PACKAGE_ROOT  # the checkout (lessons/, exercises/, build/ sit next to the packages)
LESSONS = REPO / "lessons"
EXERCISES = REPO / "exercises"
BUILD = REPO / "build"


@dataclass(frozen=True)
class Course:
    """An nbgrader course folder and the paths in it (like nbgrader's ``CourseDirectory``)."""

    root: Path = EXERCISES

    def __post_init__(self):
        object.__setattr__(self, "root", Path(self.root))

    @property
    def src(self) -> Path:
        return self.root / "src"

    @property
    def config(self) -> Path:
        return self.root / "nbgrader_config.py"

    @property
    def gradebook(self) -> Path:
        return self.root / "gradebook.db"

    @property
    def grades_csv(self) -> Path:
        return self.root / "grades.csv"

    # the instructor's side: hidden tests and solutions, every submission, every grade
    PRIVATE = ("src", "source", "submitted", "autograded", "feedback", "gradebook.db",
               "grades.csv")

    def protect(self) -> None:
        """Only the grader (root, or the instructor) may read the instructor's side: each of
        PRIVATE that exists is made 0700 (a folder) or 0600 (a file), and autograded/ and
        feedback/ are made so before anything is written in them (what a folder holds is
        then closed to everyone else whatever its own mode)."""
        for name in ("autograded", "feedback"):
            (self.root / name).mkdir(mode=0o700, exist_ok=True)
        for name in self.PRIVATE:
            p = self.root / name
            if p.exists():
                os.chmod(p, 0o700 if p.is_dir() else 0o600)

    def source(self, assignment: str) -> Path:
        """The instructor's notebook of ``assignment``."""
        return self.root / "source" / assignment / f"{assignment}.ipynb"

    def release(self, assignment: str) -> Path:
        """The released (student) notebook of ``assignment``."""
        return self.root / "release" / assignment / f"{assignment}.ipynb"

    def submitted(self, student: str, assignment: str) -> Path:
        """Where ``student``'s hand-in of ``assignment`` is read from."""
        return self.root / "submitted" / student / assignment / f"{assignment}.ipynb"

    def autograded(self, student: str, assignment: str) -> Path:
        """The folder the grader writes ``student``'s graded ``assignment`` into."""
        return self.root / "autograded" / student / assignment

    def feedback(self, student: str, assignment: str) -> Path:
        """The folder of ``student``'s feedback pages for ``assignment``."""
        return self.root / "feedback" / student / assignment

    def nbgrader_config(self):
        """The course's nbgrader_config.py as a traitlets ``Config`` (empty if it has none)."""
        from traitlets.config import Config, PyFileConfigLoader  # (only the tools that need it)

        config = Config()
        if self.config.exists():
            config.merge(PyFileConfigLoader(self.config.name, path=str(self.root)).load_config())
        return config

    def assignments(self) -> list[str]:
        """The assignments, one per percent source ``src/<a>.py``, sorted."""
        return sorted(p.stem for p in self.src.glob("*.py"))
