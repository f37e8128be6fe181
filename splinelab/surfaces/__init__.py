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
from . import tessellate  # noqa: E402
from .constructions import (  # noqa: E402
    cylinder_bezier,
    cylinder_nurbs,
    cylinder_radial_error,
    sphere_patches,
)
from .continuity import PatchJunction, patch_junction  # noqa: E402
from .tessellate import AdaptiveTessellation, grid_mesh, operation_counts  # noqa: E402

__all__ += ["tessellate", "cylinder_bezier", "cylinder_nurbs", "cylinder_radial_error",
            "sphere_patches", "PatchJunction", "patch_junction", "AdaptiveTessellation",
            "grid_mesh", "operation_counts"]
