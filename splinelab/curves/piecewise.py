"""Curves joined end to end in parameter: the global parameter concatenates the segments'.

Segment i with local domain [a_i, b_i] occupies the global interval [s_i, s_i + (b_i - a_i)],
s_0 = a_0 and s_{i+1} = s_i + (b_i - a_i); a global t maps to the local a_i + (t - s_i).
Each segment keeps its own parametrization (no rescaling), so derivatives carry over
unchanged: the derivative of the joined curve is the joined derivatives.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .base import Curve, check_curve

__all__ = ["PiecewiseCurve"]


class PiecewiseCurve(Curve):
    """A sequence of `Curve` segments traversed one after the other.

    ``segments`` is a non-empty sequence of curves of one dimension. Parameters on a
    junction belong to the later segment (the right end to the last one). With
    ``extrapolate=True`` the first and last segments' own formulas are continued.

    Parameters
    ----------
    segments : sequence of Curve
        Curves of one dimension with nonempty domains.
    extrapolate : bool, optional

    Raises
    ------
    TypeError
        If ``segments`` is not a sequence of curves.
    ValueError
        If it is empty, the dimensions differ or a domain is empty.

    Examples
    --------
    >>> import splinelab as sl
    >>> a = sl.Bezier([[0.0, 0.0], [1.0, 0.0]])
    >>> b = sl.Bezier([[1.0, 0.0], [1.0, 1.0]])
    >>> path = sl.PiecewiseCurve([a, b])
    >>> path.domain, path(1.5).tolist()
    ((0.0, 2.0), [1.0, 0.5])
    """

    def __init__(self, segments: Any, *, extrapolate: bool = False) -> None:
        if isinstance(segments, Curve) or isinstance(segments, (str, bytes)):
            raise TypeError("segments must be a sequence of Curve objects, not a single curve")
        try:
            segs = tuple(segments)
        except TypeError as exc:
            raise TypeError("segments must be a sequence of Curve objects") from exc
        if not segs:
            raise ValueError("segments must contain at least one curve")
        for i, s in enumerate(segs):
            check_curve(s, f"segments[{i}]")
        dim = segs[0].dim
        for i, s in enumerate(segs):
            if s.dim != dim:
                raise ValueError(f"segments[{i}] has dimension {s.dim}, expected {dim}")
        starts = np.array([s.domain[0] for s in segs], dtype=float)
        lengths = np.array([s.domain[1] - s.domain[0] for s in segs], dtype=float)
        if np.any(lengths <= 0):
            i = int(np.argmax(lengths <= 0))
            raise ValueError(f"segments[{i}] has an empty parameter domain {segs[i].domain}")
        breaks = starts[0] + np.concatenate([[0.0], np.cumsum(lengths)])
        breaks.setflags(write=False)
        self._segments = segs
        self._starts = starts
        self._breaks = breaks
        super().__init__((breaks[0], breaks[-1]), dim, extrapolate=extrapolate)

    @property
    def segments(self) -> tuple[Any, ...]:
        """The joined curves, in order."""
        return self._segments

    @property
    def breaks(self) -> np.ndarray:
        """Global parameters of the junctions, ends included (length n_segments + 1)."""
        return self._breaks

    @property
    def n_segments(self) -> int:
        """The number of joined curves."""
        return len(self._segments)

    def segment_index(self, t: ArrayLike) -> np.ndarray:
        """Index of the segment holding each global parameter (junctions go to the later one).

        Parameters
        ----------
        t : float or array_like

        Returns
        -------
        ndarray of int

        Examples
        --------
        >>> import splinelab as sl
        >>> a = sl.Bezier([[0.0], [1.0]])
        >>> sl.PiecewiseCurve([a, a, a]).segment_index([0.5, 1.0, 3.0]).tolist()
        [0, 1, 2]
        """
        idx = np.searchsorted(self._breaks, np.asarray(t, dtype=float), side="right") - 1
        return np.clip(idx, 0, len(self._segments) - 1)

    def local_parameter(self, t: ArrayLike) -> tuple[Any, ...]:
        """(segment index, local parameter) for each global parameter.

        Parameters
        ----------
        t : float or array_like

        Returns
        -------
        (ndarray of int, ndarray)

        Examples
        --------
        >>> import splinelab as sl
        >>> a = sl.Bezier([[0.0], [1.0]])
        >>> idx, local = sl.PiecewiseCurve([a, a]).local_parameter([0.25, 1.5])
        >>> idx.tolist(), local.tolist()
        ([0, 1], [0.25, 0.5])
        """
        t = np.asarray(t, dtype=float)
        idx = self.segment_index(t)
        return idx, self._starts[idx] + (t - self._breaks[idx])

    def _evaluate(self, t: Any) -> Any:
        idx, local = self.local_parameter(t)
        out = np.empty((t.size, self._dim))
        order = np.argsort(idx, kind="stable")  # group the parameters by segment
        bounds = np.searchsorted(idx[order], np.arange(len(self._segments) + 1))
        for i, seg in enumerate(self._segments):
            sel = order[bounds[i]:bounds[i + 1]]
            if sel.size:
                lo, hi = seg.domain
                # clip rounding from the global-to-local shift into the segment's domain,
                # except where this curve extrapolates past its first or last segment
                u = local[sel]
                if not (self.extrapolate and i in (0, len(self._segments) - 1)):
                    u = np.clip(u, lo, hi)
                out[sel] = seg._evaluate(u)
        return out

    def _derivative(self) -> Any:
        segments = [s.derivative() for s in self._segments]
        if all(d is s for d, s in zip(segments, self._segments)):
            return self  # every segment is the zero curve
        return PiecewiseCurve(segments, extrapolate=self.extrapolate)
