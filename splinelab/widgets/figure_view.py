"""`FigureView`: the anywidget that shows an explorer's figure in the browser.

The ES module (``figure_view.js``, shipped inside the package, no build step) paints the
static background PNG and the frames of `splinelab.widgets.scene` on a canvas, sends 2-D
pointer drags to the kernel (at most two messages in flight, one per 100 ms while it
predicts; stale positions dropped),
paints each drag move at once from the frame's drag Jacobian (``Explorer.drag_jacobian``)
until the kernel's exact frame arrives, and orbits 3-D axes itself. Traits: ``size`` (CSS
px), ``background`` (PNG) with ``background_id``,
``scene`` (JSON) with ``scene_data`` (float32 bytes), ``dpr`` (the browser's device pixel
ratio, for a sharp background).
"""

from __future__ import annotations

from pathlib import Path

import anywidget
import traitlets

__all__ = ["FigureView"]

HERE = Path(__file__).resolve().parent


class FigureView(anywidget.AnyWidget):
    _esm = (HERE / "figure_view.js").read_text(encoding="utf-8")
    _css = """
    .splinelab-figure { display: inline-block; line-height: 0; user-select: none; }
    .splinelab-canvas { outline: none; cursor: crosshair; }
    """
    size = traitlets.List([600, 450]).tag(sync=True)
    background = traitlets.Bytes(b"").tag(sync=True)
    background_id = traitlets.Int(0).tag(sync=True)
    scene = traitlets.Unicode("").tag(sync=True)
    scene_data = traitlets.Bytes(b"").tag(sync=True)
    dpr = traitlets.Float(1.0).tag(sync=True)
