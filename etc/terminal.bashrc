# The lab terminal of the splinelab course (make lab, make lab-instructor): your usual bash
# setup, then the course's Python environment first on PATH, so that `nbgrader validate`,
# `python` and `jupyter` are the course's. (A login shell would reset PATH from /etc/profile.)
[ -f "$HOME/.bashrc" ] && . "$HOME/.bashrc"
[ -n "$SPLINELAB_BIN" ] && export PATH="$SPLINELAB_BIN:$PATH"
