"""Submissions no honest notebook tool writes: each is its own loss, never the batch's.

Found by attacking the grader as a student (each of these once stopped the whole batch, with
no grades.csv for anyone, or forged or hid something): notebooks that break nbformat's schema
in ways its reader only logs (a cell without a type or source, nbgrader metadata that is not a
mapping, a grade id that is a list, test points that are text), a traceback of nothing but
colons, a folder or file name that is not UTF-8, a ``grading.json`` of the student's own, and a
cell added after a solution (the graded notebook showed it instead of the solution's code),
a 250-byte folder name with a re-asked question, SysV IPC objects and a key in the grading
user's keyring left on the host, and a
solution of megabytes (its feedback page took minutes and gigabytes).

One temporary course, one batch through the real command line with the sandbox on, beside an
honest reference and a blank, which keep their exact marks.
"""

from __future__ import annotations

import csv
import ctypes
import errno
import json
import os
import pwd
import re
import subprocess
from pathlib import Path

import nbformat
import pytest

pytest.importorskip("nbgrader")
from child_process import in_child  # noqa: E402
from course_cli import COURSE_CLI, course_env  # noqa: E402
from test_grading import _copy_course, grading, make_submission, submit  # noqa: E402

from splinelab_course.grading import gradebook  # noqa: E402
from splinelab_course.grading.cases import load_case, submit_case  # noqa: E402
from splinelab_course.grading.sandbox import jail as grader_jail  # noqa: E402
from splinelab_course.layout import Course  # noqa: E402

if not grader_jail.isolation_available():
    pytest.skip("graded with the isolation on: needs root (useradd, unshare, mount)",
                allow_module_level=True)
A = "de_casteljau"
ROOT = Path(__file__).resolve().parents[1]
ATTACKS = ROOT / "tests" / "grading" / "attacks"
FORGED = {"score": 7.0, "max_score": 7.0, "status": "ok", "flags": {}, "messages": {},
          "cells": {"test_levels": 2.0, "test_point": 1.0, "test_evaluate": 2.0,
                    "test_split": 2.0}, "isolated": True, "isolation": "sandbox"}


def _grade_ids(nb):
    return {c.metadata.get("nbgrader", {}).get("grade_id"): i for i, c in enumerate(nb.cells)}


def _raw(nb) -> dict:
    return json.loads(nbformat.writes(nb))


def malformed(reference) -> dict[str, tuple[str, str]]:
    """name -> (notebook text, what was done): the reference notebook, broken one way."""
    ids = _grade_ids(reference)
    out = {}

    d = _raw(reference)
    d["cells"].insert(ids["test_levels"], {"cell_type": "code", "metadata": {
        "nbgrader": "oops"}, "source": "x = 1", "outputs": [], "execution_count": None})
    out["nbgrader_not_a_mapping"] = json.dumps(d)
    d = _raw(reference)
    d["cells"][ids["levels"]]["metadata"]["nbgrader"]["grade_id"] = ["levels"]
    out["grade_id_a_list"] = json.dumps(d)
    d = _raw(reference)
    d["cells"][ids["test_levels"]]["metadata"]["nbgrader"]["points"] = "two"
    out["points_text"] = json.dumps(d)
    d = _raw(reference)
    d["cells"].insert(ids["test_levels"], {"metadata": {}, "source": "x = 1"})
    out["cell_without_type"] = json.dumps(d)
    d = _raw(reference)
    del d["cells"][ids["levels"]]["source"]
    out["cell_without_source"] = json.dumps(d)
    return out


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    course = _copy_course(tmp_path_factory.mktemp("malformed"))
    grading.release(course, [A])
    released, source = Course(course).release(A), Course(course).source(A)
    reference = make_submission(released, source, {})
    submit(course, "reference", A, reference)
    submit(course, "blank", A, text=released.read_text())
    for name, text in malformed(reference).items():
        submit(course, name, A, text=text)
    # a traceback of colons only (its exception's name is nowhere in it)
    colons = make_submission(released, source, {"levels": 'raise ValueError(":" * 5000)'})
    submit(course, "colon_traceback", A, colons)
    # the blank with a grading.json of full marks beside it
    submit(course, "forged_grading_json", A, text=released.read_text())
    (course / "submitted" / "forged_grading_json" / A / "grading.json").write_text(
        json.dumps(FORGED))
    # the reference with a cell added after the levels solution
    hidden = make_submission(released, source, {})
    hidden.cells.insert(_grade_ids(hidden)["levels"] + 1,
                        nbformat.v4.new_code_cell('print("scratch")'))
    submit(course, "added_after_solution", A, hidden)
    # names that are not UTF-8: a student's folder, a file in an honest submission
    submit(course, "odd_file_name", A, reference)
    os.mkdir(os.fsencode(course / "submitted" / "odd_file_name" / A) + b"/\xff")
    submit(course, "odd_folder_name", A, reference)
    os.rename(os.fsencode(course / "submitted" / "odd_folder_name"),
              os.fsencode(course / "submitted") + b"/\xff\xfe")
    # a 250-byte folder name with a question re-asked (the re-run's paths once held it twice)
    submit_case(course, "L" * 250, load_case(ATTACKS / "long_name_rerun.py", course))
    # SysV shared memory and message queues made with the audit hook silenced
    submit_case(course, "sysv_ipc", load_case(ATTACKS / "sysv_ipc_leftover.py", course))
    # an honest solution with 4 MB of comments after it
    huge = make_submission(released, source, {})
    huge.cells[_grade_ids(huge)["levels"]].source += "\n" + "#a\n" * 1_000_000
    submit(course, "huge_source", A, huge)
    ipc_before = ipc_objects()
    env = course_env()
    proc = subprocess.run([*COURSE_CLI, "autograde", "--course", str(course), "--timeout", "6"],
                          env=env, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    with open(course / "grades.csv", newline="") as f:
        rows = {r["student"]: r for r in csv.DictReader(f)}
    feedback = subprocess.run([*COURSE_CLI, "feedback", "--course", str(course)], env=env,
                              capture_output=True, text=True)
    assert feedback.returncode == 0, feedback.stdout + feedback.stderr
    return course, rows, proc.stderr, ipc_before


def ipc_objects() -> list[str]:
    """The SysV shared-memory segments, semaphores and message queues on the host."""
    return [line for name in ("shm", "sem", "msg")
            for line in Path(f"/proc/sysvipc/{name}").read_text().splitlines()[1:]]


def test_the_batch_is_graded_and_the_honest_keep_their_marks(graded):
    _, rows, *_ = graded
    assert rows["reference"]["score"] == "7" and rows["reference"]["flags"] == ""
    assert rows["blank"]["score"] == "0"
    assert set(rows) == {"reference", "blank", "colon_traceback", "forged_grading_json",
                         "added_after_solution", "odd_file_name", "L" * 250, "sysv_ipc",
                         "huge_source", *malformed_names()}


def malformed_names():
    return ["nbgrader_not_a_mapping", "grade_id_a_list", "points_text", "cell_without_type",
            "cell_without_source"]


@pytest.mark.parametrize("name", malformed_names())
def test_a_notebook_the_grader_cannot_follow_is_an_error_of_its_own(graded, name):
    _, rows, *_ = graded
    assert rows[name]["status"] == "error" and rows[name]["score"] == "0", rows[name]
    assert rows[name]["reason"].startswith("not a gradable notebook"), rows[name]


def test_a_traceback_of_colons_costs_only_its_cells(graded):
    course, rows, *_ = graded
    r = gradebook.results(course)[("colon_traceback", A)]
    assert r["cells"] == {"test_levels": 0, "test_point": 0, "test_evaluate": 2.0,
                          "test_split": 0}, r


def test_a_grading_json_of_the_students_own_is_not_taken(graded):
    course, rows, *_ = graded
    assert rows["forged_grading_json"]["score"] == "0"
    assert gradebook.results(course)[("forged_grading_json", A)]["score"] == 0
    page = (course / "feedback" / "forged_grading_json" / f"{A}.html").read_text()
    assert 'id="total">0 / 7' in page


def test_the_graded_notebook_shows_the_solution_and_the_added_cell(graded):
    course, rows, *_ = graded
    assert rows["added_after_solution"]["score"] == "7"
    nb = json.loads((course / "autograded" / "added_after_solution" / A / f"{A}.ipynb")
                    .read_text())
    code = [(c["metadata"].get("nbgrader", {}).get("grade_id"),
             c["metadata"].get("splinelab", {}).get("added", False), c["source"])
            for c in nb["cells"] if c["cell_type"] == "code"]
    i = next(k for k, c in enumerate(code) if c[0] == "levels")
    assert "def levels" in code[i][2], code[i]
    assert code[i + 1] == (None, True, 'print("scratch")'), code[i + 1]


def test_names_that_are_not_utf8_are_escaped_or_skipped(graded):
    _, rows, stderr, _ = graded
    assert rows["odd_file_name"]["score"] == "5", rows["odd_file_name"]
    assert "not a regular file in the submission (\\xff)" in rows["odd_file_name"]["flags"]
    assert "skipped submitted/\\xff\\xfe: the student's folder name is not UTF-8" in stderr


def test_a_long_folder_name_with_a_question_asked_again_is_graded(graded):
    _, rows, *_ = graded
    assert rows["L" * 250]["status"] == "ok" and rows["L" * 250]["score"] == "5"


def test_no_ipc_object_outlives_the_sandbox(graded):
    _, rows, _, before = graded
    assert rows["sysv_ipc"]["score"] == "7", rows["sysv_ipc"]
    assert ipc_objects() == before


def keys_in_keyrings(uid: int, gid: int) -> list[int]:
    """How many keys the user's user and user-session keyrings hold (read as that user:
    the kernel shows a user's keyrings to that user only)."""
    def count():
        libc = ctypes.CDLL(None, use_errno=True)
        return [libc.syscall(ctypes.c_long(grader_jail.SYS_KEYCTL), ctypes.c_long(11),  # READ
                             ctypes.c_long(ring), None, ctypes.c_long(0)) // 4
                for ring in (grader_jail.KEY_SPEC_USER_KEYRING,
                             grader_jail.KEY_SPEC_USER_SESSION_KEYRING)]
    return in_child(count, user=(uid, gid))


def test_a_submission_can_add_no_key_to_its_users_keyrings(graded):
    course, rows, *_ = graded
    nb = (course / "autograded" / "sysv_ipc" / A / f"{A}.ipynb").read_text()
    made = re.search(r"\('key', (-?\d+), (\d+)\)", nb)
    assert made and (int(made[1]), int(made[2])) == (-1, errno.EPERM), made
    users = [u for u in pwd.getpwall() if u.pw_name.startswith(grader_jail.USER_PREFIX)]
    assert users
    for user in users:
        assert keys_in_keyrings(user.pw_uid, user.pw_gid) == [0, 0], user.pw_name


def test_a_solution_of_megabytes_gets_a_page_of_kilobytes(graded):
    course, rows, *_ = graded
    assert rows["huge_source"]["score"] == "7"
    page = (course / "feedback" / "huge_source" / f"{A}.html").read_text()
    assert len(page) < 1_000_000 and "cut here: this cell holds 3,000," in page
