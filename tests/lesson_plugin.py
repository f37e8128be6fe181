"""Run a notebook under the lessons' nbval plugin, as `make test` runs the lessons.

``run(tmp_path, name, source)`` writes the jupytext percent ``source`` as ``tmp_path/name``
next to a copy of ``lessons/conftest.py`` (the plugin that fails a cell showing a picture
without alt text or writing to stderr) and runs pytest's nbval on it in a subprocess; it
returns the exit status and the combined output.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import nbformat

from splinelab_course import notebooks

ROOT = Path(__file__).resolve().parents[1]


def run(tmp_path: Path, name: str, source: str) -> tuple[int, str]:
    shutil.copy2(ROOT / "lessons" / "conftest.py", tmp_path / "conftest.py")
    nbformat.write(notebooks.reads(source), tmp_path / name)
    proc = subprocess.run([sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-current-env",
                           "-p", "no:randomly", "-q", "-p", "no:cacheprovider", "--rootdir",
                           str(tmp_path), name],
                          cwd=tmp_path, capture_output=True, text=True, timeout=300)
    return proc.returncode, proc.stdout + proc.stderr
