"""The grader's untrusted-data layer: the answer wire, the message channel, answer kinds.

Each hostile input here is one a submission can send (it writes to the runner's pipe from its
own process): none may run code, raise out of the grader, or pass for a right answer.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

sp = pytest.importorskip("sympy")
from splinelab_course.grading import kinds  # noqa: E402
from splinelab_course.grading.sandbox import channel, wire  # noqa: E402

MARKER = Path("/tmp/splinelab_wire_rce")
PAYLOAD = f"__import__('pathlib').Path('{MARKER}').write_text('x')"
t = sp.Symbol("t")


@pytest.mark.parametrize("value", [
    sp.Matrix([[2, -2, 1, 1], [-3, 3, -2, -1]]), sp.ImmutableMatrix([[1, t]]),
    2 * t**3 - 3 * t**2 + 1, sp.Rational(-7, 3), sp.pi * sp.sqrt(2) * t, sp.exp(-t) * sp.sin(t),
    sp.Float("0.1", 30), sp.Function("f")(t), sp.oo, sp.Piecewise((t, t > 0), (0, True)),
    sp.Symbol("x", positive=True) ** sp.Rational(1, 3), sp.Derivative(t**2, t)])
def test_sympy_answers_survive_the_wire(value):
    data = json.loads(json.dumps(wire.encode(value)))
    wire.check(data)
    assert wire.decode(data) == value


def test_arrays_keep_dtype_and_shape():
    for a in (np.arange(6.0).reshape(2, 3, 1), np.zeros((4, 0, 1, 1)), np.array([True, False]),
              np.arange(5, dtype=np.int32), np.array([1 + 2j])):
        b = wire.decode(json.loads(json.dumps(wire.encode(a))))
        assert b.dtype == a.dtype and b.shape == a.shape and np.array_equal(a, b)


@pytest.mark.parametrize("data", [
    {"matrix": ["Matrix", 1, 1, [PAYLOAD]]},
    {"matrix": ["MutableDenseMatrix", 1, 1, [PAYLOAD]]},
    {"sympy": ["Add", [PAYLOAD, {"Integer": "1"}]]},
    {"sympy": ["sympify", [PAYLOAD]]},
    {"sympy": ["Function", [PAYLOAD]]},
    {"undef": [PAYLOAD, []]},
    {"symbol": ["x", {"__class__": True}]},
    {"S": "__class__"},
    {"splinelab": ["os", {}]},
    {"int": "9" * 5000},
    {"sympy": ["Pow", [{"symbol": ["t", {}]}, {"Integer": "1000000"}]]},
    {"ndarray": ["|O", [1], "AAAAAAAAAAA="]},
    {"ndarray": ["<f8", [10**9], "AAAAAAAAAAA="]},
    {"ndarray": ["<f8", [2], "!!!!AAAAAAAAAAAAAAAAAAAA"]},
    {"a": 1, "b": 2}, [1, 2], {"float": "1e400000"},
])
def test_hostile_data_is_refused_and_runs_nothing(data):
    MARKER.unlink(missing_ok=True)
    with pytest.raises(wire.WireError):
        wire.check(data)
    with pytest.raises(wire.WireError):
        wire.decode(data)
    assert not MARKER.exists()


def test_lookalike_classes_are_opaque():
    class Matrix(sp.MutableDenseMatrix):  # a subclass that names itself a SymPy matrix
        __module__ = "sympy.matrices"

    assert "opaque" in wire.encode(Matrix([[1]]))
    assert "opaque" in wire.encode(sp.MatrixSymbol("H", 2, 2))  # an honest, unsupported one
    assert isinstance(wire.decode(wire.encode(sp.MatrixSymbol("H", 2, 2))), wire.Opaque)


def test_limits():
    with pytest.raises(wire.WireError):
        wire.encode(np.zeros(wire.MAX_ITEMS + 1))
    deep = t
    for _ in range(wire.MAX_DEPTH + 2):
        deep = sp.sin(deep)
    with pytest.raises(wire.WireError):
        wire.encode(deep)


# ---------------------------------------------------------------------------- channel
def lines(*msgs) -> bytes:
    return b"".join((m if isinstance(m, bytes) else json.dumps(m).encode()) + b"\n"
                    for m in msgs)


def honest(n_questions=(0, 1)):
    seq, out = 0, []

    def m(**kw):
        nonlocal seq
        out.append(dict(kw, seq=seq))
        seq += 1

    for i, n in enumerate(n_questions):
        m(event="begin", step=i)
        for q in range(n):
            m(event="ask", step=i, q=q)
            m(event="answer", step=i, q=q, answer={"value": {"list": [1, 2.5]}})
        m(event="end", step=i, error=None, stdout="hi")
    m(event="done")
    return out


def test_an_honest_run_is_accepted_whole():
    ch = channel.Channel([0, 1])
    ch.feed(lines(*honest()))
    assert ch.done and [e["event"] for e in ch.events] == [
        "begin", "end", "begin", "ask", "answer", "end", "done"]


@pytest.mark.parametrize("forgery", [
    b"\xff\xfe not json", {"event": "flag"}, {"event": "begin"}, [1, 2], {"event": 7},
    {"event": "end", "step": 99999, "answers": 5},
    {"event": "answer", "seq": 4, "step": 1, "q": 0,
     "answer": {"value": {"sympy": ["Add", ["x"]]}}},
    {"event": "end", "seq": 1, "step": 0, "error": None, "stdout": ""},
])
def test_a_forged_message_is_a_flag_and_the_run_goes_on(forgery):
    msgs = honest()
    ch = channel.Channel([0, 1])
    ch.feed(lines(*msgs[:4], forgery, *msgs[4:]))
    flags = [e["flag"] for e in ch.events if e["event"] == "flag"]
    assert flags and all(f.startswith("forged message") for f in flags)
    assert ch.done  # the real runner's messages still count


def test_a_flood_is_bounded_and_flagged():
    ch = channel.Channel([0, 1])
    ch.feed(b"x" * (channel.MAX_LINE + 10) + b"\n")
    big = lines({"event": "flag", "seq": 0, "flag": "x" * 200})
    for _ in range(channel.MAX_KEPT // len(big) + 10):
        ch.feed(big)
    flags = {e["flag"].split(" (")[0] for e in ch.events if e["event"] == "flag"}
    assert "event flood" in flags and len(ch.events) < 10


# ---------------------------------------------------------------------------- kinds
@pytest.mark.parametrize("ref, got, ok", [
    (np.zeros((4, 2)), [[0.0, 1.0]] * 4, True),
    (np.zeros((4, 2)), np.zeros((4, 0, 1, 1)), False),
    (np.zeros((4, 2)), np.full((4, 2), np.nan), False),
    (np.zeros((4, 2)), "[[0, 0]] * 4", False),
    ([np.zeros((3, 2)), np.zeros((2, 2))], [np.zeros((3, 2)), np.zeros((2, 0, 1))], False),
    ([t**3, t], ["t**3", "t"], False),
    ([t**3, t], [t**3, t**2], True),
    (sp.zeros(4, 4), sp.MatrixSymbol("A", 4, 4), False),
    (sp.zeros(4, 4), sp.ones(4, 4), True),
    (1.5, np.float64(2), True), (1.5, float("nan"), False), (True, 1, False),
])
def test_an_answer_must_be_of_the_reference_kind(ref, got, ok):
    assert (kinds.mismatch(got, kinds.kind_of(ref)) is None) == ok


def _answering(n_steps: int, value: dict) -> bytes:
    """A run of ``n_steps`` test cells, one question each, every answer ``value``."""
    msgs = honest((1,) * n_steps)
    for m in msgs:
        if m["event"] == "answer":
            m["answer"] = {"value": value}
    return lines(*msgs)


def _too_large(ch) -> list[int]:
    """The steps whose answer was dropped as too large."""
    step, out = None, []
    for e in ch.events:
        step = e["step"] if e["event"] == "begin" else step
        if e["event"] == "flag" and e["flag"].startswith("answers too large"):
            out.append(step)
    return out


def test_answers_are_kept_as_compact_text_counted_as_kept(monkeypatch):
    """9E15 is 5 bytes as sent and 19 as kept: three answers of 600 of them fit MAX_KEPT as
    sent but not as kept; the one over is dropped (and flagged), the run goes on."""
    monkeypatch.setattr(channel, "MAX_KEPT", 30_000)
    big = {"list": [9e15] * 600}
    ch = channel.Channel([1, 1, 1])
    ch.feed(_answering(3, big).replace(b"9000000000000000.0", b"9E15"))
    assert ch.done and _too_large(ch) == [2]
    answers = [e["answer"] for e in ch.events if e["event"] == "answer"]
    assert all(isinstance(a, str) for a in answers)
    assert json.loads(answers[0]) == {"value": big} and "missing" in json.loads(answers[2])


def test_items_are_counted_across_the_runs_of_a_submission(monkeypatch):
    """Empty lists are 12 bytes each and 250 as objects: the allowance counts them as items, for
    all the runs of a submission together (a resumed run does not start afresh)."""
    monkeypatch.setattr(channel, "MAX_KEPT_ITEMS", 10_000)
    flood = {"list": [{"list": []}] * 2500}
    shared = channel.Allowance()
    first, resumed = channel.Channel([1, 1, 1], shared), channel.Channel([1, 1, 1], shared)
    first.feed(_answering(3, flood))
    resumed.feed(_answering(3, flood))
    assert _too_large(first) == [] and _too_large(resumed) == [1, 2]
    alone = channel.Channel([1, 1, 1])  # (an allowance of its own)
    alone.feed(_answering(3, flood))
    assert _too_large(alone) == []
