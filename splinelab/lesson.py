"""Executable checks that read as one result line in a lesson.

A lesson states a result and proves it in the same breath::

    check_equal(M_H * A, sp.eye(4), "M_H is the inverse of the constraint matrix")
    check_close(curve(1.0), P[3], "Q(1) = P₃")

Each call prints ``✓ <claim>`` when the claim holds and raises ``AssertionError`` with
``✗ <claim>`` and what differed when it does not, so executing a lesson top to bottom is a test
of every claim it makes while a reader sees only the result lines. Only numpy is needed here;
SymPy objects are compared structurally, then by ``simplify`` of their difference, then by
``sympy.Eq`` (sets, infinities).

Every lesson imports this module first, so importing it inside IPython also installs the
course's figure display (`splinelab.figures.install`: the colour-vision-safe palette, and every
figure shown as a picture with its alt text); outside IPython that does nothing.
"""

from __future__ import annotations

import numpy as np

from . import figures as _figures

__all__ = ["check", "check_close", "check_equal", "CheckFailed", "Passed"]


class CheckFailed(AssertionError):
    """A lesson's claim did not hold.

    Examples
    --------
    >>> from splinelab.lesson import CheckFailed, check
    >>> try:
    ...     check(1 > 2, "one exceeds two")
    ... except CheckFailed as exc:
    ...     print(exc)
    ✗ one exceeds two
    """


class Passed:
    """What a check returns when its claim holds: true, and silent as a cell's last value
    (a bare ``True`` would print ``Out[5]: True`` under the ✓ lines).

    Parameters
    ----------
    claim : str
        The claim that held.

    Examples
    --------
    >>> from splinelab.lesson import Passed
    >>> bool(Passed("a claim")), repr(Passed("a claim"))
    (True, '✓ a claim')
    """

    __slots__ = ("claim",)

    def __init__(self, claim: str):
        self.claim = claim

    def __bool__(self) -> bool:
        return True

    def __repr__(self) -> str:
        return f"✓ {self.claim}"

    def _ipython_display_(self) -> None:  # the ✓ line is already printed
        pass


def _passed(claim: str) -> Passed:
    print(f"✓ {claim}")
    return Passed(claim)


def _claim(claim) -> str:
    if not isinstance(claim, str) or not claim.strip():
        raise TypeError(f"claim must be a non-empty string, got {claim!r}")
    return claim


def check(condition, claim: str, detail: str = "") -> Passed:
    """Print ``✓ claim`` if ``condition`` is true, else raise :class:`CheckFailed`.

    ``condition`` may be a bool, a numpy boolean (array: every element must hold) or a SymPy
    relational that evaluates to a truth value.

    Parameters
    ----------
    condition : bool, array_like of bool or SymPy relational
    claim : str
        A non-empty sentence, printed after ✓.
    detail : str
        Added to the failure message.

    Returns
    -------
    Passed

    Raises
    ------
    CheckFailed
        If the condition does not hold.
    TypeError
        If the claim is not a non-empty string.

    Examples
    --------
    >>> from splinelab.lesson import check
    >>> _ = check(2 + 2 == 4, "two and two make four")
    ✓ two and two make four
    """
    _claim(claim)
    ok = bool(np.all(np.asarray(condition, dtype=bool))) if not hasattr(condition, "free_symbols") \
        else bool(condition)
    if not ok:
        raise CheckFailed(f"✗ {claim}" + (f": {detail}" if detail else ""))
    return _passed(claim)


def check_close(actual, expected, claim: str, *, atol: float = 1e-12,
                rtol: float = 1e-12) -> Passed:
    """``✓ claim`` if ``|actual - expected| <= atol + rtol·|expected|`` elementwise (same shape).

    Parameters
    ----------
    actual, expected : array_like
        Arrays of one shape.
    claim : str
    atol, rtol : float
        Absolute and relative tolerance.

    Returns
    -------
    Passed

    Raises
    ------
    CheckFailed
        If the shapes differ, a value is not finite or a difference is too large.
    TypeError
        If the claim is not a non-empty string.

    Examples
    --------
    >>> from splinelab.lesson import check_close
    >>> _ = check_close(0.1 + 0.2, 0.3, "0.1 + 0.2 is 0.3 up to rounding")
    ✓ 0.1 + 0.2 is 0.3 up to rounding
    """
    _claim(claim)
    a = np.asarray(actual, dtype=float)
    e = np.asarray(expected, dtype=float)
    if a.shape != e.shape:
        raise CheckFailed(f"✗ {claim}: shape {a.shape} differs from the expected {e.shape}")
    if not np.all(np.isfinite(a)) or not np.allclose(a, e, atol=atol, rtol=rtol):
        err = np.max(np.abs(a - e)) if a.size else 0.0
        raise CheckFailed(f"✗ {claim}: largest difference {err:.3g} "
                          f"(allowed {atol:g} + {rtol:g}·|expected|)")
    return _passed(claim)


def _sympy_equal(sp, a, e) -> bool:
    """Structurally equal, or mathematically: the simplified difference is zero, or, where
    no difference exists (sets, truth values) or it is undefined (``-oo - (-oo)`` is NaN),
    ``sympy.Eq`` decides to true."""
    if a == e:
        return True
    if isinstance(a, sp.MatrixBase) and isinstance(e, sp.MatrixBase):
        return all(_sympy_equal(sp, x, y) for x, y in zip(a, e))
    if isinstance(a, sp.Expr) and isinstance(e, sp.Expr):
        diff = sp.simplify(a - e)
        if diff.is_zero:
            return True
        if diff.has(sp.nan) or not diff.is_finite:
            return sp.Eq(a, e) is sp.true
        return False
    try:
        return sp.Eq(a, e) is sp.true
    except (TypeError, ValueError):  # nothing to compare (an expression against a set)
        return False


def check_equal(actual, expected, claim: str) -> Passed:
    """``✓ claim`` if ``actual`` equals ``expected`` exactly.

    numpy arrays (or lists) compare elementwise with equal shapes; SymPy objects are equal
    if structurally equal or if their simplified difference is zero, matrices entry by entry;
    where there is no difference (sets such as ``EmptySet``, truth values) or it is undefined
    (``-oo - (-oo)``), ``sympy.Eq`` must evaluate to true; anything else by ``==``.

    Parameters
    ----------
    actual, expected
        Arrays, SymPy objects or plain values.
    claim : str

    Returns
    -------
    Passed

    Raises
    ------
    CheckFailed
        If they differ.
    TypeError
        If the claim is not a non-empty string.

    Examples
    --------
    >>> from splinelab.lesson import check_equal
    >>> _ = check_equal([1, 2], [1, 2], "the lists agree")
    ✓ the lists agree
    """
    _claim(claim)
    if hasattr(actual, "free_symbols") or hasattr(expected, "free_symbols"):
        import sympy as sp  # only reached when the lesson already uses SymPy

        a, e = sp.sympify(actual), sp.sympify(expected)
        if getattr(a, "shape", ()) != getattr(e, "shape", ()):
            raise CheckFailed(f"✗ {claim}: shape {getattr(a, 'shape', ())} differs from the "
                              f"expected {getattr(e, 'shape', ())}")
        ok = _sympy_equal(sp, a, e)
    elif isinstance(actual, (np.ndarray, list, tuple)) or isinstance(expected, np.ndarray):
        a, e = np.asarray(actual), np.asarray(expected)
        ok = a.shape == e.shape and bool(np.array_equal(a, e))
    else:
        ok = bool(actual == expected)
    if not ok:
        raise CheckFailed(f"✗ {claim}: got {actual!r}, expected {expected!r}")
    return _passed(claim)


_figures.install()  # inside IPython only
