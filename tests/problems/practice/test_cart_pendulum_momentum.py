"""cart_pendulum_momentum judged: right (the momenta summed, rewritten); its rate is the cart's
equation of motion, × cos θ wrong, the named
mistakes, malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols, t
from tests.problems.practice.derivations import cart_lagrange
from tests.problems.practice.derivations_exercise1 import cart_momentum

KEY = "cart_pendulum_momentum"
x, theta, M, m, l = symbols(KEY)
P = cart_momentum()


def test_right_in_any_form():
    assert grade(KEY, {"p": P}).points == 6
    other = M * x.diff(t) + m * (x.diff(t) + l * sp.sin(theta + sp.pi / 2) * theta.diff(t))
    assert grade(KEY, {"p": other}).verdict == "correct"


def test_its_rate_is_the_cart_equation():
    """d/dt p is the left side of cart_pendulum_lagrange's cart equation (= F = 0)."""
    _x, th, *_ = symbols("cart_pendulum_lagrange")
    lhs = cart_lagrange()[0].lhs.subs({th: theta, _x: x})
    assert sp.simplify(P.diff(t) - lhs) == 0


def test_a_value_multiplied_by_cos_theta_is_wrong():
    assert grade(KEY, {"p": sp.cos(theta) * P}).verdict == "wrong"


def test_the_mistakes_are_named():
    assert grade(KEY, {"p": cart_momentum(cart_in_bob=False)}).mistakes == \
        (f"{KEY}.bob_without_cart",)
    wrong = (M + m) * x.diff(t) + m * l * sp.sin(theta) * theta.diff(t)
    assert grade(KEY, {"p": wrong}).mistakes == (f"{KEY}.sin_for_cos",)


def test_malformed():
    assert "does not have" in grade(KEY, {"p": sp.Symbol("v")}).feedback
