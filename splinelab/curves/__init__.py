"""Curve families: one module per family, all built on `Curve`."""

from .base import Curve
from .power import PolynomialSpline, PowerCurve
from .bspline import BSpline

__all__ = ["Curve", "PolynomialSpline", "PowerCurve"]
__all__ += ["BSpline"]
