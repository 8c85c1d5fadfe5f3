"""slider_crank_acceleration judged: the equation and θ̈ solved, × sin θ refused with the
state, the named mistakes, malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols, t
from tests.problems.practice.derivations_fourbar import slider_acceleration

KEY = "slider_crank_acceleration"
theta = symbols(KEY)[0]
EQ = slider_acceleration()


def test_right_in_any_form():
    assert grade(KEY, EQ).verdict == "correct"
    acc, residual = theta.diff(t, 2), EQ.lhs - EQ.rhs  # linear in θ̈: solved by hand
    solved = -residual.subs(acc, 0) / residual.diff(acc)
    assert grade(KEY, sp.Eq(acc, solved)).verdict == "correct"


def test_multiplied_by_sin_theta_is_refused():
    result = grade(KEY, sp.sin(theta) * (EQ.lhs - EQ.rhs))
    assert result.verdict == "wrong" and "θ = 0" in result.feedback


def test_the_mistakes_are_named():
    assert grade(KEY, slider_acceleration(spin=False)).mistakes == (f"{KEY}.rod_spin",)
    assert grade(KEY, slider_acceleration(piston_sign=1)).mistakes == \
        (f"{KEY}.piston_force_sign",)


def test_malformed():
    assert "no acceleration" in grade(KEY, [theta]).feedback
