"""The course tooling of splinelab: lessons and exercises built from their sources, the student
and instructor editions, offline slide decks, and the nbgrader course with its sandboxed grader.

One command line, ``python -m splinelab_course <command>`` (installed as ``splinelab-course``),
serves the Makefile, the hub and the Kubernetes grading Job; ``layout`` says where everything
lives. The sandbox (``grading.sandbox``) imports only the standard library (and numpy in the
submission's process); nothing here is imported by the ``splinelab`` library.
"""
