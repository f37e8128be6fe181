"""Scratch memory kept between calls of the numeric kernels (numpy only).

Fresh memory costs a page fault per 4 KiB page on first touch (measured: about 3 µs each on
the benchmark machine), and glibc hands freed blocks of this size back to the system, so a
kernel that allocates its temporaries afresh every call pays for them again each time: in a
10,000-point interpolation, more than the arithmetic (the basis values: 0.78 ms against 0.30
ms with the temporaries kept; the banded solve: about 700 faults, 2.4 ms). `borrow` hands out
one of the few arrays kept by `give_back`; an array is out of the pool while it is borrowed
(list.pop is atomic), so concurrent calls never share one.
"""

from __future__ import annotations

import numpy as np

__all__ = ["borrow", "give_back", "KEEP", "POOL"]

KEEP = 1 << 21   # floats (16 MiB): the largest array kept
POOL = 4         # arrays kept at most

_POOL: list[np.ndarray] = []   # kept arrays, smallest first


def borrow(size: int) -> np.ndarray:
    """A flat float array of ``size`` entries (contents undefined), a view of a kept array
    when the largest kept one is large enough, else new; `give_back` it when done."""
    try:
        work = _POOL.pop()
    except IndexError:
        return np.empty(size)
    if work.size < size:
        _POOL.append(work)
        return np.empty(size)
    return work[:size]


def give_back(work: np.ndarray) -> None:
    """Keep ``work``'s base array for a later `borrow` (up to POOL arrays of KEEP floats;
    the smallest is dropped). No view of it may be used afterwards."""
    base = work.base if isinstance(work.base, np.ndarray) else work
    if base.size <= KEEP:
        _POOL.append(base)
        _POOL.sort(key=len)
        del _POOL[:-POOL]
