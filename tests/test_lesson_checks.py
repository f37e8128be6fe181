"""splinelab.lesson: a check prints one result line if its claim holds and fails loudly if not."""

import numpy as np
import pytest
import sympy as sp

from splinelab.lesson import CheckFailed, check, check_close, check_equal


def test_a_true_claim_prints_one_tick_line(capsys):
    assert check(1 + 1 == 2, "1 + 1 = 2")
    assert check_close([0.1 + 0.2], [0.3], "0.1 + 0.2 ≈ 0.3")
    assert check_equal(sp.Matrix([[1, 0]]), sp.Matrix([[1, 0]]), "rows agree")
    assert capsys.readouterr().out.splitlines() == ["✓ 1 + 1 = 2", "✓ 0.1 + 0.2 ≈ 0.3",
                                                    "✓ rows agree"]


@pytest.mark.parametrize("call", [
    lambda: check(False, "false claim"),
    lambda: check(np.array([True, False]), "false claim"),
    lambda: check_close([1.0, 2.0], [1.0, 2.1], "false claim"),
    lambda: check_close([1.0], [1.0, 1.0], "false claim"),
    lambda: check_close([np.nan], [np.nan], "false claim"),
    lambda: check_equal(np.arange(3), np.arange(1, 4), "false claim"),
    lambda: check_equal(sp.Matrix([[1, 2]]), sp.Matrix([[1, 3]]), "false claim"),
    lambda: check_equal(sp.Matrix([[1, 2]]), sp.Matrix([[1], [2]]), "false claim"),
    lambda: check_equal(sp.sin(sp.Symbol("x")) ** 2, 1, "false claim"),
    lambda: check_equal(-sp.oo, sp.oo, "false claim"),
    lambda: check_equal(sp.oo, 10**100, "false claim"),
    lambda: check_equal(sp.EmptySet, sp.FiniteSet(0), "false claim"),
    lambda: check_equal(sp.Interval(0, 1), sp.Interval.open(0, 1), "false claim"),
    lambda: check_equal(sp.EmptySet, 0, "false claim"),
    lambda: check_equal(sp.Matrix([[sp.oo, 1]]), sp.Matrix([[-sp.oo, 1]]), "false claim"),
])
def test_a_false_claim_raises_and_prints_nothing(call, capsys):
    with pytest.raises(CheckFailed, match="✗ false claim"):
        call()
    assert capsys.readouterr().out == ""


def test_symbolic_equality_is_mathematical_not_textual():
    x = sp.Symbol("x")
    assert check_equal(sp.sin(x) ** 2 + sp.cos(x) ** 2, 1, "sin² + cos² = 1")


def test_infinities_and_sets_compare_where_a_difference_is_undefined():
    x = sp.Symbol("x")
    assert check_equal(sp.limit(-1 / (1 - x), x, 1, "-"), -sp.oo, "a limit of −∞")
    assert check_equal(sp.Matrix([[sp.oo, sp.sin(x) ** 2 + sp.cos(x) ** 2]]),
                       sp.Matrix([[sp.oo, 1]]), "a matrix holding ∞")
    y = sp.Symbol("y")
    assert check_equal(sp.linsolve([x + y - 1, x + y - 2], [x, y]), sp.EmptySet,
                       "an inconsistent system has no solution")
    assert check_equal(sp.solveset(x**2 - 1, x), sp.FiniteSet(-1, 1), "x² = 1 at ±1")
    assert check_equal(sp.Union(sp.Interval(0, 1), sp.Interval(1, 2)), sp.Interval(0, 2),
                       "the union of adjacent intervals")


def test_claim_must_be_text():
    with pytest.raises(TypeError, match="claim"):
        check(True, "")


def test_a_passed_check_is_true_and_silent_as_a_cells_last_value():
    """The ✓ line is printed once; the returned value must not add an ``Out[n]: True``."""
    from IPython.core.formatters import DisplayFormatter

    result = check(True, "silent claim")
    assert result and bool(result) is True
    data, _ = DisplayFormatter().format(result)
    assert data == {}, data                 # IPython displays nothing for it
    assert repr(result) == "✓ silent claim"
