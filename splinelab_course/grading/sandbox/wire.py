"""Answers as plain data: what a submission's code returned, carried to the judge safely.

``encode`` turns a value into JSON-ready data made of tagged lists and dicts; ``decode`` builds
it back from that data alone (numpy arrays from raw bytes, SymPy objects by calling SymPy
classes named in the data, which must be SymPy ``Basic`` subclasses). No pickle, no ``eval``:
decoding runs no code that came with the data, so the judge can read a hostile submission's
answers without running any of its code. Anything else (a function, an instance of the
student's own class) becomes an :class:`Opaque` stand-in that equals nothing.

This file runs in two places: inside the sandbox (encode, standard library + numpy only at
import) and in the judge (decode). Keep it free of project imports.
"""

from __future__ import annotations

import base64
import math
from fractions import Fraction

MAX_DEPTH = 60
MAX_ITEMS = 2_000_000  # array elements and container items in one answer


class Opaque:
    """A value the wire cannot carry; it equals nothing and supports no arithmetic."""

    def __init__(self, type_name: str, text: str):
        self.type_name, self.text = type_name, text

    def __repr__(self):
        return f"<{self.type_name}: {self.text}>"

    def __eq__(self, other):
        return False

    __hash__ = object.__hash__


class TooBig(ValueError):
    pass


def encode(value, _depth: int = 0, _budget: list | None = None):
    """value -> plain JSON data (see the module docstring)."""
    budget = [MAX_ITEMS] if _budget is None else _budget
    if _depth > MAX_DEPTH:
        raise TooBig("answer nested too deeply")

    def sub(v):
        return encode(v, _depth + 1, budget)

    def spend(n):
        budget[0] -= n
        if budget[0] < 0:
            raise TooBig("answer too large")

    t = type(value)
    if value is None or t is bool or t is str:
        spend(1 + (len(value) // 64 if t is str else 0))
        return value
    if t is int:
        return value if abs(value) < 2**53 else {"int": str(value)}
    if t is float:
        return {"float": repr(value)} if not math.isfinite(value) else value
    if t is complex:
        return {"complex": [repr(value.real), repr(value.imag)]}
    if t is Fraction:
        return {"fraction": [str(value.numerator), str(value.denominator)]}
    if t in (list, tuple, set, frozenset):
        spend(len(value))
        items = [sub(v) for v in (sorted(value, key=repr) if t in (set, frozenset) else value)]
        return {t.__name__: items}
    if t is dict:
        spend(len(value))
        return {"dict": [[sub(k), sub(v)] for k, v in value.items()]}
    if t is range:
        return {"range": [value.start, value.stop, value.step]}
    mod = t.__module__ or ""
    if mod.startswith("numpy"):
        import numpy as np
        if isinstance(value, np.ndarray):
            spend(value.size)
            if value.dtype.kind in "biufc":
                arr = np.ascontiguousarray(value)
                return {"ndarray": [arr.dtype.str, list(arr.shape),
                                    base64.b64encode(arr.tobytes()).decode()]}
            return {"ndobject": [list(value.shape), [sub(v) for v in value.ravel().tolist()]]}
        if isinstance(value, np.generic) and value.dtype.kind in "biufc":
            return {"npscalar": [value.dtype.str, base64.b64encode(value.tobytes()).decode()]}
    if mod.startswith("sympy"):
        return _encode_sympy(value, sub, spend)
    if mod.split(".")[0] == "splinelab":
        data = _splinelab_data(value)
        if data is not None:
            return {"splinelab": [t.__name__, {k: sub(v) for k, v in data.items()}]}
    return {"opaque": [t.__name__, _safe_repr(value)]}


def _splinelab_data(value) -> dict | None:
    """A splinelab value object's constructor arguments, read back from its attributes (every
    curve exposes its defining data under its constructor's argument names)."""
    import inspect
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


def _encode_sympy(value, sub, spend):
    import sympy as sp
    if isinstance(value, sp.MatrixBase):
        spend(value.rows * value.cols)
        return {"matrix": [type(value).__name__, value.rows, value.cols,
                           [sub(x) for x in value]]}
    if not isinstance(value, sp.Basic):
        return {"opaque": [type(value).__name__, _safe_repr(value)]}
    spend(1)
    if isinstance(value, sp.Symbol):
        return {"symbol": [type(value).__name__, value.name,
                           {k: v for k, v in value.assumptions0.items() if v is not None}]}
    if isinstance(value, sp.Integer):
        return {"Integer": str(value.p)}
    if isinstance(value, sp.Rational):
        return {"Rational": [str(value.p), str(value.q)]}
    if isinstance(value, sp.Float):
        sign, man, exp, bc = value._mpf_
        return {"Float": [sign, str(man), exp, bc, value._prec]}
    if isinstance(value, sp.core.function.AppliedUndef):
        return {"undef": [type(value).__name__, [sub(a) for a in value.args]]}
    if value.is_Atom and not value.args:
        return {"S": type(value).__name__}
    return {"sympy": [type(value).__name__, [sub(a) for a in value.args]]}


def decode(data):
    """plain JSON data -> value (the inverse of :func:`encode`)."""
    if data is None or isinstance(data, (bool, int, float, str)):
        return data
    if isinstance(data, list):  # only inside tags
        return [decode(x) for x in data]
    ((tag, arg),) = data.items()
    if tag == "int":
        return int(arg)
    if tag == "float":
        return float(arg)
    if tag == "complex":
        return complex(float(arg[0]), float(arg[1]))
    if tag == "fraction":
        return Fraction(int(arg[0]), int(arg[1]))
    if tag in ("list", "tuple", "set", "frozenset"):
        return {"list": list, "tuple": tuple, "set": set, "frozenset": frozenset}[tag](
            decode(x) for x in arg)
    if tag == "dict":
        return {decode(k): decode(v) for k, v in arg}
    if tag == "range":
        return range(*arg)
    if tag in ("ndarray", "npscalar", "ndobject"):
        import numpy as np
        if tag == "ndobject":
            out = np.empty(len(arg[1]), dtype=object)
            out[:] = [decode(x) for x in arg[1]]
            return out.reshape(arg[0])
        dtype = np.dtype(arg[0])
        if dtype.kind not in "biufc":
            raise ValueError(f"dtype {arg[0]!r} is not numeric")
        if tag == "npscalar":
            return np.frombuffer(base64.b64decode(arg[1]), dtype=dtype)[0]
        return np.frombuffer(base64.b64decode(arg[2]), dtype=dtype).reshape(arg[1]).copy()
    if tag == "opaque":
        return Opaque(str(arg[0]), str(arg[1]))
    if tag == "splinelab":
        import splinelab
        cls = getattr(splinelab, str(arg[0]), None)
        if not isinstance(cls, type):
            raise ValueError(f"{arg[0]!r} is not a splinelab class")
        return cls(**{str(k): decode(v) for k, v in arg[1].items()})
    return _decode_sympy(tag, arg)


def _sympy_class(name: str):
    import sympy as sp
    cls = getattr(sp, name, None)
    if cls is None:
        import sympy.core.numbers as numbers
        cls = getattr(numbers, name, None)
    if not (isinstance(cls, type) and issubclass(cls, (sp.Basic, sp.MatrixBase))):
        raise ValueError(f"{name!r} is not a SymPy class")
    return cls


def _decode_sympy(tag, arg):
    import sympy as sp
    if tag == "matrix":
        cls = _sympy_class(arg[0])
        return cls(arg[1], arg[2], [decode(x) for x in arg[3]])
    if tag == "symbol":
        cls = _sympy_class(arg[0])
        return cls(str(arg[1]), **{str(k): bool(v) for k, v in arg[2].items()})
    if tag == "Integer":
        return sp.Integer(int(arg))
    if tag == "Rational":
        return sp.Rational(int(arg[0]), int(arg[1]))
    if tag == "Float":
        sign, man, exp, bc, prec = arg
        return sp.Float._new((int(sign), int(man), int(exp), int(bc)), int(prec))
    if tag == "undef":
        return sp.Function(str(arg[0]))(*[decode(a) for a in arg[1]])
    if tag == "S":
        cls = _sympy_class(arg)
        return getattr(sp.S, arg, None) or cls()
    if tag == "sympy":
        cls = _sympy_class(arg[0])
        return cls(*[decode(a) for a in arg[1]])
    raise ValueError(f"unknown tag {tag!r}")
