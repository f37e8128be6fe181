"""Interactive explorers (ipympl + ipywidgets) used by the lessons.

`Explorer` is the one base: draggable point sets and tangent handles with pixel-space
hit-testing, sliders/dropdowns, a readout, and plain-method callbacks that tests drive
without a browser. Every topic explorer extends it, one module per topic.
Importing this package loads matplotlib and ipywidgets (``import splinelab`` does not).
"""

from .analytic import AnalyticExplorer
from .base import Explorer, fmt_point
from .bezier import BezierExplorer, CircleExplorer
from .bspline import KnotVectorEditor, LocalControlExplorer
from .cardinal import CardinalExplorer
from .continuity import CoefficientExplorer, JunctionExplorer, MotionPlayer
from .fit import FitExplorer  # noqa: F401  (lesson 20)
from .hermite import HermiteExplorer, SplineExplorer
from .mesh import QueryExplorer
from .mesh3d import MeshExplorer, SubdivisionExplorer
from .nurbs import WeightsExplorer
from .polynomial import PowerBasisExplorer
from .surfaces import ControlNetExplorer, SurfaceExplorer, TessellationExplorer

__all__ = [
    "Explorer", "fmt_point",
    "AnalyticExplorer", "PowerBasisExplorer",                     # 01, 02
    "HermiteExplorer", "SplineExplorer",                          # 03
    "BezierExplorer", "CircleExplorer",                           # 04-06
    "JunctionExplorer", "CoefficientExplorer", "MotionPlayer",    # 07-09
    "KnotVectorEditor", "LocalControlExplorer", "CardinalExplorer", "WeightsExplorer",  # 10-13
    "SurfaceExplorer", "ControlNetExplorer", "TessellationExplorer",                    # 14-16
    "QueryExplorer", "MeshExplorer", "SubdivisionExplorer",                             # 17-19
]
