"""slider_crank_velocity judged: right, differentiated by the student, × cos θ wrong, the
named mistakes, malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from tests.problems.practice.derivations_fourbar import piston

KEY = "slider_crank_velocity"
theta, a, b, sigma = symbols(KEY)
XP = piston(theta, a, b, sigma).diff(theta)
ROOT = sp.sqrt(b**2 - a**2 * sp.sin(theta)**2)


def test_right_in_any_form():
    assert grade(KEY, {"x_prime": XP}).verdict == "correct"
    other = -a * sp.sin(theta) * (ROOT + sigma * a * sp.cos(theta)) / ROOT
    assert grade(KEY, other).verdict == "correct"


def test_a_value_multiplied_by_cos_theta_is_wrong():
    assert grade(KEY, {"x_prime": sp.cos(theta) * XP}).verdict == "wrong"


def test_the_mistakes_are_named():
    rod = -sigma * a**2 * sp.sin(theta) * sp.cos(theta) / ROOT
    assert grade(KEY, rod).mistakes == (f"{KEY}.crank_term_dropped",)
    assert grade(KEY, -a * sp.sin(theta) - rod).mistakes == (f"{KEY}.root_sign",)


def test_malformed():
    assert "does not have" in grade(KEY, {"x_prime": sp.Symbol("c")}).feedback
