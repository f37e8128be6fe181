"""``python -m splinelab_course <command> ...`` (the ``splinelab-course`` console script).

    lessons [--check]          lessons/src/NN_topic.py -> lessons/NN_topic.ipynb
    student [--out DIR]        the student's course root (make lab)
    slides [LESSON ...]        offline reveal.js decks in build/slides/ (make slides)
    deck-fit [DECK ...]        whether every slide of a deck fits 1280x720
    hub up|serve|down|grade|config|lessons
                               the course on one machine's JupyterHub (make hub; docs/deploy.md)
    build | release | autograde | feedback | shard | merge
                               the nbgrader course (make release, make autograde, make feedback)

``python -m splinelab_course <command> --help`` describes each command's options.
"""

from __future__ import annotations

import sys

COURSE_TOOLS = {"lessons", "student", "slides", "deck-fit", "hub"}
GRADING = {"build", "release", "autograde", "feedback", "shard", "merge"}


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] in ("-h", "--help") or argv[0] not in COURSE_TOOLS | GRADING:
        print(__doc__, file=sys.stderr if argv and argv[0] not in ("-h", "--help") else sys.stdout)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    command, rest = argv[0], argv[1:]
    # each command imports only what it needs (the grader's nbgrader, the decks' nbconvert)
    if command == "lessons":
        from . import lessons
        return lessons.main(rest)
    if command == "student":
        from . import editions
        return editions.main(["student", *rest])
    if command == "slides":
        from .slides import build
        return build.main(rest)
    if command == "deck-fit":
        from .slides import fit
        return fit.main(rest)
    if command == "hub":
        from .hub import commands as hub
        return hub.main(rest)
    from .grading import commands
    return commands.main(argv)


if __name__ == "__main__":
    sys.exit(main())
