"""Build the lesson notebooks from their percent sources.

    python -m splinelab_course lessons         lessons/src/NN_topic.py -> lessons/NN_topic.ipynb
    python -m splinelab_course lessons --check fail if a committed notebook differs from its source
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import notebooks
from .layout import LESSONS


def sources(folder: Path = LESSONS) -> list[Path]:
    """The lesson sources ``folder/src/NN_topic.py``, in teaching order."""
    return sorted((Path(folder) / "src").glob("[0-9][0-9]_*.py"))


def pairs() -> list[tuple[Path, Path]]:
    return [(src, LESSONS / f"{src.stem}.ipynb") for src in sources()]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true",
                    help="fail if a committed notebook differs from its source")
    check = ap.parse_args(argv).check
    stale = notebooks.build(pairs(), check=check)
    if check and stale:
        print("out of date (run python -m splinelab_course lessons):",
              ", ".join(p.name for p in stale))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
