"""splinelab.symbolic: exact SymPy derivations (the only part of splinelab that imports sympy).

Every matrix is derived from its definition (constraints inverted, polynomials expanded,
the Cox–de Boor recursion run on integer knots), in exact Rationals; ``splinelab.basis``
mirrors them in float64 and the tests check the two agree.
"""

from ._core import T, coefficient_matrix, power_row
from .blending import blending
from .conversion import (
    BASES,
    basis_matrix,
    bezier_to_bspline,
    bezier_to_hermite,
    bspline_to_bezier,
    catmull_rom_to_bezier,
    conversion,
    hermite_to_bezier,
)
from .junction import Junction, curvature_vector, junction
from .matrices import (
    bezier_matrix,
    bspline_matrix,
    cardinal_geometry,
    cardinal_matrix,
    constraint_matrix,
    derivative_matrix,
    hermite_constraints,
    hermite_derivative_matrix,
    hermite_matrix,
    line_matrix,
    power_matrix,
)
from .polynomials import bernstein, cox_de_boor, cox_de_boor_piece

__all__ = [
    "T", "power_row", "coefficient_matrix", "blending",
    "BASES", "basis_matrix", "conversion", "hermite_to_bezier", "bezier_to_hermite",
    "catmull_rom_to_bezier", "bspline_to_bezier", "bezier_to_bspline",
    "Junction", "junction", "curvature_vector",
    "constraint_matrix", "line_matrix", "hermite_constraints", "hermite_matrix",
    "derivative_matrix", "hermite_derivative_matrix", "power_matrix", "bezier_matrix",
    "bspline_matrix", "cardinal_geometry", "cardinal_matrix",
    "bernstein", "cox_de_boor", "cox_de_boor_piece",
]
