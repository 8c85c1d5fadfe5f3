"""Each transcribed mistake of the worked solution is really wrong — it differs from an
independent reference at generic states — and agrees where the worked solution would agree."""

import numpy as np
import sympy as sp

from lib import planar
from lib.exercise1 import approach1
from lib.exercise1 import mistakes as wrong
from lib.symbols import ex1, t
from tests.exercise1.reference import cartesian_rhs, generalized_rhs

RNG = np.random.default_rng(7)
VALUES = {ex1.m1: 1.3, ex1.m2: 0.6, ex1.h: 0.9, ex1.g: 9.81,
          ex1.f1x: 0.4, ex1.f1y: -1.2, ex1.f2x: 2.0, ex1.f2y: 0.5}


def _true_state(theta=0.7, theta_dot=1.9):
    """A state and its true accelerations (from sympy.physics.mechanics)."""
    q = (0.3, -0.2, theta)
    u = (0.5, 1.1, theta_dot)
    p = [VALUES[s] for s in (ex1.m1, ex1.m2, ex1.h, ex1.g, ex1.f1x, ex1.f1y, ex1.f2x, ex1.f2y)]
    a = generalized_rhs()(*p, *q, *u)
    subs = {}
    for coord, value, rate, accel in zip((ex1.x1, ex1.y1, ex1.theta), q, u, a, strict=True):
        subs[coord.diff(t, 2)] = accel
        subs[coord.diff(t)] = rate
        subs[coord] = value
    return subs


def _value(expr, subs):
    return float(sp.sympify(expr).subs(subs).subs(VALUES))


def test_swapped_y_equation_fails_on_the_true_motion_and_the_right_one_holds():
    subs = _true_state()
    right = approach1.equations_of_motion()[1]
    assert abs(_value(right.lhs - right.rhs, subs)) < 1e-10
    seed = wrong.approach1_y_equation()
    assert abs(_value(seed.lhs - seed.rhs, subs)) > 0.1


def test_partial_theta_lacks_the_factor_theta_dot():
    right = approach1.lagrange_terms()[ex1.theta][2]
    at_two = _true_state(theta_dot=2.0)
    assert abs(_value(right - wrong.approach1_partial_theta(), at_two)) > 0.1
    at_one = _true_state(theta_dot=1.0)  # the missing factor is invisible when θ̇ = 1
    assert abs(_value(right - wrong.approach1_partial_theta(), at_one)) < 1e-12


def test_garbled_momentum_rate_differs_from_the_derivative():
    right = approach1.lagrange_terms()[ex1.theta][1]
    assert abs(_value(right - wrong.approach1_momentum_rate_theta(), _true_state())) > 0.1


def test_theta_equation_is_right_but_does_not_follow_from_its_own_lines():
    final = wrong.approach1_theta_equation()
    right = approach1.equations_of_motion()[2]
    assert sp.simplify(ex1.h * (final.lhs - final.rhs) - (right.lhs - right.rhs)) == 0
    residual = wrong.approach1_theta_residual()
    s, c = sp.sin(ex1.theta), sp.cos(ex1.theta)
    xd, yd, wd = (q.diff(t) for q in (ex1.x1, ex1.y1, ex1.theta))
    xdd, ydd = (q.diff(t, 2) for q in (ex1.x1, ex1.y1))
    expected = ex1.m2 * ex1.h * (c * xdd - (s + c) * ydd + c * (1 - wd) * xd + s * yd)
    assert sp.expand(residual - expected) == 0
    assert abs(_value(residual, _true_state())) > 0.1


def _true_lambda(theta, theta_dot, f1, f2):
    """λ from the constrained Cartesian LagrangesMethod (its rhs μ is the book's λ)."""
    h = VALUES[ex1.h]
    q = (0.0, 0.0, h * np.cos(theta), h * np.sin(theta))
    u = (0.0, 0.0, -h * np.sin(theta) * theta_dot, h * np.cos(theta) * theta_dot)
    p = [VALUES[ex1.m1], VALUES[ex1.m2], h, VALUES[ex1.g], *f1, *f2]
    return cartesian_rhs()(*p, *q, *u)[-1]


def _seed_lambda(theta, theta_dot, f1, f2):
    subs = {ex1.theta.diff(t): theta_dot, ex1.theta: theta,
            ex1.f1x: f1[0], ex1.f1y: f1[1], ex1.f2x: f2[0], ex1.f2y: f2[1]}
    return float(wrong.approach2_lambda().subs(subs).subs(VALUES))


def test_seed_lambda_has_the_wrong_sign_on_forces_along_the_rod():
    theta, w = 0.7, 1.3
    u = np.array([np.cos(theta), np.sin(theta)])
    # pulled apart along the rod: the true rod is in tension (λ < 0), the seed's pushes
    f1, f2 = -3.0 * u, 3.0 * u
    assert _true_lambda(theta, 0.0, f1, f2) < 0 < _seed_lambda(theta, 0.0, f1, f2)
    assert abs(_true_lambda(theta, w, f1, f2) - _seed_lambda(theta, w, f1, f2)) > 1.0
    # forces across the rod: the worked solution's λ is right (its θ̇² term is)
    n = np.array([-u[1], u[0]])
    f1, f2 = 2.0 * n, -0.5 * n
    assert abs(_true_lambda(theta, w, f1, f2) - _seed_lambda(theta, w, f1, f2)) < 1e-10


def test_particle2_equation_with_flipped_rod_force_breaks_the_true_motion():
    theta, w = 0.7, 1.3
    f1, f2 = (0.4, -1.2), (2.0, 0.5)
    h = VALUES[ex1.h]
    lam = _true_lambda(theta, w, f1, f2)
    q = (0.0, 0.0, h * np.cos(theta), h * np.sin(theta))
    uvel = (0.0, 0.0, -h * np.sin(theta) * w, h * np.cos(theta) * w)
    p = [VALUES[ex1.m1], VALUES[ex1.m2], h, VALUES[ex1.g], *f1, *f2]
    accel = cartesian_rhs()(*p, *q, *uvel)[:4]
    eq = wrong.approach2_particle2_equation()
    subs = {ex1.x2.diff(t, 2): accel[2], ex1.y2.diff(t, 2): accel[3], ex1.lam: lam,
            ex1.x1: q[0], ex1.y1: q[1], ex1.x2: q[2], ex1.y2: q[3],
            ex1.f2x: f2[0], ex1.f2y: f2[1]}
    residual = (eq.lhs - eq.rhs).subs(subs).subs(VALUES)
    assert float(sp.Matrix(residual).norm()) > 0.1


def test_seed_newton_euler_rate_uses_ad_instead_of_its_transpose():
    m, c, I_c = 1.7, RNG.normal(size=2), 0.3
    M = sp.Matrix(planar.spatial_inertia(m, c, I_c))
    V = sp.Matrix(RNG.normal(size=3))
    seed = np.array(wrong.newton_euler_momentum_rate(M, V), dtype=float).ravel()
    right = planar.momentum_rate(np.array(M, float), np.array(V, float).ravel(), np.zeros(3))
    assert np.linalg.norm(seed - right) > 0.1
