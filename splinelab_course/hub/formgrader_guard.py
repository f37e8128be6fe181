"""A Jupyter server extension for the hub instructor's server: the formgrader's buttons that
collect, autograde or feed back answer 403 with a pointer to ``splinelab-course hub grade``.

nbgrader's formgrader runs those steps inside the instructor's own server: Autograde executes
the student's notebook as the instructor, unsandboxed, and Collect follows the symbolic links
a student left in the exchange. On the hub they are one sandboxed, root-run step instead
(``splinelab-course hub grade``: :mod:`.exchange` collects, the grader's sandbox runs the
code). The
rest of the formgrader (assignments, release, manual grading, the gradebook) is untouched.

The routes are put first in the server's router, so the formgrader's own handlers for the
same paths (registered by nbgrader's extension, whichever loads first) are never reached.
"""

from __future__ import annotations

import json

from jupyter_server.base.handlers import JupyterHandler
from tornado import web
from tornado.routing import HostMatches, Rule

MESSAGE = ("On this hub, collecting, autograding and releasing feedback is one sandboxed "
           "step run by the administrator: sudo splinelab-course hub grade ASSIGNMENT "
           "(docs/deploy.md). The formgrader shows its results.")
BLOCKED = [r"/formgrader/api/submission/[^/]+/[^/]+/autograde",
           r"/formgrader/api/assignment/[^/]+/collect",
           r"/formgrader/api/assignment/[^/]+(?:/[^/]+)?/generate_feedback",
           r"/formgrader/api/assignment/[^/]+(?:/[^/]+)?/release_feedback"]


class RefusedHandler(JupyterHandler):
    def _refuse(self, *_):
        self.set_status(403)
        self.set_header("Content-Type", "application/json")
        self.finish(json.dumps({"success": False, "error": MESSAGE, "log": MESSAGE}))

    get = post = put = delete = _refuse

    def check_xsrf_cookie(self):  # refused either way; no token needed to be told so
        return


def _jupyter_server_extension_points():
    return [{"module": __name__}]


def _load_jupyter_server_extension(serverapp):
    app = serverapp.web_app
    base = app.settings.get("base_url", "/").rstrip("/")
    handlers = [(base + pattern, RefusedHandler) for pattern in BLOCKED]
    router = web._ApplicationRouter(app, handlers)
    app.default_router.rules.insert(0, Rule(HostMatches(".*$"), router))
    serverapp.log.info("splinelab hub: formgrader collect/autograde/feedback refused "
                       "(splinelab-course hub grade does them, sandboxed)")


load_jupyter_server_extension = _load_jupyter_server_extension
