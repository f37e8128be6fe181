"""Timing helpers shared by the benchmarks: medians of several runs, peers timed in turn.

Every benchmark reports a ratio against a peer measured in the same run (peer time /
splinelab time, > 1 means splinelab is faster), as the median over several rounds in which
the two are timed alternately, so that a busy machine slows both alike.
"""

from __future__ import annotations

import statistics
import time


def timed(fn) -> float:
    """Wall-clock seconds of one call of ``fn()``."""
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def _batch(fn, number: int):
    def run():
        for _ in range(number):
            fn()
    return run


def median_times(funcs, rounds: int = 7, min_round: float = 0.05) -> list[float]:
    """Median seconds per call of each function, timed alternately over ``rounds`` rounds.

    A warm-up call sizes each function's batch: a fast call is repeated within a round
    until the round lasts about ``min_round`` seconds, so one descheduling on a busy
    machine does not decide the median of a millisecond call.
    """
    numbers = [max(1, int(min_round / max(timed(f), 1e-9))) for f in funcs]
    times = [[] for _ in funcs]
    for _ in range(rounds):
        for i, (f, n) in enumerate(zip(funcs, numbers)):
            times[i].append(timed(_batch(f, n)) / n)
    return [statistics.median(ts) for ts in times]


def ratio(ours, peer, repeats: int = 7) -> float:
    """Median over ``repeats`` alternating runs of peer time / splinelab time."""
    ours(), peer()  # warm caches (splinelab builds some tables lazily)
    return statistics.median(timed(peer) / timed(ours) for _ in range(repeats))
