"""splinelab: parametric curves, surfaces and polygon meshes, numerically and exactly.

``import splinelab`` loads only numpy; ``import splinelab.symbolic`` loads sympy,
``splinelab.plot`` and ``splinelab.widgets`` load matplotlib and ipywidgets.
"""

from . import basis
from .curves import Curve, PolynomialSpline, PowerCurve
from .curves.bspline import BSpline

__version__ = "0.1.0"

__all__ = ["basis", "Curve", "PolynomialSpline", "PowerCurve"]
__all__ += ["BSpline"]
