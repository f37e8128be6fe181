"""Shared pytest configuration.

Hypothesis runs derandomized by default so that `make test` (and CI) is reproducible:
every run checks the same examples. Explore new ones with
``pytest --hypothesis-profile=explore`` (random seeds, more examples).
"""

import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

ROOT = Path(__file__).resolve().parents[1]
# the command lines the tests start (python -m splinelab_course ..., tests/course_cli.py) use
# this checkout's packages
os.environ["PYTHONPATH"] = os.pathsep.join(
    p for p in (str(ROOT), os.environ.get("PYTHONPATH", "")) if p)

settings.register_profile(
    "repeatable", derandomize=True, deadline=None, print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile(
    "explore", deadline=None, max_examples=1000, print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("repeatable")


def pytest_collection_modifyitems(config, items):
    """`make test` runs on two workers (pytest-xdist, ``--dist loadgroup``): each test file
    stays on one worker (its module fixtures are built once), and the grading suites share one
    group, so two sandboxed grading batches never run at the same time (they would share the
    grading users and their process limits)."""
    for item in items:
        name = item.path.name
        group = "grading" if name.startswith("test_grading") else str(item.path)
        item.add_marker(pytest.mark.xdist_group(group))
