"""What grading records: nbgrader's gradebook (the formgrader and nbgrader's tools read it) and
grades.csv (one row per submission, with the flags naming any tampering detected)."""

from __future__ import annotations

import csv
import json
import warnings
from pathlib import Path

from ..layout import EXERCISES, Course

CSV_FIELDS = ["student", "assignment", "score", "max_score", "status", "flags", "reason"]


def write_csv(course: Path, res: dict) -> None:
    """grades.csv: one row per submission; flags as "cell: flag; ..." ("" when clean); the
    reason of a submission that could not be graded (status ``error``)."""
    # (flags and reasons quote the student's process: a lone surrogate is written escaped)
    with open(Course(course).grades_csv, "w", newline="", errors="backslashreplace") as f:
        w = csv.writer(f)
        w.writerow(CSV_FIELDS)
        for (student, a), r in sorted(res.items()):
            flags = "; ".join(f"{cell}: {flag}" for cell, fl in r["flags"].items() for flag in fl)
            w.writerow([student, a, f"{r['score']:g}", f"{r['max_score']:g}", r["status"], flags,
                        r.get("error", "")])
    Course(course).protect()  # (every student's grade: the grader's alone)


def results(course: Path = EXERCISES) -> dict[tuple[str, str], dict]:
    """Per (student, assignment): what autograde recorded (score, max_score, status, flags,
    cells, messages)."""
    out = {}
    for path in sorted(Course(course).root.glob("autograded/*/*/grading.json")):
        student, a = path.parent.parent.name, path.parent.name
        if (Course(course).submitted(student, a)).exists():
            out[(student, a)] = json.loads(path.read_text())
    return out


def record(course: Path, results: dict) -> None:
    """Write the autograded scores into nbgrader's gradebook (nbgrader's tools read them)."""
    from nbgrader.api import Gradebook, MissingEntry

    with warnings.catch_warnings():  # nbgrader's own SQLAlchemy autoflush warnings
        warnings.simplefilter("ignore")
        _record(course, results, Gradebook, MissingEntry)


def _record(course, results, Gradebook, MissingEntry):
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        # one transaction for the batch: nbgrader's API commits after every call, and each
        # SQLite commit waits for the disk (three or more per submission were a third of the
        # batch's time)
        commit, gb.db.commit = gb.db.commit, gb.db.flush
        try:
            for (student, assignment), row in results.items():
                gb.update_or_create_student(student)
                try:
                    gb.update_or_create_submission(assignment, student)
                except MissingEntry:
                    continue
                for gid, score in row["cells"].items():
                    try:
                        g = gb.find_grade(gid, assignment, assignment, student)
                    except MissingEntry:
                        continue
                    g.auto_score = score
                gb.db.flush()
        finally:
            gb.db.commit = commit
        gb.db.commit()
