"""SpanLocator against a plain binary search (np.searchsorted) on random breaks."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from splinelab._spans import SpanLocator


def reference(breaks, t):
    return np.clip(np.searchsorted(breaks, t, side="right") - 1, 0, breaks.size - 2)


@settings(max_examples=200, deadline=None)
@given(
    n=st.integers(1, 80),
    seed=st.integers(0, 2**32 - 1),
    uniform=st.booleans(),
    power=st.floats(0.2, 6.0),
)
def test_locate_matches_binary_search(n, seed, uniform, power):
    rng = np.random.default_rng(seed)
    if uniform:
        lo = rng.normal() * 10
        breaks = np.linspace(lo, lo + rng.uniform(0.1, 100), n + 1)
    else:
        breaks = np.cumsum(rng.random(n + 1) ** power + 1e-9) + rng.normal()
    # random points, the breaks themselves, and their floating-point neighbours
    t = np.concatenate([
        rng.uniform(breaks[0] - 1, breaks[-1] + 1, 2000),
        breaks, np.nextafter(breaks, -np.inf), np.nextafter(breaks, np.inf),
    ])
    got = SpanLocator(breaks).locate(t)
    np.testing.assert_array_equal(got, reference(breaks, t))


def test_clustered_breaks_need_several_passes():
    # many breaks inside one lookup cell force the refinement loop to run repeatedly
    breaks = np.r_[0.0, np.linspace(0.5, 0.5 + 1e-6, 50), 1.0]
    t = np.linspace(0.4999, 0.5001, 10001)
    np.testing.assert_array_equal(SpanLocator(breaks).locate(t), reference(breaks, t))
