"""Static reading of a lesson's check calls: how many instances a claim rests on, and
whether a check compares something with itself (CONTRIBUTING.md, "Checks").

A check is ``check(condition, claim)``, ``check_close(actual, expected, claim)`` or
``check_equal(actual, expected, claim)`` (splinelab.lesson). The helpers here read the code of a
lesson (its code cells joined in order) with :mod:`ast` and never run it.

*Breadth* of an expression: the number of instances it evaluates, as far as the code shows it:
``np.linspace(a, b, n)``, ``range(n)``, ``rng.normal(size=(n, 2))``, a literal list, a
comprehension over those (the product of its loops), a name (the breadth of what it was last
assigned, or of the ``for`` loop that appends to it), and for any other expression the largest
breadth among its parts. A symbolic claim (a SymPy call anywhere in the check's arguments or in
what they were assigned from) is a proof and needs no breadth.
"""

from __future__ import annotations

import ast
import re

CHECKS = {"check": 1, "check_close": 2, "check_equal": 2}      # index of the claim argument
UNIVERSAL = re.compile(r"\b(every|all|any|never|always)\b", re.I)
TENDENCY = re.compile(r"\b(tends?|tendency|usually|(?<!more )(?<!less )(?<!as )often"
                      r"|(?<!at )most)\b", re.I)          # not "more often", not "at most"
SAMPLE = 20            # a universal claim over fewer instances must say how many it covers
SYMBOLIC = {"sp", "sympy", "sls"}
SIZED = {"linspace": 2, "arange": None, "range": None, "normal": "size", "uniform": "size",
         "random": "size", "integers": "size", "choice": "size", "geomspace": 2, "logspace": 2}


def code_of(sources: list[str]) -> ast.Module:
    """One module from code cells (IPython magics dropped)."""
    lines = [ln for src in sources for ln in src.splitlines()
             if not ln.lstrip().startswith(("%", "!"))]
    return ast.parse("\n".join(lines))


def claim_text(node: ast.AST) -> str:
    """The literal text of a claim: string constants, f-string parts, concatenations."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    if isinstance(node, ast.JoinedStr):
        return "".join(claim_text(v) if not isinstance(v, ast.FormattedValue) else "{}"
                       for v in node.values)
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add):
        return claim_text(node.left) + claim_text(node.right)
    return "{}"


def _int(node):
    return node.value if isinstance(node, ast.Constant) and isinstance(node.value, int) else None


class Lesson:
    """The assignments and appending loops of one lesson, for breadth and tautology queries."""

    def __init__(self, module: ast.Module):
        self.module = module
        self.assigned: dict[str, list[tuple[int, ast.AST]]] = {}
        self.appended: dict[str, list[tuple[int, ast.AST]]] = {}
        for node in ast.walk(module):
            if isinstance(node, (ast.Assign, ast.AnnAssign, ast.AugAssign)):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                for target in targets:
                    for name in self._names(target):
                        self.assigned.setdefault(name, []).append((node.lineno, node.value))
            if isinstance(node, (ast.For, ast.comprehension)):
                body = node.body if isinstance(node, ast.For) else []
                for inner in (n for b in body for n in ast.walk(b)):
                    if (isinstance(inner, ast.Call) and isinstance(inner.func, ast.Attribute)
                            and inner.func.attr in ("append", "extend")
                            and isinstance(inner.func.value, ast.Name)):
                        self.appended.setdefault(inner.func.value.id, []).append(
                            (node.lineno, node.iter))
                    if isinstance(inner, ast.AugAssign) and isinstance(inner.target, ast.Name):
                        self.appended.setdefault(inner.target.id, []).append(
                            (node.lineno, node.iter))
                    if isinstance(inner, ast.Assign):
                        for t in inner.targets:
                            for name in self._names(t):
                                self.appended.setdefault(name, []).append(
                                    (node.lineno, node.iter))

    @staticmethod
    def _names(target):
        if isinstance(target, ast.Name):
            yield target.id
        elif isinstance(target, (ast.Tuple, ast.List)):
            for elt in target.elts:
                yield from Lesson._names(elt)

    def _last(self, table, name, line):
        before = [v for ln, v in table.get(name, []) if ln <= line]
        return before[-1] if before else None

    def symbolic(self, node: ast.AST, line: int, depth: int = 0) -> bool:
        """Does the expression (or what its names were assigned from) call SymPy?"""
        if depth > 6:
            return False
        for sub in ast.walk(node):
            if isinstance(sub, ast.Attribute) and isinstance(sub.value, ast.Name) \
                    and sub.value.id in SYMBOLIC:
                return True
            if isinstance(sub, ast.Name) and sub.id not in SYMBOLIC:
                value = self._last(self.assigned, sub.id, line)
                if value is not None and value is not node and self.symbolic(value, line,
                                                                             depth + 1):
                    return True
        return False

    def breadth(self, node: ast.AST, line: int, depth: int = 0) -> int:
        """How many instances the expression evaluates, as far as the code shows (≥ 1)."""
        if depth > 8 or node is None:
            return 1
        if isinstance(node, ast.Call):
            fname = node.func.attr if isinstance(node.func, ast.Attribute) else \
                node.func.id if isinstance(node.func, ast.Name) else ""
            if fname in SIZED:
                n = self._sized(node, SIZED[fname])
                if n:
                    return max(n, max((self.breadth(a, line, depth + 1) for a in node.args),
                                      default=1))
        if isinstance(node, (ast.List, ast.Tuple, ast.Set)):
            return max(len(node.elts), max((self.breadth(e, line, depth + 1) for e in node.elts),
                                           default=1))
        if isinstance(node, (ast.ListComp, ast.GeneratorExp, ast.SetComp, ast.DictComp)):
            n = 1
            for gen in node.generators:
                n *= self.breadth(gen.iter, line, depth + 1)
            inner = node.elt if not isinstance(node, ast.DictComp) else node.value
            return n * self.breadth(inner, line, depth + 1)
        if isinstance(node, ast.Name):
            value = self._last(self.assigned, node.id, line)
            loops = [it for ln, it in self.appended.get(node.id, []) if ln <= line]
            n = self.breadth(value, line, depth + 1) if value is not None else 1
            for it in loops[-1:]:
                n = max(n, self.breadth(it, line, depth + 1))
            return n
        return max((self.breadth(c, line, depth + 1) for c in ast.iter_child_nodes(node)),
                   default=1)

    @staticmethod
    def _sized(call: ast.Call, where):
        if where == "size":
            for kw in call.keywords:
                if kw.arg == "size":
                    v = kw.value
                    if _int(v):
                        return _int(v)
                    if isinstance(v, ast.Tuple) and _int(v.elts[0]):
                        return _int(v.elts[0])
            return None
        if where is None:                               # range(n), range(a, b), arange(n)
            args = [_int(a) for a in call.args]
            if len(args) == 1 and args[0] is not None:
                return args[0]
            if len(args) >= 2 and None not in args[:2]:
                return args[1] - args[0]
            return None
        return _int(call.args[where]) if len(call.args) > where else \
            next((_int(kw.value) for kw in call.keywords if kw.arg == "num"), None)

    def checks(self):
        """(line, function name, argument nodes, claim node) of every check call, except
        those inside a ``try`` that catches the failure (a lesson showing a failing check)."""
        shown = {id(n) for t in ast.walk(self.module) if isinstance(t, ast.Try)
                 and any("CheckFailed" in ast.dump(h) or "AssertionError" in ast.dump(h)
                         for h in t.handlers)
                 for b in t.body for n in ast.walk(b)}
        for node in ast.walk(self.module):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) \
                    and node.func.id in CHECKS and len(node.args) > CHECKS[node.func.id] \
                    and id(node) not in shown:
                k = CHECKS[node.func.id]
                yield node.lineno, node.func.id, node.args[:k], node.args[k]

    # -- the two rules ------------------------------------------------------------------

    def weak_universal_claims(self) -> list[str]:
        """Claims saying every/all/any/never/always whose code is not symbolic, evaluates
        fewer than SAMPLE instances and whose text does not say how many it covers."""
        bad = []
        for line, _, args, claim in self.checks():
            text = claim_text(claim)
            if not UNIVERSAL.search(text):
                continue
            if any(self.symbolic(a, line) for a in args):
                continue
            n = max(self.breadth(a, line) for a in args)
            if n >= SAMPLE or re.search(r"\d|\{\}", text):   # sampled, or says what it covers
                continue
            bad.append(f"line {line}: {text!r} rests on {n} instance(s)")
        return bad

    def tendencies_without_frequency(self) -> list[str]:
        """Claims calling something a tendency (tends, tendency, usually, often, most) that do
        not print how often it was measured (a formatted value or a number)."""
        bad = []
        for line, _, _, claim in self.checks():
            text = claim_text(claim)
            if TENDENCY.search(text) and not re.search(r"\d|\{\}", text):
                bad.append(f"line {line}: {text!r} states a tendency without its frequency")
        return bad

    def tautologies(self) -> list[str]:
        """Checks that compare an expression with itself, with a constant expression of its
        own (arithmetic, no data), or ``len(x) <= k`` for an x that cannot exceed k."""
        bad = []
        for line, fname, args, claim in self.checks():
            text = claim_text(claim)
            sides = []
            if fname in ("check_close", "check_equal"):
                sides.append((args[0], args[1]))
            else:
                for cmp in (n for n in ast.walk(args[0]) if isinstance(n, ast.Compare)):
                    operands = [cmp.left, *cmp.comparators]
                    sides += list(zip(operands, operands[1:]))
                    for op, left, right in zip(cmp.ops, operands, operands[1:]):
                        if self._len_bounded(op, left, right, line):
                            bad.append(f"line {line}: {text!r}: len() bounded by construction")
            for left, right in sides:
                if ast.dump(left) == ast.dump(right):
                    bad.append(f"line {line}: {text!r}: the same expression on both sides")
                elif self._constant(left) and self._constant(right):
                    bad.append(f"line {line}: {text!r}: constants on both sides, nothing "
                               "measured")
                elif self._copied(left, right, line) or self._copied(right, left, line):
                    bad.append(f"line {line}: {text!r}: compared with the literal it was "
                               "assigned")
        return bad

    @staticmethod
    def _constant(node) -> bool:
        """Exact arithmetic on integer literals only: decided by reading, nothing measured
        (float literals are kept: a check may show how binary floats round)."""
        return not any(isinstance(n, (ast.Name, ast.Call, ast.Attribute, ast.Subscript))
                       or (isinstance(n, ast.Constant) and not isinstance(n.value, int))
                       for n in ast.walk(node))

    def _copied(self, name_node, literal, line) -> bool:
        if not isinstance(name_node, ast.Name) or not self._constant(literal):
            return False
        value = self._last(self.assigned, name_node.id, line)
        return value is not None and ast.dump(value) == ast.dump(literal) \
            and not self.appended.get(name_node.id)

    def _len_bounded(self, op, left, right, line) -> bool:
        if not (isinstance(left, ast.Call) and isinstance(left.func, ast.Name)
                and left.func.id == "len" and left.args and _int(right) is not None):
            return False
        k, size = _int(right), self._size(left.args[0], line)
        return size is not None and ((isinstance(op, ast.LtE) and size <= k)
                                     or (isinstance(op, ast.Lt) and size < k))

    def _size(self, node, line):
        if isinstance(node, (ast.List, ast.Tuple, ast.Set)):
            return len(node.elts)
        if isinstance(node, ast.Call):
            fname = node.func.attr if isinstance(node.func, ast.Attribute) else \
                getattr(node.func, "id", "")
            if fname in SIZED:
                return self._sized(node, SIZED[fname])
        if isinstance(node, ast.Name):
            value = self._last(self.assigned, node.id, line)
            return self._size(value, line) if value is not None \
                and not self.appended.get(node.id) else None
        return None
