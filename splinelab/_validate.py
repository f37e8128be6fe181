"""Input checking shared by every numeric module.

Each helper turns user input into a float64 array of a known shape or raises a
ValueError/TypeError whose message names the offending argument.
"""

from __future__ import annotations

import numbers
from typing import Any, TypeVar

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.intp]
_T = TypeVar("_T")


def _float_array(value: Any, name: str, what: str) -> FloatArray:
    """``value`` as a new float64 array (never aliased); str, bytes, None, bool and
    non-numeric input raise TypeError, ragged input ValueError, each naming ``name``."""
    if value is None or isinstance(value, (str, bytes, bool, np.bool_)):
        raise TypeError(f"{name} must be {what}, got {type(value).__name__}")
    try:
        arr = np.array(value, dtype=float)  # always a copy: inputs are never aliased
    except (TypeError, ValueError) as exc:
        raise _ragged_or_type(value, name) from exc
    if np.asarray(value).dtype == bool:
        raise TypeError(f"{name} must contain numbers, not booleans")
    return arr


def _finite_readonly(arr: FloatArray, name: str) -> FloatArray:
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains NaN or infinite values")
    arr.setflags(write=False)
    return arr


def as_points(value: Any, name: str = "points", *, min_points: int = 1,
              dim: int | None = None) -> FloatArray:
    """Return ``value`` as a new float64 array of shape (n_points, dim).

    A 1-D input of length n is read as n points in 1-D. Ragged, non-numeric,
    empty, NaN or infinite input raises ValueError/TypeError naming ``name``.
    """
    arr = _float_array(value, name, "an array of numbers")
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.ndim != 2:
        raise ValueError(f"{name} must have shape (n_points, dim), got shape {arr.shape}")
    if arr.shape[1] < 1:
        raise ValueError(f"{name} must have at least one coordinate, got shape {arr.shape}")
    if arr.shape[0] < min_points:
        raise ValueError(f"{name} needs at least {min_points} point(s), got {arr.shape[0]}")
    if dim is not None and arr.shape[1] != dim:
        raise ValueError(f"{name} must have dimension {dim}, got {arr.shape[1]}")
    return _finite_readonly(arr, name)


def as_point(value: Any, name: str, *, dim: int | None = None) -> FloatArray:
    """Return a single point (or vector) as a float64 array of shape (dim,)."""
    arr = _float_array(value, name, "a point (array of numbers)")
    if arr.ndim == 0:
        arr = arr[None]
    if arr.ndim != 1 or arr.size == 0:
        raise ValueError(f"{name} must be a 1-D point of shape (dim,), got shape {arr.shape}")
    if dim is not None and arr.shape[0] != dim:
        raise ValueError(f"{name} must have dimension {dim}, got {arr.shape[0]}")
    return _finite_readonly(arr, name)


def as_vector(value: Any, name: str, *, length: int | None = None) -> FloatArray:
    """Return a finite 1-D float64 array (weights, breaks, ...), read-only and never aliased."""
    arr = _float_array(value, name, "a 1-D array of numbers")
    if arr.ndim != 1 or (length is not None and arr.shape[0] != length):
        want = f"({length},)" if length is not None else "(n,)"
        raise ValueError(f"{name} must be a 1-D array of shape {want}, got shape {arr.shape}")
    return _finite_readonly(arr, name)


def as_flag(value: Any, name: str = "extrapolate") -> bool:
    """Return a genuine boolean flag; anything else (1, "no", None) raises TypeError."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {type(value).__name__}")
    return bool(value)


def as_real(value: Any, name: str, *, positive: bool = False, nonnegative: bool = False) -> float:
    """Return a finite real scalar; bool and non-numbers raise TypeError."""
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, np.floating, np.integer)):
        if isinstance(value, np.ndarray) and value.ndim == 0:
            return as_real(value.item(), name, positive=positive, nonnegative=nonnegative)
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    x = float(value)
    if not np.isfinite(x):
        raise ValueError(f"{name} must be finite, got {x}")
    if positive and x <= 0:
        raise ValueError(f"{name} must be positive, got {x}")
    if nonnegative and x < 0:
        raise ValueError(f"{name} must be nonnegative, got {x}")
    return x


def as_int(value: Any, name: str, *, minimum: int | None = None, maximum: int | None = None,
           why: str = "") -> int:
    """Return an integer (bool and floats raise TypeError); ``maximum`` bounds the work an
    argument can ask for (``why`` says what the bound protects)."""
    if isinstance(value, bool) or not isinstance(value, (numbers.Integral, np.integer)):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
    n = int(value)
    if minimum is not None and n < minimum:
        raise ValueError(f"{name} must be at least {minimum}, got {n}")
    if maximum is not None and n > maximum:
        reason = f" ({why})" if why else ""
        raise ValueError(f"{name} must be at most {maximum}, got {n}{reason}")
    return n


def as_parameters(t: Any, name: str = "t") -> tuple[FloatArray, bool]:
    """Return (array_1d, was_scalar) for a scalar or 1-D parameter input.

    NaN and infinite parameters always raise ValueError (also when a curve extrapolates:
    no formula gives a meaningful point there, so never a silent NaN).
    """
    if t is None or isinstance(t, (str, bytes, bool, np.bool_)):
        raise TypeError(f"{name} must be a number or a 1-D array of numbers, "
                        f"got {type(t).__name__}")
    try:
        arr = np.asarray(t, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be a number or a 1-D array of numbers") from exc
    scalar = arr.ndim == 0
    if arr.ndim > 1:
        raise ValueError(f"{name} must be a scalar or a 1-D array, got shape {arr.shape}")
    arr = np.atleast_1d(arr)
    if np.isnan(arr).any():
        raise ValueError(f"{name} contains NaN")
    if np.isinf(arr).any():
        raise ValueError(f"{name} must be finite, got an infinite value")
    return arr, scalar


def check_in_domain(t: FloatArray, domain: tuple[float, float], name: str = "t", *,
                    extrapolate: bool = False, rtol: float = 1e-12) -> None:
    """Raise ValueError if any parameter lies outside ``domain`` (unless extrapolating)."""
    if extrapolate or t.size == 0:
        return
    lo, hi = domain
    slack = rtol * max(1.0, abs(lo), abs(hi))
    if not np.isfinite(t).all():
        raise ValueError(f"{name} must be finite, got an infinite value")
    if t.min() < lo - slack or t.max() > hi + slack:
        bad = float(t[(t < lo - slack) | (t > hi + slack)][0])
        raise ValueError(
            f"{name}={bad!r} is outside the domain [{lo}, {hi}]; "
            "build the curve with extrapolate=True to evaluate outside it"
        )


def _ragged_or_type(value: Any, name: str) -> Exception:
    try:
        np.array(value)
    except ValueError:
        return ValueError(f"{name} is ragged: every point must have the same number of coordinates")
    return TypeError(f"{name} must contain only real numbers")


def as_knots(knots: Any, degree: int, name: str = "knots") -> FloatArray:
    """Return a read-only float64 knot vector; checks order, finiteness and length.

    A full knot vector has n_ctrl + degree + 1 entries, so it needs at least
    2·(degree + 1) of them, and a nonempty domain [knots[degree], knots[n_ctrl]].
    """
    kv = _float_array(knots, name, "a 1-D array of numbers")
    if kv.ndim != 1:
        raise ValueError(f"{name} must be 1-D, got shape {kv.shape}")
    if not np.all(np.isfinite(kv)):
        raise ValueError(f"{name} contains NaN or infinite values")
    if kv.size < 2 * (degree + 1):
        raise ValueError(
            f"{name} has {kv.size} entries; degree {degree} needs at least {2 * (degree + 1)} "
            "(n_ctrl + degree + 1 with n_ctrl >= degree + 1)"
        )
    if np.any(np.diff(kv) < 0):
        i = int(np.argmax(np.diff(kv) < 0))
        raise ValueError(
            f"{name} must be nondecreasing: {name}[{i}]={kv[i]} > {name}[{i + 1}]={kv[i + 1]}"
        )
    n_ctrl = kv.size - degree - 1
    if not kv[degree] < kv[n_ctrl]:
        raise ValueError(
            f"{name} gives an empty domain [{kv[degree]}, {kv[n_ctrl]}] for degree {degree}"
        )
    kv.setflags(write=False)
    return kv


# the most elements (points, faces, samples) one call may produce: an argument asking for
# more would exhaust memory, so it is refused before any work starts
MAX_OUTPUT = 1 << 26


def check_output_size(count: Any, name: str, what: str) -> None:
    """ValueError naming ``name`` if a call would produce more than `MAX_OUTPUT` ``what``
    (``count`` is the estimate from the input counts: an integer, or (factor, base,
    exponent) for a count that grows geometrically with a number of levels)."""
    if isinstance(count, tuple):  # (factor, base, exponent): factor·base^exponent, no big ints
        factor, base, exponent = count
        count = factor * base ** min(exponent, 64)
    if count > MAX_OUTPUT:
        shown = f"{count:,}" if count < 10**15 else f"~10^{len(str(int(count))) - 1}"
        raise ValueError(f"{name}: the result would have {shown} {what}, more than the "
                         f"{MAX_OUTPUT:,} that fit in memory; use a smaller {name}")


def as_count(value: Any, name: str, *, minimum: int = 0, what: str = "points") -> int:
    """An integer count of output elements, at least ``minimum`` and within `MAX_OUTPUT`."""
    n = as_int(value, name, minimum=minimum)
    check_output_size(n, name, what)
    return n


def as_homogeneous_matrix(matrix: Any, translation: Any,
                          dim: int) -> tuple[FloatArray, bool]:
    """(homogeneous (dim+1)x(dim+1) matrix, is_affine) from x -> A x + b (``matrix`` A of
    shape (dim, dim), optional ``translation`` b) or a homogeneous ``matrix``."""
    try:
        m = np.array(matrix, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError("matrix must be a 2-D array of numbers") from exc
    if m.shape == (dim, dim):
        h = np.eye(dim + 1)
        h[:dim, :dim] = m
        if translation is not None:
            tr = np.array(translation, dtype=float)
            if tr.shape != (dim,):
                raise ValueError(f"translation must have shape ({dim},), got {tr.shape}")
            h[:dim, dim] = tr
    elif m.shape == (dim + 1, dim + 1):
        if translation is not None:
            raise ValueError("translation must be None for a homogeneous (dim+1)x(dim+1) matrix")
        h = m
    else:
        raise ValueError(f"matrix must have shape ({dim}, {dim}) or ({dim + 1}, {dim + 1}), "
                         f"got {m.shape}")
    if not np.all(np.isfinite(h)):
        raise ValueError("matrix contains NaN or infinite values")
    affine = bool(np.all(h[dim, :dim] == 0) and h[dim, dim] == 1)
    return h, affine


def as_instance(value: Any, cls: type[_T], name: str, what: str) -> _T:
    """``value`` if it is an instance of ``cls``, else TypeError: "``name`` must be a
    ``what``, got <type>" (the one check for curve, mesh and surface arguments)."""
    if not isinstance(value, cls):
        raise TypeError(f"{name} must be a {what}, got {type(value).__name__}")
    return value
