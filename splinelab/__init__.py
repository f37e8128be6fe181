"""splinelab: parametric curves, surfaces and polygon meshes, numerically and exactly.

``import splinelab`` loads only numpy; ``import splinelab.symbolic`` loads sympy,
``splinelab.plot`` and ``splinelab.widgets`` load matplotlib and ipywidgets.
"""

from . import basis, continuity, geometry
from .curves import Curve, PolynomialSpline, PowerCurve
from .curves.bspline import BSpline
from .curves.cardinal import CatmullRom
from .curves.chaikin import chaikin
from .curves.nurbs import NURBS
from .curves.bezier import Bezier
from .curves.rational import RationalBezier
from . import ops
from .curves import analytic
from .curves.hermite import CubicSpline, Hermite, HermiteSpline
from .curves.piecewise import PiecewiseCurve

__version__ = "0.1.0"

__all__ = ["basis", "Curve", "PolynomialSpline", "PowerCurve"]
__all__ += ["continuity", "geometry"]
__all__ += ["BSpline"]
__all__ += ["Bezier", "RationalBezier"]
__all__ += ["analytic", "Hermite", "HermiteSpline", "CubicSpline", "PiecewiseCurve"]
__all__ += ["CatmullRom", "NURBS", "chaikin"]
__all__ += ["ops"]

from . import surfaces  # noqa: E402

__all__ += ["surfaces"]
from . import mesh  # noqa: E402

__all__ += ["mesh"]
