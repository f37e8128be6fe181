"""The Curve contract on every curve of this issue: shapes, derivatives, tangent, curvature,
sampling, domains and extrapolation."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import splinelab as sl

an = sl.analytic
PTS = [[0.0, 0.0], [1.0, 2.0], [3.0, 1.0], [4.0, 3.0]]
TAN = [[1.0, 1.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]

FACTORIES = {
    "PowerCurve": lambda **kw: sl.PowerCurve([[1, -1], [0, 2], [3, 0], [0, 1]], **kw),
    "Hermite": lambda **kw: sl.Hermite([0, 0], [1, 1], [1, 0], [0, 1], **kw),
    "HermiteSpline": lambda **kw: sl.HermiteSpline(PTS, TAN, **kw),
    "CubicSpline natural": lambda **kw: sl.CubicSpline(PTS, **kw),
    "CubicSpline clamped": lambda **kw: sl.CubicSpline(PTS, "clamped", [[1, 0], [0, 1]], **kw),
    "CubicSpline closed": lambda **kw: sl.CubicSpline(PTS, "closed", **kw),
    "line": lambda **kw: an.Line([0, 0], [1, 2], **kw),
    "ray": lambda **kw: an.Line([0, 0], direction=[1, 2], **kw),
    "circle": lambda **kw: an.Circle([0, 0], 2.0, **kw),
    "arc": lambda **kw: an.Circle([0, 0], 2.0, 0.5, 2.0, **kw),
    "ellipse": lambda **kw: an.Ellipse([1, 1], 3.0, 1.0, 0.4, **kw),
    "parabola": lambda **kw: an.Parabola([0, 0], 1.0, **kw),
    "hyperbola": lambda **kw: an.Hyperbola([0, 0], 1.0, 2.0, **kw),
    "piecewise": lambda **kw: sl.PiecewiseCurve(
        [an.Line([0, 0], [1, 0]), sl.Hermite([1, 0], [2, 1], [1, 0], [0, 1])], **kw),
}


@pytest.fixture(params=sorted(FACTORIES), ids=str)
def name(request):
    return request.param


def test_call_shapes(name):
    c = FACTORIES[name]()
    lo, hi = c.domain
    assert c(lo).shape == (c.dim,)
    assert c(np.float32(lo)).shape == (c.dim,)
    assert c(np.linspace(lo, hi, 7)).shape == (7, c.dim)
    assert c([lo, hi]).shape == (2, c.dim)
    assert c(np.array([])).shape == (0, c.dim)
    np.testing.assert_allclose(c(np.array([lo, hi]))[0], c(lo))


def test_sample_and_parameters(name):
    c = FACTORIES[name]()
    s = c.sample(11)
    assert s.shape == (11, c.dim)
    np.testing.assert_allclose(s[0], c(c.domain[0]))
    np.testing.assert_allclose(s[-1], c(c.domain[1]))
    np.testing.assert_allclose(c.parameters(5), np.linspace(*c.domain, 5))


def test_derivatives_against_finite_differences(name):
    c = FACTORIES[name]()
    assert c.derivative(0) is c
    lo, hi = c.domain
    t = np.linspace(lo, hi, 13)[1:-1] + 1e-3  # off the joints
    h = 1e-5
    for nu in (1, 2):
        lower = c.derivative(nu - 1)
        fd = (lower(t + h) - lower(t - h)) / (2 * h)
        np.testing.assert_allclose(c.derivative(nu)(t), fd, atol=1e-5 * (1 + np.abs(fd).max()))
    # derivative(2) is the derivative of the derivative
    np.testing.assert_allclose(c.derivative(2)(t), c.derivative().derivative()(t))
    assert c.derivative().domain == c.domain


def test_tangent_unit_and_curvature_formula(name):
    c = FACTORIES[name]()
    lo, hi = c.domain
    t = np.linspace(lo, hi, 9)[1:-1] + 1e-3
    tan = c.tangent(t)
    np.testing.assert_allclose(np.linalg.norm(tan, axis=1), 1.0)
    d1, d2 = c.derivative()(t), c.derivative(2)(t)
    np.testing.assert_allclose(tan, d1 / np.linalg.norm(d1, axis=1)[:, None])
    # 2D by hand: |x'y'' - y'x''| / |Q'|^3
    kappa = np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3
    np.testing.assert_allclose(c.curvature(t), kappa, rtol=1e-9, atol=1e-12)


def test_domain_errors_and_extrapolate_keyword(name):
    c = FACTORIES[name]()
    lo, hi = c.domain
    for bad in (lo - 0.5, hi + 0.5):
        with pytest.raises(ValueError, match="t=.*outside the domain"):
            c(bad)
        with pytest.raises(ValueError, match="outside the domain"):
            c(np.array([lo, bad]))
    with pytest.raises(ValueError, match="NaN"):
        c(np.nan)
    with pytest.raises(ValueError, match="t"):
        c(np.ones((2, 2)))
    e = FACTORIES[name](extrapolate=True)
    assert e.extrapolate and not c.extrapolate
    assert np.all(np.isfinite(e(np.array([lo - 0.5, hi + 0.5]))))
    assert e.derivative().extrapolate
    with pytest.raises(ValueError, match="NaN"):
        e(np.nan)


@settings(max_examples=40, deadline=None)
@given(st.floats(0.01, 100), st.floats(-np.pi, np.pi))
def test_circle_curvature_is_one_over_radius(r, t):
    np.testing.assert_allclose(an.Circle([0, 0], r, -np.pi, np.pi).curvature(t), 1 / r,
                               rtol=1e-10)
    c3 = an.Circle([0, 0, 0], r, -np.pi, np.pi, normal=[1, 1, 0])
    np.testing.assert_allclose(c3.curvature(t), 1 / r, rtol=1e-10)


def test_curvature_of_a_cubic_spline_circle_approximation():
    """A closed spline through n points of a circle of radius r has curvature -> 1/r with an
    O(h^2) error (curvature does not depend on the parametrization's speed)."""
    r = 3.0

    def error(n):
        a = 2 * np.pi * np.arange(n) / n
        s = sl.CubicSpline(r * np.column_stack([np.cos(a), np.sin(a)]), "closed")
        return np.abs(s.curvature(np.linspace(0, n, 10 * n)) - 1 / r).max() * r

    e64, e128 = error(64), error(128)
    assert e64 < 3e-3
    assert 3.0 < e64 / e128 < 5.0  # halving h quarters the error


def test_vanishing_tangent_raises():
    h = sl.Hermite([0, 0], [1, 1], [0, 0], [1, 0])  # Q'(0) = 0
    with pytest.raises(ValueError, match="tangent"):
        h.tangent(0.0)
    with pytest.raises(ValueError, match="tangent"):
        h.curvature(np.array([0.5, 0.0]))
    h.tangent(0.5)  # fine elsewhere
    with pytest.raises(ValueError, match="tangent"):
        sl.PowerCurve([[1.0, 1.0], [0.0, 0.0], [0.0, 0.0]]).tangent(0.0)  # (t², t²) at 0


def test_derivative_order_must_be_a_nonnegative_int():
    c = sl.Hermite([0], [1], [0], [0])
    with pytest.raises(ValueError, match="nu"):
        c.derivative(-1)
    with pytest.raises(TypeError, match="nu"):
        c.derivative(1.5)


def test_extrapolate_is_read_only_on_curves_and_surfaces():
    """Curves and surfaces are immutable values: the flag is fixed at construction."""
    from splinelab.surfaces import BezierPatch

    objects = [sl.Bezier([[0, 0], [1, 1]], extrapolate=True),
               sl.BSpline.clamped([[0, 0], [1, 1], [2, 0]], 2),
               sl.CatmullRom([[0, 0], [1, 1], [2, 0], [3, 1]]),
               sl.NURBS.circle((0.0, 0.0), 1.0),
               BezierPatch(np.zeros((2, 2, 3)))]
    for obj in objects:
        before = obj.extrapolate
        with pytest.raises(AttributeError):
            obj.extrapolate = not before
        assert obj.extrapolate == before
    assert objects[0].derivative().extrapolate is True


def test_every_constructor_runs_its_parents_init_and_the_base_setup_once(monkeypatch):
    calls = []
    for cls in (sl.Curve, sl.PolynomialSpline, sl.HermiteSpline):
        original = cls.__init__

        def spy(self, *args, _cls=cls, _original=original, **kwargs):
            calls.append(_cls.__name__)
            _original(self, *args, **kwargs)

        monkeypatch.setattr(cls, "__init__", spy)
    for name, make in FACTORIES.items():
        calls.clear()
        curve = make()
        segments = len(curve.segments) if isinstance(curve, sl.PiecewiseCurve) else 0
        assert calls.count("Curve") == 1 + segments, name   # segments are curves too
        if isinstance(curve, sl.HermiteSpline):   # Hermite, CubicSpline: through the parent
            assert calls == ["HermiteSpline", "PolynomialSpline", "Curve"], name
