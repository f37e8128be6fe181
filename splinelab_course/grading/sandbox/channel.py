"""The grader's end of the runner's message pipe: bounded, checked, never trusted.

The runner (runner.py) writes one JSON object per line; student code runs in the same process
and can write anything to the same pipe, so every line is data to check, not a report:

* a line is at most ``MAX_LINE`` bytes (a longer one is skipped, unread); a submission keeps
  at most ``MAX_KEPT`` bytes of accepted messages and ``MAX_KEPT_ITEMS`` decoded items (wire's
  count: every list, dict and array element, every SymPy node) of answers, all its runs
  together (an :class:`Allowance`: a resumed run does not start afresh), and none of the
  rejected messages (only their count). An answer is kept as its compact JSON text, counted
  as kept, so the grader's memory and the judge's captures do not grow with how the data
  was written (``9E15`` is 4 bytes sent, 18 as re-serialized; ``{"list":[]}`` is 12 bytes
  sent and 250 as Python objects);
* each message has the schema of its kind (``begin``, ``ask``, ``answer``, ``flag``, ``end``,
  ``done``) and the next sequence number ``seq``; a ``begin`` opens the next step, an
  ``answer`` answers the question last served, an ``end`` closes the open step; answers are
  checked with ``wire.check``;
* anything else (a malformed line, a message out of sequence, a second answer, an ``end`` for
  a step that is not open) is dropped and becomes the flag ``forged message`` on the current
  step (once per reason); more than ``MAX_REJECTED`` of them, or too many accepted bytes, are
  an ``event flood``; an answer in sequence but over the allowance is dropped (kept as
  missing) with the flag ``answers too large`` on its step. Nothing a message says raises here.

So a submission that forges messages can at most replace its own answers, and is flagged as
soon as the real runner's next message arrives out of sequence (from then on, the run's
messages no longer line up: the rest of the run counts as unanswered).
"""

from __future__ import annotations

import json

from . import wire

MAX_LINE = 8 << 20  # bytes of one message (the largest honest answer: 4.3 MB)
MAX_KEPT = 24 << 20  # bytes of messages kept per submission (answers as kept; honest: < 5 MB)
MAX_KEPT_ITEMS = 2_000_000  # decoded items of answers kept per submission (honest: < 420,000)
MAX_TEXT = 20_000  # characters of a step's stdout or error kept
MAX_FLAG = 300
MAX_REJECTED = 1000  # rejected messages before the run counts as a flood


class Allowance:
    """What the grader still keeps of one submission: bytes of messages, items of answers
    (one shared by the Channels of all its runs: a resumed run does not start afresh)."""

    def __init__(self):
        self.bytes, self.items = MAX_KEPT, MAX_KEPT_ITEMS


class Channel:
    """Parse and check a run's messages (see the module doc); ``feed`` bytes as they come.
    An accepted answer event's ``answer`` is its data while ``on_accept`` sees it, and its
    compact JSON text once ``feed`` is done with it."""

    def __init__(self, n_questions: list[int], allowance: Allowance | None = None):
        self.allowance = Allowance() if allowance is None else allowance
        self.n_questions = n_questions  # questions per step (0 for a student cell)
        self.seq = 0
        self.step = None  # the open step
        self.last = -1  # the last step begun
        self.served = 0  # questions of the open step served
        self.answered = 0
        self.done = False
        self.rejected = 0
        self.flood = False
        self.forged = False
        self._flagged: set[str] = set()
        self.events: list[dict] = []  # accepted messages, in order (+ the grader's own flags)
        self._line = bytearray()
        self._skipping = False

    # ------------------------------------------------------------------ bytes in
    def feed(self, data: bytes, on_accept=None) -> list[dict]:
        """Accepted messages completed by ``data`` (each passed to ``on_accept`` as soon as
        it is accepted, before the next one is read)."""
        out = []
        while data:
            nl = data.find(b"\n")
            chunk, data = (data, b"") if nl < 0 else (data[:nl], data[nl + 1:])
            if not self._skipping:
                if len(self._line) + len(chunk) > MAX_LINE:
                    self._skipping = True
                    self._line.clear()
                    self.flag_here("event flood (a message over the size limit)")
                else:
                    self._line += chunk
            if nl >= 0:
                if not self._skipping:
                    ev = self._accept(bytes(self._line))
                    if ev is not None:
                        out.append(ev)
                        if on_accept is not None:
                            on_accept(ev)
                        if ev["event"] == "answer":
                            self._keep(ev)
                self._line.clear()
                self._skipping = False
        return out

    def flag_here(self, text: str) -> None:
        """A flag of the grader's own on the current step (each text once per step)."""
        key = f"{self.last}:{text}"
        if key not in self._flagged:
            self._flagged.add(key)
            self.events.append({"event": "flag", "flag": text, "trusted": True})

    # ------------------------------------------------------------------ one message
    def _accept(self, line: bytes) -> dict | None:
        items = 0
        try:
            ev = json.loads(line)
            why = self._invalid(ev)
            if why is None and ev["event"] == "answer":
                items = answer_items(ev["answer"])
        except wire.WireError as exc:
            why = f"malformed answer: {exc}"
        except (ValueError, RecursionError):
            why = "not JSON"
        if why is None and ev["event"] != "answer" and len(line) > self.allowance.bytes:
            why = "over the limit"
        if why:
            self.forged = True
            self.rejected += 1
            if self.rejected > MAX_REJECTED or why == "over the limit":
                self.flag_here("event flood (more messages than the limit)")
            else:
                self.flag_here(f"forged message ({why})")
            return None
        self.seq += 1
        kind = ev["event"]
        if kind != "answer":
            self.allowance.bytes -= len(line)
        elif items > self.allowance.items:
            self._drop(ev)
        else:
            self.allowance.items -= items
        if kind == "begin":
            self.step, self.last, self.served, self.answered = ev["step"], ev["step"], 0, 0
        elif kind == "ask":
            self.served += 1
        elif kind == "answer":
            self.answered += 1
        elif kind == "end":
            ev = dict(ev, stdout=ev["stdout"][-MAX_TEXT:],
                      error=None if ev["error"] is None else ev["error"][-MAX_TEXT:])
            self.step = None
        elif kind == "done":
            self.done = True
        self.events.append(ev)
        return ev

    def _keep(self, ev: dict) -> None:
        """The answer as compact JSON text, charged to the allowance (or dropped)."""
        text = json.dumps(ev["answer"], separators=(",", ":"))
        if len(text) > self.allowance.bytes:
            self._drop(ev)
            text = json.dumps(ev["answer"], separators=(",", ":"))
        self.allowance.bytes -= len(text)
        ev["answer"] = text

    def _drop(self, ev: dict) -> None:
        ev["answer"] = {"missing": "the answers were too large to keep"}
        self.flag_here(f"answers too large (a submission's answers: at most {MAX_KEPT_ITEMS:,} "
                       f"items, {MAX_KEPT >> 20} MiB)")

    def _invalid(self, ev) -> str | None:
        """Why ``ev`` is not the message that may come next (None if it is)."""
        if not isinstance(ev, dict) or not isinstance(ev.get("event"), str):
            return "not a message"
        if ev.get("seq") != self.seq or type(ev.get("seq")) is not int:
            return "out of sequence"
        if self.done:
            return "after the end"
        kind, keys = ev["event"], set(ev)
        step = ev.get("step")
        if kind == "begin":
            if keys != {"event", "seq", "step"} or step != self.last + 1 or self.step is not None \
                    or type(step) is not int or step >= len(self.n_questions):
                return "unexpected begin"
            return None
        if kind == "flag":
            f = ev.get("flag")
            if keys != {"event", "seq", "flag"} or not isinstance(f, str) or len(f) > MAX_FLAG:
                return "malformed flag"
            return None
        if self.step is None and kind != "done":
            return f"{kind} outside a step"
        if kind == "ask":
            if keys != {"event", "seq", "step", "q"} or step != self.step or \
                    ev.get("q") != self.served or self.served != self.answered or \
                    self.served >= self.n_questions[self.step]:
                return "unexpected question request"
            return None
        if kind == "answer":
            if keys != {"event", "seq", "step", "q", "answer"} or step != self.step or \
                    ev.get("q") != self.answered or self.answered >= self.served:
                return "unexpected answer"
            return None
        if kind == "end":
            if keys != {"event", "seq", "step", "error", "stdout"} or step != self.step or \
                    not isinstance(ev["stdout"], str) or \
                    not (ev["error"] is None or isinstance(ev["error"], str)):
                return "unexpected end"
            return None
        if kind == "done":
            if keys != {"event", "seq"} or self.step is not None or \
                    self.last != len(self.n_questions) - 1:
                return "unexpected done"
            return None
        return f"unknown kind {kind[:20]!r}"


def answer_items(a) -> int:
    """The decoded items of an answer's data (WireError unless it is well formed)."""
    if not isinstance(a, dict):
        raise wire.WireError("not a mapping")
    keys = set(a)
    if keys == {"missing"} and isinstance(a["missing"], str):
        return 0
    if keys == {"raised"} and isinstance(a["raised"], list) and len(a["raised"]) == 2 and \
            all(isinstance(x, str) and len(x) <= 1000 for x in a["raised"]):
        return 0
    if "value" in a and keys <= {"value", "args_after"}:
        return sum(wire.check(a[k]) for k in keys)
    raise wire.WireError("unknown keys")
