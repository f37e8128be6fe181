"""Blending functions: the polynomials T(t)·M, one per geometry row."""

from __future__ import annotations

import sympy as sp

from ._core import parameter, power_row

__all__ = ["blending"]


def blending(matrix, t=None) -> list:
    """[b_0(t), ..., b_n(t)] = T(t)·M expanded, so Q(t) = sum_j b_j(t) G_j."""
    m = sp.Matrix(matrix)
    if not m.is_square:
        raise ValueError(f"matrix must be square, got shape {m.shape}")
    t = parameter(t)
    return [sp.expand(b) for b in power_row(m.shape[0] - 1, t) * m]
