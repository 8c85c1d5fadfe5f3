"""slider_crank_constant_speed judged: τ from the student's Euler–Lagrange equation at θ̈ = 0,
as a dict and as an equation; × cos θ refused with the state; the named mistakes."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols, t
from tests.problems.practice.derivations_fourbar import piston

KEY = "slider_crank_constant_speed"
theta, a, b, m3, omega, sigma, P, tau = symbols(KEY)
X = piston(theta, a, b, sigma)


def torque(inertia=1):
    w = theta.diff(t)
    T = inertia * m3 * X.diff(t)**2 / 2
    lhs = T.diff(w).diff(t) - T.diff(theta) + P * X.diff(theta)
    return lhs.subs(theta.diff(t, 2), 0).subs(w, omega)


def test_right_in_any_form():
    assert grade(KEY, {"tau": torque()}).verdict == "correct"
    assert grade(KEY, sp.Eq(tau, torque())).verdict == "correct"


def test_multiplied_by_cos_theta_is_refused():
    result = grade(KEY, sp.cos(theta) * (tau - torque()))
    assert result.verdict == "wrong" and "θ = π/2" in result.feedback


def test_the_mistakes_are_named():
    inertial = torque() - P * X.diff(theta)
    assert grade(KEY, torque() + inertial).mistakes == (f"{KEY}.inertial_factor",)
    assert grade(KEY, torque(inertia=0)).mistakes == (f"{KEY}.inertia_forgotten",)


def test_malformed():
    assert "does not have" in grade(KEY, {"tau": sp.Symbol("c")}).feedback
