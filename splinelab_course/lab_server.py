"""The course's Jupyter server, tuned for explorers: the kernel's websocket without Nagle.

An explorer's frame and a widget update are small websocket messages. tornado leaves Nagle's
algorithm on for websockets (``tornado.websocket.WebSocketHandler.set_nodelay``), so such a
message can wait for the browser's delayed acknowledgement of the previous one (40 ms on
Linux) before it leaves the server. ``etc/jupyter_server_common.py`` (both roles, the hub's
servers included) and the browser tests' server (`splinelab_course.browser.JupyterLab`) set
``ServerApp.kernel_websocket_connection_class`` to `CONNECTION_CLASS`. Measured by
``benchmarks/bench_ui.py`` (its echo row, an empty widget round trip): 52 ms before, 26 ms
after, median of 100, on the course's 2-core machine.
"""

from __future__ import annotations

from jupyter_server.services.kernels.connection.channels import ZMQChannelsWebsocketConnection

__all__ = ["CONNECTION_CLASS", "NoDelayKernelConnection"]


class NoDelayKernelConnection(ZMQChannelsWebsocketConnection):
    """jupyter_server's kernel websocket connection with TCP_NODELAY on its socket."""

    def connect(self):
        self.websocket_handler.set_nodelay(True)
        return super().connect()


CONNECTION_CLASS = f"{__name__}.{NoDelayKernelConnection.__name__}"
