"""Curve–curve intersection: subdivision of bounding boxes, then Newton–Raphson.

[CAD] §2.5.6 solves a(s) - b(t) = 0 by Newton–Raphson from an initial guess. Guesses
come from recursive subdivision: pieces whose boxes do not overlap cannot meet; pairs of
overlapping pieces are halved (the larger first) until both are nearly straight, and the
closest points of their chords seed Gauss–Newton on r(s, t) = a(s) - b(t) (least squares
steps, so the same code works in 3D and at tangencies where the Jacobian is singular).
"""

from __future__ import annotations

import numpy as np

from .._validate import as_int, as_real
from ..curves._pieces import Piece, root_pieces
from ..curves.base import Curve, check_curve


def _chord_params(p: Piece, q: Piece) -> tuple[float, float] | None:
    """Parameters of the closest points of the two chords (clamped to the chords)."""
    a0, a1, b0, b1 = p.hull[0], p.hull[-1], q.hull[0], q.hull[-1]
    u, v = a1 - a0, b1 - b0
    w = a0 - b0
    mat = np.array([[u @ u, -(u @ v)], [-(u @ v), v @ v]])
    rhs = np.array([-(u @ w), v @ w])
    try:
        x, y = np.linalg.solve(mat, rhs)
    except np.linalg.LinAlgError:
        x, y = 0.5, 0.5
    x, y = np.clip([x, y], 0, 1)
    return p.lo + x * (p.hi - p.lo), q.lo + y * (q.hi - q.lo)


def _newton(a: Curve, b: Curve, s: np.ndarray, t: np.ndarray,
            iters: int = 80) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    da, db = a.derivative(), b.derivative()
    (alo, ahi), (blo, bhi) = a.domain, b.domain
    for _ in range(iters):
        r = a._evaluate(s) - b._evaluate(t)  # (k, dim)
        jac = np.stack([da._evaluate(s), -db._evaluate(t)], axis=2)  # (k, dim, 2)
        jt = np.swapaxes(jac, 1, 2)
        normal = jt @ jac
        g = (jt @ r[:, :, None])[:, :, 0]
        # Levenberg-damped normal equations: tiny damping keeps singular (tangent) cases solvable
        damp = 1e-14 * np.trace(normal, axis1=1, axis2=2)[:, None, None] * np.eye(2) + 1e-300
        step = np.linalg.solve(normal + damp, g[:, :, None])[:, :, 0]
        s_new = np.clip(s - step[:, 0], alo, ahi)
        t_new = np.clip(t - step[:, 1], blo, bhi)
        if np.all(np.abs(s_new - s) + np.abs(t_new - t) <= 1e-16):
            s, t = s_new, t_new
            break
        s, t = s_new, t_new
    res = np.linalg.norm(a._evaluate(s) - b._evaluate(t), axis=1)
    return s, t, res


def intersect(a: Curve, b: Curve, *, tol: float = 1e-9, flat: float = 1e-3,
              max_depth: int = 40) -> np.ndarray:
    """Parameter pairs (s, t) with a(s) = b(t), shape (k, 2), sorted by s.

    A pair is accepted when |a(s) - b(t)| <= ``tol``·(size of the two curves' box);
    near-duplicates (same point within 1e-7 of that size) are merged, which is how
    tangential contacts found from several candidate pairs come out once. Curves that
    do not meet give an empty (0, 2) array. Curves with a Bézier form (Bézier, rational
    Bézier, B-spline, NURBS, polynomial splines) start as their Bézier pieces, with exact
    boxes (convex hulls); for other curves the boxes come from samples. Curves that
    share a whole piece (overlap) meet in infinitely many points: the result is then a
    sample of them, about one per flat piece, and its cost grows like 1/sqrt(``flat``).

    Parameters
    ----------
    a, b : Curve
        Two curves of the same dimension.
    tol : float
        Accepted residual |a(s) - b(t)|, relative to the size of the curves' box.
    flat : float
        Pieces this flat (relative chord deviation) seed Newton's method.
    max_depth : int
        Bound on the halvings of a pair of pieces.

    Returns
    -------
    ndarray, shape (k, 2)
        The parameter pairs, sorted by s.

    Raises
    ------
    TypeError
        If ``a`` or ``b`` is not a `Curve`.
    ValueError
        If the dimensions differ or a tolerance is not positive.

    Examples
    --------
    >>> import splinelab as sl
    >>> up = sl.Bezier([[-1.0, 1.0], [0.0, -1.0], [1.0, 1.0]])       # y = x^2
    >>> flat = sl.Bezier([[-1.0, 0.25], [1.0, 0.25]])               # y = 1/4
    >>> sl.ops.intersect(up, flat).round(12).tolist()             # x = -1/2, 1/2
    [[0.25, 0.25], [0.75, 0.75]]
    """
    for name, c in (("a", a), ("b", b)):
        check_curve(c, name)
    if a.dim != b.dim:
        raise ValueError(f"a and b must have the same dimension, got {a.dim} and {b.dim}")
    tol = as_real(tol, "tol", positive=True)
    flat = as_real(flat, "flat", positive=True)
    max_depth = as_int(max_depth, "max_depth", minimum=0)
    pa, pb = root_pieces(a), root_pieces(b)
    box_a = np.array([p.box for p in pa])            # (k_a, 2, dim)
    box_b = np.array([q.box for q in pb])
    lo = np.minimum(box_a[:, 0].min(axis=0), box_b[:, 0].min(axis=0))
    hi = np.maximum(box_a[:, 1].max(axis=0), box_b[:, 1].max(axis=0))
    scale = max(float(np.linalg.norm(hi - lo)), 1e-300)
    margin = 1e-9 * scale
    # first pairs: the pieces of a and b whose boxes overlap, tested all at once
    overlap = ~np.any((box_a[:, None, 0] > box_b[None, :, 1] + margin)
                      | (box_b[None, :, 0] > box_a[:, None, 1] + margin), axis=2)
    seeds = []
    stack = [(pa[i], pb[j], 0) for i, j in zip(*np.nonzero(overlap))][::-1]
    while stack:
        p, q, depth = stack.pop()
        if np.any(p.box[0] > q.box[1] + margin) or np.any(q.box[0] > p.box[1] + margin):
            continue
        flat_enough = max(p.flatness, q.flatness) <= flat * scale
        if depth >= max_depth or (flat_enough and depth >= 4):
            seeds.append(_chord_params(p, q))
            continue
        if p.size >= q.size:
            left, right = p.split()
            stack += [(left, q, depth + 1), (right, q, depth + 1)]
        else:
            left, right = q.split()
            stack += [(p, left, depth + 1), (p, right, depth + 1)]
    if not seeds:
        return np.empty((0, 2))
    s0, t0 = np.array(seeds).T
    s, t, res = _newton(a, b, s0, t0)
    good = res <= tol * scale
    s, t, res = s[good], t[good], res[good]
    order = np.argsort(res, kind="stable")
    kept: list[int] = []
    pts = a._evaluate(s) if s.size else np.empty((0, a.dim))
    for i in order:
        if all(np.linalg.norm(pts[i] - pts[j]) > 1e-7 * scale for j in kept):
            kept.append(i)
    out = np.array([[s[i], t[i]] for i in kept]).reshape(-1, 2)
    return out[np.argsort(out[:, 0])]
