"""The Makefile a user meets first: `make help` lists every target, `make clean` keeps a
student's course (build/course/, with the notebooks they edited) and says so."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.skipif(shutil.which("make") is None, reason="needs make")


def phony_targets() -> list[str]:
    text = (ROOT / "Makefile").read_text().replace("\\\n", " ")
    (line,) = re.findall(r"^\.PHONY:(.*)$", text, re.M)
    return line.split()


def test_make_help_lists_every_target():
    out = subprocess.run(["make", "-s", "-C", str(ROOT), "help"], capture_output=True,
                         text=True, check=True).stdout
    listed = set(re.findall(r"^\s+([a-z-]+(?: / [a-z-]+)?)\s", out, re.M))
    listed = {t for item in listed for t in item.split(" / ")}
    internal = {"help", "hub-env"}  # (help itself; the hub's environment, built by hub)
    missing = [t for t in phony_targets() if t not in listed | internal]
    assert missing == [], out


def test_make_clean_keeps_the_students_course(tmp_path):
    shutil.copy(ROOT / "Makefile", tmp_path / "Makefile")
    edited = tmp_path / "build" / "course" / "exercises" / "a" / "a.ipynb"
    edited.parent.mkdir(parents=True)
    edited.write_text("my answers")
    (tmp_path / "build" / "slides").mkdir()
    (tmp_path / "exercises" / "autograded").mkdir(parents=True)
    res = subprocess.run(["make", "-s", "-C", str(tmp_path), "clean"], capture_output=True,
                         text=True)
    assert res.returncode == 0, res.stderr
    assert edited.read_text() == "my answers"
    assert not (tmp_path / "build" / "slides").exists()
    assert not (tmp_path / "exercises" / "autograded").exists()
    assert "kept build/course/" in res.stdout
    subprocess.run(["make", "-s", "-C", str(tmp_path), "clean-course"], capture_output=True,
                   check=True)
    assert not edited.exists()
