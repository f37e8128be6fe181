"""B-spline curves on a full knot vector (scipy's convention).

Q(t) = sum_i N_{i,p}(t) P_i on [u_p, u_n] with n = n_ctrl and knots u_0 <= ... <= u_{n+p}.
Evaluation converts each nonempty span to power form once (Taylor coefficients from the
derivative splines), so a call is one span lookup plus a Horner step; `de_boor` is the
classical corner-cutting evaluation (The NURBS Book A3.1 / de Boor 1972) kept as the
independent method.
"""

from __future__ import annotations

from math import factorial
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from .._validate import (
    as_int,
    as_knots,
    as_points,
    as_real,
)
from ..basis import bspline_basis, find_span
from ._pieces import Pieces
from .base import Curve, RationalCurve
from .bezier import Bezier
from .homogeneous import map_homogeneous, projective_map
from .power import PolynomialSpline


def _split_parameter(curve: Curve, t: Any) -> float:
    """The split parameter of ``curve.split(t)``: t strictly inside the domain (default
    its midpoint)."""
    lo, hi = curve.domain
    x = 0.5 * (lo + hi) if t is None else as_real(t, "t")
    if not lo < x < hi:
        raise ValueError(f"t must lie strictly inside the domain ({lo}, {hi}), got {x}")
    return x


def de_boor(knots: Any, control_points: Any, degree: int, t: Any, span: Any = None) -> Any:
    """de Boor's algorithm, vectorized over t: repeated affine corner cutting in each span.

    d_j^r = (1 - a) d_{j-1}^{r-1} + a d_j^{r-1}, a = (t - u_{j+k-p}) / (u_{j+1+k-r} - u_{j+k-p});
    ``span`` forces the span index (right limits at a knot). 0/0 is taken as 0.
    """
    p = degree
    t = np.asarray(t, dtype=float)
    k = find_span(knots, p, t) if span is None else np.broadcast_to(span, t.shape)
    j = np.arange(p + 1)
    d = control_points[k[:, None] - p + j]  # (m, p+1, dim)
    for r in range(1, p + 1):
        jj = j[r:]
        lo = knots[jj + k[:, None] - p]
        hi = knots[jj + 1 + k[:, None] - r]
        denom = hi - lo
        with np.errstate(divide="ignore", invalid="ignore"):
            a = np.where(denom != 0, (t[:, None] - lo) / denom, 0.0)[..., None]
        d[:, r:] = (1.0 - a) * d[:, r - 1:-1] + a * d[:, r:]
    return d[:, p]


def _insert(knots: np.ndarray, control_points: np.ndarray, degree: int, x: float,
            times: int) -> tuple[np.ndarray, np.ndarray]:
    """(knots, control points) after inserting the valid knot x ``times`` times (Boehm;
    The NURBS Book A5.1 repeated): the one home of knot insertion."""
    p, kv, cp = degree, knots, np.array(control_points)
    hi = knots[control_points.shape[0]]
    for _ in range(times):
        k = int(np.searchsorted(kv, x, side="right") - 1)
        k = min(k, kv.size - p - 2) if x == hi else k
        i = np.arange(k - p + 1, k + 1)
        denom = kv[i + p] - kv[i]
        with np.errstate(divide="ignore", invalid="ignore"):
            a = np.where(denom != 0, (x - kv[i]) / denom, 0.0)[:, None]
        new = np.empty((cp.shape[0] + 1, cp.shape[1]))
        new[: k - p + 1] = cp[: k - p + 1]
        new[k - p + 1: k + 1] = (1 - a) * cp[k - p: k] + a * cp[k - p + 1: k + 1]
        new[k + 1:] = cp[k:]
        kv = np.insert(kv, k + 1, x)
        cp = new
    return kv, cp


class BSpline(Curve):
    """Q(t) = sum_i N_{i,degree}(t) P_i with a full knot vector (Piegl–Tiller ch. 3).

    The domain is [knots[degree], knots[n_ctrl]]; knot multiplicity m at an interior knot
    leaves the curve C^(degree - m) there.

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
        Nondecreasing knot vector (scipy's convention).
    control_points : array_like, shape (n_ctrl, dim)
    degree : int
        Polynomial degree p >= 0; needs at least p + 1 control points.
    extrapolate : bool, optional
        Accept parameters outside the domain (default False).

    Raises
    ------
    ValueError
        If the knots are decreasing, of the wrong length or give an empty domain, or the
        degree is too high for the control points.

    Examples
    --------
    >>> import splinelab as sl
    >>> c = sl.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], degree=2)
    >>> c.knots.tolist()
    [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]
    >>> c(0.0).tolist(), c(1.0).tolist()          # clamped: ends interpolate
    ([0.0, 0.0], [4.0, 0.0])
    >>> len(c.to_bezier())                           # one Bézier piece per span
    2
    """

    def __init__(self, knots: Any, control_points: Any, degree: int, *,
                 extrapolate: bool = False) -> None:
        p = as_int(degree, "degree", minimum=0)
        cp = as_points(control_points, "control_points")
        if cp.shape[0] < p + 1:
            raise ValueError(
                f"degree {p} needs at least {p + 1} control points, got {cp.shape[0]}; "
                "lower the degree or add control points"
            )
        kv = as_knots(knots, p)
        if kv.size != cp.shape[0] + p + 1:
            raise ValueError(
                f"knots must have n_ctrl + degree + 1 = {cp.shape[0] + p + 1} entries, "
                f"got {kv.size}"
            )
        self._setup(kv, cp, p, extrapolate=extrapolate)

    def _setup(self, knots: np.ndarray, control_points: np.ndarray, degree: int, *,
               extrapolate: bool = False) -> None:
        """Store valid data (full knot vector, control points, degree), read-only."""
        knots.setflags(write=False)
        control_points.setflags(write=False)
        self._knots = knots
        self._control_points = control_points
        self._degree = degree
        n = control_points.shape[0]
        Curve.__init__(self, (knots[degree], knots[n]), control_points.shape[1],
                       extrapolate=extrapolate)
        self._power: PolynomialSpline | None | Literal[False] = None

    # -- defining data ------------------------------------------------------------
    @property
    def knots(self) -> np.ndarray:
        """The full knot vector, length n_ctrl + degree + 1, read-only."""
        return self._knots

    @property
    def control_points(self) -> np.ndarray:
        """The control points, shape (n_ctrl, dim), read-only."""
        return self._control_points

    @property
    def degree(self) -> int:
        """The polynomial degree p."""
        return self._degree

    @property
    def n_ctrl(self) -> int:
        """The number of control points."""
        return self._control_points.shape[0]

    # -- constructors -------------------------------------------------------------
    @classmethod
    def uniform(cls, points: ArrayLike, degree: int = 3, *, extrapolate: bool = False) -> Any:
        """Uniform knots 0, 1, ..., n_ctrl + degree; domain [degree, n_ctrl].

        Parameters
        ----------
        points : array_like, shape (n_ctrl, dim)
            The control points.
        degree : int
        extrapolate : bool, optional

        Returns
        -------
        BSpline

        Raises
        ------
        ValueError
            If there are fewer than degree + 1 points.

        Examples
        --------
        >>> import splinelab as sl
        >>> c = sl.BSpline.uniform([[0, 0], [1, 2], [3, 2], [4, 0]], 2)
        >>> c.knots.tolist(), c.domain
        ([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0], (2.0, 4.0))
        """
        p = as_int(degree, "degree", minimum=0)
        cp = as_points(points, "points")
        if cp.shape[0] < p + 1:
            raise ValueError(f"degree {p} needs at least {p + 1} points, got {cp.shape[0]}")
        return cls(np.arange(cp.shape[0] + p + 1, dtype=float), cp, p, extrapolate=extrapolate)

    @classmethod
    def clamped(cls, points: ArrayLike, degree: int = 3, *, extrapolate: bool = False) -> Any:
        """Open uniform knots on [0, 1]: degree + 1 equal end knots, equally spaced interior
        knots; the curve starts at the first control point and ends at the last.

        Parameters
        ----------
        points : array_like, shape (n_ctrl, dim)
            The control points.
        degree : int
        extrapolate : bool, optional

        Returns
        -------
        BSpline

        Raises
        ------
        ValueError
            If there are fewer than degree + 1 points.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 2).knots.tolist()
        [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]
        """
        p = as_int(degree, "degree", minimum=0)
        cp = as_points(points, "points")
        n = cp.shape[0]
        if n < p + 1:
            raise ValueError(f"degree {p} needs at least {p + 1} points, got {n}")
        inner = np.linspace(0.0, 1.0, n - p + 1)
        knots = np.concatenate([np.zeros(p), inner, np.ones(p)])
        return cls(knots, cp, p, extrapolate=extrapolate)

    @classmethod
    def periodic(cls, points: ArrayLike, degree: int = 3, *, extrapolate: bool = False) -> Any:
        """Closed uniform B-spline: the first ``degree`` points are repeated at the end.

        Domain [degree, degree + n_points]; the curve is C^(degree-1) everywhere, also where
        it closes.

        Parameters
        ----------
        points : array_like, shape (n, dim)
            The distinct control points, in order around the curve.
        degree : int
            At least 1.
        extrapolate : bool, optional

        Returns
        -------
        BSpline

        Raises
        ------
        ValueError
            If there are fewer than degree + 1 points.

        Examples
        --------
        >>> import numpy as np
        >>> import splinelab as sl
        >>> c = sl.BSpline.periodic([[0, 0], [1, 0], [1, 1], [0, 1]], 3)
        >>> lo, hi = c.domain
        >>> bool(np.allclose(c(lo), c(hi)))                     # closed
        True
        """
        p = as_int(degree, "degree", minimum=1)
        cp = as_points(points, "points")
        if cp.shape[0] < p + 1:
            raise ValueError(f"a closed degree-{p} curve needs at least {p + 1} points")
        wrapped = np.concatenate([cp, cp[:p]])
        return cls(np.arange(wrapped.shape[0] + p + 1, dtype=float), wrapped, p,
                   extrapolate=extrapolate)

    # -- evaluation ---------------------------------------------------------------
    def basis(self, t: ArrayLike) -> np.ndarray:
        """Basis values N_{i,degree}(t) (Cox–de Boor, `splinelab.basis.bspline_basis`).

        Parameters
        ----------
        t : float or array_like
            Parameters in the domain.

        Returns
        -------
        ndarray, shape (m, n_ctrl)

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.BSpline.clamped([[0], [1], [2]], 2).basis(0.5).tolist()
        [[0.25, 0.5, 0.25]]
        """
        return bspline_basis(self._knots, self._degree, t, extrapolate=self.extrapolate)

    def de_boor(self, t: ArrayLike) -> np.ndarray:
        """Evaluate by de Boor's algorithm (The NURBS Book A3.1; independent of the power-form
        fast path that ``curve(t)`` uses).

        Parameters
        ----------
        t : float or array_like
            Parameters in the domain.

        Returns
        -------
        ndarray, shape (dim,) or (m, dim)

        Raises
        ------
        ValueError
            If a parameter lies outside the domain (unless extrapolating).

        Examples
        --------
        >>> import splinelab as sl
        >>> c = sl.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 3)
        >>> c.de_boor(0.5).tolist(), c(0.5).tolist()
        ([2.0, 1.5], [2.0, 1.5])
        """
        arr, scalar = self._parameters(t)
        out = de_boor(self._knots, self._control_points, self._degree, arr)
        return out[0] if scalar else out

    def to_power(self) -> PolynomialSpline:
        """The same curve as a `PolynomialSpline`, one segment per nonempty knot span (Taylor
        coefficients Q^(j)(u_span+) / j! from the derivative splines).

        Returns
        -------
        PolynomialSpline

        Raises
        ------
        OverflowError
            If a span is too short for power-form coefficients.

        Examples
        --------
        >>> import splinelab as sl
        >>> p = sl.BSpline.clamped([[0], [1], [2]], 1).to_power()
        >>> p.n_segments, p.breaks.tolist()
        (2, [0.0, 0.5, 1.0])
        """
        power = self._power
        if not isinstance(power, PolynomialSpline):
            power = self._power = self._build_power()
        return power

    def _build_power(self) -> PolynomialSpline:
        p, kv = self._degree, self._knots
        spans = np.array([i for i in range(p, self.n_ctrl) if kv[i] < kv[i + 1]])
        starts = kv[spans]
        coeffs = np.empty((spans.size, p + 1, self._dim))
        curve = self
        for j in range(p + 1):  # coefficient of s^j is Q^(j)(u_span+) / j!
            # the derivative spline keeps the span numbering shifted by j
            values = de_boor(curve._knots, curve._control_points, curve._degree, starts,
                             span=spans - j)
            coeffs[:, p - j] = values / factorial(j)
            if j < p:
                curve = curve._derivative()
        breaks = np.append(starts, kv[self.n_ctrl])
        return PolynomialSpline(coeffs, breaks, extrapolate=self.extrapolate)

    def _evaluate(self, t: Any) -> Any:
        if self._power is None:
            try:
                self._power = self._build_power()
            except OverflowError:
                # spans so short that the Taylor coefficients overflow: use de Boor
                self._power = False
        if self._power is False:
            return de_boor(self._knots, self._control_points, self._degree, t)
        return self._power._evaluate(t)

    def _derivative(self) -> Any:
        """Q' is a B-spline of degree p - 1 on knots[1:-1] with control points
        p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1}) (The NURBS Book eq. 3.8); 0/0 := 0."""
        p, kv, cp = self._degree, self._knots, self._control_points
        if p == 0:
            if not np.any(cp):
                return self  # the zero curve is its own derivative
            return BSpline._trusted(kv, np.zeros_like(cp), 0, extrapolate=self.extrapolate)
        denom = kv[p + 1:-1] - kv[1:-p - 1]
        with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
            scale = np.divide(p, denom, out=np.zeros_like(denom), where=denom != 0)
            d = (cp[1:] - cp[:-1]) * scale[:, None]
        if not np.all(np.isfinite(d)):
            raise OverflowError("knots: a span is so short that the derivative overflows")
        return BSpline._trusted(kv[1:-1], d, p - 1, extrapolate=self.extrapolate)

    # -- knots ----------------------------------------------------------------------
    def multiplicity(self, t: float) -> int:
        """How many times the value t occurs in the knot vector.

        Parameters
        ----------
        t : float

        Returns
        -------
        int

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.BSpline.clamped([[0], [1], [2], [3]], 2).multiplicity(0.0)
        3
        """
        x = as_real(t, "t")
        return int(np.count_nonzero(self._knots == x))

    def continuity_at(self, t: float) -> float:
        """Parametric continuity at t: C^(degree - m) at a knot of multiplicity m, infinite
        between knots (a negative value means the curve may break there).

        Parameters
        ----------
        t : float

        Returns
        -------
        float

        Examples
        --------
        >>> import splinelab as sl
        >>> c = sl.BSpline.clamped([[0], [1], [2], [3]], 2)
        >>> c.continuity_at(0.5), c.continuity_at(0.25)
        (1.0, inf)
        """
        m = self.multiplicity(t)
        return float(self._degree - m) if m else np.inf

    def insert_knot(self, t: float, times: int = 1) -> BSpline:
        """Boehm's knot insertion: the same curve with t added ``times`` times.

        Q_i = (1 - a_i) P_{i-1} + a_i P_i with a_i = (t - u_i) / (u_{i+p} - u_i) for
        k - p + 1 <= i <= k (The NURBS Book A5.1 for one insertion, repeated).

        Parameters
        ----------
        t : float
            The knot to insert, inside the domain.
        times : int
            How many times; the multiplicity may reach the degree (degree + 1 at the ends).

        Returns
        -------
        BSpline
            The same curve with ``times`` more knots and control points.

        Raises
        ------
        ValueError
            If t is outside the domain or the multiplicity would exceed its limit.

        Examples
        --------
        >>> import numpy as np
        >>> import splinelab as sl
        >>> c = sl.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 3)
        >>> d = c.insert_knot(0.5)
        >>> d.knots.tolist(), bool(np.allclose(d.sample(9), c.sample(9)))
        ([0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 1.0], True)
        """
        x = as_real(t, "t")
        times = as_int(times, "times", minimum=0)
        lo, hi = self._domain
        if not lo <= x <= hi:
            raise ValueError(f"t={x} is outside the domain [{lo}, {hi}]")
        p = self._degree
        # interior knots up to multiplicity p (C^0; p = 0 splits a constant piece, so 1),
        # the domain ends up to p + 1 (clamped)
        limit = max(p, 1) if lo < x < hi else p + 1
        if self.multiplicity(x) + times > limit:
            raise ValueError(
                f"times={times}: the knot {x} would exceed multiplicity {limit} "
                f"(it already occurs {self.multiplicity(x)} times)"
            )
        kv, cp = _insert(self._knots, self._control_points, p, x, times)
        return BSpline._trusted(kv, cp, p, extrapolate=self.extrapolate)

    def _trimmed_data(self, t0: Any, t1: Any) -> Any:
        """(knots, control points) of the curve over [t0, t1] mapped to [0, 1], clamped.

        After Boehm insertion t0 and t1 occur p times (Piegl–Tiller A5.1), the basis
        functions alive on [t0, t1] are N_(first-p) .. N_last, and on those spans none of
        them depends on its outermost knot, so the end knots can all be set to t0 and t1.
        """
        p = self._degree
        kv, cp = self._knots, self._control_points
        for x in (t0, t1):
            need = p - int(np.count_nonzero(kv == x))
            if need > 0:
                kv, cp = _insert(kv, cp, p, x, need)
        first = int(find_span(kv, p, np.array([t0]))[0])
        last = int(np.searchsorted(kv, t1, side="left")) - 1
        knots = np.array(kv[first - p: last + p + 2])
        knots[: p + 1], knots[-(p + 1):] = t0, t1
        return (knots - t0) / (t1 - t0), cp[first - p: last + 1]

    def _trim(self, t0: Any, t1: Any) -> Curve:
        """Inside the domain a clamped BSpline on [0, 1] (knot insertion); outside it
        (extrapolating) the generic wrapper."""
        if not (self._domain[0] <= t0 and t1 <= self._domain[1]):
            return super()._trim(t0, t1)
        return self._clamped_piece(t0, t1)

    def _clamped_piece(self, t0: float, t1: float) -> BSpline:
        """The clamped B-spline on [0, 1] of the curve over [t0, t1] inside the domain."""
        knots, cp = self._trimmed_data(t0, t1)
        return BSpline._trusted(knots, np.array(cp), self._degree, extrapolate=self.extrapolate)

    def _transform(self, matrix: Any, affine: bool) -> Curve:
        """Affine: the BSpline of the mapped control points. Projective: the NURBS with
        homogeneous control points M·(P, 1), exact."""
        if affine:
            return BSpline._trusted(self._knots, projective_map(self._control_points, matrix),
                                    self._degree, extrapolate=self.extrapolate)
        hom = map_homogeneous(np.hstack([self._control_points, np.ones((self.n_ctrl, 1))]),
                              matrix)
        return RationalCurve.of(BSpline._trusted(self._knots, hom, self._degree,
                                                 extrapolate=self.extrapolate))

    def split(self, t: float | None = None) -> tuple[BSpline, BSpline]:
        """The pieces over [a, t] and [t, b] of the domain [a, b], each a clamped B-spline
        reparametrized to [0, 1] (knot insertion, as `splinelab.ops.trim`), like
        `Bezier.split`.

        Parameters
        ----------
        t : float, optional
            Strictly inside the domain (default: its midpoint).

        Returns
        -------
        (BSpline, BSpline)

        Raises
        ------
        ValueError
            If t is not strictly inside the domain.

        Examples
        --------
        >>> import splinelab as sl
        >>> c = sl.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 3)
        >>> left, right = c.split(0.5)
        >>> left(1.0).tolist() == c(0.5).tolist() == right(0.0).tolist()
        True
        """
        x = _split_parameter(self, t)
        lo, hi = self._domain
        return self._clamped_piece(lo, x), self._clamped_piece(x, hi)

    def to_bezier(self) -> list[Bezier]:
        """One `Bezier` on [0, 1] per nonempty span (every breakpoint raised to
        multiplicity p; `bezier_control_points`).

        Returns
        -------
        list of Bezier

        Examples
        --------
        >>> import splinelab as sl
        >>> c = sl.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 2)
        >>> [b.control_points.tolist() for b in c.to_bezier()][0]
        [[0.0, 0.0], [1.0, 2.0], [2.0, 2.0]]
        """
        return [Bezier._trusted(c) for c in self.bezier_control_points()]

    def _bezier_pieces(self) -> Pieces:
        lo, hi = self._domain
        kv = self._knots
        return Pieces(self.bezier_control_points(), np.unique(kv[(kv >= lo) & (kv <= hi)]),
                      False)

    def bezier_control_points(self) -> np.ndarray:
        """Bézier control points of every nonempty span.

        On the span [u_J, u_J+1] the i-th Bézier point is the blossom value
        b(u_J^(p - i), u_J+1^i) (Ramshaw's blossoming; Farin §8.3, Piegl–Tiller §5.4 reach
        the same points by knot insertion, A5.6): de Boor's algorithm with one argument per
        level, run for every span and every i at once as arrays (p + 1, spans, p + 1, dim).

        Returns
        -------
        ndarray, shape (n_spans, degree + 1, dim)

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.BSpline.clamped([[0], [2], [4]], 1).bezier_control_points().tolist()
        [[[0.0], [2.0]], [[2.0], [4.0]]]
        """
        p = self._degree
        kv, cp = self._knots, self._control_points
        n = cp.shape[0] - 1
        spans = np.flatnonzero(kv[p:n + 1] < kv[p + 1:n + 2]) + p      # span index J
        if p == 0:
            return cp[spans][:, None]
        out_i = np.arange(p + 1)[:, None]
        # d[i, s, l]: de Boor column l (control point J - p + l) for output i of span s
        d = np.array(np.broadcast_to(cp[spans[:, None] - p + np.arange(p + 1)],
                                     (p + 1, spans.size, p + 1, cp.shape[1])))
        left, right = kv[spans], kv[spans + 1]
        for r in range(1, p + 1):
            x = np.where(r <= p - out_i, left, right)                    # (p + 1, spans)
            g = spans[:, None] - p + np.arange(r, p + 1)                 # knot indices
            lo, hi = kv[g], kv[g + p + 1 - r]
            alpha = ((x[:, :, None] - lo) / (hi - lo))[..., None]
            d[:, :, r:] = (1.0 - alpha) * d[:, :, r - 1:p] + alpha * d[:, :, r:]
        return np.ascontiguousarray(d[:, :, p].transpose(1, 0, 2))

    def __repr__(self) -> str:
        return (f"<BSpline degree={self._degree} n_ctrl={self.n_ctrl} dim={self._dim} "
                f"domain=[{self._domain[0]:g}, {self._domain[1]:g}]>")
