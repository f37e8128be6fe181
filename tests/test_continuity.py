"""Numeric junction analysis and join builders: hand-derived cases, SymPy derivations of the
Bézier join conditions, symbolic-vs-numeric classification, and hypothesis property tests."""

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import splinelab as sl
import splinelab.symbolic as symbolic
from splinelab import continuity as cn

Bezier = sl.Bezier


def power(rows):
    return sl.PowerCurve(rows)


# -- the worked example of [MESH] ---------------------------------------------------------------

N_CURVE = [[1, 1], [2, 0], [-2, 0]]  # n(t) = (t^2 + 2t - 2, t^2)
R_CURVE = [[1, 0], [2, 1], [1, 1]]  # r(t) = (t^2 + 2t + 1, t + 1)


def test_worked_example_is_c0_g1_ratio_2_not_g2():
    j = cn.junction(power(N_CURVE), power(R_CURVE))
    assert j.meets and j.C == 0 and j.G == 1
    assert j.ratio == pytest.approx(2.0)  # n'(1) = (4, 2) = 2·r'(0) = 2·(2, 1)
    assert np.allclose(j.derivatives_a[1], [4, 2]) and np.allclose(j.derivatives_b[1], [2, 1])
    # by hand: κ = |x'y'' - y'x''| / |r'|^3; n: |4·2 - 2·2| / 20^(3/2) = √5/50,
    # r: |2·0 - 1·2| / 5^(3/2) = 2√5/25, and the signs differ (n turns left, r turns right)
    assert j.curvature_a == pytest.approx(math.sqrt(5) / 50)
    assert j.curvature_b == pytest.approx(2 * math.sqrt(5) / 25)
    assert power(N_CURVE).signed_curvature(1.0) > 0 > power(R_CURVE).signed_curvature(0.0)
    assert j.beta2 is None and j.zero_tangent is None
    assert "G1" in repr(j) and "not G2" in repr(j)
    md = j._repr_markdown_()
    assert md.count("\n|") >= 6 and "| point | (1, 1) | (1, 1) | yes |" in md


def test_worked_example_shifted_does_not_meet():
    j = cn.junction(power(N_CURVE), power([[1, 0], [2, 1], [1, 1.01]]))
    assert (j.C, j.G, j.meets) == (-1, -1, False)
    assert "do not meet" in repr(j)


def test_proportional_second_derivatives_are_not_g2():
    # a(t) = (2(t-1), (t-1)^2): a'(1) = (2, 0), a''(1) = (0, 2); b(s) = (s, s^2): b' = (1, 0),
    # b'' = (0, 2). So a' = 2 b' and a'' = 1·b'' (the slides' G2 test passes), but by hand
    # κ_a = |2·2| / 2^3 = 1/2 while κ_b = |1·2| / 1 = 2: not G2.
    a = power([[0, 1], [2, -2], [-2, 1]])
    b = power([[0, 1], [1, 0], [0, 0]])
    j = cn.junction(a, b)
    assert (j.C, j.G) == (0, 1) and j.ratio == pytest.approx(2)
    assert (j.curvature_a, j.curvature_b) == (pytest.approx(0.5), pytest.approx(2.0))
    assert "slides' G2 test would accept" in repr(j)


def test_g2_with_non_proportional_second_derivatives():
    # a(t) = ((t-1) + (t-1)^2, (t-1)^2): a' = (1, 0), a'' = (2, 2); b(s) = (s, s^2): b'' = (0, 2).
    # κN: a: (2,2) minus its tangential part (2,0) = (0, 2); b: (0, 2). Equal -> G2, although
    # a'' and b'' are not parallel; b'' = a'' + β2·a' with β2 = -2 (by hand).
    a = power([[1, 1], [-1, -2], [0, 1]])
    b = power([[0, 1], [1, 0], [0, 0]])
    j = cn.junction(a, b)
    assert (j.C, j.G) == (1, 2)
    assert j.ratio == pytest.approx(1) and j.beta2 == pytest.approx(-2)
    assert np.allclose(j.curvature_vector_a, [0, 2]) and np.allclose(j.curvature_vector_b, [0, 2])


def test_reversed_tangent_is_not_g1():
    a = power([[1, 0], [0, 0]])  # a(t) = (t, 0), a' = (1, 0)
    b = power([[-3, 0], [1, 0]])  # b(s) = (1 - 3s, 0): meets, b' = (-3, 0) = -a'/3
    j = cn.junction(a, b)
    assert (j.C, j.G) == (0, 0) and j.ratio == pytest.approx(-1 / 3)
    assert "opposite" in repr(j)


def test_corner_is_g0():
    j = cn.junction(power([[1, 0], [0, 0]]), power([[0, 1], [1, 0]]))
    assert (j.C, j.G, j.ratio) == (0, 0, None)


def test_zero_length_tangent_reported_not_classified():
    a = power([[1, 0], [-3, 0], [3, 0], [0, 0]])  # (t^3 - 3t^2 + 3t) = 1 - (1-t)^3: a'(1) = 0
    b = power([[1, 0], [1, 0]])  # (1 + s, 0): b'(0) = (1, 0)
    j = cn.junction(a, b)
    assert j.zero_tangent == "a" and j.G == 0 and j.ratio is None and j.C == 0
    assert j.curvature_a is None and j.curvature_vector_a is None
    assert "Zero-length tangent" in repr(j)
    # b2 = 1 + s^3 has the same jets as a = 1 - (1-t)^3 at the joint (0, 0, 6 by hand): C3,
    # yet both tangents vanish, so G stays 0 and the zero tangent is reported
    b2 = power([[1, 0], [0, 0], [0, 0], [1, 0]])
    j2 = cn.junction(a, b2)
    assert j2.zero_tangent == "both" and j2.C == 3 and j2.G == 0


def test_c3_with_nonzero_tangent_is_g3():
    b = power([[1, 2], [0, 1], [1, 0], [0, 0]])
    a = power([[1, 2], [-3, -5], [4, 4], [-2, -1]])  # a(t) = b(t - 1): same cubic shifted
    j = cn.junction(a, b)
    assert j.C == 3 and j.G == 3 and j.capped and j.ratio == pytest.approx(1)
    assert "C3+" in repr(j)


def test_tolerance_is_relative_to_scale():
    big = 1e6
    a = power([[big, big], [0, 0]])
    b = power([[1e-4 + big, big], [big, big]])
    # |difference| = 1e-4 against values ~ 1.4e6: within tol=1e-9 relative
    j = cn.junction(a, b)
    assert j.G >= 1 and j.C >= 1


def test_junction_bad_input():
    a2, a3 = power([[1, 0], [0, 0]]), power([[1, 0, 0], [0, 0, 0]])
    with pytest.raises(ValueError, match="dimension"):
        cn.junction(a2, a3)
    with pytest.raises(TypeError, match="a must be"):
        cn.junction(np.zeros(3), a2)
    with pytest.raises(ValueError, match="tol"):
        cn.junction(a2, a2, tol=-1)
    with pytest.raises(ValueError, match="max_order"):
        cn.junction(a2, a2, max_order=1)


# -- SymPy derivations of the Bézier join conditions -------------------------------------------

def _sym_bezier(name, degree, t):
    pts = [sp.Matrix(sp.symbols(f"{name}{i}x {name}{i}y")) for i in range(degree + 1)]
    curve = sum((sp.binomial(degree, i) * t**i * (1 - t) ** (degree - i) * pts[i]
                 for i in range(degree + 1)), sp.zeros(2, 1))
    return pts, curve


@pytest.mark.parametrize("n,m", [(3, 3), (2, 4), (4, 3), (5, 2)])
def test_bezier_join_conditions_derived_with_sympy(n, m):
    t, k, b2 = sp.symbols("t k beta2", positive=True)
    p, a = _sym_bezier("p", n, t)
    q, b = _sym_bezier("q", m, t)
    ends_a = [a.diff(t, j).subs(t, 1) for j in range(3)]
    ends_b = [b.diff(t, j).subs(t, 0) for j in range(3)]
    # G2 join in junction's convention: b = a at the point, b' = a'/k, b'' = a''/k^2 + β2 a'
    eqs = list(ends_b[0] - ends_a[0]) + list(ends_b[1] - ends_a[1] / k) \
        + list(ends_b[2] - ends_a[2] / k**2 - b2 * ends_a[1])
    unknowns = [c for i in range(3) for c in q[i]]
    sol = sp.solve(eqs, unknowns, dict=True)[0]
    # closed forms stated in the docstrings
    want_q1 = p[n][0] + sp.Rational(n, m) * (p[n][0] - p[n - 1][0]) / k
    assert sp.simplify(sol[q[1][0]] - want_q1) == 0
    if n == m == 3:
        c2 = {k: 1, b2: 0}
        for c in range(2):
            assert sp.expand(sol[q[2][c]].subs(c2) - (p[1][c] - 4 * p[2][c] + 4 * p[3][c])) == 0
    # numeric builder equals the SymPy solution for random data
    rng = np.random.default_rng(n * 10 + m)
    P, Q = rng.normal(size=(n + 1, 2)), rng.normal(size=(m + 1, 2))
    kv, bv = 1.7, -0.6
    subs = {k: kv, b2: bv}
    subs.update({c: P[i, j] for i in range(n + 1) for j, c in enumerate(p[i])})
    got = cn.join_g2(Bezier(P), Bezier(Q), kv, bv).control_points
    for i in range(3):
        want = [float(sol[c].subs(subs)) for c in q[i]]
        assert np.allclose(got[i], want, atol=1e-12)
    assert np.array_equal(got[3:], Q[3:])  # the rest of b did not move


def test_builders_move_fewest_points_and_do_not_mutate():
    rng = np.random.default_rng(7)
    P, Q = rng.normal(size=(4, 3)), rng.normal(size=(4, 3))
    a, b = Bezier(P), Bezier(Q)
    before = np.array(b.control_points, copy=True)
    for build, moved in ((cn.join_c0, 1), (cn.join_c1, 2), (cn.join_c2, 3),
                         (lambda a, b: cn.join_g1(a, b, 2.5), 2)):
        nb = build(a, b)
        assert type(nb) is type(b) and nb is not b
        assert np.array_equal(nb.control_points[moved:], Q[moved:])
        assert not np.allclose(nb.control_points[moved - 1], Q[moved - 1])
    assert np.array_equal(b.control_points, before)
    c = cn.join_c1(a, b).control_points
    assert np.allclose(c[0], P[3]) and np.allclose(c[1], 2 * P[3] - P[2])  # cubic C1 by hand
    g = cn.join_g1(a, b, 4.0).control_points
    assert np.allclose(g[1], P[3] + (P[3] - P[2]) / 4)


def test_builder_bad_input():
    a = Bezier([[0, 0], [1, 0], [2, 1], [3, 1]])
    with pytest.raises(ValueError, match="k"):
        cn.join_g1(a, a, -1.0)
    with pytest.raises(ValueError, match="b: a degree-1"):
        cn.join_c2(a, Bezier([[0, 0], [1, 1]]))
    with pytest.raises(TypeError, match="b must be a Bézier"):
        cn.join_c1(a, power([[1, 0], [0, 0]]))
    with pytest.raises(ValueError, match="dimension"):
        cn.join_c0(a, Bezier([[0, 0, 0], [1, 1, 1]]))


# -- property tests: built by construction, classified exactly as built ------------------------

coord = st.floats(-10, 10, allow_nan=False, allow_infinity=False)


@st.composite
def bezier_pair(draw):
    dim = draw(st.sampled_from([2, 3]))
    n = draw(st.integers(2, 5))
    m = draw(st.integers(2, 5))
    P = np.array(draw(st.lists(st.lists(coord, min_size=dim, max_size=dim),
                               min_size=n + 1, max_size=n + 1)))
    Q = np.array(draw(st.lists(st.lists(coord, min_size=dim, max_size=dim),
                               min_size=m + 1, max_size=m + 1)))
    # a well-conditioned end tangent, and b's control points not piled on the joint
    assume(np.linalg.norm(P[-1] - P[-2]) > 0.1)
    return Bezier(P), Bezier(Q)


def _normal_offset(tangent, rng):
    v = rng.normal(size=tangent.shape)
    v -= np.dot(v, tangent) / np.dot(tangent, tangent) * tangent
    return v / np.linalg.norm(v)


def _kappa(c, t):
    # written here, independent of continuity.py: κ = |r' x r''| / |r'|^3
    d1, d2 = c.derivative(1)(t), c.derivative(2)(t)
    cross = np.cross(d1, d2) if c.dim == 3 else d1[0] * d2[1] - d1[1] * d2[0]
    return np.linalg.norm(cross) / np.linalg.norm(d1) ** 3


def _kappa_differs(a, b):
    ka, kb = _kappa(a, a.domain[1]), _kappa(b, b.domain[0])
    return abs(ka - kb) > 1e-6 * max(1.0, ka, kb)


@settings(max_examples=80, deadline=None)
@given(bezier_pair(), st.floats(0.2, 5.0))
def test_random_g1_joins_classified_as_built(pair, k):
    a, b = pair
    nb = cn.join_g1(a, b, k)
    assume(_kappa_differs(a, nb))
    j = cn.junction(a, nb)
    assert j.G == 1 and j.ratio == pytest.approx(k, rel=1e-9)
    assert j.C == (1 if abs(k - 1) < 1e-9 else 0)
    # perturbing q1 off the tangent line drops G1 to G0
    q = np.array(nb.control_points)
    q[1] += 1e-3 * _normal_offset(j.derivatives_a[1], np.random.default_rng(0))
    jp = cn.junction(a, Bezier(q))
    assert jp.G == 0 and jp.C == 0 and jp.ratio is None


@settings(max_examples=80, deadline=None)
@given(bezier_pair())
def test_random_c1_joins_classified_as_built(pair):
    a, b = pair
    nb = cn.join_c1(a, b)
    assume(_kappa_differs(a, nb))
    j = cn.junction(a, nb)
    assert (j.C, j.G) == (1, 1) and j.ratio == pytest.approx(1)
    # sliding q1 along the tangent keeps G1 but loses C1
    q = np.array(nb.control_points)
    q[1] += 0.01 * (q[1] - q[0])
    jp = cn.junction(a, Bezier(q))
    assert (jp.C, jp.G) == (0, 1) and jp.ratio == pytest.approx(1 / 1.01)
    # moving q0 breaks the contact
    q[0] += 1e-3
    assert cn.junction(a, Bezier(q)).G == -1


@settings(max_examples=80, deadline=None)
@given(bezier_pair(), st.floats(0.2, 5.0), st.floats(-3, 3))
def test_random_g2_joins_are_g2_not_c2(pair, k, beta2):
    a, b = pair
    assume(abs(k - 1) > 1e-3 or abs(beta2) > 1e-3)
    nb = cn.join_g2(a, b, k, beta2)
    j = cn.junction(a, nb)
    assert j.G == 2 and j.ratio == pytest.approx(k, rel=1e-9)
    assert j.beta2 == pytest.approx(beta2, rel=1e-6, abs=1e-6)
    assert j.C == (1 if abs(k - 1) < 1e-9 else 0)
    assert cn.cross_curvature_condition(a, nb)
    # bending b's second derivative off the tangent drops G2 to G1
    q = np.array(nb.control_points)
    q[2] += 1e-2 * _normal_offset(j.derivatives_a[1], np.random.default_rng(1))
    jp = cn.junction(a, Bezier(q))
    assert jp.G == 1 and not cn.cross_curvature_condition(a, Bezier(q))


@settings(max_examples=60, deadline=None)
@given(bezier_pair())
def test_random_c2_joins_classified_as_built(pair):
    a, b = pair
    nb = cn.join_c2(a, b)
    j = cn.junction(a, nb)
    assert j.C >= 2 and j.G >= 2 and j.beta2 == pytest.approx(0, abs=1e-6)
    q = np.array(nb.control_points)
    q[2] += 1e-2 * (q[2] - q[1] + 1.0)
    jp = cn.junction(a, Bezier(q))
    assert jp.C == 1


# -- the cross-product curvature condition ([CAD] Eq. 2.63) ------------------------

def test_cross_condition_needs_g1_a_corner_of_equal_curvature_passes_it():
    # a(t) = (t - 1, (t - 1)^2 / 2): a'(1) = (1, 0), a''(1) = (0, 1), κ_s = 1 (by hand)
    # b(s) = (-s^2 / 2, s): b'(0) = (0, 1), b''(0) = (-1, 0), κ_s = 0·0 - 1·(-1) = 1
    a = power([[0, 0.5], [1, -1], [-1, 0.5]])
    b = power([[-0.5, 0], [0, 1], [0, 0]])
    assert cn.cross_curvature_condition(a, b)  # Eq. 2.63 holds ...
    j = cn.junction(a, b)
    assert (j.G, j.ratio) == (0, None)  # ... yet it is a 90° corner: not even G1


def test_notes_eq_2_65_is_sufficient_not_necessary():
    # G2 with β2 != 0: Eq. 2.63 holds, but b''(0) != (α2/α1)^2 a''(1) (Eq. 2.65 fails)
    a = power([[1, 1], [-1, -2], [0, 1]])
    b = power([[0, 1], [1, 0], [0, 0]])
    assert cn.cross_curvature_condition(a, b) and cn.junction(a, b).G == 2
    a1, a2 = a.derivative(1)(1.0), a.derivative(2)(1.0)
    b1, b2 = b.derivative(1)(0.0), b.derivative(2)(0.0)
    ratio = np.linalg.norm(b1) / np.linalg.norm(a1)
    assert not np.allclose(b2, ratio**2 * a2)


def test_cross_condition_3d_matches_junction_on_g1_joins():
    rng = np.random.default_rng(3)
    for _ in range(20):
        a = Bezier(rng.normal(size=(4, 3)))
        b = cn.join_g1(a, Bezier(rng.normal(size=(4, 3))), rng.uniform(0.3, 3))
        assert cn.cross_curvature_condition(a, b) == (cn.junction(a, b).G >= 2)
        b2 = cn.join_g2(a, b, rng.uniform(0.3, 3), rng.normal())
        assert cn.cross_curvature_condition(a, b2) and cn.junction(a, b2).G >= 2


def test_cross_condition_zero_tangent_raises():
    a = power([[1, 0], [-3, 0], [3, 0], [0, 0]])
    with pytest.raises(ValueError, match="tangent vanishes"):
        cn.cross_curvature_condition(a, power([[1, 0], [1, 0]]))


# -- piecewise curves and Hermite joins ---------------------------------------------------------

def test_junctions_of_a_piecewise_curve_classify_each_joint():
    rng = np.random.default_rng(11)
    s0 = Bezier(rng.normal(size=(4, 2)))
    s1 = cn.join_g1(s0, Bezier(rng.normal(size=(4, 2))), 3.0)  # G1, ratio 3
    s2 = cn.join_c1(s1, Bezier(rng.normal(size=(4, 2))))  # C1
    s3 = cn.join_c2(s2, Bezier(rng.normal(size=(3, 2))))  # C2 into a quadratic
    s4 = cn.join_c0(s3, Bezier(rng.normal(size=(4, 2))))  # C0 only (a corner)
    js = cn.junctions(sl.PiecewiseCurve([s0, s1, s2, s3, s4]))
    assert [(j.C, j.G) for j in js] == [(0, 1), (1, 1), (2, 2), (0, 0)]
    assert js[0].ratio == pytest.approx(3.0)


def test_junctions_of_splines_cubic_spline_is_c2_hermite_spline_c1():
    rng = np.random.default_rng(5)
    pts = rng.normal(size=(6, 3))
    js = cn.junctions(sl.CubicSpline(pts))
    assert len(js) == 4 and all(j.C == 2 and j.G == 2 for j in js)
    hs = cn.junctions(sl.HermiteSpline(pts, rng.normal(size=(6, 3))))
    assert all(j.C == 1 for j in hs)
    with pytest.raises(TypeError, match="piecewise"):
        cn.junctions(pts)


@pytest.mark.parametrize("k", [0.5, 1.0, 3.0])
def test_hermite_join_is_g1_with_ratio_k(k):
    h1 = sl.Hermite([0, 0], [1, 1], [1, 0], [0, 2])
    h2 = cn.hermite_join(h1, [3, 0], [1, -1], k)
    assert isinstance(h2, sl.Hermite)
    assert np.allclose(h2.p0, h1.p1) and np.allclose(h2.v0, np.array([0, 2]) / k)
    j = cn.junction(h1, h2)
    assert j.G >= 1 and j.ratio == pytest.approx(k) and (j.C >= 1) == (k == 1.0)
    with pytest.raises(ValueError, match="p1"):
        cn.hermite_join(h1, [1, 2, 3], [1, 1], k)
    with pytest.raises(ValueError, match="k"):
        cn.hermite_join(h1, [1, 2], [1, 1], 0.0)


# -- numeric vs symbolic classification ---------------------------------------------------------

small = st.integers(-4, 4)


@st.composite
def exact_pair(draw):
    """b: integer cubic; a: cubic in (t-1) whose jets at t = 1 are built to a chosen level."""
    B = [sp.Matrix([draw(small), draw(small)]) for _ in range(4)]  # b(0), b'(0), b''(0)/2, ...
    level = draw(st.sampled_from(["none", "G0", "G1", "G2", "C1", "C2", "C3", "rev"]))
    k = sp.Rational(draw(st.sampled_from([1, 2, 3, 5])), draw(st.sampled_from([1, 2, 3])))
    rnd = [sp.Matrix([draw(small), draw(small)]) for _ in range(4)]
    jb = [B[0], B[1], 2 * B[2], 6 * B[3]]
    ja = list(rnd)
    if level != "none":
        ja[0] = jb[0]
    if level in ("G1", "G2", "rev"):
        ja[1] = (k if level != "rev" else -k) * jb[1]
    if level == "G2":
        ja[2] = k**2 * jb[2] + draw(small) * jb[1]
    if level in ("C1", "C2", "C3"):
        ja[1] = jb[1]
    if level in ("C2", "C3"):
        ja[2] = jb[2]
    if level == "C3":
        ja[3] = jb[3]
    t = sp.Symbol("t")
    b = sum((B[i] * t**i for i in range(4)), sp.zeros(2, 1))
    a = sum((ja[i] / math.factorial(i) * (t - 1) ** i for i in range(4)), sp.zeros(2, 1))
    return a, b, t


def _to_power(expr, t):
    rows = [sp.Poly(e, t).all_coeffs() for e in expr]
    rows = [[0] * (4 - len(r)) + r for r in rows]
    return sl.PowerCurve(np.array([[float(x) for x in r] for r in rows]).T)


@settings(max_examples=60, deadline=None)
@given(exact_pair())
def test_numeric_junction_agrees_with_symbolic(data):
    a, b, t = data
    s = symbolic.junction(a, b, t, at=(1, 0), max_order=3)
    j = cn.junction(_to_power(a, t), _to_power(b, t))
    assert (j.C, j.G, j.meets) == (s.C, s.G, s.meets)
    if s.ratio is not None and s.ratio != 0:
        assert j.ratio == pytest.approx(float(s.ratio))
    if s.beta2 is not None:
        assert j.beta2 == pytest.approx(float(s.beta2), abs=1e-9)
    for x, y in ((j.curvature_a, s.curvature_p), (j.curvature_b, s.curvature_q)):
        assert (x is None) == (y is None)
        if x is not None:
            assert x == pytest.approx(float(y), abs=1e-12)
