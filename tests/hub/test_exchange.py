"""splinelab_course/hub/exchange.py on a stand-in exchange in a temporary directory (no hub
needed; the owner checks need root to make a file another user's).
``test_student_attacks.py`` makes the same attacks on the running hub, as a real student."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
import yaml

from splinelab_course.hub import exchange

REPO = Path(__file__).resolve().parents[2]

ME = os.getuid()
OTHER = 65534  # nobody
A = "hw"
SECRET = "ab" * 32


def submission(inbound: Path, entry: str, files: dict[str, str], secret: str | None = SECRET,
               stamp: str = "2026-01-02 03:04:05.000000 UTC") -> Path:
    d = inbound / entry
    d.mkdir()
    for name, text in {**files, "timestamp.txt": stamp,
                       **({"submission_secret.txt": secret} if secret else {})}.items():
        (d / name).parent.mkdir(parents=True, exist_ok=True)
        (d / name).write_text(text)
    return d


@pytest.fixture
def course(tmp_path):
    (tmp_path / "inbound").mkdir()
    (tmp_path / "feedback").mkdir()
    return tmp_path


def test_only_regular_files_of_the_student_are_collected(course, tmp_path):
    secret_file = tmp_path / "passwords.txt"
    secret_file.write_text("root:hunter2\n")
    d = submission(course / "inbound", f"anna+{A}+2026-01-02 03:04:05.000000 UTC+r",
                   {f"{A}.ipynb": "{}", "data/points.csv": "1,2\n", "own.txt": "x"})
    (d / "notes.html").symlink_to(secret_file)
    (d / "linkdir").symlink_to(tmp_path)
    os.mkfifo(d / "pipe")
    os.link(d / "own.txt", d / "twin.txt")
    (d / ".ipynb_checkpoints").mkdir()
    (d / ".ipynb_checkpoints" / f"{A}-checkpoint.ipynb").write_text("{}")
    subs, refused = exchange.collect(course, A, {"anna": ME}, (f"{A}.ipynb",))
    assert sorted(subs["anna"].files) == ["data/points.csv", f"{A}.ipynb",
                                          "submission_secret.txt", "timestamp.txt"]
    why = {r.rsplit("/", 1)[-1] for r in refused}
    assert why == {"notes.html: symbolic link", "linkdir: symbolic link",
                   "pipe: not a regular file (device, fifo or socket)",
                   "own.txt: hard link", "twin.txt: hard link"}, refused


def test_the_latest_valid_submission_is_taken(course):
    inbound = course / "inbound"
    submission(inbound, f"anna+{A}+2026-01-01 00:00:00.000000 UTC+a", {f"{A}.ipynb": "old"})
    submission(inbound, f"anna+{A}+2026-01-02 00:00:00.000000 UTC+b", {f"{A}.ipynb": "new"})
    submission(inbound, f"anna+{A}+2026-01-03 00:00:00.000000 UTC+c", {f"{A}.ipynb": "x"},
               secret=None)  # forged without nbgrader's secret: refused, not a crash
    submission(inbound, f"anna+{A}+2026-01-04 00:00:00.000000 UTC+d", {"other.ipynb": "x"})
    submission(inbound, "anna+other+2026-01-05 00:00:00.000000 UTC+e", {f"{A}.ipynb": "x"})
    subs, refused = exchange.collect(course, A, {"anna": ME}, (f"{A}.ipynb",))
    assert subs["anna"].files[f"{A}.ipynb"] == b"new"
    assert [r.split(": ", 1)[1] for r in refused] == [
        "no regular file hw.ipynb", "no valid timestamp.txt and submission_secret.txt"]


@pytest.mark.skipif(os.geteuid() != 0, reason="needs root to make another user's folder")
def test_a_folder_in_another_students_name_is_refused(course):
    forged = submission(course / "inbound", f"anna+{A}+2026-01-09 00:00:00.000000 UTC+z",
                        {f"{A}.ipynb": "forged"})
    for p in [forged, *forged.iterdir()]:
        os.chown(p, OTHER, OTHER)
    (course / "inbound" / f"ben+{A}+x").symlink_to(forged)
    subs, refused = exchange.collect(course, A, {"anna": ME, "ben": OTHER})
    assert subs == {}
    assert any(r.endswith("names anna but is owned by nobody") for r in refused), refused
    assert any("not a directory" in r for r in refused), refused


def test_a_symlinked_inbound_is_not_followed(course, tmp_path):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (course / "inbound").rmdir()
    (course / "inbound").symlink_to(elsewhere)
    with pytest.raises(OSError):
        exchange.collect(course, A, {"anna": ME})


def test_feedback_is_released_under_nbgraders_name_and_not_through_links(course, tmp_path):
    page = tmp_path / "page.html"
    page.write_text("<p>score 3 / 4</p>")
    target = tmp_path / "victim"
    target.write_text("keep")
    name = exchange.feedback_name(SECRET, A)
    # nbgrader.utils.notebook_hash(secret=SECRET, notebook_id=A), worked out by hand
    import hashlib
    assert name == hashlib.md5((SECRET + A).encode()).hexdigest() + ".html"
    (course / "feedback" / f".{name}.tmp").symlink_to(target)  # a planted link is replaced
    assert exchange.release_feedback(course, {("anna", A): (SECRET, page)}) == [name]
    assert (course / "feedback" / name).read_text() == "<p>score 3 / 4</p>"
    assert target.read_text() == "keep"
    assert oct((course / "feedback" / name).stat().st_mode & 0o777) == "0o644"


@pytest.mark.skipif(os.geteuid() != 0, reason="needs root to make the students' files theirs")
def test_the_jobs_collector_command_refuses_every_hub_attack(tmp_path):
    """``splinelab-course hub collect``, the entry point the Kubernetes grading Job calls, on
    a stand-in exchange holding the attacks of the one-machine hub: a symbolic link to a
    secret, a hard link, a file of another owner, a folder forged in another student's name,
    a folder naming nobody on the roster, the notebook itself a link to the hidden tests.
    Positive control: the honest submission arrives byte for byte."""
    import json
    import subprocess
    import sys

    anna, ben = 60001, 60002
    course = tmp_path / "exchange" / "splinelab"
    (course / "outbound" / A).mkdir(parents=True)
    inbound = course / "inbound"
    inbound.mkdir()
    hidden = tmp_path / "source.ipynb"
    hidden.write_text('{"hidden": "tests"}')
    honest = '{"cells": ["anna"]}'
    d = submission(inbound, f"anna+{A}+2026-01-02 03:04:05.000000 UTC+r",
                   {f"{A}.ipynb": honest, "own.txt": "x", "root.txt": "planted"})
    (d / "notes.html").symlink_to(hidden)
    os.link(d / "own.txt", d / "twin.txt")
    forged = submission(inbound, f"anna+{A}+2026-01-09 00:00:00.000000 UTC+z",
                        {f"{A}.ipynb": "forged by ben"})
    b = submission(inbound, f"ben+{A}+2026-01-03 00:00:00.000000 UTC+q", {})
    (b / f"{A}.ipynb").symlink_to(hidden)
    ghost = submission(inbound, f"carl+{A}+2026-01-03 00:00:00.000000 UTC+q", {f"{A}.ipynb": "x"})
    for top, uid in ((d, anna), (forged, ben), (b, ben), (ghost, ben)):
        for p in [top, *top.rglob("*")]:
            os.lchown(p, uid, uid)
    os.chown(d / "root.txt", 0, 0)
    roster = tmp_path / "roster.json"
    roster.write_text(json.dumps({"anna": anna, "ben": ben}))
    into = tmp_path / "course"
    # the Job's own command, its pod's paths moved here
    job = yaml.safe_load((REPO / "deploy" / "kubernetes" / "grading-job.yaml").read_text())
    [step] = [c for c in job["spec"]["template"]["spec"]["initContainers"]
              if c["name"] == "collect"]
    here = {"python": sys.executable, "/srv/nbgrader/exchange": str(tmp_path / "exchange"),
            "/etc/splinelab/roster/students.json": str(roster), "/scratch/collected": str(into)}
    cmd = [here.get(w, w) for w in step["command"]]
    assert cmd[1:6] == ["-P", "-m", "splinelab_course", "hub", "collect"]
    assert not any(w.startswith(("/srv", "/etc", "/scratch")) for w in cmd), cmd
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=60, cwd=REPO)
    assert res.returncode == 0, res.stderr
    got = {str(p.relative_to(into / "submitted")) for p in (into / "submitted").rglob("*")
           if p.is_file()}
    assert got == {f"anna/{A}/{A}.ipynb", f"anna/{A}/submission_secret.txt",
                   f"anna/{A}/timestamp.txt"}, got
    assert (into / "submitted" / "anna" / A / f"{A}.ipynb").read_text() == honest
    report = (into / "collect-report.txt").read_text()
    for why in ("notes.html: symbolic link", "own.txt: hard link", "twin.txt: hard link",
                "root.txt: not the student's", f"names anna but is owned by {ben}",
                "carl+hw+2026-01-03 00:00:00.000000 UTC+q: no such student",
                "ben+hw+2026-01-03 00:00:00.000000 UTC+q: no regular file hw.ipynb"):
        assert why in report, (why, report)
    assert "hidden" not in "".join(p.read_text() for p in into.rglob("*") if p.is_file())
    # a roster that gives a student root's uid (or is not a name -> uid map) is refused
    roster.write_text(json.dumps({"anna": 0}))
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=60, cwd=REPO)
    assert res.returncode != 0 and "--roster" in res.stderr


def test_the_jobs_feedback_release_needs_every_result_isolated(tmp_path):
    """``splinelab-course hub release-feedback`` (the Job's last root step) publishes the
    grader's page under nbgrader's name; with one result graded without isolation it
    releases nothing."""
    import hashlib
    import json
    import subprocess
    import sys

    course, ex = tmp_path / "graded", tmp_path / "exchange"
    (ex / "splinelab" / "feedback").mkdir(parents=True)
    for student, isolated in (("anna", True), ("ben", True)):
        (course / "autograded" / student / A).mkdir(parents=True)
        (course / "autograded" / student / A / "grading.json").write_text(
            json.dumps({"isolated": isolated}))
        (course / "feedback" / student).mkdir(parents=True)
        (course / "feedback" / student / f"{A}.html").write_text(f"<p>{student}</p>")
        (course / "submitted" / student / A).mkdir(parents=True)
        (course / "submitted" / student / A / "submission_secret.txt").write_text(
            student[0] * 32)
    cmd = [sys.executable, "-m", "splinelab_course", "hub", "release-feedback",
           "--exchange", str(ex), "--course", str(course)]
    (course / "autograded" / "ben" / A / "grading.json").write_text('{"isolated": false}')
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert res.returncode == 4 and "without isolation" in res.stderr
    assert list((ex / "splinelab" / "feedback").iterdir()) == []
    (course / "autograded" / "ben" / A / "grading.json").write_text('{"isolated": true}')
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert res.returncode == 0, res.stderr
    for student in ("anna", "ben"):
        name = hashlib.md5((student[0] * 32 + A).encode()).hexdigest() + ".html"
        assert (ex / "splinelab" / "feedback" / name).read_text() == f"<p>{student}</p>"
