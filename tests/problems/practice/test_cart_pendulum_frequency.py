"""cart_pendulum_frequency judged: right, rewritten, × (M + m)/M wrong, the named mistakes,
malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from tests.problems.practice.derivations_exercise1 import cart_frequency

KEY = "cart_pendulum_frequency"
M, m, l, g = symbols(KEY)
OMEGA = cart_frequency()


def test_right_in_any_form():
    assert grade(KEY, {"omega": OMEGA}).points == 6
    assert grade(KEY, sp.sqrt(g / l + m * g / (M * l))).verdict == "correct"


def test_a_factor_that_vanishes_nowhere_still_is_wrong():
    assert grade(KEY, {"omega": OMEGA * (M + m) / M}).verdict == "wrong"


def test_the_mistakes_are_named():
    assert grade(KEY, {"omega": cart_frequency(cart_moves=False)}).mistakes == \
        (f"{KEY}.cart_fixed",)
    assert grade(KEY, {"omega": sp.sqrt((M + m) * g / (m * l))}).mistakes == \
        (f"{KEY}.masses_swapped",)


def test_malformed():
    assert "does not have" in grade(KEY, {"omega": sp.Symbol("k")}).feedback
