"""Parametric surfaces and tensor-product patches (same style as the curve API)."""

from .base import Surface
from .patches import BezierPatch, BicubicPatch, BSplinePatch, NURBSPatch, TensorPatch

__all__ = ["Surface", "TensorPatch", "BezierPatch", "BSplinePatch", "NURBSPatch", "BicubicPatch"]
