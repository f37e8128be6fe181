"""The course's Jupyter server settings: the kernel websocket without Nagle's delay."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("jupyter_server")

from traitlets.config.loader import PyFileConfigLoader  # noqa: E402
from traitlets.utils.importstring import import_item  # noqa: E402

from splinelab_course import lab_server  # noqa: E402

ETC = Path(__file__).resolve().parents[1] / "etc"


@pytest.mark.parametrize("role", ["student", "instructor"])
def test_both_roles_serve_the_kernel_websocket_without_nagle(role):
    cfg = PyFileConfigLoader("jupyter_server_config.py", path=str(ETC / role)).load_config()
    name = cfg.ServerApp.kernel_websocket_connection_class
    assert name == lab_server.CONNECTION_CLASS
    assert import_item(name) is lab_server.NoDelayKernelConnection


def test_the_connection_turns_nagle_off_before_it_connects(monkeypatch):
    calls = []

    class Handler:
        def set_nodelay(self, value):
            calls.append(("nodelay", value))

    def connect(self):
        calls.append(("connect", None))

    monkeypatch.setattr(lab_server.ZMQChannelsWebsocketConnection, "connect", connect)
    conn = lab_server.NoDelayKernelConnection.__new__(lab_server.NoDelayKernelConnection)
    monkeypatch.setattr(lab_server.NoDelayKernelConnection, "websocket_handler", Handler(),
                        raising=False)
    conn.connect()
    assert calls == [("nodelay", True), ("connect", None)]
