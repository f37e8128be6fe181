"""splinelab.circle_approx: cubic Bézier arcs of a circle, checked against closed forms,
published constants and an independent minimizer."""

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from splinelab import circle_approx as ca


def _arc(theta, k, t):
    """The arc by the Bernstein sum written out here (not the library's Bezier)."""
    p = ca.arc_control_points(theta, k)
    t = np.asarray(t, float)[:, None]
    return ((1 - t) ** 3 * p[0] + 3 * t * (1 - t) ** 2 * p[1] + 3 * t**2 * (1 - t) * p[2]
            + t**3 * p[3])


def test_quarter_circle_constants():
    # 4/3·(√2 - 1) for the midpoint rule; the minimax value 0.5519150244935106 (the
    # well-known optimum for a quarter circle, error ±1.96e-4)
    assert ca.midpoint_k(np.pi / 2) == pytest.approx(4 * (np.sqrt(2) - 1) / 3, rel=1e-15)
    k = ca.minimax_k(np.pi / 2)
    assert k == pytest.approx(0.5519150244935106, abs=1e-9)
    e = ca.arc_radial_error(np.pi / 2, k, np.linspace(0, 1, 4001))
    assert e.max() == pytest.approx(1.96e-4, rel=0.01)
    assert e.max() == pytest.approx(-e.min(), rel=1e-6)        # equioscillation


@pytest.mark.parametrize("n", [2, 3, 4, 6, 8, 12])
def test_midpoint_rule_and_minimax_against_an_independent_minimizer(n):
    th = 2 * np.pi / n
    q = _arc(th, ca.midpoint_k(th), [0.0, 0.5, 1.0])
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-14)
    t = np.linspace(0, 1, 4001)
    ref = minimize_scalar(lambda k: np.abs(np.linalg.norm(_arc(th, k, t), axis=1) - 1).max(),
                          bounds=(0.9 * ca.midpoint_k(th), ca.midpoint_k(th)),
                          method="bounded", options={"xatol": 1e-12}).x
    assert ca.minimax_k(th) == pytest.approx(ref, abs=1e-7)


def test_circle_error_is_the_arc_error_around_the_whole_circle():
    ang, err = ca.circle_error(4, ca.midpoint_k(np.pi / 2), samples_per_arc=101)
    assert ang.shape == err.shape == (404,)
    one = np.linalg.norm(_arc(np.pi / 2, ca.midpoint_k(np.pi / 2), np.linspace(0, 1, 101)),
                         axis=1) - 1
    np.testing.assert_allclose(err, np.tile(one, 4), atol=1e-14)
    assert err.min() >= -1e-15                                 # midpoint rule: never inside
    covered = np.mod(ang, 2 * np.pi)
    assert covered.min() < 0.02 and covered.max() > 2 * np.pi - 0.02


@pytest.mark.parametrize("call, match", [
    (lambda: ca.midpoint_k(0.0), "theta"),
    (lambda: ca.minimax_k(np.nan), "theta"),
    (lambda: ca.minimax_k(1.0, tol=0), "tol"),
    (lambda: ca.circle_error(0, 0.5), "n_arcs"),
    (lambda: ca.circle_error(2.5, 0.5), "n_arcs"),
    (lambda: ca.circle_error(4, 0.5, samples_per_arc=1), "samples_per_arc"),
    (lambda: ca.arc_control_points(1.0, np.inf), "k"),
    (lambda: ca.arc_control_points(1.0, 0.5, radius=-1), "radius"),
])
def test_bad_input_names_the_argument(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_the_widget_module_uses_the_library():
    from splinelab.widgets import bezier

    assert bezier.minimax_k is ca.minimax_k and bezier.circle_error is ca.circle_error
