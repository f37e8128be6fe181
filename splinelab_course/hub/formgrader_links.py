"""A Jupyter server extension for the hub instructor's server: the formgrader's links to files,
folders, notebooks and the terminal point into JupyterLab behind the hub's prefix.

nbgrader 0.9's formgrader, opened on its own (``/user/<instructor>/formgrader/``, not inside
JupyterLab's panel), links a course folder to ``/tree/<path>``, a graded notebook to
``/notebooks/<path>`` and a file to ``/edit/<path>`` (``linkTo`` in its ``static/js/utils.js``),
and the command line to ``<base_url>/terminals/1``: the classic notebook's pages, the first
three without the server's base URL. On the hub those leave the instructor's server (the hub
answers 404), and none of them is a JupyterLab page. Every formgrader page (its own and the
grading page nbconvert renders) loads ``utils.js``; this extension serves it with an addition
(:data:`ADDITION`): a ``linkTo`` that points at ``<base_url>/lab/tree/<path>`` (inside
JupyterLab's panel nbgrader's own, which sends JupyterLab a message, is kept) and the terminal
link at ``<base_url>/lab/terminals/1``; the base URL is taken from the script's own URL (the
formgrader's own pages and its grading page set the page's ``base_url`` differently). The
route is put first in the server's router, as in :mod:`.formgrader_guard`.
"""

from __future__ import annotations

from pathlib import Path

from jupyter_server.base.handlers import JupyterHandler
from tornado import web
from tornado.routing import HostMatches, Rule

UTILS = "/formgrader/static/js/utils.js"
ADDITION = """
// --- the hub's links (splinelab_course/hub/formgrader_links.py) ---
;  // (utils.js ends without one: the function below would be called on its last expression)
(function () {
  var nbgraderLinkTo = linkTo;
  // the server's base URL from this file's own (pages set base_url differently, after it)
  var server = document.currentScript.src.replace(/^[a-z]+:\\/\\/[^\\/]+/, "")
    .replace(/\\/formgrader\\/static\\/js\\/utils\\.js([?#].*)?$/, "");
  function lab() {
    return server + "/lab";
  }
  linkTo = function (type, path) {
    if (window !== window.top) {
      return nbgraderLinkTo(type, path);
    }
    var url = lab() + "/tree/" + path.split("/").map(encodeURIComponent).join("/");
    return function (_, el) {
      return $(el).attr("href", url).attr("target", "_blank")[0];
    };
  };
  $(function () {
    $("a[href$='/terminals/1']").attr("href", lab() + "/terminals/1");
  });
})();
"""


def utils_js() -> bytes:
    """nbgrader's ``utils.js`` with :data:`ADDITION` after it."""
    from nbgrader.server_extensions.formgrader import handlers

    return (Path(handlers.static_path, "js", "utils.js").read_bytes()
            + ADDITION.encode())


class UtilsHandler(JupyterHandler):
    @web.authenticated
    def get(self):
        self.set_header("Content-Type", "application/javascript; charset=UTF-8")
        self.set_header("Cache-Control", "no-cache")
        self.finish(utils_js())


def _jupyter_server_extension_points():
    return [{"module": __name__}]


def _load_jupyter_server_extension(serverapp):
    app = serverapp.web_app
    base = app.settings.get("base_url", "/").rstrip("/")
    router = web._ApplicationRouter(app, [(base + UTILS, UtilsHandler)])
    app.default_router.rules.insert(0, Rule(HostMatches(".*$"), router))
    serverapp.log.info("splinelab hub: the formgrader's links point into JupyterLab")


load_jupyter_server_extension = _load_jupyter_server_extension
