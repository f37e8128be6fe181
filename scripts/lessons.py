"""Build the lesson notebooks from their percent sources.

    python scripts/lessons.py            lessons/src/NN_topic.py -> lessons/NN_topic.ipynb
    python scripts/lessons.py --check    fail if a committed notebook differs from its source
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import notebooks  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
LESSONS = ROOT / "lessons"


def sources() -> list[Path]:
    return sorted((LESSONS / "src").glob("[0-9][0-9]_*.py"))


def pairs() -> list[tuple[Path, Path]]:
    return [(src, LESSONS / f"{src.stem}.ipynb") for src in sources()]


def main(argv: list[str]) -> int:
    check = "--check" in argv
    stale = notebooks.build(pairs(), check=check)
    if check and stale:
        print("out of date (run python scripts/lessons.py):", ", ".join(p.name for p in stale))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
