"""Pieces with a hull that can be split: the machinery behind flattening Bézier-form curves.

A piece is a Bernstein coefficient array on [0, 1] (homogeneous coordinates for a rational
curve, projected by ``hull``); the curve piece lies in the convex hull of the projected
coefficients (Farin §4.2, positive weights for the rational case). A piece is *flat* when
every hull point lies within ``tol`` of the chord from its first to its last point; a piece
that is not flat is split at 1/2 by de Casteljau (Farin §3.1) and both halves are tested
again ([COS426]'s recursive subdivision).

`flatten_pieces` does the same subdivision level by level: all pieces of one depth are
tested and split at once as an array (k, n + 1, d), so the work is a few numpy operations per
level instead of Python calls per piece, and the output is the polyline the depth-first
recursion gives, point for point.
"""

from __future__ import annotations

import numpy as np


def split_half(c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """de Casteljau at t = 1/2 for a stack of pieces (k, n + 1, d): (left, right)."""
    n = c.shape[1] - 1
    left = np.empty_like(c)
    right = np.empty_like(c)
    level = c
    left[:, 0] = c[:, 0]
    right[:, n] = c[:, n]
    for r in range(1, n + 1):
        level = 0.5 * (level[:, :-1] + level[:, 1:])
        left[:, r] = level[:, 0]
        right[:, n - r] = level[:, -1]
    return left, right


def chord_distances(p: np.ndarray) -> np.ndarray:
    """Largest distance of each piece's hull points (k, n + 1, dim) from its chord
    p[:, 0] - p[:, -1] (distance to p[:, 0] where the chord has zero length)."""
    a = p[:, :1]
    ab = p[:, -1:] - a
    den = np.einsum("kid,kid->ki", ab, ab)
    rel = p - a
    with np.errstate(invalid="ignore", divide="ignore"):
        u = np.where(den > 0, np.einsum("kid,kjd->kj", ab, rel) / den, 0.0)
    u = np.clip(u, 0.0, 1.0)
    off = rel - u[..., None] * ab
    return np.sqrt(np.einsum("kjd,kjd->kj", off, off).max(axis=1))


def flatten_pieces(pieces: np.ndarray, tol: float, max_depth: int, hull=None) -> np.ndarray:
    """Polyline through a chain of pieces (k, n + 1, d), each adaptively subdivided until
    flat within ``tol`` or ``max_depth`` halvings deep; returns (points, dim).

    ``hull`` maps coefficient stacks to hull points (identity for polynomial pieces, the
    projection for homogeneous ones). Pieces are consecutive: piece j ends where j + 1
    starts, and the polyline is the start of the first piece followed by the end of every
    accepted sub-piece in parameter order.
    """
    hull = hull or (lambda c: c)
    first = hull(pieces[:1, :1])[0, 0]
    active = pieces
    owner = np.arange(pieces.shape[0])   # which input piece each active piece belongs to
    index = np.zeros(pieces.shape[0], dtype=np.int64)   # position inside it at this depth
    ends, keys_piece, keys_pos = [], [], []
    for depth in range(max_depth + 1):
        pts = hull(active)
        done = chord_distances(pts) <= tol if depth < max_depth else np.ones(len(active), bool)
        if np.any(done):
            ends.append(pts[done, -1])
            keys_piece.append(owner[done])
            # end parameter (index + 1) / 2^depth, on a common scale of 2^max_depth
            keys_pos.append((index[done] + 1) << (max_depth - depth))
        if np.all(done):
            break
        left, right = split_half(active[~done])
        k = left.shape[0]
        active = np.empty((2 * k,) + left.shape[1:])
        active[0::2], active[1::2] = left, right
        owner = np.repeat(owner[~done], 2)
        index = np.repeat(2 * index[~done], 2) + np.tile([0, 1], k)
    order = np.lexsort((np.concatenate(keys_pos), np.concatenate(keys_piece)))
    return np.vstack([first[None], np.concatenate(ends)[order]])


MAX_LEVEL_DEPTH = 62  # positions are int64 fractions of 2^max_depth
