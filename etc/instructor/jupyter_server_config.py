"""The course's JupyterLab server: the settings both roles share (etc/jupyter_server_common.py);
what differs by role is in this folder's JSON and labconfig files."""

import os

load_subconfig(  # noqa: F821  (provided by traitlets when Jupyter loads this file)
    os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                 "jupyter_server_common.py"))
