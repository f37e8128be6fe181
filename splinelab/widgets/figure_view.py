"""`FigureView`: the anywidget that shows an explorer's figure in the browser.

The ES module (``figure_view.js``, shipped inside the package, no build step) paints the
static background PNG and the frames of `splinelab.widgets.scene` on a canvas, sends 2-D
pointer drags to the kernel (at most two messages in flight, one per 100 ms while it
predicts; stale positions dropped),
paints each drag move at once from the frame's drag Jacobian (``Explorer.drag_jacobian``)
until the kernel's exact frame arrives, and orbits 3-D axes itself. Traits: ``size`` (CSS
px), ``background`` (PNG) with ``background_id``,
``scene`` (JSON) with ``scene_data`` (float32 bytes), ``dpr`` (the browser's device pixel
ratio, for a sharp background), ``label`` (the accessible name) and ``description`` (the
state in words, announced through a polite live region at most once a second and when a
move ends). Keyboard: Tab and Shift+Tab step through the frame's ``handles`` (and 3-D
views), arrow keys move the selected handle by ``KEY_STEP_PX`` (Shift: ten times) as a press,
a move and a release, the kernel's drag path, and turn a 3-D view (+ and - zoom).
Reduced motion (the browser's ``prefers-reduced-motion: reduce``): a control that animates
by itself (class ``splinelab-autoplay``, e.g. the motion player's ▶) is not shown, so
nothing moves unless the student steps it (the player's frame slider).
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
    .splinelab-canvas:focus-visible { outline: 2px solid #000; outline-offset: 2px; }
    .splinelab-live { position: absolute; width: 1px; height: 1px; overflow: hidden;
                      clip: rect(0 0 0 0); clip-path: inset(50%); white-space: nowrap; }
    @media (prefers-reduced-motion: reduce) {
      .splinelab-autoplay { display: none !important; }
    }
    """
    size = traitlets.List([600, 450]).tag(sync=True)
    background = traitlets.Bytes(b"").tag(sync=True)
    background_id = traitlets.Int(0).tag(sync=True)
    scene = traitlets.Unicode("").tag(sync=True)
    scene_data = traitlets.Bytes(b"").tag(sync=True)
    dpr = traitlets.Float(1.0).tag(sync=True)
    label = traitlets.Unicode("").tag(sync=True)
    description = traitlets.Unicode("").tag(sync=True)
