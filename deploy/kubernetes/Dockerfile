# The single-user image of the splinelab course: splinelab[lab] (JupyterLab, ipywidgets,
# ipympl, the lessons' explorers) plus the student side of nbgrader and jupyterhub-singleuser
# (the `hub` extra), nothing else. Build from the repository root:
#     docker build -f deploy/kubernetes/Dockerfile -t splinelab-singleuser:0.1.0 .
# Zero to JupyterHub runs it (deploy/kubernetes/z2jh-values.yaml); Binder/repo2docker users can use the
# same file (repo2docker honours a Dockerfile).
FROM python:3.11-slim-bookworm

ARG NB_USER=jovyan
ARG NB_UID=1000
ENV PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    PYTHONUNBUFFERED=1 \
    JUPYTER_CONFIG_PATH=/etc/splinelab/student \
    NB_USER=${NB_USER} \
    HOME=/home/${NB_USER}

# a non-root user; Kubernetes may run each pod under another uid (see the values file)
RUN useradd --create-home --uid "${NB_UID}" --gid users --shell /bin/bash "${NB_USER}"

# the packages (the library and the course tooling), not editable, from a copy of the sources
# that is removed again
COPY pyproject.toml README.md /tmp/splinelab/
COPY splinelab /tmp/splinelab/splinelab
COPY splinelab_course /tmp/splinelab/splinelab_course
RUN pip install "/tmp/splinelab[lab,hub,grading]" \
    && rm -rf /tmp/splinelab

# role configuration (the course's etc/<role>: which nbgrader tools appear; plus the exchange
# and idle culling) and the student edition of the lessons, written by the same code as the
# one-machine hub's (splinelab-course hub config / lessons); students get
# /etc/splinelab/student, the instructor's pod /etc/splinelab/instructor (JUPYTER_CONFIG_PATH,
# set per user by the hub)
COPY etc /tmp/splinelab-config/etc
COPY lessons/src /tmp/splinelab-config/lessons/src
RUN splinelab-course hub config --source /tmp/splinelab-config --etc /etc/splinelab \
        --exchange /srv/nbgrader/exchange --course-dir /home/${NB_USER}/splinelab \
    && splinelab-course hub lessons --source /tmp/splinelab-config --out /opt/splinelab/lessons \
    && rm -rf /tmp/splinelab-config

# the grading Job's nbgrader configuration, root's: the Job never reads the instructor's
COPY exercises/nbgrader_config.py /opt/splinelab/grading/nbgrader_config.py

# the grader is the installed course package (python -m splinelab_course, the `splinelab-course`
# console script) for the sharded autograde Job (deploy/kubernetes/grading-job.yaml); it needs
# nothing beyond splinelab[lab]. Nothing secret: the hidden tests live in the instructor's course,
# never in the image.

# the entry point copies the lessons into each new home on first start
COPY deploy/kubernetes/start-singleuser.sh /usr/local/bin/start-singleuser.sh
RUN chmod 0755 /usr/local/bin/start-singleuser.sh \
    && chgrp users /etc/passwd && chmod g+w /etc/passwd

USER ${NB_UID}
WORKDIR /home/${NB_USER}
EXPOSE 8888
ENTRYPOINT ["/usr/local/bin/start-singleuser.sh"]
CMD ["jupyterhub-singleuser"]
