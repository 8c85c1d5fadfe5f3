"""slider_crank_torque judged: the equation and τ solved, × sin θ refused with the state, the
named mistake, malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from tests.problems.practice.derivations import slider_torque_equation, slider_x

KEY = "slider_crank_torque"
theta, a, b, m1, m2, m3, g, sigma, P, tau = symbols(KEY)
EQ = slider_torque_equation()
TAU = EQ.lhs + P * slider_x((theta, a, b, sigma)).diff(theta)


def test_right_in_any_form():
    assert grade(KEY, EQ).verdict == "correct"
    assert grade(KEY, {"τ": TAU}).verdict == "correct"


def test_multiplied_by_sin_theta_is_refused():
    result = grade(KEY, sp.sin(theta) * (EQ.lhs - EQ.rhs))
    assert result.verdict == "wrong" and "θ = 0" in result.feedback


def test_the_mistake_is_named():
    assert grade(KEY, slider_torque_equation(+1)).mistakes == (f"{KEY}.piston_force_sign",)


def test_malformed():
    assert "not linear" in grade(KEY, EQ.lhs - tau**2).feedback
