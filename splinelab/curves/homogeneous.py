"""Homogeneous coordinates on arrays: lifting weighted points, projecting, projective maps.

A rational curve C(t) = A(t) / w(t) is stored as the polynomial curve H(t) = (A(t), w(t))
in one dimension more (`splinelab.curves.base.RationalCurve`); these are the array
operations it, the rational families, flattening and intersection share. numpy only.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validate import as_points, as_vector


def lift(points: np.ndarray, weights: Any,
         name: str = "weights") -> tuple[np.ndarray, np.ndarray]:
    """Homogeneous control points (w_i P_i, w_i); weights must be finite and positive."""
    w = as_vector(weights, name)
    if w.shape[0] != points.shape[0]:
        raise ValueError(f"{name} must have one weight per control point "
                         f"({points.shape[0]}), got {w.shape[0]}")
    if np.any(w <= 0):
        raise ValueError(f"{name} must all be positive, got {float(w[w <= 0][0])!r}")
    return np.column_stack([points * w[:, None], w]), w


def project(homogeneous: np.ndarray) -> np.ndarray:
    """Divide by the last coordinate: (x_1, ..., x_d, w) -> (x_1/w, ..., x_d/w)."""
    return homogeneous[..., :-1] / homogeneous[..., -1:]


def projective_map(points: np.ndarray, matrix: Any) -> np.ndarray:
    """Apply a (dim+1)x(dim+1) projective matrix to points: homogenize (P, 1), multiply,
    divide by w (Foley–van Dam §5.6). ValueError if a point is sent to infinity (w = 0)."""
    m = np.asarray(matrix, dtype=float)
    dim = points.shape[-1]
    if m.shape != (dim + 1, dim + 1):
        raise ValueError(f"matrix must have shape {(dim + 1, dim + 1)}, got {m.shape}")
    h = np.concatenate([points, np.ones(points.shape[:-1] + (1,))], axis=-1) @ m.T
    if np.any(h[..., -1] == 0):
        raise ValueError("matrix sends a point to infinity (homogeneous w = 0)")
    return project(h)


def map_homogeneous(homogeneous: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """M·(w P, w) for homogeneous control points; the weights must stay positive (else a
    control point is sent to or beyond infinity and the curve through the plane w = 0)."""
    out = homogeneous @ matrix.T
    if np.any(out[:, -1] <= 0):
        raise ValueError("matrix makes a homogeneous weight zero or negative "
                         "(a control point is sent to or beyond infinity)")
    return out


def as_homogeneous_points(control_points: Any,
                          weights: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Validated (points, weights, homogeneous points) for a rational curve constructor."""
    cp = as_points(control_points, "control_points")
    hp, w = lift(cp, weights)
    return cp, w, hp
