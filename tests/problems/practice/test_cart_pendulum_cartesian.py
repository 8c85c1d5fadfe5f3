"""cart_pendulum_cartesian judged: either multiplier convention, with or without the
constraint, × y_p (vanishes at φ = ±π/2), the named mistake, malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from tests.problems.practice.derivations import cart_cartesian

KEY = "cart_pendulum_cartesian"


def test_right_in_any_convention_and_with_the_constraint():
    assert "problem's convention" in grade(KEY, cart_cartesian()).feedback
    result = grade(KEY, cart_cartesian(scale=-3, constraint=True))
    assert result.verdict == "correct" and "-0.3333 times" in result.feedback


def test_multiplied_by_y_p_is_refused_and_the_state_named():
    eqs = cart_cartesian()
    y_p = symbols(KEY)[2]
    result = grade(KEY, [eqs[0], y_p * (eqs[1].lhs - eqs[1].rhs), eqs[2]])
    assert result.verdict == "wrong" and "φ = π/2" in result.feedback


def test_the_fixed_pivot_is_named():
    assert grade(KEY, cart_cartesian(fixed_pivot=True)).mistakes == (f"{KEY}.fixed_pivot",)


def test_malformed():
    x = symbols(KEY)[0]
    assert "no acceleration" in grade(KEY, [x]).feedback
    assert "does not have" in grade(KEY, [sp.Symbol("theta")]).feedback
