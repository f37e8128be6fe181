#!/bin/sh
# Entry point of the single-user image. Kubernetes runs each student's pod under its own uid
# (deploy/kubernetes/z2jh-values.yaml), so that the nbgrader exchange's Unix permissions keep students
# apart as on the local hub. nbgrader and Jupyter look the uid up in /etc/passwd: give it the
# hub's user name (the image leaves /etc/passwd writable by group users, inside the pod only).
set -eu
if ! id -un >/dev/null 2>&1; then
    echo "${JUPYTERHUB_USER:-student}:x:$(id -u):$(id -g):splinelab:${HOME}:/bin/bash" >> /etc/passwd
fi
# the lessons: the user's own copy, made once (later starts keep the student's edits)
[ -d "${HOME}/lessons" ] || cp -r /opt/splinelab/lessons "${HOME}/lessons"
# fetched assignments land in ~/exercises/<assignment>/ (the image's nbgrader configuration)
mkdir -p "${HOME}/exercises"
exec "$@"
