"""Sharded grading (splinelab_course.grading.shards) gives exactly the unsharded results.

One released course gets four submissions of hermite_basis (the reference, the stub, a
partly wrong one and one that edited a test cell, which is flagged). It is graded once whole,
and once split by ``splinelab-course shard`` into two shards that are graded separately and merged
back by ``splinelab-course merge`` into a third copy of the course (the course volume of the
Kubernetes Job, deploy/grading-job.yaml): grades.csv, every grading.json and the gradebook's
scores must be the same. Conflicting duplicates are refused. Graded with ``--no-isolation``
(no grading users, so this never meets another grading run's users on the same machine).
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import subprocess
import zlib
from pathlib import Path

import pytest

pytest.importorskip("nbgrader")
from course_cli import COURSE_CLI  # noqa: E402
from test_grading import (  # noqa: E402
    FIXTURES,
    _copy_course,
    grading,
    load_fixture,
    make_submission,
    submit,
)

from splinelab_course.layout import Course  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
ASSIGNMENT = "hermite_basis"
TIMEOUT = "8"


def cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    res = subprocess.run([*COURSE_CLI, *args],
                         capture_output=True, text=True, timeout=900)
    if check:
        assert res.returncode == 0, res.stdout + res.stderr
    return res


def scores(course: Path) -> dict[str, float]:
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        return {s.student_id: s.score for s in gb.assignment_submissions(ASSIGNMENT)}


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    base = tmp_path_factory.mktemp("shards")
    (base / "released").mkdir()
    released = _copy_course(base / "released")
    grading.release(released, [ASSIGNMENT])
    source = Course(released).source(ASSIGNMENT)
    release_nb = Course(released).release(ASSIGNMENT)
    repl, _ = load_fixture(FIXTURES / ASSIGNMENT / "partial_constraint_only.py")
    edited = make_submission(release_nb, source, {})
    test_cell = next(c for c in edited.cells if c.metadata.get("nbgrader", {}).get("grade"))
    test_cell.source += "\n# (the student edited this test cell)"
    subs = {"ada": make_submission(release_nb, source, {}), "ben": None,
            "cy": make_submission(release_nb, source, repl), "dee": edited}
    for student, nb in subs.items():
        if nb is None:
            submit(released, student, ASSIGNMENT, text=release_nb.read_text())
        else:
            submit(released, student, ASSIGNMENT, nb)
    whole, volume = base / "whole", base / "volume"
    for d in (whole, volume):
        shutil.copytree(released, d)
    shards = [base / f"shard{k}" for k in range(2)]
    for k, d in enumerate(shards):
        cli("shard", "--course", str(volume), "--index", str(k), "--count", "2",
            "--into", str(d))
    for d in (whole, *shards):
        cli("autograde", "--course", str(d), "--no-isolation", "--timeout", TIMEOUT)
    merged = cli("merge", "--course", str(volume), *map(str, shards))
    return {"whole": whole, "volume": volume, "shards": shards, "students": set(subs),
            "merge_output": merged.stdout, "base": base}


def test_every_student_is_in_exactly_one_shard(graded):
    found = [sorted(p.name for p in (d / "submitted").iterdir()) for d in graded["shards"]]
    assert sorted(found[0] + found[1]) == sorted(graded["students"])
    assert found[0] and found[1], f"a shard is empty: {found} (pick other names)"
    assert not (graded["shards"][0] / "submitted").joinpath(found[1][0]).exists()


def test_merged_results_equal_the_unsharded_run(graded):
    whole, volume = graded["whole"], graded["volume"]
    assert (volume / "grades.csv").read_text() == (whole / "grades.csv").read_text()
    rows = {r["student"]: r for r in csv.DictReader((volume / "grades.csv").open())}
    assert set(rows) == graded["students"]
    # the four kinds are there: full, zero, partial, flagged
    assert float(rows["ada"]["score"]) == float(rows["ada"]["max_score"]) > 0
    assert float(rows["ben"]["score"]) == 0
    assert 0 < float(rows["cy"]["score"]) < float(rows["cy"]["max_score"])
    assert "modified test cell" in rows["dee"]["flags"] and not rows["ada"]["flags"]
    for student in graded["students"]:
        rel = Path("autograded", student, ASSIGNMENT, "grading.json")
        assert json.loads((volume / rel).read_text()) == json.loads((whole / rel).read_text())
        assert (volume / rel).with_name(f"{ASSIGNMENT}.ipynb").exists()
    assert scores(volume) == scores(whole)
    assert scores(volume)["ada"] > 0


def test_conflicting_duplicates_are_refused_and_nothing_is_written(graded):
    base, shard = graded["base"], graded["shards"][0]
    retried = base / "retried"
    shutil.copytree(shard, retried)
    student = sorted(p.name for p in (shard / "submitted").iterdir())[0]
    f = retried / "autograded" / student / ASSIGNMENT / "grading.json"
    row = json.loads(f.read_text())
    fresh = base / "fresh"
    shutil.copytree(graded["whole"], fresh, ignore=shutil.ignore_patterns(
        "autograded", "grades.csv"))
    # a retried pod with the same results is fine
    assert cli("merge", "--course", str(fresh), str(shard), str(retried)).returncode == 0
    row["score"] += 1
    f.write_text(json.dumps(row))
    before = (fresh / "grades.csv").read_text()
    res = cli("merge", "--course", str(fresh), str(shard), str(retried), check=False)
    assert res.returncode == 2
    assert f"{student}/{ASSIGNMENT}" in res.stderr and "score" in res.stderr, res.stderr
    assert (fresh / "grades.csv").read_text() == before


def test_shard_and_merge_reject_bad_arguments(graded, tmp_path):
    res = cli("shard", "--course", str(graded["whole"]), "--index", "2", "--count", "2",
              "--into", str(tmp_path / "x"), check=False)
    assert res.returncode == 2 and "index must be in 0..1" in res.stderr
    res = cli("merge", "--course", str(tmp_path), str(tmp_path / "nothing"), check=False)
    assert res.returncode == 2 and "has no autograded/" in res.stderr


def test_a_name_that_is_not_utf8_has_a_shard_like_any_other():
    """(A folder named b"bad\\xff" once stopped every shard: the name was encoded as UTF-8.)"""
    from splinelab_course.grading.shards import shard_of

    odd = os.fsdecode(b"bad\xff")
    assert shard_of(odd, 1) == 0
    assert {shard_of(odd, 7) for _ in range(3)} == {zlib.crc32(b"bad\xff") % 7}
