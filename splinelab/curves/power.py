"""Polynomial curves in power (monomial) form, single and piecewise.

Q(t) = T·C with T = [t^n, ..., t, 1] and C one row per power (highest first), one
column per coordinate: the matrix form (Foley–van Dam §11.2) with the basis matrix folded into C.
`PolynomialSpline` stores one such C per segment on local parameter t - t_i; every
matrix-form spline family (Hermite, cardinal, uniform B-spline) builds one from
C_i = M·G_i, so evaluation and differentiation are written once, here.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import _bernstein as bern
from .._power import differentiate, reexpand
from .._spans import SpanLocator
from .._validate import as_flag, as_instance, as_points, as_vector
from ._pieces import Pieces
from .base import Curve
from .bezier import Bezier


def _horner(coefficients: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Evaluate sum_j C[..., j, :] s^(n-j) for stacked coefficient rows (highest power first)."""
    # broadcast the leading row to (m, dim): a single segment's rows have shape (dim,)
    out = np.array(np.broadcast_to(coefficients[..., 0, :], s.shape + coefficients.shape[-1:]),
                   dtype=float)
    for j in range(1, coefficients.shape[-2]):
        out *= s[:, None]
        out += coefficients[..., j, :]
    return out


def _horner_gather(rows: np.ndarray, idx: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Horner per coordinate with segment coefficients gathered by ``idx``.

    ``rows`` is the coefficient array laid out (dim, degree + 1, n_segments), so each
    gather is contiguous and no (m, degree + 1, dim) temporary is formed.
    """
    dim, n_coef, _ = rows.shape
    out = np.empty((dim, s.size))
    for k in range(dim):
        acc = np.take(rows[k, 0], idx)
        for j in range(1, n_coef):
            acc *= s
            acc += np.take(rows[k, j], idx)
        out[k] = acc
    return out.T


class PolynomialSpline(Curve):
    """Piecewise polynomial: segment i covers [breaks[i], breaks[i+1]] with
    Q(t) = sum_j C_i[j] (t - breaks[i])^(n-j).

    ``coefficients`` has shape (n_segments, degree + 1, dim), highest power first.

    Parameters
    ----------
    coefficients : array_like, shape (n_segments, degree + 1, dim)
    breaks : array_like, shape (n_segments + 1,), optional
        Strictly increasing breakpoints (default 0, 1, ..., n_segments).
    extrapolate : bool, optional
        Continue the first and last segments past the ends.

    Raises
    ------
    TypeError
        If the coefficients are not real numbers.
    ValueError
        If the shapes do not match, a value is not finite or the breaks do not increase.

    Examples
    --------
    >>> import splinelab as sl
    >>> ramp = sl.PolynomialSpline([[[1.0], [0.0]], [[0.0], [1.0]]])   # t, then 1
    >>> ramp([0.5, 1.5]).ravel().tolist()
    [0.5, 1.0]
    """

    def __init__(self, coefficients: Any, breaks: Any = None, *, extrapolate: bool = False) -> None:
        try:
            coeffs = np.array(coefficients, dtype=float)
        except (TypeError, ValueError) as exc:
            raise TypeError("coefficients must be a (n_segments, degree + 1, dim) array of "
                            "real numbers") from exc
        if coeffs.ndim != 3 or coeffs.shape[0] < 1 or coeffs.shape[1] < 1 or coeffs.shape[2] < 1:
            raise ValueError(
                "coefficients must have shape (n_segments, degree + 1, dim), "
                f"got shape {coeffs.shape}"
            )
        if not np.all(np.isfinite(coeffs)):
            raise ValueError("coefficients contain NaN or infinite values")
        brk = None
        if breaks is not None:
            brk = np.array(as_vector(breaks, "breaks", length=coeffs.shape[0] + 1))
            if np.any(np.diff(brk) <= 0):
                raise ValueError("breaks must be strictly increasing")
        self._setup(coeffs, brk, extrapolate=extrapolate)

    def _setup(self, coeffs: np.ndarray, breaks: np.ndarray | None, *,
               extrapolate: bool = False) -> None:
        """Store valid coefficients (n_segments, degree + 1, dim) and increasing breaks
        (None: 0, 1, ..., n_segments), read-only."""
        brk = np.arange(coeffs.shape[0] + 1, dtype=float) if breaks is None else breaks
        coeffs.setflags(write=False)
        brk.setflags(write=False)
        self._coefficients = coeffs
        self._breaks = brk
        self._locator = SpanLocator(brk)
        self._rows = np.ascontiguousarray(coeffs.transpose(2, 1, 0))
        Curve.__init__(self, (brk[0], brk[-1]), coeffs.shape[2], extrapolate=extrapolate)

    @property
    def coefficients(self) -> np.ndarray:
        """The coefficients, shape (n_segments, degree + 1, dim), highest power first, read-only."""
        return self._coefficients

    @property
    def breaks(self) -> np.ndarray:
        """The breakpoints, shape (n_segments + 1,), strictly increasing, read-only."""
        return self._breaks

    @property
    def degree(self) -> int:
        """The polynomial degree of the segments."""
        return self._coefficients.shape[1] - 1

    @property
    def n_segments(self) -> int:
        """The number of segments."""
        return self._coefficients.shape[0]

    def segment_index(self, t: np.ndarray) -> np.ndarray:
        """Index of the segment holding each parameter (a break belongs to the later segment,
        the right end to the last one).

        Parameters
        ----------
        t : array_like, shape (m,)

        Returns
        -------
        ndarray of int, shape (m,)

        Examples
        --------
        >>> import splinelab as sl
        >>> s = sl.HermiteSpline([[0, 0], [1, 1], [2, 0]], [[1, 0], [1, 0], [1, 0]])
        >>> s.segment_index([0.5, 1.0, 2.0]).tolist()
        [0, 1, 1]
        """
        return self._locator.locate(np.asarray(t, dtype=float))

    def _evaluate(self, t: Any) -> Any:
        if self.n_segments == 1:
            return _horner(self._coefficients[0], t - self._breaks[0])
        idx = self._locator.locate(t)
        return _horner_gather(self._rows, idx, t - self._breaks[idx])

    def _derivative(self) -> Any:
        if self.degree == 0 and not np.any(self._coefficients):
            return self  # the zero curve is its own derivative
        return PolynomialSpline._trusted(differentiate(self._coefficients), self._breaks,
                                         extrapolate=self.extrapolate)


    def _trim(self, t0: Any, t1: Any) -> PolynomialSpline:
        """Binomial re-expansion of every covered segment on the mapped breaks."""
        brk = self._breaks
        delta = t1 - t0
        first = int(self.segment_index(np.array([t0]))[0])
        last = int(np.searchsorted(brk, t1, side="left")) - 1
        last = min(max(last, first), self.n_segments - 1)
        coeffs, breaks = [], [0.0]
        for i in range(first, last + 1):
            start = max(brk[i], t0)
            coeffs.append(reexpand(self._coefficients[i], start - brk[i], delta))
            breaks.append(1.0 if i == last else (brk[i + 1] - t0) / delta)
        return PolynomialSpline._trusted(np.array(coeffs), np.array(breaks),
                                         extrapolate=self.extrapolate)

    def bezier_control_points(self) -> np.ndarray:
        """Bézier control points of every segment: the segment re-expanded on s in [0, 1]
        (`splinelab._power.reexpand`), then converted from power to Bernstein form.

        Returns
        -------
        ndarray, shape (n_segments, degree + 1, dim)

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.PowerCurve([[1.0], [0.0], [0.0]]).bezier_control_points()[0].ravel().tolist()  # t^2
        [0.0, 0.0, 1.0]
        """
        widths = np.diff(self._breaks)
        return np.array([bern.from_power(reexpand(c, 0.0, h))
                         for c, h in zip(self._coefficients, widths)])

    def to_bezier(self) -> list[Bezier]:
        """One `Bezier` on [0, 1] per segment (`bezier_control_points`). Hermite, cubic
        and Catmull–Rom splines inherit it.

        Returns
        -------
        list of Bezier
            n_segments curves of this degree.

        Examples
        --------
        >>> import splinelab as sl
        >>> h = sl.Hermite([0, 0], [3, 0], [3, 3], [3, -3])
        >>> h.to_bezier()[0].control_points.tolist()        # P1 = p0 + v0/3, P2 = p1 - v1/3
        [[0.0, 0.0], [1.0, 1.0], [2.0, 1.0], [3.0, 0.0]]
        """
        return [Bezier._trusted(c, extrapolate=self.extrapolate)
                for c in self.bezier_control_points()]

    def _bezier_pieces(self) -> Pieces:
        return Pieces(self.bezier_control_points(), self._breaks, False)

    def _affine_coefficients(self, matrix: Any, affine: bool) -> Any:
        if not affine:
            raise ValueError("a projective matrix does not map a polynomial curve to a "
                             "polynomial curve; use transform_samples or a rational curve")
        c = np.array(self._coefficients @ matrix[:-1, :-1].T)
        c[:, -1] += matrix[:-1, -1]  # b acts on the constant term only (the power basis
        return c                     # does not sum to one)

    def _transform(self, matrix: Any, affine: bool) -> PolynomialSpline:
        """Affine maps only: A on every coefficient, b on the constant term."""
        return PolynomialSpline._trusted(self._affine_coefficients(matrix, affine),
                                         self._breaks, extrapolate=self.extrapolate)


class PowerCurve(PolynomialSpline):
    """Q(t) = T·C on [0, 1], T = [t^n, ..., t, 1]; ``coefficients`` has shape (n + 1, dim).

    The power basis is easy to evaluate but its coefficients have no geometric meaning
    and it is ill-conditioned at high degree (use `Bezier` there).

    Parameters
    ----------
    coefficients : array_like, shape (n + 1, dim)
        Rows of C, highest power first.
    extrapolate : bool, optional
        Accept parameters outside [0, 1].

    Examples
    --------
    >>> import splinelab as sl
    >>> q = sl.PowerCurve([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]])     # (t^2, t)
    >>> q(0.5).tolist(), q.degree
    ([0.25, 0.5], 2)
    """

    def __init__(self, coefficients: Any, *, extrapolate: bool = False) -> None:
        c = as_points(coefficients, "coefficients")
        super().__init__(c[None], extrapolate=extrapolate)

    @property
    def coefficients(self) -> np.ndarray:
        """The rows of C, highest power first, shape (degree + 1, dim), read-only."""
        return self._coefficients[0]

    @classmethod
    def from_bezier(cls, curve: Bezier, *, extrapolate: bool | None = None) -> PowerCurve:
        """The same polynomial as a Bézier curve, in power form: C = M_n·P (M_n the
        degree-n Bézier matrix, `splinelab.basis.bezier_matrix`).

        Parameters
        ----------
        curve : Bezier
        extrapolate : bool, optional
            Default: the Bézier curve's.

        Returns
        -------
        PowerCurve

        Raises
        ------
        TypeError
            If ``curve`` is not a `Bezier`.

        Examples
        --------
        >>> import splinelab as sl
        >>> sl.PowerCurve.from_bezier(sl.Bezier([[0.0], [1.0], [0.0]])).coefficients.tolist()
        [[-2.0], [2.0], [0.0]]
        """
        b = as_instance(curve, Bezier, "curve", "Bezier")
        ext = b.extrapolate if extrapolate is None else as_flag(extrapolate)
        return cls._trusted(bern.to_power(b.control_points)[None], None, extrapolate=ext)

    def _trim(self, t0: Any, t1: Any) -> PowerCurve:
        return PowerCurve._trusted(reexpand(self._coefficients[0], t0, t1 - t0)[None], None,
                                   extrapolate=self.extrapolate)

    def _transform(self, matrix: Any, affine: bool) -> PowerCurve:
        return PowerCurve._trusted(self._affine_coefficients(matrix, affine), None,
                                   extrapolate=self.extrapolate)

    def _derivative(self) -> Any:
        if self.degree == 0 and not np.any(self._coefficients):
            return self  # the zero curve is its own derivative
        return PowerCurve._trusted(differentiate(self._coefficients), None,
                                   extrapolate=self.extrapolate)
