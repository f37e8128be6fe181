"""An explorer's `FigureView` front end (figure_view.js) run in node, wired to the kernel
object in this process: what the browser would receive, paint and send, without a browser.

``JsView(explorer)`` renders one view of the explorer's FigureView model in node
(tests/figure_view_harness.mjs, a stand-in DOM and canvas). ``sync()`` sends the traits that
changed since the last sync in one message (as ipywidgets does at the end of a kernel
step), ``painted()`` is the kernel frame number and CRC-32 of the numbers of the view's last
paint, and the messages the view sends (pointer, keyboard, view) are handed to the explorer
as the browser's comm would hand them.
"""

from __future__ import annotations

import base64
import json
import shutil
import subprocess
import zlib
from pathlib import Path

HARNESS = Path(__file__).resolve().parent / "figure_view_harness.mjs"
NODE = shutil.which("node")
TRAITS = ("size", "background", "background_id", "scene", "scene_data", "dpr", "label",
          "description")


def kernel_frame(fv) -> dict:
    """The kernel's current frame: its number and the CRC-32 of its own numbers (without a
    drag Jacobian appended)."""
    sc = json.loads(fv.scene)
    data = fv.scene_data
    if "jac" in sc:
        data = data[:4 * sc["jac"]["o"]]
    return {"frame": sc.get("frame"), "crc": zlib.crc32(data) & 0xFFFFFFFF, "n": len(data) // 4}


class JsView:
    def __init__(self, explorer):
        self.ex = explorer
        self.fv = explorer.figure_view
        self.proc = subprocess.Popen([NODE, str(HARNESS)], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, text=True, bufsize=1)
        self.kernel_messages: list[dict] = []
        self.fv.send = self._kernel_send   # the explorer's custom messages go to the view
        _ = explorer.widget                 # displayed: frames are sent from now on
        self._last = self._state()
        self.view = self._call({"op": "render", "state": self._encode(self._last)})["view"]

    # -- plumbing ----------------------------------------------------------------------
    def _state(self) -> dict:
        return {k: getattr(self.fv, k) for k in TRAITS if self.fv.has_trait(k)}

    @staticmethod
    def _encode(state: dict) -> dict:
        return {k: {"b64": base64.b64encode(v).decode()} if isinstance(v, bytes) else v
                for k, v in state.items()}

    def _call(self, cmd: dict) -> dict:
        self.proc.stdin.write(json.dumps(cmd) + "\n")
        self.proc.stdin.flush()
        answer = json.loads(self.proc.stdout.readline())
        if "error" in answer:
            raise RuntimeError(f"figure_view.js: {answer['error']}")
        return answer

    def _kernel_send(self, content, *args, **kwargs):
        self.kernel_messages.append(content)
        self.sync()
        self._call({"op": "msg", "content": content})

    def sync(self) -> None:
        """Send the traits the kernel changed since the last sync, as one message."""
        now = self._state()
        changed = {k: v for k, v in now.items() if self._last.get(k) != v}
        self._last = now
        if changed:
            self._call({"op": "set", "state": self._encode(changed)})

    def deliver(self) -> int:
        """Hand the messages the view sent to the explorer (each answered before the next,
        as the kernel handles a comm); returns how many were delivered."""
        n = 0
        while True:
            sent = self._call({"op": "painted", "view": self.view})["sent"]
            if not sent:
                return n
            for msg in sent:
                self.ex._on_view_message(self.fv, msg, [])
                self.sync()
                n += 1

    # -- what a test uses ----------------------------------------------------------------
    def painted(self) -> dict | None:
        self.sync()
        return self._call({"op": "painted", "view": self.view})["painted"]

    def fresh_view(self) -> int:
        """A second view of the same model (what a re-rendered output shows)."""
        self.sync()
        return self._call({"op": "render", "state": {}})["view"]

    def painted_by(self, view: int) -> dict | None:
        return self._call({"op": "painted", "view": view})["painted"]

    def key(self, key: str, *, shift: bool = False, view: int | None = None) -> None:
        self._call({"op": "event", "view": self.view if view is None else view,
                    "type": "keydown", "props": {"key": key, "shiftKey": shift}})

    def pointer(self, kind: str, x: float, y: float) -> None:
        """A left-button pointer event at canvas CSS pixel (x, y)."""
        self._call({"op": "event", "view": self.view, "type": kind,
                    "props": {"clientX": x, "clientY": y, "button": 0, "pointerId": 1}})

    def focus(self) -> None:
        self._call({"op": "event", "view": self.view, "type": "focus"})

    def blur(self) -> None:
        self._call({"op": "event", "view": self.view, "type": "blur"})

    def timers(self) -> None:
        self._call({"op": "timers"})

    def dom(self) -> list[dict]:
        self.sync()
        return self._call({"op": "dom", "view": self.view})["elements"]

    def close(self) -> None:
        if self.proc.poll() is None:
            self.proc.stdin.close()
            self.proc.wait(timeout=10)
