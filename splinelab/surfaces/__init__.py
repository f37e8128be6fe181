"""Parametric surfaces and tensor-product patches (same style as the curve API)."""

from .base import Surface
from .patches import BezierPatch, BicubicPatch, BSplinePatch, NURBSPatch, TensorPatch

__all__ = ["Surface", "TensorPatch", "BezierPatch", "BSplinePatch", "NURBSPatch", "BicubicPatch"]
from .parametric import (  # noqa: E402
    FormulaSurface,
    SweptSurface,
    ellipsoid,
    revolution,
    sphere,
    sweep,
    torus,
)

__all__ += ["FormulaSurface", "SweptSurface", "ellipsoid", "revolution", "sphere", "sweep", "torus"]
