"""The kind of an answer, taken from the reference's answer, and checked before any assert.

An instructor's check is written for answers of the reference's kind: ``np.allclose`` of an
array with an empty axis broadcasts to nothing and is True, NaN points are "inside" nothing,
and ``sp.sympify`` / ``sp.expand`` of a string parse and evaluate it. So the plan
(:mod:`.judge`) records :func:`kind_of` every reference answer, and the judge hands a
student's answer to the check only if :func:`mismatch` finds nothing:

* an array (or anything ``np.asarray`` turns into a numeric array) where the reference has an
  array: the same shape, a numeric dtype, finite wherever the reference is all finite;
* a list or tuple where the reference has one: the same length, item by item;
* a SymPy expression where the reference has one (never a string), a SymPy matrix of the same
  shape where the reference has a matrix;
* a number where the reference has a number (finite if the reference's is);
* for anything else, the same type.
"""

from __future__ import annotations

import numbers

import numpy as np

MAX_KIND_ITEMS = 64  # list items described one by one (longer lists: their length only)


def kind_of(value) -> dict:
    """A JSON description of the reference answer ``value`` (see the module doc)."""
    t = type(value)
    if value is None:
        return {"any": True}
    if t is bool or isinstance(value, np.bool_):
        return {"bool": True}
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "biufc":
            return {"array": list(value.shape), "finite": bool(np.isfinite(value).all())}
        return {"type": "ndarray"}
    if isinstance(value, (numbers.Number, np.number)) and not _is_sympy(value):
        return {"number": True, "finite": bool(np.isfinite(complex(value)))}
    if isinstance(value, (list, tuple)):
        out = {"seq": len(value)}
        if len(value) <= MAX_KIND_ITEMS:
            out["items"] = [kind_of(v) for v in value]
        return out
    if _is_sympy(value):
        import sympy as sp
        if isinstance(value, sp.MatrixBase):
            return {"matrix": list(value.shape)}
        return {"sympy": True}
    if isinstance(value, dict):
        return {"type": "dict"}
    return {"type": t.__name__}


def mismatch(value, kind: dict | None, where: str = "your answer") -> str | None:
    """Why ``value`` is not of the reference's ``kind`` (None if it is)."""
    if not kind or "any" in kind:
        return None
    if "bool" in kind:
        return None if isinstance(value, (bool, np.bool_)) else _wrong(where, value, "a bool")
    if "array" in kind:
        try:
            arr = np.asarray(value)
        except Exception:  # noqa: BLE001 (a ragged or odd answer)
            return _wrong(where, value, "an array")
        if arr.dtype.kind not in "biufc":
            return _wrong(where, value, "an array of numbers")
        if list(arr.shape) != kind["array"]:
            return f"{where} has shape {tuple(arr.shape)}, not the expected shape"
        if kind.get("finite") and not np.isfinite(arr).all():
            return f"{where} contains NaN or infinite values"
        return None
    if "number" in kind:
        if _is_sympy(value):
            import sympy as sp
            ok = isinstance(value, sp.Number)
            finite = ok and bool(value.is_finite)
        else:
            ok = isinstance(value, (numbers.Number, np.number)) and \
                not isinstance(value, (bool, np.bool_)) or \
                (isinstance(value, np.ndarray) and value.shape == () and value.dtype.kind in "iufc")
            finite = ok and bool(np.isfinite(complex(value)))
        if not ok:
            return _wrong(where, value, "a number")
        if kind.get("finite") and not finite:
            return f"{where} is NaN or infinite"
        return None
    if "seq" in kind:
        if isinstance(value, np.ndarray) and value.ndim >= 1:
            items = list(value)
        elif isinstance(value, (list, tuple)):
            items = value
        else:
            return _wrong(where, value, "a list")
        if len(items) != kind["seq"]:
            return f"{where} has {len(items)} items, not the expected number"
        for i, (v, k) in enumerate(zip(items, kind.get("items", []))):
            why = mismatch(v, k, f"item {i} of {where}")
            if why:
                return why
        return None
    if "matrix" in kind:
        import sympy as sp
        if not isinstance(value, sp.MatrixBase):
            return _wrong(where, value, "a SymPy Matrix")
        if list(value.shape) != kind["matrix"]:
            return f"{where} has shape {value.shape}, not the expected shape"
        return None
    if "sympy" in kind:
        import sympy as sp
        if isinstance(value, sp.Basic) and not isinstance(value, sp.MatrixBase):
            return None
        if isinstance(value, numbers.Number) and not isinstance(value, bool):
            return None  # (a plain number for a SymPy number)
        return _wrong(where, value, "a SymPy expression")
    name = kind.get("type")
    if name and type(value).__name__ != name:
        return _wrong(where, value, f"a {name}")
    return None


def _wrong(where, value, expected) -> str:
    return f"{where} is a {type(value).__name__}, where {expected} is expected"


def _is_sympy(value) -> bool:
    import sys
    sp = sys.modules.get("sympy")
    return sp is not None and isinstance(value, (sp.Basic, sp.MatrixBase))
