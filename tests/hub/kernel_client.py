"""Run code in a kernel of a user's single-user server, as JupyterLab does: start it with the
REST API, send ``execute_request`` over the kernel's websocket, collect what comes back.

Authenticated with the user's browser session (its cookies, and the ``_xsrf`` cookie as the
X-XSRFToken header for the REST call), so the kernel is started by the real server that the
hub spawned, inside that user's limits.
"""

from __future__ import annotations

import asyncio
import datetime
import json
import uuid
from concurrent.futures import ThreadPoolExecutor


def start_kernel(page, server_url: str) -> str:
    xsrf = next((c["value"] for c in page.context.cookies() if c["name"] == "_xsrf"), "")
    resp = page.request.post(f"{server_url}/api/kernels", data="{}",
                             headers={"X-XSRFToken": xsrf, "Content-Type": "application/json"})
    assert resp.ok, (resp.status, resp.text()[:500])
    return resp.json()["id"]


def execute(page, server_url: str, kernel_id: str, code: str, timeout: float = 120) -> dict:
    """{"stdout": text, "error": ename or None, "state": "idle" | "restarting" | "dead" |
    "closed" | "timeout"}: how the execution ended."""
    cookie = "; ".join(f"{c['name']}={c['value']}" for c in page.context.cookies())
    ws_url = server_url.replace("http", "ws", 1) + f"/api/kernels/{kernel_id}/channels"
    # in a thread of its own: the sync Playwright API already runs an event loop in this one
    with ThreadPoolExecutor(1) as pool:
        return pool.submit(asyncio.run, _execute(ws_url, cookie, code, timeout)).result()


async def _execute(ws_url: str, cookie: str, code: str, timeout: float) -> dict:
    from tornado.httpclient import HTTPRequest
    from tornado.websocket import websocket_connect

    ws = await websocket_connect(HTTPRequest(ws_url, headers={"Cookie": cookie}))
    msg_id, session = uuid.uuid4().hex, uuid.uuid4().hex
    ws.write_message(json.dumps({
        "header": {"msg_id": msg_id, "username": "test", "session": session,
                   "msg_type": "execute_request", "version": "5.3",
                   "date": datetime.datetime.now(datetime.timezone.utc).isoformat()},
        "parent_header": {}, "metadata": {}, "channel": "shell", "buffers": [],
        "content": {"code": code, "silent": False, "store_history": False,
                    "user_expressions": {}, "allow_stdin": False, "stop_on_error": True}}))
    out = {"stdout": "", "error": None, "state": "timeout"}
    loop = asyncio.get_running_loop()
    deadline = loop.time() + timeout
    try:
        while (left := deadline - loop.time()) > 0:
            try:
                raw = await asyncio.wait_for(ws.read_message(), left)
            except asyncio.TimeoutError:
                break
            if raw is None:
                out["state"] = "closed"
                break
            msg = json.loads(raw)
            kind, content = msg.get("msg_type"), msg.get("content", {})
            mine = msg.get("parent_header", {}).get("msg_id") == msg_id
            if kind == "status" and content.get("execution_state") in ("restarting", "dead"):
                out["state"] = content["execution_state"]  # the kernel died (not our reply)
                break
            if not mine:
                continue
            if kind == "stream":
                out["stdout"] += content.get("text", "")
            elif kind == "error":
                out["error"] = content.get("ename")
            elif kind == "status" and content.get("execution_state") == "idle":
                out["state"] = "idle"
                break
    finally:
        ws.close()
    return out
