"""slider_crank_closure judged: right, rewritten (sin² = 1 − cos²), an Eq in x refused (x is
no symbol of the problem), the named mistakes, malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from tests.problems.practice.derivations import slider_x

KEY = "slider_crank_closure"
theta, a, b, sigma = symbols(KEY)
X = slider_x((theta, a, b, sigma))


def test_right_in_any_form():
    assert grade(KEY, {"x": X}).verdict == "correct"
    other = a * sp.cos(theta) + sigma * sp.sqrt(b**2 - a**2 + a**2 * sp.cos(theta)**2)
    assert grade(KEY, other).verdict == "correct"


def test_a_value_multiplied_by_cos_theta_is_wrong():
    assert grade(KEY, {"x": sp.cos(theta) * X}).verdict == "wrong"


def test_the_mistakes_are_named():
    swapped = a * sp.cos(theta) - sigma * sp.sqrt(b**2 - a**2 * sp.sin(theta)**2)
    assert grade(KEY, {"x": swapped}).mistakes == (f"{KEY}.branches_swapped",)
    cos_root = a * sp.cos(theta) + sigma * sp.sqrt(b**2 - a**2 * sp.cos(theta)**2)
    assert grade(KEY, {"x": cos_root}).mistakes == (f"{KEY}.cos_under_root",)


def test_malformed():
    assert "does not have" in grade(KEY, {"x": sp.Symbol("c")}).feedback
    assert grade(KEY, [X, X]).verdict == "wrong"
