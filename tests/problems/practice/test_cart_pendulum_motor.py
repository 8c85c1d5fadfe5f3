"""cart_pendulum_motor judged: the six equations, and the solved dict; an equation × cos θ
refused with the state; the named mistakes; malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from tests.problems.practice.derivations_fourbar import cart_motor_equations

KEY = "cart_pendulum_motor"
S = symbols(KEY)
EQS = cart_motor_equations()


def test_right_as_equations_and_solved():
    assert grade(KEY, EQS).verdict == "correct"
    solved = sp.solve(EQS, S[7:], dict=True)[0]
    answer = {str(k): v for k, v in solved.items()}
    assert grade(KEY, answer).verdict == "correct"


def test_an_equation_multiplied_by_cos_theta_is_refused():
    theta = S[1]
    result = grade(KEY, [*EQS[:-1], sp.cos(theta) * EQS[-1]])
    assert result.verdict == "wrong" and "θ = π/2" in result.feedback


def test_the_mistakes_are_named():
    Fax, Fay = S[7], S[8]
    flipped = [e.xreplace({Fax: -Fax, Fay: -Fay}) for e in EQS]
    assert grade(KEY, flipped).mistakes == (f"{KEY}.joint_sign",)
    assert grade(KEY, cart_motor_equations(reaction=False)).mistakes == \
        (f"{KEY}.motor_reaction",)


def test_malformed():
    assert "contains none of the unknowns" in grade(KEY, [S[1]]).feedback
