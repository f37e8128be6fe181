"""splinelab: parametric curves, surfaces and polygon meshes, numerically and exactly.

``import splinelab`` loads numpy, the curve classes, ``basis``, ``geometry``, ``continuity``
and ``ops``. ``surfaces``, ``mesh`` and ``fit`` (numpy only, but some 30 modules, which would
take the import past 1.5x ``import numpy``; benchmarks/bench_import.py) load on first
attribute access, so ``sl.mesh.cube()`` just works and no library module imports inside a
function. What needs a heavy dependency is separate: ``import splinelab.symbolic`` loads sympy, and
``splinelab.plot`` / ``splinelab.widgets`` load matplotlib and ipywidgets.
"""

from importlib import import_module

from . import basis, continuity, geometry, ops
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

_LAZY = ("surfaces", "mesh", "fit")

__all__ = [
    "basis", "analytic", "continuity", "geometry", "ops", *_LAZY,
    "Curve", "PolynomialSpline", "PowerCurve", "Hermite", "HermiteSpline", "CubicSpline",
    "Bezier", "RationalBezier", "BSpline", "NURBS", "CatmullRom", "chaikin", "PiecewiseCurve",
]


def __getattr__(name):  # PEP 562: import the surface and mesh subpackages on first access
    if name in _LAZY:
        module = import_module(f".{name}", __name__)
        globals()[name] = module
        return module
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
