"""Blending functions: the polynomials T(t)·M, one per geometry row."""

from __future__ import annotations

import sympy as sp

from ._core import parameter, power_row

__all__ = ["blending"]


def blending(matrix, t=None) -> list:
    """[b_0(t), ..., b_n(t)] = T(t)·M expanded, so Q(t) = sum_j b_j(t) G_j.

    Parameters
    ----------
    matrix : sympy.Matrix
        A square basis matrix M.
    t : sympy.Symbol, optional

    Returns
    -------
    list of sympy expressions

    Raises
    ------
    ValueError
        If the matrix is not square.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.blending(S.bezier_matrix(2))
    [t**2 - 2*t + 1, -2*t**2 + 2*t, t**2]
    """
    m = sp.Matrix(matrix)
    if not m.is_square:
        raise ValueError(f"matrix must be square, got shape {m.shape}")
    t = parameter(t)
    return [sp.expand(b) for b in power_row(m.shape[0] - 1, t) * m]
