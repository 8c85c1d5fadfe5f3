"""scotch_yoke_motion judged: the equation and θ̈ solved, × sin θ refused with the state, the
named mistakes, malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols, t
from tests.problems.practice.derivations_fourbar import yoke_equation

KEY = "scotch_yoke_motion"
theta = symbols(KEY)[0]
EQ = yoke_equation()


def test_right_in_any_form():
    assert grade(KEY, EQ).verdict == "correct"
    acc = theta.diff(t, 2)
    assert grade(KEY, sp.Eq(acc, sp.solve(EQ, acc)[0])).verdict == "correct"


def test_multiplied_by_sin_theta_is_refused():
    result = grade(KEY, sp.sin(theta) * (EQ.lhs - EQ.rhs))
    assert result.verdict == "wrong" and "θ = 0" in result.feedback


def test_the_mistakes_are_named():
    assert grade(KEY, yoke_equation(velocity=sp.cos)).mistakes == (f"{KEY}.yoke_velocity",)
    assert grade(KEY, yoke_equation(flywheel=0)).mistakes == (f"{KEY}.flywheel_forgotten",)


def test_malformed():
    assert "Python string" in grade(KEY, "J a = tau").feedback
