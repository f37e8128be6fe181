"""Change of basis between cubic (or degree-n) forms: G_target = C·G_source.

The same curve satisfies T·M_s·G_s = T·M_t·G_t for all t, so M_s·G_s = M_t·G_t and
C = M_t^-1·M_s (the Hermite→Bézier and Catmull–Rom→Bézier conversions of lessons 04 and 06
are cases).
"""

from __future__ import annotations

import sympy as sp

from ._core import HALF, degree_arg
from .matrices import bezier_matrix, bspline_matrix, cardinal_matrix, hermite_matrix, power_matrix

__all__ = [
    "BASES", "basis_matrix", "conversion", "hermite_to_bezier", "bezier_to_hermite",
    "catmull_rom_to_bezier", "bspline_to_bezier", "bezier_to_bspline",
]

_CUBIC_ONLY = ("hermite", "catmull_rom", "cardinal")
BASES = ("power", "hermite", "bezier", "bspline", "catmull_rom", "cardinal")


def basis_matrix(name: str, tension=HALF, degree: int = 3) -> sp.Matrix:
    """The basis matrix called ``name`` (one of BASES); ``tension`` is used by 'cardinal'.

    Parameters
    ----------
    name : str
        One of `BASES`.
    tension : number
        For "cardinal".
    degree : int
        For "power", "bezier" and "bspline".

    Returns
    -------
    sympy.Matrix

    Raises
    ------
    ValueError
        For an unknown name.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.basis_matrix("bezier", degree=2)
    Matrix([
    [ 1, -2, 1],
    [-2,  2, 0],
    [ 1,  0, 0]])
    """
    if not isinstance(name, str) or name not in BASES:
        raise ValueError(f"basis must be one of {sorted(BASES)}, got {name!r}")
    degree = degree_arg(degree)
    if name in _CUBIC_ONLY and degree != 3:
        raise ValueError(f"the {name} basis is cubic only, got degree={degree}")
    if name == "power":
        return power_matrix(degree)
    if name == "hermite":
        return hermite_matrix()
    if name == "bezier":
        return bezier_matrix(degree)
    if name == "bspline":
        return bspline_matrix(degree)
    if name == "catmull_rom":
        return cardinal_matrix(sp.Rational(1, 2))
    return cardinal_matrix(tension)


def conversion(source: str, target: str, tension=HALF, degree: int = 3) -> sp.Matrix:
    """C = M_target^-1·M_source, so G_target = C·G_source describes the same curve.

    Mirrors ``splinelab.basis.conversion``; ``degree`` (default 3) also allows power, bezier
    and bspline of other degrees. A singular target (cardinal with tension 0) raises.

    Parameters
    ----------
    source, target : str
        Names in `BASES`.
    tension : number
    degree : int

    Returns
    -------
    sympy.Matrix

    Raises
    ------
    ValueError
        For unknown names or a singular target.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.conversion("hermite", "bezier").row(1)
    Matrix([[1, 0, 1/3, 0]])
    """
    m_src = basis_matrix(source, tension, degree)
    m_tgt = basis_matrix(target, tension, degree)
    if sp.simplify(m_tgt.det()) == 0:
        raise ValueError(
            f"the {target} matrix is singular (tension={tension}), so it cannot be a target"
        )
    return (m_tgt.inv() * m_src).applyfunc(sp.cancel)


def hermite_to_bezier() -> sp.Matrix:
    """Bézier controls from [P0, P1, R0, R1]: expect P0, P0 + R0/3, P1 - R1/3, P1.

    Returns
    -------
    sympy.Matrix
        4 x 4.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.hermite_to_bezier().row(2)
    Matrix([[0, 1, 0, -1/3]])
    """
    return conversion("hermite", "bezier")


def bezier_to_hermite() -> sp.Matrix:
    """Hermite geometry [P0, P3, 3(P1-P0), 3(P3-P2)] from Bézier controls.

    Returns
    -------
    sympy.Matrix
        4 x 4.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.bezier_to_hermite().row(2)
    Matrix([[-3, 3, 0, 0]])
    """
    return conversion("bezier", "hermite")


def catmull_rom_to_bezier() -> sp.Matrix:
    """Bézier controls of a Catmull–Rom segment from [P_{i-1}, P_i, P_{i+1}, P_{i+2}].

    Returns
    -------
    sympy.Matrix
        4 x 4.

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.catmull_rom_to_bezier().row(1)
    Matrix([[-1/6, 1, 1/6, 0]])
    """
    return conversion("catmull_rom", "bezier")


def bspline_to_bezier(degree: int = 3) -> sp.Matrix:
    """Bézier controls of one uniform B-spline segment of any degree.

    Parameters
    ----------
    degree : int
    Returns
    -------
    sympy.Matrix
        (degree + 1) x (degree + 1).

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.bspline_to_bezier(2).row(0)
    Matrix([[1/2, 1/2, 0]])
    """
    return conversion("bspline", "bezier", degree=degree)


def bezier_to_bspline(degree: int = 3) -> sp.Matrix:
    """Uniform B-spline controls that reproduce a Bézier segment of any degree.

    Parameters
    ----------
    degree : int
    Returns
    -------
    sympy.Matrix
        (degree + 1) x (degree + 1).

    Examples
    --------
    >>> import splinelab.symbolic as S
    >>> S.bezier_to_bspline(2).row(0)
    Matrix([[2, -1, 0]])
    """
    return conversion("bezier", "bspline", degree=degree)
