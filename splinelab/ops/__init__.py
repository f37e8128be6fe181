"""Curve manipulation for every family (the CAD chapter's §2.5 [CAD]): segmentation and trimming,
intersection, transformation, arc length and arc-length reparametrization, flattening.

Each operation re-expresses its result in the input's own family where one exists
(Bézier, rational Bézier, power form) and otherwise returns a generic wrapper `Curve`.
"""

from .flatten import flatten
from .intersect import intersect
from .length import ArcLengthCurve, arc_length, arc_length_parametrize, nearest
from .transform import transform, transform_points, transform_samples
from .trim import Reparametrized, segment, trim

__all__ = [
    "trim", "segment", "Reparametrized", "intersect", "transform", "transform_points",
    "transform_samples", "arc_length", "arc_length_parametrize", "ArcLengthCurve", "nearest",
    "flatten",
]
