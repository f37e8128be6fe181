"""Run every benchmarks/bench_*.py in turn (each prints its own ratio table)."""

from __future__ import annotations

import runpy
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def main() -> int:
    names = sys.argv[1:]
    for path in sorted(HERE.glob("bench_*.py")):
        if names and path.stem not in names:
            continue
        if not names and path.stem == "bench_ui":  # a browser run of its own: make bench-ui
            continue
        print(f"\n== {path.stem} ==", flush=True)
        runpy.run_path(str(path), run_name="__main__")
    return 0


if __name__ == "__main__":
    sys.exit(main())
