"""The course on one machine's JupyterHub, made to hold against its students (docs/deploy.md).

- :mod:`.site`: one installation: ``up`` (Unix accounts, homes, lessons, course, exchange),
  ``serve``, ``down`` (everything stopped by pid and removed);
- :mod:`.roles`: the role configuration and the student edition of the lessons (also written
  into the Kubernetes image);
- :mod:`.exchange`: the nbgrader exchange's layout, the root-run collector (regular files of
  the named student only) and the feedback release; the Kubernetes grading Job uses it too;
- :mod:`.grade`: collect, sandboxed autograde, feedback, release: one root-run step;
- :mod:`splinelab_course.cgroups` (shared with the grader), :mod:`.private_view`: each user's
  cgroup and private view of the machine,
  entered by the spawner of deploy/one-machine/jupyterhub_config.py;
- :mod:`.formgrader_guard`: the instructor server's extension that refuses the formgrader's
  collect, autograde and feedback buttons; :mod:`.formgrader_links`: the one that points the
  formgrader's file, folder and terminal links into JupyterLab behind the hub's prefix;
- :mod:`.commands`: ``splinelab-course hub up|serve|down|grade|config|lessons``.
"""
