"""splinelab.symbolic: every derivation satisfies the constraints that define it."""

from __future__ import annotations

import itertools

import pytest
import sympy as sp

import splinelab.symbolic as S

t = sp.Symbol("t")


def curve(matrix, geometry):
    """Q(t) = T·M·G for a 1-coordinate symbolic geometry column."""
    n = matrix.shape[0] - 1
    return sp.expand((sp.Matrix([[t**p for p in range(n, -1, -1)]]) * matrix * geometry)[0, 0])


def symbolic_geometry(n, name="G"):
    return sp.Matrix(sp.symbols(f"{name}0:{n}"))


# -- line and Hermite ----------------------------------------------------------------------

def test_line_interpolates_endpoints():
    g = symbolic_geometry(2)
    q = curve(S.line_matrix(), g)
    assert sp.expand(q.subs(t, 0) - g[0]) == 0
    assert sp.expand(q.subs(t, 1) - g[1]) == 0
    assert sp.degree(q, t) == 1


def test_hermite_reproduces_its_four_constraints():
    g = symbolic_geometry(4)  # P(0), P(1), P'(0), P'(1)
    q = curve(S.hermite_matrix(), g)
    dq = sp.diff(q, t)
    got = [q.subs(t, 0), q.subs(t, 1), dq.subs(t, 0), dq.subs(t, 1)]
    assert all(sp.expand(a - b) == 0 for a, b in zip(got, g, strict=True))


def test_hermite_constraints_times_matrix_is_identity():
    assert S.hermite_constraints() * S.hermite_matrix() == sp.eye(4)
    # the rows really are T(0), T(1), T'(0), T'(1)
    assert S.hermite_constraints().row(3) == sp.Matrix([[3, 2, 1, 0]])


def test_hermite_derivative_matrix_gives_q_prime():
    g = symbolic_geometry(4)
    md = S.hermite_derivative_matrix()
    assert md.row(0) == sp.zeros(1, 4)  # T = [t^3, t^2, t, 1] kept; the t^3 row is zero
    assert sp.expand(curve(md, g) - sp.diff(curve(S.hermite_matrix(), g), t)) == 0


def test_derivative_matrix_any_basis():
    for m in (S.bezier_matrix(5), S.bspline_matrix(4)):
        g = symbolic_geometry(m.shape[0])
        assert sp.expand(curve(S.derivative_matrix(m), g) - sp.diff(curve(m, g), t)) == 0


# -- Bézier ----------------------------------------------------------------------------------

@pytest.mark.parametrize("n", range(1, 8))
def test_bezier_columns_are_bernstein(n):
    blend = S.blending(S.bezier_matrix(n))
    for j in range(n + 1):
        # Bernstein written out independently: C(n,j) t^j (1-t)^(n-j)
        expected = sp.binomial(n, j) * t**j * (1 - t) ** (n - j)
        assert sp.expand(blend[j] - expected) == 0


def test_bezier_interpolates_end_points_with_end_tangents():
    n = 4
    g = symbolic_geometry(n + 1)
    q = curve(S.bezier_matrix(n), g)
    assert q.subs(t, 0) == g[0] and q.subs(t, 1) == g[n]
    assert sp.expand(sp.diff(q, t).subs(t, 0) - n * (g[1] - g[0])) == 0


def test_bernstein_helper():
    assert sp.expand(S.bernstein(3, 1, t) - 3 * t * (1 - t) ** 2) == 0
    assert sp.expand(sum(S.bernstein(6, i, t) for i in range(7))) == 1
    with pytest.raises(ValueError, match="i must be"):
        S.bernstein(3, 4, t)
    with pytest.raises(TypeError, match="t must be"):
        S.bernstein(3, 1, "t")


# -- B-spline --------------------------------------------------------------------------------

@pytest.mark.parametrize("d", range(1, 6))
def test_bspline_blending_partition_nonnegative_and_smooth(d):
    m = S.bspline_matrix(d)
    b = S.blending(m)
    assert sp.expand(sum(b)) == 1
    # nonnegative on [0, 1]: check at many rationals and that no real root lies inside (0, 1)
    for j, bj in enumerate(b):
        assert all(bj.subs(t, sp.Rational(k, 20)) >= 0 for k in range(21))
        roots = sp.Poly(bj, t).real_roots()
        assert not any(0 < r < 1 for r in roots), (j, roots)
    # C^(d-1) across the joint: segment s uses controls s..s+d, the next one s+1..s+d+1.
    # With controls c_0..c_{d+1}, the end of segment 0 must match the start of segment 1.
    c = symbolic_geometry(d + 2, "c")
    seg0 = curve(m, c[: d + 1, :])
    seg1 = curve(m, c[1:, :])
    for k in range(d):
        assert sp.expand(sp.diff(seg0, t, k).subs(t, 1) - sp.diff(seg1, t, k).subs(t, 0)) == 0
    # ... and not C^d in general
    assert sp.expand(sp.diff(seg0, t, d).subs(t, 1) - sp.diff(seg1, t, d).subs(t, 0)) != 0


def test_bspline_cubic_matches_the_classic_matrix_via_hand_derivation():
    # the uniform cubic B-spline blends, derived by hand from the truncated-power form
    # N(x) = 1/6 * sum_l (-1)^l C(4,l) (x-l)_+^3; control 0 on the segment is N(t + 3)
    def n_cardinal(x):
        return sum((-1) ** l * sp.binomial(4, l) * sp.Max(x - l, 0) ** 3 for l in range(5)) / 6

    b = S.blending(S.bspline_matrix(3))
    for j in range(4):
        for k in range(11):
            x = sp.Rational(k, 10)
            assert b[j].subs(t, x) == n_cardinal(x + 3 - j)


def test_cox_de_boor_piecewise_and_piece():
    knots = [0, 0, 0, 1, 2, 2, 3, 3, 3]
    n_ctrl = len(knots) - 3
    for x in [sp.Rational(k, 7) for k in range(0, 21)]:
        total = sum(S.cox_de_boor(knots, i, 2, t).subs(t, x) for i in range(n_ctrl))
        assert total == 1
    # the piece on span [1, 2) agrees with the Piecewise there, and is a single polynomial
    piece = S.cox_de_boor_piece(knots, 2, 2, 3, t)
    full = S.cox_de_boor(knots, 2, 2, t)
    assert sp.Poly(piece, t).degree() <= 2
    for k in range(10):
        x = 1 + sp.Rational(k, 10)
        assert piece.subs(t, x) == full.subs(t, x)
    # degree 0 on a repeated knot: empty span gives 0 (0/0 := 0 throughout)
    assert S.cox_de_boor([0, 1, 1, 2], 1, 0, t).subs(t, 1) == 0


def test_cox_de_boor_bad_input():
    with pytest.raises(ValueError, match="knots must be nondecreasing"):
        S.cox_de_boor([0, 2, 1, 3], 0, 1, t)
    with pytest.raises(ValueError, match="i must be"):
        S.cox_de_boor([0, 1, 2], 1, 1, t)
    with pytest.raises(ValueError, match="span must be"):
        S.cox_de_boor_piece([0, 1, 2, 3], 0, 1, 5, t)
    with pytest.raises(TypeError, match="knots"):
        S.cox_de_boor("0123", 0, 1, t)


# -- cardinal / Catmull–Rom ------------------------------------------------------------------

def test_cardinal_tangent_rule():
    tau = sp.Symbol("tau")
    g = symbolic_geometry(4)  # P_{i-1}, P_i, P_{i+1}, P_{i+2}
    q = curve(S.cardinal_matrix(tau), g)
    dq = sp.diff(q, t)
    assert sp.expand(q.subs(t, 0) - g[1]) == 0 and sp.expand(q.subs(t, 1) - g[2]) == 0
    assert sp.expand(dq.subs(t, 0) - tau * (g[2] - g[0])) == 0
    assert sp.expand(dq.subs(t, 1) - tau * (g[3] - g[1])) == 0


def test_catmull_rom_equals_independent_bezier_construction():
    # Catmull–Rom segment as a Bézier with controls P_i, P_i + (P_{i+1}-P_{i-1})/6,
    # P_{i+1} - (P_{i+2}-P_i)/6, P_{i+1} ([COS426]), written out here as a matrix
    sixth = sp.Rational(1, 6)
    to_bezier = sp.Matrix([[0, 1, 0, 0], [-sixth, 1, sixth, 0],
                           [0, sixth, 1, -sixth], [0, 0, 1, 0]])
    assert S.cardinal_matrix(sp.Rational(1, 2)) == S.bezier_matrix(3) * to_bezier
    assert S.catmull_rom_to_bezier() == to_bezier
    # a float tension is taken exactly
    assert S.cardinal_matrix(0.5) == S.cardinal_matrix(sp.Rational(1, 2))


def test_cardinal_bad_tension():
    with pytest.raises(TypeError, match="tension"):
        S.cardinal_matrix("0.5")
    with pytest.raises(ValueError, match="tension"):
        S.cardinal_matrix(float("nan"))
    with pytest.raises(TypeError, match="tension"):
        S.cardinal_matrix(True)


# -- conversion ------------------------------------------------------------------------------

def test_conversion_hermite_bezier_by_hand():
    # Bézier controls of a Hermite segment: P0, P0 + R0/3, P1 - R1/3, P1 (from B'(0) = 3(P1-P0))
    p0, p1, r0, r1 = sp.symbols("p0 p1 r0 r1")
    got = S.hermite_to_bezier() * sp.Matrix([p0, p1, r0, r1])
    assert sp.expand(got - sp.Matrix([p0, p0 + r0 / 3, p1 - r1 / 3, p1])) == sp.zeros(4, 1)


@pytest.mark.parametrize("source,target", list(itertools.permutations(S.BASES, 2)))
def test_conversion_same_curve_and_round_trip(source, target):
    tau = sp.Rational(2, 7)
    c = S.conversion(source, target, tau)
    g = symbolic_geometry(4)
    q_src = curve(S.basis_matrix(source, tau), g)
    q_tgt = curve(S.basis_matrix(target, tau), c * g)
    assert sp.expand(q_src - q_tgt) == 0
    assert S.conversion(target, source, tau) * c == sp.eye(4)


def test_conversion_symbolic_tension_and_other_degrees():
    tau = sp.Symbol("tau", positive=True)
    c = S.conversion("cardinal", "bezier", tau)
    assert c[1, 0] == -tau / 3
    for d in (2, 4, 5):
        c = S.bspline_to_bezier(d)
        assert S.bezier_matrix(d) * c == S.bspline_matrix(d)
        assert S.bezier_to_bspline(d) * c == sp.eye(d + 1)


def test_conversion_bad_input():
    with pytest.raises(ValueError, match="basis must be one of"):
        S.conversion("nurbs", "bezier")
    with pytest.raises(ValueError, match="singular"):
        S.conversion("bezier", "cardinal", 0)
    with pytest.raises(ValueError, match="cubic only"):
        S.conversion("hermite", "bezier", degree=4)
    with pytest.raises(TypeError, match="degree"):
        S.bezier_matrix(2.0)
    with pytest.raises(ValueError, match="degree"):
        S.bspline_matrix(0)


def test_blending_bad_input():
    with pytest.raises(ValueError, match="square"):
        S.blending(sp.Matrix([[1, 2, 3]]))
    with pytest.raises(TypeError, match="t must be"):
        S.blending(S.line_matrix(), t=3)


# -- junction --------------------------------------------------------------------------------

def _curvature_2d(x):
    """Signed curvature of a plane curve, independent of the library: (x'y'' - y'x'')/|x'|^3."""
    d1, d2 = [sp.diff(c, t) for c in x], [sp.diff(c, t, 2) for c in x]
    return (d1[0] * d2[1] - d1[1] * d2[0]) / (d1[0] ** 2 + d1[1] ** 2) ** sp.Rational(3, 2)


def test_junction_worked_example_of_the_mesh_slides():
    n = (t**2 + 2 * t - 2, t**2)
    r = (t**2 + 2 * t + 1, t + 1)
    j = S.junction(n, r, t, at=(1, 0))
    assert j.meets and j.C == 0
    assert j.derivatives_p[1] == sp.Matrix([4, 2]) and j.derivatives_q[1] == sp.Matrix([2, 1])
    assert j.ratio == 2
    kn = _curvature_2d(n).subs(t, 1)
    kr = _curvature_2d(r).subs(t, 0)
    # sqrt(5)/50 vs -2 sqrt(5)/25: different size, and they even bend opposite ways
    assert sp.simplify(kn - kr) != 0
    assert sp.simplify(abs(kn) - j.curvature_p) == 0
    assert sp.simplify(abs(kr) - j.curvature_q) == 0
    assert j.G == 1
    assert "not C1" in j.explanation and "not G2" in j.explanation


def test_junction_proportional_second_derivatives_but_not_g2():
    # same velocity (1, 1) at the joint, second derivatives (0, 1) and (0, 2): proportional
    # with a positive factor (a proportionality test would say G2), but the curvature doubles
    p = (t, t**2 / 2)
    q = (1 + t, sp.Rational(1, 2) + t + t**2)
    j = S.junction(p, q, t)
    assert j.C == 1 and j.ratio == 1
    assert S.junction(p, q, t).derivatives_q[2] == 2 * j.derivatives_p[2]
    assert sp.simplify(_curvature_2d(p).subs(t, 1) - _curvature_2d(q).subs(t, 0)) != 0
    assert j.G == 1 and j.beta2 is None
    assert "test would call G2" in j.explanation


def test_junction_g2_without_proportional_second_derivatives():
    # q is p reparametrized by s -> 1 + 2s + s^2: the same geometric curve, so G2 (even G-inf),
    # but q''(0) = 4 p''(1) + 2 p'(1) = (2, 6) is not parallel to p''(1) = (0, 1)
    p = (t, t**2 / 2)
    u = 1 + 2 * t + t**2
    q = (u, u**2 / 2)
    j = S.junction(p, q, t)
    assert j.ratio == sp.Rational(1, 2)
    p2, q2 = j.derivatives_p[2], j.derivatives_q[2]
    assert sp.simplify(p2[0] * q2[1] - p2[1] * q2[0]) != 0   # not proportional
    assert sp.simplify(_curvature_2d(p).subs(t, 1) - _curvature_2d(q).subs(t, 0)) == 0
    assert j.G == 2 and j.C == 0
    # q'' = beta1^2 p'' + beta2 p' with beta1 = 2 (chain rule: u' = 2, u'' = 2)
    assert j.beta2 == 2
    assert "not proportional" in j.explanation


def test_junction_c_capped_and_no_meet_and_reversed_tangent():
    p = sp.Matrix([t, t**3])
    j = S.junction(p, p.subs(t, t + 1), t, max_order=3)
    assert j.C == 3 and j.capped and j.G == 3
    j = S.junction((t, t), (t, t + 1), t)
    assert not j.meets and j.C == -1 and j.G == -1
    j = S.junction((t, 0), (1 - t, 0), t)   # meets at (1, 0), comes back: p' = -q'
    assert j.meets and j.ratio == -1 and j.G == 0


def test_junction_zero_velocity_is_c1_but_not_reported_g1():
    # p(t) = (t^3, t^2) has p'(0) = 0: C^1 with its own copy, but no unit tangent there
    p = (t**3, t**2)
    j = S.junction(p, p, t, at=(0, 0))
    assert j.C == 4 and j.G == 0 and j.ratio is None and j.curvature_p is None
    assert "no unit tangent" in j.explanation


def test_junction_3d_and_space_curvature():
    p = (sp.cos(t), sp.sin(t), t)            # helix: κ = 1/2 everywhere
    j = S.junction(p, p, t, at=(0, 2 * sp.pi))
    assert not j.meets
    q = (sp.cos(t), sp.sin(t), t + 2 * sp.pi)
    j = S.junction(p, q, t, at=(2 * sp.pi, 0))
    assert j.meets and j.C == 4 and sp.simplify(j.curvature_p - sp.Rational(1, 2)) == 0


def test_junction_bad_input():
    with pytest.raises(ValueError, match="same dimension"):
        S.junction((t, t), (t, t, t), t)
    with pytest.raises(TypeError, match="t must be"):
        S.junction((t, t), (t, t), "t")
    with pytest.raises(TypeError, match="p must"):
        S.junction("t", (t, t), t)
    with pytest.raises(ValueError, match="at must"):
        S.junction((t, t), (t, t), t, at=(1,))
    with pytest.raises(ValueError, match="max_order"):
        S.junction((t, t), (t, t), t, max_order=1)
    with pytest.raises(ValueError, match="row or column"):
        S.junction(sp.Matrix([[t, t], [t, t]]), (t, t), t)
    a = sp.Symbol("a")
    with pytest.raises(ValueError, match="cannot decide"):
        S.junction((t, 0), (a * t + 1, 0), t)
