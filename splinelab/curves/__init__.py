"""Curve families: one module per family, all built on `Curve`."""

from .base import Curve
from .power import PolynomialSpline, PowerCurve
from .bspline import BSpline
from .cardinal import CatmullRom
from .chaikin import chaikin
from .nurbs import NURBS

__all__ = ["Curve", "PolynomialSpline", "PowerCurve"]
__all__ += ["BSpline"]
__all__ += ["CatmullRom", "NURBS", "chaikin"]
