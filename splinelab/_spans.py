"""Locate which interval of a strictly increasing breakpoint array holds each parameter.

`SpanLocator(breaks).locate(t)` returns i with breaks[i] <= t < breaks[i+1], clipped to
[0, n_intervals - 1] (so the right end and any extrapolated values fall into the end
intervals). Uniform breaks use arithmetic; others a uniform lookup grid refined by a
few vectorized comparisons, which beats a binary search on unsorted input.
"""

from __future__ import annotations

import numpy as np


class SpanLocator:
    """Interval lookup for fixed, strictly increasing ``breaks`` (length n_intervals + 1)."""

    def __init__(self, breaks: np.ndarray):
        b = np.asarray(breaks, dtype=float)
        self.breaks = b
        self.n = b.size - 1
        self.lo = float(b[0])
        width = float(b[-1] - b[0])
        steps = np.diff(b)
        self.uniform = bool(np.all(np.abs(steps - width / self.n) <= 1e-13 * width))
        self.upper = np.append(b[1:-1], np.inf)  # the last interval extends to the right
        if self.uniform:
            self.scale = self.n / width
            return
        # lookup grid: each cell stores the interval holding its left edge
        cells = 4 * self.n
        self.scale = cells / width
        edges = self.lo + np.arange(cells) / self.scale
        self.table = np.clip(np.searchsorted(b, edges, side="right") - 1, 0, self.n - 1)
        # the most breaks any one cell can contain bounds the refinement passes
        counts = np.bincount(
            np.clip(((b[1:-1] - self.lo) * self.scale).astype(np.intp), 0, cells - 1),
            minlength=cells,
        )
        self.passes = int(counts.max(initial=0)) + 1
        self.cells = cells

    def locate(self, t: np.ndarray) -> np.ndarray:
        n = self.n
        if n == 1:
            return np.zeros(t.shape, dtype=np.intp)
        x = (t - self.lo) * self.scale
        if self.uniform:
            idx = np.clip(x, 0, n - 1).astype(np.intp)
            # guard against rounding at the breaks themselves
            idx -= t < self.breaks[idx]
            idx += t >= self.breaks[np.minimum(idx + 1, n)]
            np.clip(idx, 0, n - 1, out=idx)
            return idx
        cell = np.clip(x, 0, self.cells - 1).astype(np.intp)
        idx = self.table[cell]
        upper = self.upper
        for _ in range(self.passes):
            step = t >= upper[idx]
            if not step.any():
                break
            idx += step
        # cells store the interval of their left edge, so t is never left of breaks[idx]
        # except by rounding in x: step back where needed
        back = (idx > 0) & (t < self.breaks[idx])
        idx -= back
        return idx
