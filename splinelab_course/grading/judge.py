"""Plan and judge the hidden checks of an assignment in a clean process (no student code runs here).

A test cell stays ordinary Python with asserts (visible part and hidden part). Grading splits it:

1. ``plan`` runs the instructor notebook (reference solutions included) and records, per
   instructor code cell, every call the cell makes to a name the solution cells define, with
   its arguments as plain data (:mod:`.sandbox.wire`), and the value of every such name the
   cell reads without calling it. That list of questions, without the answers, is what the
   sandbox gets.
2. The sandbox (:mod:`.runner`) asks the student's code exactly those questions and
   sends back the answers as plain data.
3. ``judge`` runs the instructor's test cells again, here, with every student name bound to a
   stand-in that returns the student's recorded answer (or raises the student's recorded
   exception). The asserts therefore run on this process's own numpy, SymPy and splinelab,
   which student code never touched; a failing assert (or a student exception) fails the cell.

Usage (the grader calls these; paths are JSON files)::

    python -m splinelab_course.grading.judge plan SOURCE.ipynb PLAN.json [SOURCE PLAN ...]
    python -m splinelab_course.grading.judge judge SOURCE.ipynb PLAN.json CAPTURES.json RESULTS.json

CAPTURES.json holds JSON lines (:func:`read_captures`).
"""

from __future__ import annotations

import ast
import builtins
import functools
import json
import os
import sys
import traceback
import tracemalloc
from pathlib import Path

import numpy as np

from . import kinds
from .cells import nbg
from .sandbox import wire


class Notebook:
    """The cells of a notebook file, read as plain JSON (nbformat's validation is slow)."""

    class Cell:
        def __init__(self, d):
            src = d.get("source", "")
            self.source = "".join(src) if isinstance(src, list) else src
            self.cell_type, self.metadata = d["cell_type"], d.get("metadata", {})

    def __init__(self, path):
        self.cells = [self.Cell(c) for c in json.loads(Path(path).read_text())["cells"]]



def student_names(nb) -> set[str]:
    """Top-level names the solution cells define (functions, classes, assigned variables)."""
    names = set()
    for cell in nb.cells:
        if cell.cell_type != "code" or not nbg(cell).get("solution"):
            continue
        for node in ast.parse(cell.source).body:
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                names.add(node.name)
            elif isinstance(node, (ast.Assign, ast.AnnAssign, ast.AugAssign)):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                for t in targets:
                    names |= {n.id for n in ast.walk(t) if isinstance(n, ast.Name)}
    return names


@functools.lru_cache(maxsize=256)
def loaded_names(source: str) -> frozenset[str]:
    return frozenset(n.id for n in ast.walk(ast.parse(source)) if isinstance(n, ast.Name))


@functools.lru_cache(maxsize=256)
def compiled(source: str, name: str):
    """The code of a cell, compiled once per judge process (every submission runs it)."""
    return compile(source, name, "exec")


def imported_modules(nb) -> list[str]:
    mods = set()
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        for node in ast.walk(ast.parse(cell.source)):
            if isinstance(node, ast.Import):
                mods |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
                mods.add(node.module.split(".")[0])
    return sorted(mods)


def instructor_cells(nb):
    """(grade_id, source) of every code cell that is not a solution cell, in order."""
    return [(nbg(c).get("grade_id", f"cell{i}"), c.source) for i, c in enumerate(nb.cells)
            if c.cell_type == "code" and not nbg(c).get("solution")]


def run_cell(source: str, ns: dict, stand_ins: dict) -> None:
    """exec an instructor cell with student names replaced by stand-ins in ITS namespace only
    (student functions keep theirs, so calls between them are not intercepted)."""
    glb = dict(ns)
    glb.update(stand_ins)
    try:
        exec(compiled(source, "<check>"), glb)
    finally:  # names defined before a failing line stay defined, as in a notebook
        for k, v in glb.items():
            if k not in stand_ins:
                ns[k] = v


# ------------------------------------------------------------------------------ plan
MIN_CHAINED = 24  # characters of an answer's encoding before it counts as "chained"


class Recorder:
    """Stand-in for a solution function while planning: records each call as a question,
    with the reference answer's kind (:mod:`.kinds`). An argument that is (an item of) the
    reference's answer to an earlier question of the cell becomes ``{"answer_of": [k, i..]}``:
    the sandbox passes the student's own answer there, so a chained check (``step(step(m))``)
    never carries a reference answer into the sandbox."""

    def __init__(self, name, func, entries, produced):
        self.name, self.func, self.entries, self.produced = name, func, entries, produced

    def __call__(self, *args, **kwargs):
        entry = {"name": self.name, "kind": "call",
                 "args": chain(wire.encode(list(args)), self.produced),
                 "kwargs": chain(wire.encode(dict(kwargs)), self.produced)}
        if tracemalloc.is_tracing():  # the check measures this call's memory: so will the grader
            entry["trace_memory"] = True
        self.entries.append(entry)
        try:
            out = self.func(*args, **kwargs)
        except Exception as exc:
            entry["expect_raises"] = type(exc).__name__
            raise
        entry["answer_kind"] = kinds.kind_of(out)
        remember(out, len(self.entries) - 1, self.produced)
        return out


def remember(value, k: int, produced: dict) -> None:
    """Note the encodings of question k's answer and of its items (for :func:`chain`)."""
    try:
        data = wire.encode(value)
    except wire.WireError:
        return
    items = [([k], data)]
    for tag in ("tuple", "list"):
        if isinstance(data, dict) and tag in data and len(data[tag]) <= 16:
            items += [([k, i], x) for i, x in enumerate(data[tag])]
    for path, x in items:
        text = json.dumps(x)
        if len(text) >= MIN_CHAINED:
            produced.setdefault(text, path)


def chain(data, produced: dict):
    """``data`` with every part that is a remembered answer replaced by ``answer_of``."""
    if not produced or not isinstance(data, dict):
        return data
    path = produced.get(json.dumps(data))
    if path is not None:
        return {"answer_of": path}
    ((tag, arg),) = data.items()
    if tag in ("list", "tuple"):
        return {tag: [chain(x, produced) for x in arg]}
    if tag == "dict":
        return {tag: [[chain(k, produced), chain(v, produced)] for k, v in arg]}
    return data


def resolve(data, values: list):
    """Question data -> Python values, ``answer_of`` taken from ``values`` (the answers of
    this cell so far)."""
    if isinstance(data, dict) and len(data) == 1:
        ((tag, arg),) = data.items()
        if tag == "answer_of":
            if values is None:  # (only checking that the rest decodes)
                return None
            value = values[arg[0]]
            for i in arg[1:]:
                value = value[i]
            return value
        if tag in ("list", "tuple"):
            items = [resolve(x, values) for x in arg]
            return items if tag == "list" else tuple(items)
        if tag == "dict":
            return {resolve(k, values): resolve(v, values) for k, v in arg}
    return wire.decode(data)


def plan(source_nb) -> dict:
    """The questions each instructor cell asks of the solution names (see the module doc)."""
    names = student_names(source_nb)
    ns = {"__name__": "__main__"}
    cells = {}
    for cell in source_nb.cells:
        if cell.cell_type != "code":
            continue
        meta = nbg(cell)
        if meta.get("solution"):
            exec(compile(cell.source, "<solution>", "exec"), ns)
            continue
        gid = meta.get("grade_id")
        entries: list = []
        produced: dict = {}
        used = names & loaded_names(cell.source)
        stand_ins = {}
        for n in sorted(used):
            if n not in ns:
                continue
            if callable(ns[n]):
                stand_ins[n] = Recorder(n, ns[n], entries, produced)
            else:
                entries.append({"name": n, "kind": "value", "answer_kind": kinds.kind_of(ns[n])})
                remember(ns[n], len(entries) - 1, produced)
        run_cell(cell.source, ns, stand_ins)
        for e in entries:  # every question must survive the wire
            if e["kind"] == "call":
                resolve(e["args"], None)
        cells[gid] = entries
    forbidden = sorted({name for c in source_nb.cells
                        for name in c.metadata.get("grading", {}).get("forbidden", [])})
    return {"student_names": sorted(names), "modules": imported_modules(source_nb),
            "cells": cells, "forbidden": forbidden}


# ------------------------------------------------------------------------------ judge
class NoAnswer(Exception):
    """The submission gave no answer (it timed out, exited or was flagged before)."""


class StudentError(Exception):
    """Stands for an exception of a type the judge does not know by name."""


class WrongKind(NoAnswer):
    """The answer is not of the reference answer's kind (:mod:`.kinds`)."""


class Replay:
    """Stand-in for a student function: returns the recorded answers in order."""

    def __init__(self, name, state):
        self.name, self.state = name, state

    def __call__(self, *args, **kwargs):
        st = self.state
        i = st["next"]
        st["next"] += 1
        seen = {"name": self.name, "kind": "call", "args": wire.encode(list(args)),
                "kwargs": wire.encode(dict(kwargs))}
        j = st["calls"][i] if i < len(st["calls"]) else None
        if j is not None:
            for key in ("answer_kind", "trace_memory"):
                if key in st["entries"][j]:
                    seen[key] = st["entries"][j][key]
        st["seen"].append(seen)
        if j is None or asked_differs(st["entries"][j], self.name, args, kwargs, st["values"]):
            st["retry"] = True  # the question depends on an earlier answer: ask it next round
            raise NoAnswer("this check builds on one of your earlier answers, which differs "
                           "from the expected one")
        if j >= len(st["answers"]):
            raise NoAnswer(f"no answer recorded for {self.name}")
        got = st["answers"][j]
        st["last"] = (self.name, args, kwargs, got)
        value = answer(got, st, st["entries"][j].get("answer_kind"), args, kwargs)
        st["values"][j] = value
        return value


def asked_differs(asked, name, args, kwargs, values) -> bool:
    return asked["name"] != name or not same_question(asked, args, kwargs, values)


def answer(got, state=None, kind=None, args=(), kwargs=None):
    """The student's recorded answer as the check sees it: the value (if of the reference's
    kind), or the student's exception raised again."""
    if "peak" in got and tracemalloc.is_tracing():  # replay the call's measured peak memory
        held = bytearray(min(int(got["peak"]), 1 << 32))
        del held
    if "value" in got:
        try:
            value = wire.decode(got["value"])
        except wire.WireError as exc:
            raise NoAnswer(f"your answer could not be read ({exc})") from None
        why = kinds.mismatch(value, kind)
        if why:
            raise WrongKind(why)
        if "args_after" in got:
            # it changed its arguments: the check fails (a check that computes its expected
            # value after the call would otherwise compute it from what the call left there)
            name = state["last"][0] if state and state.get("last") else "the function"
            raise StudentError(f"your {name}(...) changed the arrays it was given; it must "
                               "leave its input as it is")
        return value
    if "raised" in got:
        name, msg = got["raised"]
        cls = getattr(builtins, name, None)
        exc = cls(msg) if isinstance(cls, type) and issubclass(cls, Exception) and \
            cls.__module__ == "builtins" else StudentError(f"{name}: {msg}")
        if state is not None:
            state["raised"] = exc
        raise exc
    raise NoAnswer(got.get("missing", "no answer"))


def same_question(asked, args, kwargs, values=None) -> bool:
    if (wire.encode(list(args)), wire.encode(dict(kwargs))) == (asked["args"], asked["kwargs"]):
        return True
    try:
        return close(resolve(asked["args"], values), list(args)) and \
            close(resolve(asked["kwargs"], values), dict(kwargs))
    except Exception:  # noqa: BLE001
        return False


def close(a, b) -> bool:
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(close(x, y) for x, y in zip(a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(close(a[k], b[k]) for k in a)
    if isinstance(a, (np.ndarray, float, np.floating)) or isinstance(b, (np.ndarray, float)):
        a, b = np.asarray(a), np.asarray(b)
        return a.shape == b.shape and bool(np.allclose(a, b, rtol=1e-9, atol=1e-12))
    return bool(a == b)


def describe(value, limit: int = 160) -> str:
    """A short, student-readable rendering of a value (no code)."""
    if isinstance(value, np.ndarray):
        if value.size <= 12:
            text = np.array2string(value, precision=4, suppress_small=True, separator=", ")
        else:
            text = f"an array of shape {value.shape}"
    elif isinstance(value, (list, tuple)) and len(value) > 6:
        text = f"a {type(value).__name__} of {len(value)} items"
    else:
        text = repr(value) if not hasattr(value, "free_symbols") else str(value)
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 1] + "…"


def call_text(name, args, kwargs) -> str:
    parts = [describe(a, 60) for a in args] + [f"{k}={describe(v, 60)}" for k, v in kwargs.items()]
    return f"{name}({', '.join(parts)})"


def explain(exc: BaseException, state, visible: bool) -> str:
    """What failed, in the student's terms: the check's own message, and the student's answer
    to the last question the check asked (never the check's code)."""
    if isinstance(exc, NoAnswer):
        head = str(exc)
    elif isinstance(exc, AssertionError):
        head = str(exc) or ("a check shown in the notebook failed" if visible
                            else "a further check (with other inputs than the notebook's) failed")
    elif isinstance(exc, StudentError) or type(exc).__name__ in dir(builtins):
        head = f"{type(exc).__name__}: {exc}"
    else:
        head = f"{type(exc).__name__}: {exc}"
    last = state.get("last")
    if last is None:
        return head
    if state.get("raised") is exc:  # the student's own exception: say only that
        head = ""
        exc = NoAnswer()
    name, args, kwargs, got = last
    if "value" in got:
        your = f"your {call_text(name, args, kwargs)} gave {describe(wire.decode(got['value']))}"
    elif "raised" in got:
        your = f"your {call_text(name, args, kwargs)} raised {got['raised'][0]}: {got['raised'][1]}"
    else:
        your = f"{call_text(name, args, kwargs)} gave no answer ({got.get('missing', '?')})"
    return f"{head}; {your}" if head and (not isinstance(exc, NoAnswer) or "value" in got) \
        else your


def judge_one(source_nb, the_plan: dict, capture: dict) -> dict:
    """{grade_id: {"passed": bool, "message": str}} for one submission's recorded answers."""
    while tracemalloc.is_tracing():  # (a check the last submission's answer broke off in
        tracemalloc.stop()           # may have left it on: its peaks would count here)
    names = set(the_plan["student_names"])
    ns = {"__name__": "__main__"}
    out = {}
    visible_src = capture.get("visible", {})
    own = capture.get("plan_cells", {})  # questions re-asked for this submission
    for gid, source in instructor_cells(source_nb):
        entries = own.get(gid, the_plan["cells"].get(gid, []))
        got = capture.get("answers", {}).get(gid, [])
        state = {"next": 0, "entries": entries, "answers": got, "values": [None] * len(entries),
                 "calls": [j for j, e in enumerate(entries) if e["kind"] == "call"],
                 "last": None, "seen": [], "retry": False}
        stand_ins = {n: Replay(n, state) for n in names & loaded_names(source)}
        refused = None
        for j, (e, a) in enumerate(zip(entries, got)):
            if e["kind"] == "value" and "value" in a:
                try:
                    state["values"][j] = stand_ins[e["name"]] = answer(a, kind=e.get(
                        "answer_kind"))
                except NoAnswer as exc:
                    refused = f"{e['name']}: {exc}"
        for e in entries[len(got):]:
            if e["kind"] == "value":
                stand_ins.pop(e["name"], None)
        if refused:
            out[gid] = {"passed": False, "message": refused}
            continue
        try:
            run_cell(source, ns, stand_ins)
            out[gid] = {"passed": True, "message": ""}
        except BaseException as exc:  # noqa: BLE001 (every failure fails the cell only)
            if isinstance(exc, (KeyboardInterrupt, SystemExit)):
                raise
            try:
                visible = _in_visible_part(exc, source, visible_src.get(gid))
                message = explain(exc, state, visible)
            except Exception as why:  # noqa: BLE001 (an answer the message cannot show)
                message = f"the check failed ({type(exc).__name__}; {type(why).__name__})"
            out[gid] = {"passed": False, "message": message[:2000]}
            if state["retry"]:
                out[gid]["retry"] = [e for e in entries if e["kind"] == "value"] + state["seen"]
    return out


def judge_safely(source_nb, the_plan: dict, capture: dict) -> dict:
    """judge_one, or every cell failed with the reason if judging itself failed."""
    try:
        return judge_one(source_nb, the_plan, capture)
    except (KeyboardInterrupt, SystemExit):
        raise
    except BaseException as exc:  # noqa: BLE001 (one submission's data never sinks the batch)
        return {gid: {"passed": False, "message": f"the check could not run on this answer "
                      f"({type(exc).__name__})"} for gid, _ in instructor_cells(source_nb)}


def read_captures(path: Path):
    """(key, capture) of each submission in a captures file: JSON lines, the first what all
    share (``{"visible": ...}``), then one ``[key, capture]`` per submission (so the judge
    holds one submission's answers at a time)."""
    with open(path) as f:
        shared = json.loads(f.readline())
        for line in f:
            key, capture = json.loads(line)
            yield key, dict(shared, **capture)


def jailed(fd: int, folder: Path) -> None:
    """The judge in its sandbox (:mod:`.sandbox.jail`, role "judge"): judge the submissions
    of ``folder``/captures.json in order, one JSON line per verdict on ``fd`` (the grader
    watches the pace: a submission that takes too long is flagged "judge limit")."""
    source = Notebook(folder / "source.ipynb")
    the_plan = json.loads((folder / "plan.json").read_text())
    for key, cap in read_captures(folder / "captures.json"):
        line = json.dumps({"key": key, "verdict": judge_safely(source, the_plan, cap)}) + "\n"
        data = line.encode()
        while data:
            data = data[os.write(fd, data):]
    os._exit(0)


def _in_visible_part(exc, source: str, visible: str | None) -> bool:
    """Did the failing line come from the part of the cell the student can see?"""
    if not visible:
        return False
    for frame in reversed(traceback.extract_tb(exc.__traceback__)):
        if frame.filename == "<check>":
            lines = source.splitlines()
            line = lines[frame.lineno - 1].strip() if 0 < frame.lineno <= len(lines) else ""
            hidden_start = source.find("### BEGIN HIDDEN TESTS")
            pos = sum(len(x) + 1 for x in lines[: frame.lineno - 1])
            return bool(line) and (hidden_start < 0 or pos < hidden_start)
    return False


def main(argv):
    if argv[0] == "plan":  # plan SOURCE OUT [SOURCE OUT ...]
        for src, dst in zip(argv[1::2], argv[2::2]):
            Path(dst).write_text(json.dumps(plan(Notebook(src))))
        return 0
    source = Notebook(argv[1])
    the_plan = json.loads(Path(argv[2]).read_text())
    results = {key: judge_safely(source, the_plan, cap)
               for key, cap in read_captures(Path(argv[3]))}
    Path(argv[4]).write_text(json.dumps(results))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
