"""How the grader shares out judge runs (autograde._judge), with a stand-in for the jailed judge.

A judge run that ends before it judged everyone (it died, or ran out of time) is charged to
none of them: only a submission the judge cannot finish alone is failed "judge limit", and a
run gets no more captures than fit CAPTURES_MAX.
"""

from __future__ import annotations

import json
from queue import Queue
from types import SimpleNamespace

import nbformat
import pytest

pytest.importorskip("nbgrader")
from splinelab_course.grading import autograde, judge  # noqa: E402


@pytest.fixture
def judged(tmp_path, monkeypatch):
    """Judge ``answers`` (student -> answers text) with a stand-in judge that dies on more
    than three submissions at once and never finishes "sinks_alone"; return the verdicts and
    the students of each judge run."""
    runs = []

    def run_judge(folder, slot, timeout, isolate, server, quota):
        got = [key for key, _ in judge.read_captures(folder / ".grader" / "captures.json")]
        runs.append(got)
        if len(got) > 3:
            return {}
        return {s: {"c": {"passed": True, "message": ""}} for s in got
                if s != "sinks_alone"}

    monkeypatch.setattr(autograde.jail, "run_judge", run_judge)
    (tmp_path / "a.plan.json").write_text("{}")
    (tmp_path / "a.ipynb").write_text("{}")
    book = SimpleNamespace(name="a", released=nbformat.v4.new_notebook(),
                           source_path=tmp_path / "a.ipynb", points={"c": 1.0})
    slots: Queue = Queue()
    slots.put(0)

    def grade(answers: dict[str, str]):
        ran = {}
        for s, text in answers.items():
            (tmp_path / f"{s}.answers.json").write_text(text)
            ran[s] = {"answers": tmp_path / f"{s}.answers.json"}
        verdicts = autograde._judge(book, ran, tmp_path, 0, slots,
                                    SimpleNamespace(get=lambda slot: None), False)
        return verdicts, runs

    return grade


def test_only_a_submission_that_sinks_the_judge_alone_is_charged(judged):
    students = ["anna", "ben", "sinks_alone", "cleo", "dan", "eve"]
    verdicts, runs = judged({s: json.dumps({"c": [{"value": 1}]}) for s in students})
    limited = {s for s, v in verdicts.items() if v["c"].get("judge_limit")}
    assert limited == {"sinks_alone"} and set(verdicts) == set(students)
    assert runs[0] == students and ["sinks_alone"] in runs


def test_a_judge_run_gets_the_captures_that_fit(judged, monkeypatch):
    monkeypatch.setattr(autograde, "CAPTURES_MAX", 3000)  # (three of these, not four)
    big = json.dumps({"c": [{"value": "x" * 900}]})
    verdicts, runs = judged({f"s{i}": big for i in range(5)})
    assert runs == [["s0", "s1", "s2"], ["s3", "s4"]]
    assert not any(v["c"].get("judge_limit") for v in verdicts.values())
