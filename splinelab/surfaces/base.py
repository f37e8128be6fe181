"""The `Surface` base: grid/pointwise evaluation, domain checks, partials and normals.

A subclass implements ``_partial_grid(u, v, du, dv)`` -> (len(u), len(v), dim), the mixed
partial d^(du+dv) Q / du^du dv^dv on the grid u x v, and sets ``_domain`` =
((u0, u1), (v0, v1)) and ``_dim``. ``_partial_points(u, v, du, dv)`` (pointwise, equal
lengths) defaults to the diagonal of small grids and should be overridden where a direct
formula is cheaper.

``derivative(du, dv)`` returns a surface of the same family where the family can say what
that is (a tensor-product patch of the differenced net); otherwise a private `_Partial`
that evaluates the parent's partials and has no control points or iso-curves of its own.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_int, as_parameters, check_in_domain, check_output_size
from ..geometry import cross


class Surface:
    """A parametric surface Q(u, v) in R^dim over [u0, u1] x [v0, v1].

    ``surface(u, v)``: scalars give (dim,); 1-D arrays give the grid (len(u), len(v), dim)
    (as scipy's ``grid=True``; a scalar u or v drops its axis), or with ``grid=False``
    the points (m, dim) at the pairs (u_i, v_i).

    Examples
    --------
    >>> import numpy as np
    >>> import splinelab as sl
    >>> s = sl.surfaces.sphere(radius=2.0)
    >>> s(np.linspace(0, 1, 3), np.linspace(-1, 1, 5)).shape      # a grid
    (3, 5, 3)
    >>> round(float(np.linalg.norm(s(0.3, 0.4))), 12)
    2.0
    """

    _domain = ((0.0, 1.0), (0.0, 1.0))
    _dim = 3
    _extrapolate = False

    def _partial_grid(self, u: Any, v: Any, du: Any,
                      dv: Any) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def _partial_points(self, u: Any, v: Any, du: Any, dv: Any) -> Any:
        out = np.empty((u.size, self._dim))
        for i in range(u.size):
            out[i] = self._partial_grid(u[i:i + 1], v[i:i + 1], du, dv)[0, 0]
        return out

    def _evaluate_grid(self, u: Any, v: Any) -> Any:
        return self._partial_grid(u, v, 0, 0)

    def _evaluate_points(self, u: Any, v: Any) -> Any:
        return self._partial_points(u, v, 0, 0)

    def _derivative(self, du: int, dv: int) -> Surface:
        """The partial surface; families with a closed form (patches) override this."""
        return _Partial(self, du, dv)

    @property
    def extrapolate(self) -> bool:
        """Whether parameters outside the domain are accepted (fixed at construction)."""
        return self._extrapolate

    @property
    def domain(self) -> Any:
        """((u0, u1), (v0, v1))."""
        return self._domain

    @property
    def dim(self) -> int:
        """Number of coordinates of each point."""
        return self._dim

    def _params(self, u: Any, v: Any) -> Any:
        uu, su = as_parameters(u, "u")
        vv, sv = as_parameters(v, "v")
        check_in_domain(uu, self._domain[0], "u", extrapolate=self.extrapolate)
        check_in_domain(vv, self._domain[1], "v", extrapolate=self.extrapolate)
        return uu, su, vv, sv

    def __call__(self, u: Any, v: Any, *, grid: bool = True) -> Any:
        uu, su, vv, sv = self._params(u, v)
        if su and sv:
            return self._evaluate_grid(uu, vv)[0, 0]
        if grid:
            out = self._evaluate_grid(uu, vv)
            return out[0] if su else out[:, 0] if sv else out
        if uu.size != vv.size:
            uu, vv = np.broadcast_arrays(uu, vv) if 1 in (uu.size, vv.size) else (uu, vv)
            if uu.size != vv.size:
                raise ValueError(f"u and v must have equal lengths with grid=False, "
                                 f"got {uu.size} and {vv.size}")
        return self._evaluate_points(np.ascontiguousarray(uu), np.ascontiguousarray(vv))

    def derivative(self, du: int = 1, dv: int = 0) -> Surface:
        """The surface of the mixed partial d^(du+dv) Q / du^du dv^dv (du = dv = 0 returns self).

        Parameters
        ----------
        du, dv : int
            Orders along u and v, >= 0.

        Returns
        -------
        Surface
            A patch of the same family where one exists.

        Raises
        ------
        TypeError
            If an order is not an integer.
        ValueError
            If an order is negative.

        Examples
        --------
        >>> import numpy as np
        >>> import splinelab as sl
        >>> s = sl.surfaces.sphere((0, 0, 0), 2.0)
        >>> s.derivative(1, 0)(0.0, 0.0).round(12).tolist()            # d/du at (2, 0, 0)
        [0.0, 2.0, 0.0]
        """
        du = as_int(du, "du", minimum=0)
        dv = as_int(dv, "dv", minimum=0)
        if du == dv == 0:
            return self
        return self._derivative(du, dv)

    def normal(self, u: ArrayLike, v: ArrayLike, *, grid: bool = True) -> np.ndarray:
        """Unit normal (Q_u x Q_v) / |Q_u x Q_v| (3D only).

        Where one partial vanishes (a degenerate corner or a pole) the normal is the limit
        along the surface: Q_u x Q_v is replaced by its first nonvanishing expansion
        term, Q_uv x Q_v + Q_u x Q_vv evaluated by the mixed partials.

        Parameters
        ----------
        u, v : float or array_like
            Parameters in the domain.
        grid : bool
            A grid (len(u), len(v), 3) (default) or the points (u_i, v_i).

        Returns
        -------
        ndarray, shape (..., 3)

        Raises
        ------
        ValueError
            If the surface is not in 3D, or the normal is undefined there.

        Examples
        --------
        >>> import splinelab as sl
        >>> (sl.surfaces.sphere((0, 0, 0), 2.0).normal(0.0, 0.0).round(12) + 0.0).tolist()
        [1.0, 0.0, 0.0]
        """
        if self._dim != 3:
            raise ValueError(f"normal needs a surface in 3D, this one has dim={self._dim}")
        qu = self.derivative(1, 0)(u, v, grid=grid)
        qv = self.derivative(0, 1)(u, v, grid=grid)
        n = cross(qu, qv)
        length = np.linalg.norm(n, axis=-1, keepdims=True)
        scale = max(1.0, float(np.abs(qu).max(initial=0)), float(np.abs(qv).max(initial=0)))
        bad = length[..., 0] <= 1e-12 * scale**2
        if np.any(bad):
            quv = self.derivative(1, 1)(u, v, grid=grid)
            quu = self.derivative(2, 0)(u, v, grid=grid)
            qvv = self.derivative(0, 2)(u, v, grid=grid)
            # step into the domain: d/du (Q_u x Q_v) = Q_uu x Q_v + Q_u x Q_uv and
            # d/dv (Q_u x Q_v) = Q_uv x Q_v + Q_u x Q_vv, signed toward the interior
            su, sv = self._inward(u, v, grid)
            alt = (su * (cross(quu, qv) + cross(qu, quv))
                   + sv * (cross(quv, qv) + cross(qu, qvv)))
            n = np.where(bad[..., None], alt, n)
            length = np.linalg.norm(n, axis=-1, keepdims=True)
            if np.any(length <= 1e-12 * scale**2):
                raise ValueError("u, v: the surface is singular there (no tangent plane)")
        return n / length

    def _inward(self, u: Any, v: Any, grid: Any) -> Any:
        (u0, u1), (v0, v1) = self._domain
        uu = np.asarray(u, dtype=float)
        vv = np.asarray(v, dtype=float)
        su = np.where(uu < (u0 + u1) / 2, 1.0, -1.0)
        sv = np.where(vv < (v0 + v1) / 2, 1.0, -1.0)
        if grid and (uu.ndim or vv.ndim):
            su, sv = np.meshgrid(np.atleast_1d(su), np.atleast_1d(sv), indexing="ij")
        return su[..., None], sv[..., None]

    def grid_parameters(self, nu: int = 20, nv: int = 20) -> tuple[Any, ...]:
        """Evenly spaced parameter vectors covering the domain.

        Parameters
        ----------
        nu, nv : int
            Numbers of parameters along u and v, >= 2.

        Returns
        -------
        (ndarray, ndarray)
            Shapes (nu,) and (nv,).

        Raises
        ------
        ValueError
            If a count is below 2 or the grid would not fit in memory.

        Examples
        --------
        >>> import splinelab as sl
        >>> u, v = sl.surfaces.sphere((0, 0, 0), 1.0).grid_parameters(3, 2)
        >>> u.round(6).tolist(), v.round(6).tolist()
        ([0.0, 3.141593, 6.283185], [-1.570796, 1.570796])
        """
        nu = as_int(nu, "nu", minimum=2)
        nv = as_int(nv, "nv", minimum=2)
        check_output_size(nu * nv, "nu, nv", "grid points")
        (u0, u1), (v0, v1) = self._domain
        return np.linspace(u0, u1, nu), np.linspace(v0, v1, nv)

    def sample(self, nu: int = 20, nv: int = 20) -> np.ndarray:
        """Points on an nu x nv parameter grid (`grid_parameters`).

        Parameters
        ----------
        nu, nv : int
            Numbers of parameters along u and v, >= 2.

        Returns
        -------
        ndarray, shape (nu, nv, dim)

        Raises
        ------
        ValueError
            If a count is below 2 or the grid would not fit in memory.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.surfaces.sphere((0, 0, 0), 1.0).sample(5, 4).shape
        (5, 4, 3)
        """
        u, v = self.grid_parameters(nu, nv)
        return self(u, v)

    def __repr__(self) -> str:
        (u0, u1), (v0, v1) = self._domain
        return (f"<{type(self).__name__} dim={self._dim} "
                f"domain=[{u0:g}, {u1:g}]x[{v0:g}, {v1:g}]>")


class _Partial(Surface):
    """The mixed partial (du, dv) of a surface that has no closed-form derivative family:
    it evaluates ``parent._partial_grid`` at the summed order and exposes nothing else."""

    def __init__(self, parent: Surface, du: int, dv: int) -> None:
        self._parent, self._order = parent, (du, dv)
        self._domain, self._dim = parent._domain, parent._dim
        self._extrapolate = parent.extrapolate

    def _partial_grid(self, u: Any, v: Any, du: Any, dv: Any) -> Any:
        return self._parent._partial_grid(u, v, self._order[0] + du, self._order[1] + dv)

    def _partial_points(self, u: Any, v: Any, du: Any, dv: Any) -> Any:
        return self._parent._partial_points(u, v, self._order[0] + du, self._order[1] + dv)

    def _derivative(self, du: Any, dv: Any) -> Any:
        return _Partial(self._parent, self._order[0] + du, self._order[1] + dv)

    def __repr__(self) -> str:
        return f"<partial {self._order} of {self._parent!r}>"
