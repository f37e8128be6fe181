"""splinelab: parametric curves, surfaces and polygon meshes, numerically and exactly.

``import splinelab`` loads numpy and the curve classes only. The subpackages
``continuity``, ``geometry``, ``ops``, ``surfaces`` and ``mesh`` load on first use
(``sl.mesh.cube()`` just works); ``import splinelab.symbolic`` loads sympy, and
``splinelab.plot`` / ``splinelab.widgets`` load matplotlib and ipywidgets.
"""

from importlib import import_module

from . import basis
from .curves import (
    NURBS,
    BSpline,
    CatmullRom,
    CubicSpline,
    Curve,
    Hermite,
    HermiteSpline,
    PiecewiseCurve,
    PolynomialSpline,
    PowerCurve,
    RationalBezier,
    analytic,
    chaikin,
)
from .curves.bezier import Bezier

__version__ = "0.1.0"

_LAZY = ("continuity", "geometry", "ops", "surfaces", "mesh")

__all__ = [
    "basis", "analytic", *_LAZY,
    "Curve", "PolynomialSpline", "PowerCurve", "Hermite", "HermiteSpline", "CubicSpline",
    "Bezier", "RationalBezier", "BSpline", "NURBS", "CatmullRom", "chaikin", "PiecewiseCurve",
]


def __getattr__(name):  # PEP 562: import the heavier subpackages on first access
    if name in _LAZY:
        module = import_module(f".{name}", __name__)
        globals()[name] = module
        return module
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
