"""One explorer of every class, built the way the lessons build them (their figure sizes).

Shared by the widget tests (``cases()``), the browser tests (tests/ui) and
benchmarks/bench_ui.py (``notebook()``). Each case: (class name, constructor expression,
handle label to drag or None, whether it has a 3-D view to orbit).
"""

from __future__ import annotations

SETUP = """\
%matplotlib widget
import numpy as np
import splinelab as sl
from splinelab import mesh as M
from splinelab.surfaces import BezierPatch, revolution
from splinelab.widgets import *

def vase_from(points, angle):
    curve = sl.Bezier(np.column_stack([points[:, 0], np.zeros(len(points)), points[:, 1]]))
    return revolution(curve, angle=angle)

def box_model(distance, subdivide):
    m = M.extrude(M.square(), 0, distance, keep_base=True)
    return m

net0 = np.zeros((4, 4, 3))
net0[..., 0], net0[..., 1] = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
net0[1:3, 1:3, 2] = 1.5
rng = np.random.default_rng(7)
a_net = np.zeros((4, 4, 3))
a_net[..., 0], a_net[..., 1] = np.meshgrid(np.linspace(0, 1, 4), np.linspace(0, 1, 4),
                                           indexing="ij")
a_net[..., 2] = 0.3 * rng.normal(size=(4, 4))
b_net = a_net.copy(); b_net[..., 0] += 1; b_net[0] = a_net[-1]
"""

# (name, constructor expression, handle label to drag or None, orbit the 3-D view)
EXPLORERS = [
    ("AnalyticExplorer", "AnalyticExplorer()", "C", False),
    ("PowerBasisExplorer", "PowerBasisExplorer()", "P1", False),
    ("HermiteExplorer", "HermiteExplorer(p0=(0, 0), p1=(3, 0), v0=(3, 3), v1=(3, -3), "
     "show_blending=True)", "P1", False),
    ("SplineExplorer", "SplineExplorer(bc='natural')", "P2", False),
    ("BezierExplorer", "BezierExplorer([(0, 0), (1, 2), (2, -1), (4, 2), (5, 0)], hull=True, "
     "show_basis=True, line=[(0.0, 1.2), (5.0, 0.6)])", "P2", False),
    ("CircleExplorer", "CircleExplorer(n_arcs=4, rule='midpoint')", "P1", False),
    ("JunctionExplorer", "JunctionExplorer()", "Q2", False),
    ("CoefficientExplorer", "CoefficientExplorer()", "n(1)", False),
    ("MotionPlayer", "MotionPlayer()", "Q2", False),
    ("KnotVectorEditor", "KnotVectorEditor()", "u4", False),
    ("LocalControlExplorer", "LocalControlExplorer(degree=3, knots='uniform')", "P3", False),
    ("CardinalExplorer", "CardinalExplorer()", "P2", False),
    ("WeightsExplorer", "WeightsExplorer()", "P1", False),
    ("SurfaceExplorer", "SurfaceExplorer(vase_from, [[1.0, 0.0], [1.8, 0.6], [0.3, 1.2], "
     "[0.9, 2.0]], {'angle': (0.3, 2 * np.pi, 2 * np.pi, 0.01)}, curve=sl.Bezier)", "P1", True),
    ("ControlNetExplorer", "ControlNetExplorer(net0)", "P11", True),
    ("TessellationExplorer", "TessellationExplorer(BezierPatch(a_net), BezierPatch(b_net), "
     "tol_a=0.0, tol_b=-2.0)", None, True),
    ("QueryExplorer", "QueryExplorer()", "3", False),
    ("MeshExplorer", "MeshExplorer(box_model, {'distance': (0.0, 2.0, 1.0, 0.1), "
     "'subdivide': (0, 5, 0)}, title='box modeling')", None, True),
    ("SubdivisionExplorer", "SubdivisionExplorer(M.cube(), max_level=4)", None, True),
    ("FitExplorer", "FitExplorer()", "Q3", False),
]



def namespace() -> dict:
    """SETUP executed (without the %matplotlib line), for building cases in the kernel."""
    ns: dict = {}
    exec("\n".join(line for line in SETUP.splitlines() if not line.startswith("%")), ns)
    return ns


def build(name: str, ns: dict | None = None):
    """The explorer of case ``name``."""
    ns = namespace() if ns is None else ns
    expr = {n: e for n, e, _, _ in EXPLORERS}[name]
    return eval(expr, ns)  # noqa: S307 - our own constructor expressions


# the last cell of ``notebook``: prints the kernel's current frame of every explorer (its
# number and the CRC-32 of its float32 numbers), for comparing with what the page painted
FRAMES = """\
# kernel frames
import json as _json, zlib as _zlib
def _kernel_frame(fv):
    sc = _json.loads(fv.scene)
    data = fv.scene_data[:4 * sc["jac"]["o"]] if "jac" in sc else fv.scene_data
    return {"frame": sc["frame"], "crc": _zlib.crc32(data) & 0xFFFFFFFF, "n": len(data) // 4}
print("FRAMES " + _json.dumps([_kernel_frame(globals()[n].figure_view) for n in %r]))
"""


def notebook(specs) -> dict:
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells.append(nbformat.v4.new_code_cell(SETUP))
    for name, expr, _, _ in specs:
        nb.cells.append(nbformat.v4.new_code_cell(f"ex_{name} = {expr}\nex_{name}"))
    nb.cells.append(nbformat.v4.new_code_cell(FRAMES % [f"ex_{n}" for n, *_ in specs]))
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    return nb


