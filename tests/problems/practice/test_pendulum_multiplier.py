"""pendulum_multiplier judged: right, rewritten (cos θ from the height), × cos θ wrong, the
named mistakes, malformed; the reference against the tension of a hanging pendulum."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols, t
from tests.problems.practice.derivations_exercise1 import pendulum_lam

KEY = "pendulum_multiplier"
theta, m, l, g = symbols(KEY)
LAM = pendulum_lam()


def test_right_in_any_form():
    assert grade(KEY, {"lam": LAM}).points == 8
    other = -m * theta.diff(t)**2 / 2 - m * g * (1 - 2 * sp.sin(theta / 2)**2) / (2 * l)
    assert grade(KEY, {"lam": other}).verdict == "correct"


def test_a_value_multiplied_by_cos_theta_is_wrong():
    assert grade(KEY, {"lam": sp.cos(theta) * LAM}).verdict == "wrong"


def test_the_mistakes_are_named():
    assert grade(KEY, {"lam": -LAM}).mistakes == (f"{KEY}.tension_sign",)
    assert grade(KEY, {"lam": pendulum_lam(centripetal=False)}).mistakes == (f"{KEY}.static",)


def test_malformed():
    assert "does not have" in grade(KEY, {"lam": sp.Symbol("c")}).feedback


def test_hanging_at_rest_the_rod_pulls_with_the_weight():
    """The rod's pull −2λ l on the bob is m g at θ = 0, θ̇ = 0."""
    assert sp.simplify(-2 * l * LAM.subs(theta.diff(t), 0).subs(theta, 0) - m * g) == 0
