"""Analytic curves: defining equations, analytic derivatives, incremental generation, conics."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import splinelab as sl

an = sl.analytic
pos = st.floats(0.1, 20, allow_nan=False)
ang = st.floats(-np.pi, np.pi, allow_nan=False)
xy = st.tuples(st.floats(-50, 50), st.floats(-50, 50)).map(np.array)


def test_public_names():
    assert sl.analytic is __import__("splinelab.curves.analytic", fromlist=["x"])
    for name in ("Line", "Circle", "Ellipse", "Parabola", "Hyperbola", "conic_through_points"):
        assert callable(getattr(sl.analytic, name))
    for alias in ("line", "circle", "ellipse", "parabola", "hyperbola", "conic"):
        assert not hasattr(sl.analytic, alias)     # one name for each thing
    assert issubclass(an.Circle, sl.Curve) and issubclass(an.Line, sl.Curve)


@settings(max_examples=50, deadline=None)
@given(xy, pos, ang)
def test_circle_radius_curvature_and_derivative(center, r, start):
    c = an.Circle(center, r, start, start + 3.0)
    t = np.linspace(start, start + 3.0, 13)
    p = c(t)
    np.testing.assert_allclose(np.linalg.norm(p - center, axis=1), r, rtol=1e-12)
    np.testing.assert_allclose(c.curvature(t), 1.0 / r, rtol=1e-10)
    # by hand: Q' = r(-sin t, cos t), Q'' = -r(cos t, sin t)
    np.testing.assert_allclose(c.derivative()(t), r * np.column_stack([-np.sin(t), np.cos(t)]),
                               atol=1e-12 * r)
    np.testing.assert_allclose(c.derivative(2)(t), -(p - center), atol=1e-11 * (r + 50))
    np.testing.assert_allclose(c(start), center + r * np.array([np.cos(start), np.sin(start)]),
                               atol=1e-12 * (r + 50))


def test_circle_in_3d_plane():
    n = np.array([1.0, 2.0, 2.0]) / 3
    c = an.Circle([1.0, 0.0, -1.0], 2.0, normal=n * 3)
    p = c.sample(50)
    np.testing.assert_allclose((p - [1, 0, -1]) @ n, 0.0, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(p - [1, 0, -1], axis=1), 2.0)
    np.testing.assert_allclose(c.normal, n)
    np.testing.assert_allclose(c.curvature(c.parameters(9)), 0.5)
    # default 3-D plane is the xy plane at z = z_c (Eq. 2.16)
    d = an.Circle([0.0, 0.0, 5.0], 1.0)
    np.testing.assert_allclose(d(np.pi / 2), [0.0, 1.0, 5.0], atol=1e-15)


@settings(max_examples=50, deadline=None)
@given(xy, pos, pos, ang)
def test_ellipse_equation(center, a, b, rot):
    e = an.Ellipse(center, a, b, rot)
    p = e.sample(40) - center
    u = np.array([np.cos(rot), np.sin(rot)])
    v = np.array([-u[1], u[0]])
    np.testing.assert_allclose((p @ u / a) ** 2 + (p @ v / b) ** 2, 1.0, atol=1e-10)
    # focal property for a >= b: |PF1| + |PF2| = 2a
    if a > b:
        f = np.sqrt(a * a - b * b) * u
        np.testing.assert_allclose(np.linalg.norm(p - f, axis=1) + np.linalg.norm(p + f, axis=1),
                                   2 * a, rtol=1e-9)


@settings(max_examples=50, deadline=None)
@given(xy, pos, ang)
def test_parabola_focus_directrix(vertex, a, rot):
    """|P - F| equals the distance from P to the directrix (the focus-directrix definition)."""
    par = an.Parabola(vertex, a, rot, -3.0, 3.0)
    p = par.sample(31)
    focus = par.focus
    axis = par.axis
    np.testing.assert_allclose(axis, [np.cos(rot), np.sin(rot)], atol=1e-15)
    directrix_distance = (p - (vertex - a * axis)) @ axis
    np.testing.assert_allclose(np.linalg.norm(p - focus, axis=1), directrix_distance,
                               rtol=1e-9, atol=1e-9 * (a + 1))
    np.testing.assert_allclose(par(0.0), vertex)


@settings(max_examples=50, deadline=None)
@given(xy, pos, pos, ang, st.sampled_from([1, -1]))
def test_hyperbola_equation_and_foci(center, a, b, rot, branch):
    h = an.Hyperbola(center, a, b, rot, -2.0, 2.0, branch=branch)
    p = h.sample(30) - center
    u = np.array([np.cos(rot), np.sin(rot)])
    v = np.array([-u[1], u[0]])
    np.testing.assert_allclose((p @ u / a) ** 2 - (p @ v / b) ** 2, 1.0, atol=1e-8)
    assert np.all(np.sign(p @ u) == branch)
    f = np.sqrt(a * a + b * b) * u
    gap = np.linalg.norm(p - f, axis=1) - np.linalg.norm(p + f, axis=1)
    np.testing.assert_allclose(np.abs(gap), 2 * a, rtol=1e-8)


def test_lines():
    seg = an.Line([1.0, 2.0, 3.0], [3.0, 2.0, 0.0])
    np.testing.assert_allclose(seg(np.array([0.0, 0.5, 1.0])),
                               [[1, 2, 3], [2, 2, 1.5], [3, 2, 0]])
    np.testing.assert_allclose(seg.derivative()(0.3), [2.0, 0.0, -3.0])  # Eq. 2.11
    np.testing.assert_allclose(seg.derivative(2)(0.3), 0.0)
    np.testing.assert_allclose(seg.curvature(np.array([0.2, 0.8])), 0.0)
    ray = an.Line([1.0, 1.0], direction=[3.0, 4.0], start=-5.0, end=5.0)
    np.testing.assert_allclose(ray(5.0), [4.0, 5.0])  # t is distance along the unit direction
    np.testing.assert_allclose(ray.direction, [0.6, 0.8])
    assert ray.p1 is None
    free = an.Line([0.0, 0.0], direction=[1.0, 0.0], extrapolate=True)
    np.testing.assert_allclose(free(-1e6), [-1e6, 0.0])


CURVES = [
    an.Circle([1.0, -2.0], 3.0, 0.5, 5.0),
    an.Ellipse([0.0, 1.0], 4.0, 1.5, 0.7),
    an.Ellipse([0.0, 1.0, 2.0], 4.0, 1.5, 0.7, normal=[0.0, 1.0, 1.0]),
    an.Parabola([1.0, 1.0], 0.5, 1.0, -2.0, 3.0),
    an.Hyperbola([-1.0, 0.0], 2.0, 1.0, -0.4, -1.5, 1.5),
    an.Line([0.0, 0.0], [2.0, 1.0]),
]


@pytest.mark.parametrize("curve", CURVES, ids=lambda c: type(c).__name__)
def test_incremental_equals_direct(curve):
    for n in (2, 17, 500):
        pts = curve.incremental(n)
        np.testing.assert_allclose(pts, curve.sample(n), atol=1e-12 * (1 + np.abs(pts).max()))


@pytest.mark.parametrize("curve", CURVES, ids=lambda c: type(c).__name__)
def test_analytic_derivatives_match_finite_differences(curve):
    t = np.linspace(*curve.domain, 11)[1:-1]
    h = 1e-6
    for nu in (1, 2):
        lower = curve.derivative(nu - 1)
        fd = (lower(t + h) - lower(t - h)) / (2 * h)
        np.testing.assert_allclose(curve.derivative(nu)(t), fd, atol=1e-6 * (1 + np.abs(fd).max()))


def test_incremental_saved_count():
    c = an.Circle([0.0, 0.0], 1.0)
    _, saved = c.incremental(100, return_saved=True)
    assert saved == 2 * 100 - 4  # direct: sin+cos per point; incremental: 2 for φ(start), 2 for δ
    _, saved = an.Parabola([0, 0], 1.0).incremental(50, return_saved=True)
    assert saved == 0


def test_rotation_recurrence_of_the_notes_and_its_correction():
    """[CAD] Eqs. 2.18/2.21 step the point itself. In the ellipse's own axes
    (X, Y) = (x - x_c, y - y_c): X' = X cos δ - (a/b) Y sin δ, Y' = Y cos δ + (b/a) X sin δ.
    [CAD] prints the y-update with a minus sign (and a/b) like the x-update;
    that version leaves the ellipse, the corrected one reproduces it.
    """
    a, b, n = 3.0, 1.0, 64
    e = an.Ellipse([0.0, 0.0], a, b)
    delta = 2 * np.pi / (n - 1)
    c, s = np.cos(delta), np.sin(delta)
    good = np.empty((n, 2))
    bad = np.empty((n, 2))
    good[0] = bad[0] = [a, 0.0]
    for i in range(n - 1):
        x, y = good[i]
        good[i + 1] = [x * c - (a / b) * y * s, y * c + (b / a) * x * s]
        x, y = bad[i]
        bad[i + 1] = [x * c - (a / b) * y * s, y * c - (a / b) * x * s]
    np.testing.assert_allclose(good, e.sample(n), atol=1e-12)
    np.testing.assert_allclose(e.incremental(n), good, atol=1e-12)
    assert np.abs(bad - e.sample(n)).max() > 0.5
    # the step matrix is the rotation by δ acting on (cos t, sin t)
    np.testing.assert_allclose(e.step_matrix(n)[:2, :2], [[c, -s], [s, c]])


def test_parabola_recurrence_of_the_notes():
    """Eq. 2.23: x' = x + (y - y_v)δ + aδ², y' = y + 2aδ, checked step by step."""
    a, v = 0.75, np.array([1.0, -2.0])
    par = an.Parabola(v, a, 0.0, 0.0, 4.0)
    n = 41
    delta = 4.0 / (n - 1)
    pts = [par(0.0)]
    for _ in range(n - 1):
        x, y = pts[-1]
        pts.append(np.array([x + (y - v[1]) * delta + a * delta**2, y + 2 * a * delta]))
    np.testing.assert_allclose(np.array(pts), par.incremental(n), atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(xy, st.floats(0.5, 10), st.floats(0.5, 10), ang, st.integers(0, 2**31 - 1))
def test_conic_recovers_an_ellipse(center, a, b, rot, seed):
    e = an.Ellipse(center, a, b, rot)
    t = np.sort(np.random.default_rng(seed).uniform(0, 2 * np.pi, 5))
    if np.min(np.diff(np.concatenate([t, [t[0] + 2 * np.pi]]))) < 0.2:
        t = np.linspace(0, 2 * np.pi, 6)[:5] + 0.1
    con = an.conic_through_points(e(t))
    assert con.kind == "ellipse"
    fit = con.curve
    np.testing.assert_allclose(fit.center, center, atol=1e-6 * (1 + np.abs(center).max()))
    np.testing.assert_allclose(sorted([fit.a, fit.b]), sorted([a, b]), rtol=1e-6)
    # every point of the fitted parametric ellipse lies on the true one
    p = fit.sample(50) - center
    u = np.array([np.cos(rot), np.sin(rot)])
    v = np.array([-u[1], u[0]])
    np.testing.assert_allclose((p @ u / a) ** 2 + (p @ v / b) ** 2, 1.0, atol=1e-6)


def test_conic_coefficients_by_hand():
    # unit circle: x² + y² - 1 = 0
    pts = np.column_stack([np.cos([0.1, 1, 2, 3, 4]), np.sin([0.1, 1, 2, 3, 4])])
    con = an.conic_through_points(pts)
    expected = np.array([1, 0, 1, 0, 0, -1]) / np.sqrt(3)
    np.testing.assert_allclose(con.coefficients * np.sign(con.coefficients[0]), expected,
                               atol=1e-12)
    assert con.kind == "ellipse"
    # x = y² has no x² term: [CAD]'s normalisation a = 1 (Eq. 2.25) cannot express it
    y = np.array([-2.0, -1.0, 0.5, 1.0, 3.0])
    con = an.conic_through_points(np.column_stack([y**2, y]))
    assert con.kind == "parabola"
    expected = np.array([0, 0, 1, -1, 0, 0]) / np.sqrt(2)
    np.testing.assert_allclose(con.coefficients * np.sign(con.coefficients[2]), expected,
                               atol=1e-12)
    par = con.curve
    assert par.a == pytest.approx(0.25)  # y² = 4·(1/4)·x
    np.testing.assert_allclose(par.vertex, [0.0, 0.0], atol=1e-12)
    # rectangular hyperbola xy = 1 through points on both branches
    x = np.array([1.0, 2.0, 0.5, -1.0, -3.0])
    con = an.conic_through_points(np.column_stack([x, 1 / x]))
    assert con.kind == "hyperbola" and len(con.curves) == 2
    for branch in con.curves:
        q = branch.sample(20)
        np.testing.assert_allclose(q[:, 0] * q[:, 1], 1.0, atol=1e-9)


def test_conic_parabola_and_hyperbola_from_curves():
    par = an.Parabola([2.0, -1.0], 1.5, 0.8, -2.0, 2.0)
    con = an.conic_through_points(par(np.array([-2.0, -1.0, 0.0, 1.5, 2.0])))
    assert con.kind == "parabola"
    fit = con.curve
    np.testing.assert_allclose(fit.focus, par.focus, atol=1e-8)
    np.testing.assert_allclose(fit.vertex, par.vertex, atol=1e-8)
    np.testing.assert_allclose(abs(con(par.sample(30))).max(), 0.0, atol=1e-10)
    hyp = an.Hyperbola([1.0, 1.0], 2.0, 0.5, 0.3, -2.0, 2.0)
    con = an.conic_through_points(hyp(np.array([-2.0, -1.0, 0.0, 1.0, 2.0])))
    assert con.kind == "hyperbola" and len(con.curves) == 1
    fit = con.curve
    assert (fit.a, fit.b) == (pytest.approx(2.0), pytest.approx(0.5))
    np.testing.assert_allclose(abs(con(fit.sample(30))).max(), 0.0, atol=1e-10)


@pytest.mark.parametrize("pts, match", [
    ([[0, 0], [1, 1], [2, 2], [0, 1], [3, 1]], "collinear"),      # three collinear: line pair
    ([[0, 0], [1, 1], [2, 2], [3, 3], [3, 1]], "collinear"),      # four collinear: not unique
    ([[0, 0], [1, 2], [0, 0], [0, 1], [3, 1]], "coincide"),
    ([[0, 0], [1, 2], [0, 1], [3, 1]], "5 points"),
    ([[0, 0, 0]] * 5, "dimension 2"),
])
def test_conic_rejects_degenerate_input(pts, match):
    with pytest.raises(ValueError, match=match):
        an.conic_through_points(pts)
