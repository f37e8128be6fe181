"""The make targets an instructor and a student type, run as they run them.

A copy of the checkout (the files git tracks, with their timestamps, so make sees the
project's own environment as up to date and installs nothing) goes through
``make release`` -> two hand-ins -> ``make autograde`` -> ``make feedback``, and ``make lab``
is started and asked for its file list (the lessons and the released exercises). ``make slides``
and ``make hub`` are run by CI itself.
"""

from __future__ import annotations

import csv
import json
import os
import secrets
import shutil
import signal
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import nbformat
import pytest

from splinelab_course.browser import free_port

ROOT = Path(__file__).resolve().parents[2]
VENV = Path(sys.prefix)
ASSIGNMENT = "de_casteljau"

from test_grading import make_submission, nbgrader_cells  # noqa: E402

pytestmark = pytest.mark.skipif(
    not all((VENV / f".stamp-{x}").exists() for x in ("grading", "lab")) or shutil.which("make")
    is None, reason="runs inside the project's make-built environment (make test-ui)")


@pytest.fixture(scope="module")
def checkout(tmp_path_factory) -> Path:
    dest = tmp_path_factory.mktemp("clone") / "splinelab"
    files = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                           check=True).stdout.decode().split("\0")
    for name in filter(None, files):
        src = ROOT / name
        if src.is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)
    return dest


def make_command(checkout: Path, *targets: str, **variables) -> list[str]:
    """``make -C copy TARGET...`` on the project's environment, which make must never
    rebuild: the copy's pyproject.toml may be newer than a stamp, and an editable reinstall
    from the copy would point the environment at a temporary directory. ``-o`` marks the
    environment's files as old, so make takes them as they are."""
    keep = [f"-o{VENV / 'bin' / 'python'}"] + [f"-o{stamp}" for stamp in
                                               sorted(VENV.glob(".stamp-*"))]
    return ["make", "-C", str(checkout), *keep, *targets, f"VENV={VENV}",
            *(f"{k}={v}" for k, v in variables.items())]


@pytest.fixture(scope="module", autouse=True)
def environment_untouched():
    """The project's environment still imports splinelab from this checkout afterwards."""
    yield
    where = subprocess.run([sys.executable, "-c", "import splinelab; print(splinelab.__file__)"],
                           cwd="/", capture_output=True, text=True).stdout.strip()
    assert where.startswith(str(ROOT)), f"the environment now imports splinelab from {where}"


def make(checkout: Path, *targets: str, **variables) -> subprocess.CompletedProcess:
    proc = subprocess.run(make_command(checkout, *targets, **variables),
                          capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "pip" not in proc.stdout, "make reinstalled the environment: " + proc.stdout[-2000:]
    return proc


@pytest.fixture(scope="module")
def graded(checkout):
    course = checkout / "exercises"
    make(checkout, "release")
    released = course / "release" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb"
    source = course / "source" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb"
    for student, nb in [("honest", make_submission(released, source, {})),
                        ("blank", nbformat.read(released, as_version=4))]:
        target = course / "submitted" / student / ASSIGNMENT / f"{ASSIGNMENT}.ipynb"
        target.parent.mkdir(parents=True)
        nbformat.write(nb, target)
    make(checkout, "autograde")
    make(checkout, "feedback")
    with open(course / "grades.csv", newline="") as f:
        rows = {r["student"]: r for r in csv.DictReader(f) if r["assignment"] == ASSIGNMENT}
    total = sum(c.metadata.nbgrader["points"]
                for c in nbgrader_cells(nbformat.read(source, as_version=4), grade=True))
    return course, rows, total, source


def test_make_release_writes_every_assignment_without_solutions(checkout, graded):
    course = graded[0]
    sources = sorted(p.name for p in (course / "source").iterdir() if p.is_dir())
    released = sorted(p.name for p in (course / "release").iterdir() if p.is_dir())
    assert released == sources and len(sources) >= 15
    text = (course / "release" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb").read_text()
    assert "### BEGIN SOLUTION" not in text and "### BEGIN HIDDEN TESTS" not in text


def test_make_autograde_gives_full_marks_and_zero_with_no_flags(graded):
    _, rows, total, _ = graded
    assert float(rows["honest"]["score"]) == total > 0
    assert float(rows["blank"]["score"]) == 0
    assert rows["honest"]["flags"] == "" and rows["blank"]["flags"] == ""


def test_make_feedback_writes_a_page_per_student_without_hidden_tests(graded):
    course, _, total, source = graded
    hidden = [line.strip() for c in nbformat.read(source, as_version=4).cells
              if "### BEGIN HIDDEN TESTS" in c.source
              for line in c.source.split("### BEGIN HIDDEN TESTS", 1)[1].splitlines()
              if len(line.strip()) > 20 and "END HIDDEN" not in line]
    assert hidden, "the assignment has hidden tests to leak"
    for student in ("honest", "blank"):
        pages = list((course / "feedback" / student).rglob("*.html"))
        assert pages, f"no feedback page for {student}"
        html = pages[0].read_text()
        assert not [h for h in hidden if h in html], "feedback shows hidden test code"
    assert f"{total:g}" in (next((course / "feedback" / "honest").rglob("*.html"))).read_text()


def test_make_lab_serves_the_students_lessons_and_released_exercises(checkout, graded):
    port, token = free_port(), secrets.token_hex(16)
    env = dict(os.environ, JUPYTER_TOKEN=token)
    proc = subprocess.Popen(make_command(checkout, "lab", PORT=port), env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            start_new_session=True)
    try:
        listing = None
        deadline = time.monotonic() + 180
        while time.monotonic() < deadline and proc.poll() is None:
            try:
                url = f"http://127.0.0.1:{port}/api/contents/?token={token}"
                with urllib.request.urlopen(url, timeout=5) as r:
                    listing = {item["name"] for item in json.load(r)["content"]}
                break
            except OSError:
                time.sleep(1)
        assert listing is not None, proc.stdout.read1().decode(errors="replace")[-3000:] \
            if proc.poll() is not None else "make lab did not answer in 180 s"
        assert "exercises" in listing and not {"src", "source"} & listing
        assert len([n for n in listing if n.endswith(".ipynb")]) >= 20  # the lessons
        course = checkout / "build" / "course"
        assert (course / "exercises" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb").exists()
        assert not (course / "exercises" / "source").exists()
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/lab?token={token}",
                                    timeout=10) as r:
            assert r.status == 200
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
