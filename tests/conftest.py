"""Shared pytest configuration.

Hypothesis runs derandomized by default so that `make test` (and CI) is reproducible:
every run checks the same examples. Explore new ones with
``pytest --hypothesis-profile=explore`` (random seeds, more examples).
"""

from hypothesis import HealthCheck, settings

settings.register_profile(
    "repeatable", derandomize=True, deadline=None, print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile(
    "explore", deadline=None, max_examples=1000, print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("repeatable")
