"""Answers as strict data: what a submission's code returned, carried to the judge safely.

``encode`` (in the sandbox) turns a value into JSON-ready data made of tagged lists and dicts;
``check`` (in the grader) verifies that data against the format and its limits without
building anything; ``decode`` (in the judge) builds the value back from that data alone:

* numbers, strings, ``None``; lists, tuples, sets, dicts of them;
* numpy arrays and scalars of a numeric dtype, from raw bytes, with their dtype and shape;
* SymPy expressions as a tree of an allow-listed set of node types (``SYMPY_NODES``), each
  rebuilt by calling its class on already built SymPy arguments with ``evaluate=False``;
  symbols from their name, numbers from integers. Nothing is ever parsed from a string, so a
  string answer stays a string (and is a wrong answer where the reference returns an
  expression: the judge (:mod:`..kinds`) compares every answer with the reference's kind);
* the value objects of ``splinelab`` (a curve) from their constructor arguments.

Anything else (a function, an instance of the student's own class, a subclass of an allowed
class) becomes an :class:`Opaque` stand-in that equals nothing. Limits: ``MAX_ITEMS`` array
elements and container items, ``MAX_NODES`` SymPy nodes, ``MAX_DEPTH`` nesting, integers of at
most ``MAX_INT_DIGITS`` digits, SymPy integer exponents of at most ``MAX_EXPONENT``. Data that
breaks the format or a limit raises :class:`WireError` (a flag on that submission, never an
error of the grader).

This file runs in the sandbox (encode, standard library + numpy at import), the grader (check)
and the judge (decode). Keep it free of project imports.
"""

from __future__ import annotations

import base64
import binascii
import math
from fractions import Fraction

MAX_DEPTH = 60
MAX_ITEMS = 2_000_000  # array elements and container items in one answer
MAX_NODES = 20_000  # SymPy nodes in one answer
MAX_INT_DIGITS = 400
MAX_EXPONENT = 1000
MAX_STR = 100_000  # characters of one string
DTYPES = frozenset(f"{e}{k}{n}" for e in "<>|=" for k, ns in
                   (("b", "1"), ("i", "1248"), ("u", "1248"), ("f", "248"), ("c", "8"))
                   for n in ns) | {"|b1", "<c16", ">c16", "<f16"}
# SymPy node types an answer may contain, by class name (looked up on the sympy module; the
# class's identity is checked on both ends, so a subclass of one of them is opaque)
SYMPY_NODES = frozenset("""Add Mul Pow Abs sign exp log sin cos tan cot sec csc asin acos atan
    atan2 sinh cosh tanh asinh acosh atanh floor ceiling Min Max Tuple Equality Unequality
    StrictLessThan LessThan StrictGreaterThan GreaterThan Derivative Integral Piecewise
    ExprCondPair And Or Not re im conjugate binomial""".split())
SYMPY_ATOMS = frozenset("""Zero One NegativeOne Half Pi Exp1 ImaginaryUnit Infinity
    NegativeInfinity ComplexInfinity NaN EulerGamma GoldenRatio BooleanTrue
    BooleanFalse""".split())
SYMBOL_ASSUMPTIONS = frozenset("""commutative real positive negative nonnegative nonpositive
    integer rational zero nonzero finite complex imaginary even odd prime""".split())
MATRICES = ("MutableDenseMatrix", "ImmutableDenseMatrix")


class Opaque:
    """A value the wire cannot carry; it equals nothing and supports no arithmetic."""

    def __init__(self, type_name: str, text: str):
        self.type_name, self.text = type_name, text

    def __repr__(self):
        return f"<{self.type_name}: {self.text}>"

    def __eq__(self, other):
        return False

    __hash__ = object.__hash__


class WireError(ValueError):
    """Data that is not in the wire's format or breaks one of its limits."""


TooBig = WireError  # (encode's name for an answer over a limit)


class _Budget:
    def __init__(self):
        self.items, self.nodes = MAX_ITEMS, MAX_NODES

    def spend(self, n=1, nodes=0):
        self.items -= n
        self.nodes -= nodes
        if self.items < 0:
            raise WireError("answer too large")
        if self.nodes < 0:
            raise WireError("expression too large")


# ------------------------------------------------------------------------------ encode
def encode(value, _depth: int = 0, _budget: _Budget | None = None):
    """value -> plain JSON data (see the module docstring)."""
    budget = _Budget() if _budget is None else _budget
    if _depth > MAX_DEPTH:
        raise WireError("answer nested too deeply")

    def sub(v):
        return encode(v, _depth + 1, budget)

    t = type(value)
    if value is None or t is bool:
        return value
    if t is str:
        budget.spend(1 + len(value) // 64)
        if len(value) > MAX_STR:
            raise WireError("string too long")
        return value
    if t is int:
        return value if abs(value) < 2**53 else {"int": _int_text(value)}
    if t is float:
        return {"float": repr(value)} if not math.isfinite(value) else value
    if t is complex:
        return {"complex": [repr(value.real), repr(value.imag)]}
    if t is Fraction:
        return {"fraction": [_int_text(value.numerator), _int_text(value.denominator)]}
    if t in (list, tuple, set, frozenset):
        budget.spend(len(value))
        items = list(value)
        if t in (set, frozenset):
            items = sorted(items, key=repr)
        return {t.__name__: [sub(v) for v in items]}
    if t is dict:
        budget.spend(len(value))
        return {"dict": [[sub(k), sub(v)] for k, v in value.items()]}
    if t is range:
        return {"range": [value.start, value.stop, value.step]}
    mod = t.__module__ or ""
    if mod.startswith("numpy"):
        import numpy as np
        if t is np.ndarray:
            budget.spend(value.size)
            if value.dtype.str in DTYPES:
                arr = np.ascontiguousarray(value)
                return {"ndarray": [arr.dtype.str, list(arr.shape),
                                    base64.b64encode(arr.tobytes()).decode()]}
            if value.dtype.kind == "O":
                return {"ndobject": [list(value.shape), [sub(v) for v in value.ravel().tolist()]]}
        if isinstance(value, np.generic) and t.__module__ == "numpy" \
                and value.dtype.str in DTYPES:
            return {"npscalar": [value.dtype.str, base64.b64encode(value.tobytes()).decode()]}
    if mod.startswith("sympy") or _is_sympy(value):
        return _encode_sympy(value, sub, budget)
    if mod.split(".")[0] == "splinelab":
        data = _splinelab_data(value)
        if data is not None:
            return {"splinelab": [t.__name__, {k: sub(v) for k, v in data.items()}]}
    return {"opaque": [t.__name__[:60], _safe_repr(value)]}


def _int_text(n: int) -> str:
    if abs(n) >= 10 ** MAX_INT_DIGITS:
        raise WireError("integer too large")
    return str(n)


def _splinelab_data(value) -> dict | None:
    """A splinelab value object's constructor arguments, read back from its attributes (every
    curve exposes its defining data under its constructor's argument names)."""
    import inspect

    import splinelab
    if getattr(splinelab, type(value).__name__, None) is not type(value):
        return None
    try:
        params = inspect.signature(type(value).__init__).parameters
    except (TypeError, ValueError):
        return None
    data = {}
    for name, p in list(params.items())[1:]:
        if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            return None
        try:
            data[name] = getattr(value, name)
        except AttributeError:
            if p.default is p.empty:
                return None
    return data


def _safe_repr(value) -> str:
    try:
        return object.__repr__(value)[:120]
    except Exception:  # noqa: BLE001 (a hostile __repr__ cannot stop the capture)
        return "?"


def _is_sympy(value) -> bool:
    import sys
    sp = sys.modules.get("sympy")
    return sp is not None and isinstance(value, sp.Basic)


def _sympy_cls(name: str):
    import sympy as sp
    if name == "ExprCondPair":
        from sympy.functions.elementary.piecewise import ExprCondPair
        return ExprCondPair
    return getattr(sp, name, None)


def _encode_sympy(value, sub, budget):
    import sympy as sp
    t = type(value)
    name = t.__name__
    budget.spend(1, nodes=1)
    if name in MATRICES and _sympy_cls(name) is t:
        budget.spend(value.rows * value.cols)
        return {"matrix": [name, value.rows, value.cols, [sub(x) for x in value]]}
    if t is sp.Symbol:
        return {"symbol": [value.name[:200], {k: v for k, v in value.assumptions0.items()
                                               if v is not None and k in SYMBOL_ASSUMPTIONS}]}
    if t is sp.Integer:
        return {"Integer": _int_text(int(value))}
    if t is sp.Rational:
        return {"Rational": [_int_text(int(value.p)), _int_text(int(value.q))]}
    if t is sp.Float:  # (its exact binary value: sign, mantissa, exponent, bit count)
        sign, man, exp, bc = value._mpf_
        return {"Float": [sign, _int_text(int(man)), exp, bc, int(value._prec)]}
    if isinstance(value, sp.core.function.AppliedUndef) and \
            type(t) is sp.core.function.UndefinedFunction:
        return {"undef": [name[:200], [sub(a) for a in value.args]]}
    if name in SYMPY_ATOMS and type(getattr(sp.S, name, None)) is t:
        return {"S": name}
    if name in SYMPY_NODES and _sympy_cls(name) is t:
        return {"sympy": [name, [sub(a) for a in value.args]]}
    return {"opaque": [name[:60], _safe_repr(value)]}


# ------------------------------------------------------------------------------ check
def check(data) -> int:
    """Raise WireError unless ``data`` is in the wire's format and within its limits (builds
    nothing: the grader checks every answer it receives with this); else its items (array
    and container elements, SymPy nodes, strings per 64 characters) as the limits count them."""
    budget = _Budget()
    _walk(data, 0, budget, build=False)
    return MAX_ITEMS - budget.items


def decode(data):
    """plain JSON data -> value (the inverse of :func:`encode`); WireError if malformed."""
    try:
        return _walk(data, 0, _Budget(), build=True)
    except WireError:
        raise
    except (TypeError, ValueError, KeyError, IndexError, AttributeError, OverflowError,
            ArithmeticError, RecursionError, binascii.Error) as exc:
        raise WireError(f"malformed answer ({type(exc).__name__})") from None


def _need(cond, what="malformed answer"):
    if not cond:
        raise WireError(what)


def _int(text) -> int:
    _need(isinstance(text, str) and 0 < len(text) <= MAX_INT_DIGITS + 1 and
          text.lstrip("-").isdigit() and text.isascii(), "integer too large or malformed")
    return int(text)


def _float(text) -> float:
    _need(isinstance(text, (str, int, float)) and not isinstance(text, bool))
    if isinstance(text, str):
        _need(len(text) <= 40)
    return float(text)


def _walk(data, depth, budget, build):
    _need(depth <= MAX_DEPTH, "answer nested too deeply")
    if data is None or isinstance(data, (bool, int, float)):
        _need(not isinstance(data, int) or isinstance(data, bool) or abs(data) < 2**53)
        return data
    if isinstance(data, str):
        _need(len(data) <= MAX_STR, "string too long")
        budget.spend(1 + len(data) // 64)
        return data
    _need(isinstance(data, dict) and len(data) == 1)
    ((tag, arg),) = data.items()

    def sub(x):
        return _walk(x, depth + 1, budget, build)

    if tag == "int":
        return _int(arg)
    if tag == "float":
        _need(arg in ("nan", "inf", "-inf"))
        return float(arg)
    if tag in ("complex", "fraction"):
        _need(isinstance(arg, list) and len(arg) == 2)
        if tag == "complex":
            return complex(_float(arg[0]), _float(arg[1]))
        _need(_int(arg[1]) != 0)
        return Fraction(_int(arg[0]), _int(arg[1]))
    if tag in ("list", "tuple", "set", "frozenset"):
        _need(isinstance(arg, list))
        budget.spend(len(arg))
        items = [sub(x) for x in arg]
        if not build:
            return None
        return {"list": list, "tuple": tuple, "set": set, "frozenset": frozenset}[tag](items)
    if tag == "dict":
        _need(isinstance(arg, list) and all(isinstance(kv, list) and len(kv) == 2 for kv in arg))
        budget.spend(len(arg))
        pairs = [(sub(k), sub(v)) for k, v in arg]
        return dict(pairs) if build else None
    if tag == "range":
        _need(isinstance(arg, list) and len(arg) == 3 and
              all(type(x) is int and abs(x) < 2**53 for x in arg) and arg[2] != 0)
        return range(*arg)
    if tag in ("ndarray", "npscalar", "ndobject"):
        return _walk_numpy(tag, arg, budget, build, sub)
    if tag == "opaque":
        _need(isinstance(arg, list) and len(arg) == 2 and all(isinstance(x, str) for x in arg))
        return Opaque(arg[0][:60], arg[1][:120])
    if tag == "splinelab":
        _need(isinstance(arg, list) and len(arg) == 2 and isinstance(arg[0], str) and
              isinstance(arg[1], dict) and all(isinstance(k, str) for k in arg[1]))
        kwargs = {k: sub(v) for k, v in arg[1].items()}
        import splinelab
        cls = getattr(splinelab, arg[0], None)
        _need(isinstance(cls, type) and cls.__module__.split(".")[0] == "splinelab",
              f"{arg[0][:60]!r} is not a splinelab class")
        return cls(**kwargs) if build else None
    return _walk_sympy(tag, arg, budget, build, sub)


def _walk_numpy(tag, arg, budget, build, sub):
    _need(isinstance(arg, list))
    if tag == "ndobject":
        _need(len(arg) == 2 and isinstance(arg[0], list) and isinstance(arg[1], list))
        shape = _shape(arg[0], len(arg[1]))
        budget.spend(len(arg[1]))
        items = [sub(x) for x in arg[1]]
        if not build:
            return None
        import numpy as np
        out = np.empty(len(items), dtype=object)
        out[:] = items
        return out.reshape(shape)
    _need(len(arg) == (2 if tag == "npscalar" else 3) and isinstance(arg[0], str) and
          arg[0] in DTYPES and isinstance(arg[-1], str))
    itemsize = int(arg[0][2:]) if arg[0][1] != "b" else 1
    nbytes = len(arg[-1]) * 3 // 4 - arg[-1][-2:].count("=")
    if tag == "npscalar":
        _need(nbytes == itemsize)
    else:
        _need(isinstance(arg[1], list))
        size = nbytes // itemsize
        budget.spend(size)
        shape = _shape(arg[1], size)
        _need(size * itemsize == nbytes)
    if not build:
        return None
    import numpy as np
    raw = base64.b64decode(arg[-1], validate=True)
    flat = np.frombuffer(raw, dtype=np.dtype(arg[0]))
    return flat[0] if tag == "npscalar" else flat.reshape(shape).copy()


def _shape(shape, size) -> tuple:
    _need(len(shape) <= 32 and all(type(n) is int and 0 <= n <= MAX_ITEMS for n in shape))
    _need(math.prod(shape) == size, "array shape does not match its data")
    return tuple(shape)


SYMPY_TAGS = frozenset({"Integer", "Rational", "Float", "symbol", "S", "sympy", "undef"})


def _sympy_args(items: list) -> None:
    """Every argument of a SymPy node must be a SymPy node (or a plain number)."""
    _need(all((isinstance(x, (int, float)) and not isinstance(x, bool)) or
              (isinstance(x, dict) and len(x) == 1 and next(iter(x)) in SYMPY_TAGS)
              for x in items), "a non-SymPy value inside a SymPy expression")


def _walk_sympy(tag, arg, budget, build, sub):
    budget.spend(1, nodes=1)
    if tag == "matrix":
        _need(isinstance(arg, list) and len(arg) == 4 and arg[0] in MATRICES and
              type(arg[1]) is int and type(arg[2]) is int and 0 <= arg[1] and 0 <= arg[2] and
              isinstance(arg[3], list) and len(arg[3]) == arg[1] * arg[2])
        budget.spend(len(arg[3]))
        _sympy_args(arg[3])
        items = [sub(x) for x in arg[3]]
        if not build:
            return None
        cls = _sympy_cls(arg[0])
        return cls(arg[1], arg[2], [_basic(x) for x in items])
    if tag == "symbol":
        _need(isinstance(arg, list) and len(arg) == 2 and isinstance(arg[0], str) and
              len(arg[0]) <= 200 and isinstance(arg[1], dict) and
              all(k in SYMBOL_ASSUMPTIONS and isinstance(v, bool) for k, v in arg[1].items()))
        if not build:
            return None
        import sympy as sp
        return sp.Symbol(arg[0], **arg[1])
    if tag == "Integer":
        n = _int(arg)
        if not build:
            return None
        import sympy as sp
        return sp.Integer(n)
    if tag == "Rational":
        _need(isinstance(arg, list) and len(arg) == 2)
        p, q = _int(arg[0]), _int(arg[1])
        _need(q != 0)
        if not build:
            return None
        import sympy as sp
        return sp.Rational(p, q)
    if tag == "Float":
        _need(isinstance(arg, list) and len(arg) == 5 and arg[0] in (0, 1) and
              all(type(x) is int for x in arg[2:]) and abs(arg[2]) < 10**6 and
              0 < arg[4] <= 4000)
        man = _int(arg[1])
        _need(man >= 0 and arg[3] == man.bit_length())
        if not build:
            return None
        import sympy as sp
        if man == 0:  # (zero has no binary value of its own)
            return sp.Float(0, precision=arg[4])
        return sp.Float._new((arg[0], man, arg[2], arg[3]), arg[4])
    if tag == "undef":
        _need(isinstance(arg, list) and len(arg) == 2 and isinstance(arg[0], str) and
              0 < len(arg[0]) <= 200 and arg[0].isidentifier() and isinstance(arg[1], list))
        _sympy_args(arg[1])
        args = [sub(a) for a in arg[1]]
        if not build:
            return None
        import sympy as sp
        return sp.Function(arg[0])(*[_basic(a) for a in args])
    if tag == "S":
        _need(arg in SYMPY_ATOMS)
        if not build:
            return None
        import sympy as sp
        return getattr(sp.S, arg)
    if tag == "sympy":
        _need(isinstance(arg, list) and len(arg) == 2 and arg[0] in SYMPY_NODES and
              isinstance(arg[1], list))
        _sympy_args(arg[1])
        if arg[0] == "Pow":
            _need(len(arg[1]) == 2)
            e = arg[1][1]
            e = _int(e["Integer"]) if isinstance(e, dict) and "Integer" in e else e
            _need(not isinstance(e, int) or abs(e) <= MAX_EXPONENT, "exponent too large")
        args = [sub(a) for a in arg[1]]
        if not build:
            return None
        return _build_node(arg[0], [_basic(a) for a in args])
    raise WireError(f"unknown tag {str(tag)[:40]!r}")


def _basic(x):
    """A decoded value as a SymPy argument: SymPy objects as they are, plain numbers by
    direct construction (never sympify, which parses strings)."""
    import sympy as sp
    if isinstance(x, sp.Basic):
        return x
    if isinstance(x, bool):
        return sp.true if x else sp.false
    if isinstance(x, int):
        return sp.Integer(x)
    if isinstance(x, float):
        return sp.Float(x)
    raise WireError(f"a {type(x).__name__} inside a SymPy expression")


def _build_node(name, args):
    import sympy as sp
    cls = _sympy_cls(name)
    if name in ("Piecewise",):
        _need(all(isinstance(a, sp.Tuple) or type(a).__name__ == "ExprCondPair" for a in args))
        return cls(*[(a.args[0], a.args[1]) for a in args], evaluate=False)
    if name == "ExprCondPair":
        _need(len(args) == 2)
        return cls(*args)
    if name in ("Tuple", "Derivative", "Integral", "And", "Or", "Not"):
        return cls(*args)
    if name in ("binomial", "atan2", "Equality", "Unequality", "StrictLessThan", "LessThan",
                "StrictGreaterThan", "GreaterThan"):
        _need(len(args) == 2)
    return cls(*args, evaluate=False)
