"""scotch_yoke_torque judged: τ from the student's equation of motion at θ̈ = 0, θ̇ = ω, as a
dict and as an equation; × sin θ refused with the state; the named mistakes; malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols, t
from tests.problems.practice.derivations_fourbar import yoke_equation

KEY = "scotch_yoke_torque"
theta, a, J, m1, m3, g, omega, P, tau = symbols(KEY)


def torque():
    eq = yoke_equation()
    th, *_, tau_m = symbols("scotch_yoke_motion")
    at_speed = (eq.lhs - eq.rhs).subs(th.diff(t, 2), 0).subs(th.diff(t), omega)
    return sp.solve(at_speed, tau_m)[0]


def test_right_in_any_form():
    assert grade(KEY, {"tau": torque()}).verdict == "correct"
    assert grade(KEY, sp.Eq(tau, torque())).verdict == "correct"


def test_multiplied_by_sin_theta_is_refused():
    result = grade(KEY, sp.Eq(sp.sin(theta) * tau, sp.sin(theta) * torque()))
    assert result.verdict == "wrong" and "θ = 0" in result.feedback


def test_the_mistakes_are_named():
    inertial = m3 * a**2 * omega**2 * sp.sin(theta) * sp.cos(theta)
    assert grade(KEY, torque() + inertial).mistakes == (f"{KEY}.inertial_factor",)
    flipped = torque() + 2 * P * a * sp.sin(theta)
    assert grade(KEY, flipped).mistakes == (f"{KEY}.piston_force_sign",)


def test_malformed():
    assert "not linear" in grade(KEY, sp.Eq(tau**2, torque())).feedback
