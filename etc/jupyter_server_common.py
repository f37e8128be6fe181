"""Server settings of the course's JupyterLab for both roles (etc/student and etc/instructor
load this file): terminals run bash with etc/terminal.bashrc, which puts the Python environment
that runs this server (the course's .venv, or the hub's environment) first on their PATH; the
kernel's websocket sends without Nagle's delay (splinelab_course/lab_server.py)."""

import os
import sys

c = get_config()  # noqa: F821  (provided by traitlets when Jupyter loads this file)

os.environ["SPLINELAB_BIN"] = os.path.dirname(sys.executable)
c.ServerApp.terminado_settings = {
    "shell_command": ["bash", "--rcfile",
                      os.path.join(os.path.dirname(os.path.abspath(__file__)), "terminal.bashrc")],
}
c.ServerApp.kernel_websocket_connection_class = \
    "splinelab_course.lab_server.NoDelayKernelConnection"
