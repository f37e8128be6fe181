"""Curve families: one module per family, all built on `Curve`."""

from .base import Curve
from .power import PolynomialSpline, PowerCurve
from .bspline import BSpline
from .cardinal import CatmullRom
from .chaikin import chaikin
from .nurbs import NURBS
from .bezier import Bezier
from .rational import RationalBezier
from . import analytic
from .hermite import CubicSpline, Hermite, HermiteSpline
from .piecewise import PiecewiseCurve

__all__ = ["Curve", "PolynomialSpline", "PowerCurve"]
__all__ += ["BSpline"]
__all__ += ["Bezier", "RationalBezier"]
__all__ += ["analytic", "Hermite", "HermiteSpline", "CubicSpline", "PiecewiseCurve"]
__all__ += ["CatmullRom", "NURBS", "chaikin"]
