"""Curve families: one module per family, all built on `Curve`."""

from .base import Curve
from .power import PolynomialSpline, PowerCurve

__all__ = ["Curve", "PolynomialSpline", "PowerCurve"]
