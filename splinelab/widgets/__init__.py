"""Interactive explorers (ipympl + ipywidgets) used by the lessons.

`Explorer` is the one base: draggable point sets and tangent handles with pixel-space
hit-testing, sliders/dropdowns, a readout, and plain-method callbacks that tests drive
without a browser. Topic explorers (`HermiteExplorer`, `SplineExplorer`, ...) extend it.
Importing this package loads matplotlib and ipywidgets (``import splinelab`` does not).
"""

from .base import Explorer, fmt_point
from .hermite import HermiteExplorer, SplineExplorer

__all__ = ["Explorer", "fmt_point", "HermiteExplorer", "SplineExplorer"]
