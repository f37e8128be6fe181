"""Surfaces built from patches: the two-patch open cylinder of [UCT] and a sphere.

The cylinder exercise ([UCT]): an open cylinder of radius r and height h about the z
axis from two patches. Build one half (the semicircle y >= 0 swept up by h); the other
is its image under the half-turn (x, y, z) -> (-x, -y, z), which maps the half's end
lines onto each other, so the two patches meet along both seams.

* Exact: a rational patch, quadratic NURBS semicircle (two 90° arcs, weights 1, √2/2, 1,
  √2/2, 1) in u times a line in v (`cylinder_nurbs`).
* Polynomial: a bicubic Bézier patch whose u-rows are the one-cubic semicircle
  approximation (r, 0), (r, kr), (-r, kr), (-r, 0) with k = 4/3 (exact at the ends and at
  the middle, where y(1/2) = (3/4)kr = r), v-rows at heights 0, h/3, 2h/3, h
  (`cylinder_bezier`). Its radius |Q| / r - 1 reaches about +1.8 % (`cylinder_radial_error`;
  lesson 15 finds the maximum exactly with SymPy).

A sphere: revolve the exact quarter-circle meridian by exact quarter-circle arcs: eight
rational biquadratic octant patches (weights w_i w_j, control points (x_i ρ_j, y_i ρ_j, z_j));
the poles are degenerate edges (`sphere_patches`).

The Utah teapot is not included: no package on the reachable registries that we could
install ships its 32 patches as data.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_point, as_real
from .patches import BezierPatch, NURBSPatch

__all__ = ["cylinder_nurbs", "cylinder_bezier", "cylinder_radial_error", "sphere_patches",
           "half_turn", "revolve_rational"]

_W = np.sqrt(0.5)


def half_turn(points: Any) -> np.ndarray:
    """(x, y, z) -> (-x, -y, z): the rotation by π about the z axis."""
    p = np.array(points, dtype=float)
    p[..., :2] *= -1.0
    return p


def revolve_rational(arc_xy: Any, arc_w: Any, profile_rz: Any, profile_w: Any) -> Any:
    """Control net and weights of the exact surface of revolution about z of a rational
    profile (ρ_j, z_j; w_j) by a rational unit-circle arc (x_i, y_i; w_i):
    P_ij = (x_i ρ_j, y_i ρ_j, z_j), w_ij = w_i w_j (numerator and denominator of the product
    of the two rational functions; z/1 is rewritten over the arc's denominator)."""
    a = np.asarray(arc_xy, dtype=float)
    p = np.asarray(profile_rz, dtype=float)
    net = np.empty((len(a), len(p), 3))
    net[..., 0] = a[:, None, 0] * p[None, :, 0]
    net[..., 1] = a[:, None, 1] * p[None, :, 0]
    net[..., 2] = p[None, :, 1]
    return net, np.outer(arc_w, profile_w)


def _parse(radius: Any, height: Any, center: Any) -> Any:
    r = as_real(radius, "radius", positive=True)
    h = as_real(height, "height", positive=True)
    c = as_point(center, "center", dim=3)
    return r, h, c


def cylinder_nurbs(radius: float = 1.0, height: float = 1.0, center: ArrayLike = (0.0, 0.0,
                   0.0)) -> list[NURBSPatch]:
    """The exact open cylinder as two NURBS patches (u: half circle, v: height).

    Parameters
    ----------
    radius, height : float
    center : array_like, shape (3,)

    Returns
    -------
    list of NURBSPatch

    Examples
    --------
    >>> import splinelab as sl
    >>> halves = sl.surfaces.cylinder_nurbs()
    >>> hi, lo = sl.surfaces.cylinder_radial_error(halves[0])
    >>> len(halves), abs(hi) < 1e-14 and abs(lo) < 1e-14        # exact
    (2, True)
    """
    r, h, c = _parse(radius, height, center)
    arc = np.array([[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0]], dtype=float)
    net, w = revolve_rational(arc, [1, _W, 1, _W, 1], [[r, 0.0], [r, h]], [1.0, 1.0])
    knots_u, knots_v = [0, 0, 0, 0.5, 0.5, 1, 1, 1], [0, 0, 1, 1]
    return [NURBSPatch(knots_u, knots_v, net + c, w, 2, 1),
            NURBSPatch(knots_u, knots_v, half_turn(net) + c, w, 2, 1)]


def cylinder_bezier(radius: float = 1.0, height: float = 1.0, center: ArrayLike = (0.0, 0.0, 0.0),
                    k: float = 4.0 / 3.0) -> list[Any]:
    """The two bicubic Bézier patches of [UCT] approximating the open cylinder.

    Parameters
    ----------
    radius, height : float
    center : array_like, shape (3,)
    k : float
        Handle length in radii (4/3 gives [UCT]'s patches).

    Returns
    -------
    list of BicubicPatch
        Two half-cylinder patches.

    Examples
    --------
    >>> import splinelab as sl
    >>> halves = sl.surfaces.cylinder_bezier()
    >>> len(halves), round(sl.surfaces.cylinder_radial_error(halves[0])[0], 4)   # 1.8 % off
    (2, 0.0184)
    """
    r, h, c = _parse(radius, height, center)
    k = as_real(k, "k", positive=True)
    ring = np.array([[r, 0.0], [r, k * r], [-r, k * r], [-r, 0.0]])
    net = np.empty((4, 4, 3))
    net[..., :2] = ring[:, None, :]
    net[..., 2] = np.linspace(0.0, h, 4)[None, :]
    return [BezierPatch(net + c), BezierPatch(half_turn(net) + c)]


def cylinder_radial_error(patch: Any, radius: float = 1.0, center: ArrayLike = (0.0, 0.0, 0.0),
                          n: int = 2001) -> tuple[Any, ...]:
    """max over a dense grid of (distance from the axis) / radius - 1, and its minimum.

    Parameters
    ----------
    patch : Surface
    radius : float
    center : array_like, shape (3,)
        The axis is the vertical line through ``center``.
    n : int
        Grid size per direction.

    Returns
    -------
    (float, float)
        Largest and smallest relative radial error.

    Examples
    --------
    >>> import splinelab as sl
    >>> hi, lo = sl.surfaces.cylinder_radial_error(sl.surfaces.cylinder_bezier()[0])
    >>> hi > 0 and lo >= -1e-12                 # the Bézier half-cylinder bulges out
    True
    """
    r = as_real(radius, "radius", positive=True)
    c = as_point(center, "center", dim=3)
    ulo, uhi = patch.domain[0]
    u = np.linspace(ulo, uhi, n)
    q = patch(u, patch.domain[1][0]) - c
    rel = np.hypot(q[:, 0], q[:, 1]) / r - 1.0
    return float(rel.max()), float(rel.min())


def sphere_patches(radius: float = 1.0, center: ArrayLike = (0.0, 0.0, 0.0)) -> list[NURBSPatch]:
    """The exact sphere as 8 rational biquadratic octant patches (u: longitude quarter,
    v: equator to pole), ordered north then south, counter-clockwise from +x.

    Parameters
    ----------
    radius : float
    center : array_like, shape (3,)

    Returns
    -------
    list of NURBSPatch
        Eight octants.

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> octants = sl.surfaces.sphere_patches(2.0)
    >>> u = np.linspace(0, 1, 7)
    >>> len(octants), bool(np.allclose(np.linalg.norm(octants[3](u, u), axis=-1), 2.0))
    (8, True)
    """
    r = as_real(radius, "radius", positive=True)
    c = as_point(center, "center", dim=3)
    quarter = np.array([[1, 0], [1, 1], [0, 1]], dtype=float)
    w = [1.0, _W, 1.0]
    knots = [0, 0, 0, 1, 1, 1]
    out = []
    for sign in (1.0, -1.0):
        meridian = r * np.array([[1, 0], [1, sign], [0, sign]], dtype=float)
        for q in range(4):
            rot = np.array([[np.cos(q * np.pi / 2), -np.sin(q * np.pi / 2)],
                            [np.sin(q * np.pi / 2), np.cos(q * np.pi / 2)]]).round(15)
            arc = quarter @ rot.T
            net, wts = revolve_rational(arc, w, meridian, w)
            if sign < 0:           # keep Q_u x Q_v pointing outward
                net, wts = net[::-1], wts[::-1]
            out.append(NURBSPatch(knots, knots, net + c, wts, 2, 2))
    return out
