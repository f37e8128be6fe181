"""splinelab_course/hub/exchange.py on a stand-in exchange in a temporary directory (no hub
needed; the owner checks need root to make a file another user's).
``test_student_attacks.py`` makes the same attacks on the running hub, as a real student."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from splinelab_course.hub import exchange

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
