"""Curve families: one module per family, all built on `Curve`."""

from . import analytic
from .base import Curve
from .bezier import Bezier
from .bspline import BSpline
from .cardinal import CatmullRom
from .chaikin import chaikin
from .hermite import CubicSpline, Hermite, HermiteSpline
from .nurbs import NURBS
from .piecewise import PiecewiseCurve
from .power import PolynomialSpline, PowerCurve
from .rational import RationalBezier

__all__ = ["Curve", "PolynomialSpline", "PowerCurve"]
__all__ += ["BSpline"]
__all__ += ["Bezier", "RationalBezier"]
__all__ += ["analytic", "Hermite", "HermiteSpline", "CubicSpline", "PiecewiseCurve"]
__all__ += ["CatmullRom", "NURBS", "chaikin"]
