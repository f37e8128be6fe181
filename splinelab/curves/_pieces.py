"""Pieces with a hull that can be split: the machinery behind flattening and intersecting.

A piece is a Bernstein coefficient array on [0, 1] (homogeneous coordinates for a rational
curve, projected by `hull`); the curve piece lies in the convex hull of the projected
coefficients (Farin §4.2, positive weights for the rational case). A piece is *flat* when
every hull point lies within ``tol`` of the chord from its first to its last point; a piece
that is not flat is split at 1/2 by de Casteljau (Farin §3.1) and both halves are tested
again ([COS426]'s recursive subdivision).

Every family that converts to Bézier pieces (Bézier, rational Bézier, B-spline, NURBS,
polynomial splines) says so with ``Curve._bezier_pieces()``, which `bezier_pieces` turns
into one `Pieces` value: the coefficient stack (k, n + 1, d), the curve parameters where the
pieces meet, and whether the coefficients are homogeneous. Flattening (`flatten_pieces`)
and intersection (`Piece`, `root_pieces`) both start from it, so both use exact hulls.

`flatten_pieces` subdivides level by level: all pieces of one depth are tested and split
at once. The stack is stored coordinate-major, (n + 1, d, k), so every step is a few numpy
operations on contiguous rows of length k, and the output is the polyline the depth-first
recursion gives, point for point (each accepted piece carries its dyadic end parameter and
one argsort puts them in order).
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from .. import _bernstein as bern
from .._validate import as_int, as_real
from ..geometry import segment_distances
from .homogeneous import project

MAX_LEVEL_DEPTH = 62  # positions are int64 fractions of 2^max_depth


class Pieces(NamedTuple):
    """A curve as consecutive Bézier-form pieces: piece j is ``coeffs[j]`` (Bernstein
    coefficients on [0, 1], homogeneous when ``rational``) and covers the curve parameters
    [breaks[j], breaks[j + 1]]."""

    coeffs: np.ndarray
    breaks: np.ndarray
    rational: bool


def hull(c: np.ndarray, rational: bool) -> np.ndarray:
    """Hull points of coefficient arrays (..., d): the projection x/w when ``rational``."""
    return project(c) if rational else c


def bezier_pieces(curve: Any) -> Pieces | None:
    """The curve's `Pieces` if its family converts to Bézier pieces of one degree, else None."""
    return curve._bezier_pieces()


def _split_columns(c: np.ndarray) -> np.ndarray:
    """de Casteljau at 1/2 of every column of c (n + 1, d, m): the left halves in columns
    [0, m), the right halves in [m, 2m) of one (n + 1, d, 2m) array."""
    m = c.shape[2]
    out = np.empty(c.shape[:2] + (2 * m,))
    bern.split_half(c, out[..., :m], out[..., m:])
    return out


def _chord_distances(h: np.ndarray) -> np.ndarray:
    """Largest distance of each column's hull points h (n + 1, dim, k) from its chord
    h[0]-h[n] (clamped to the segment; distance to h[0] when the chord has zero length).
    The end points are on the chord, so only the interior points are measured."""
    a = h[0]
    ab = h[-1] - a                                      # (dim, k)
    rel = h[1:-1] - a                                   # (n - 1, dim, k)
    den = (ab * ab).sum(axis=0)
    den += den == 0                                     # a zero chord has ab = 0, so u = 0
    u = (rel * ab).sum(axis=1)
    u /= den
    np.clip(u, 0.0, 1.0, out=u)
    rel -= u[:, None] * ab
    rel *= rel
    return np.sqrt(rel.sum(axis=1).max(axis=0))


def chord_distances(p: np.ndarray) -> np.ndarray:
    """Largest distance of each piece's hull points (k, n + 1, dim) from its chord."""
    p = np.asarray(p, dtype=float)
    if p.shape[1] < 3:
        return np.zeros(p.shape[0])
    return _chord_distances(np.ascontiguousarray(p.transpose(1, 2, 0)))


def flatten_pieces(pieces: np.ndarray, tol: float, max_depth: int,
                   rational: bool = False) -> np.ndarray:
    """Polyline through a chain of pieces (k, n + 1, d), each adaptively subdivided until
    flat within ``tol`` or ``max_depth`` halvings deep; returns (points, dim).

    Pieces are consecutive: piece j ends where j + 1 starts, and the polyline is the start
    of the first piece followed by the end of every accepted sub-piece in parameter order.
    """
    pieces = np.asarray(pieces, dtype=float)
    k = pieces.shape[0]
    if k.bit_length() + max_depth > 63:    # keys (up to k·2^D) overflow int64: one at a time
        lines = [flatten_pieces(pieces[j:j + 1], tol, max_depth, rational) for j in range(k)]
        return np.vstack([lines[0]] + [line[1:] for line in lines[1:]])
    first = hull(pieces[0, 0], rational)
    active = np.ascontiguousarray(pieces.transpose(1, 2, 0))       # (n + 1, d, k)
    # key of a piece's start on one scale: input piece j, fraction f of it -> (j + f)·2^D
    start = np.arange(k, dtype=np.int64) << max_depth
    ends, keys = [], []
    for depth in range(max_depth + 1):
        h = hull(active.transpose(0, 2, 1), rational).transpose(0, 2, 1)  # (n+1, dim, k)
        step = 1 << (max_depth - depth)
        if depth == max_depth or active.shape[0] < 3:                # all accepted
            ends.append(h[-1])
            keys.append(start + step)
            break
        flat = _chord_distances(h) <= tol
        hit = np.flatnonzero(flat)
        if hit.size == flat.size:
            ends.append(h[-1])
            keys.append(start + step)
            break
        if hit.size:
            ends.append(h[-1].take(hit, axis=1))
            keys.append(start.take(hit) + step)
            keep = np.flatnonzero(~flat)
            active = active.take(keep, axis=2)
            start = start.take(keep)
        active = _split_columns(active)
        start = np.concatenate([start, start + (step >> 1)])
    order = np.argsort(np.concatenate(keys))
    line = np.concatenate(ends, axis=1)[:, order].T
    return np.vstack([first[None], line])


def flatten_curve(curve: Any, tol: float, min_depth: int = 3, max_depth: int = 24) -> np.ndarray:
    """Polyline vertices (k, dim) following any curve within ``tol`` (`Curve.flatten`).

    Curves with a Bézier form use exact subdivision of their Bézier pieces with the
    convex-hull flatness test, all pieces at once (``min_depth`` does not apply). Any
    other curve is cut adaptively by parameter: an interval is accepted (after
    ``min_depth`` halvings) when five interior samples lie within 3/4·tol of its chord (a
    margin for what the samples miss); this is a sampled test, not a bound.
    """
    tol = as_real(tol, "tol", positive=True)
    min_depth = as_int(min_depth, "min_depth", minimum=0)
    form = bezier_pieces(curve)
    if form is not None:
        # every piece of every span subdivided together, level by level (exact hulls)
        return flatten_form(form, tol, max_depth)
    max_depth = as_int(max_depth, "max_depth", minimum=min_depth)
    lo, hi = curve.domain
    probe = np.linspace(0, 1, 7)[1:-1]
    out = [curve._evaluate(np.array([lo]))[0]]
    stack = [(lo, hi, 0)]
    while stack:
        a, b, depth = stack.pop()
        pts = curve._evaluate(np.concatenate([[a, b], a + (b - a) * probe]))
        flat = segment_distances(pts[2:], pts[0], pts[1]).max() <= 0.75 * tol
        if depth >= max_depth or (depth >= min_depth and flat):
            out.append(pts[1])
            continue
        m = 0.5 * (a + b)
        stack.append((m, b, depth + 1))
        stack.append((a, m, depth + 1))
    return np.array(out)


def flatten_form(form: Pieces, tol: float, max_depth: int) -> np.ndarray:
    """`flatten_pieces` of a curve's `Pieces` after validating ``tol`` and ``max_depth``."""
    tol = as_real(tol, "tol", positive=True)
    max_depth = as_int(max_depth, "max_depth", minimum=0, maximum=MAX_LEVEL_DEPTH,
                       why="positions along the curve are 64-bit dyadic fractions")
    return flatten_pieces(form.coeffs, tol, max_depth, form.rational)


# -- pieces for intersection ------------------------------------------------------------

class Piece:
    """A parameter interval [lo, hi] of a curve with points whose hull holds it: exact
    (the projected Bernstein coefficients ``data``) for Bézier-form pieces, approximate
    (nine samples, the box padded by their distance from the chord) otherwise."""

    __slots__ = ("curve", "lo", "hi", "data", "rational", "hull", "flatness", "box", "size")

    def __init__(self, curve: Any, lo: float, hi: float, data: Any = None,
                 rational: bool = False) -> None:
        self.curve, self.lo, self.hi, self.data, self.rational = curve, lo, hi, data, rational
        if data is None:
            self.hull = curve._evaluate(np.linspace(lo, hi, 9))
        else:
            self.hull = hull(data, rational)
        self.flatness = float(chord_distances(self.hull[None])[0])
        pad = self.flatness if data is None else 0.0
        self.box = np.array([self.hull.min(axis=0) - pad, self.hull.max(axis=0) + pad])
        self.size = float(np.linalg.norm(self.box[1] - self.box[0]))

    def split(self) -> tuple[Piece, Piece]:
        """The two halves [lo, mid] and [mid, hi] (de Casteljau at 1/2 when exact)."""
        mid = 0.5 * (self.lo + self.hi)
        if self.data is None:
            return Piece(self.curve, self.lo, mid), Piece(self.curve, mid, self.hi)
        left, right = bern.split_half(self.data)
        return (Piece(self.curve, self.lo, mid, left, self.rational),
                Piece(self.curve, mid, self.hi, right, self.rational))


def root_pieces(curve: Any) -> list[Piece]:
    """The curve as a list of `Piece`: one exact piece per Bézier piece where the family
    converts to Bézier form, else one sampled piece over the whole domain."""
    form = bezier_pieces(curve)
    if form is None:
        lo, hi = curve.domain
        return [Piece(curve, lo, hi)]
    b = form.breaks
    return [Piece(curve, float(b[j]), float(b[j + 1]), c, form.rational)
            for j, c in enumerate(form.coeffs)]
