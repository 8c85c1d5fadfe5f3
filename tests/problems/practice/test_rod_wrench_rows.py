"""rod_wrench_rows judged: right, rewritten, × cos θ wrong, the named mistakes, malformed; the
weights are the Jacobian (∂c/∂θ, 1) and make the rows' combination Euler–Lagrange."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from tests.problems.practice.derivations_exercise1 import rod_weights

KEY = "rod_wrench_rows"
theta, m, l, g = symbols(KEY)
W = rod_weights()


def test_right_in_any_form():
    assert grade(KEY, W).points == 8
    other = W | {"w_y": l * sp.sin(theta / 2) * sp.cos(theta / 2)}
    assert grade(KEY, other).verdict == "correct"


def test_a_weight_multiplied_by_cos_theta_is_wrong():
    assert grade(KEY, W | {"w_y": sp.cos(theta) * W["w_y"]}).verdict == "wrong"


def test_the_mistakes_are_named():
    end = W | {"w_x": 2 * W["w_x"], "w_y": 2 * W["w_y"]}
    assert grade(KEY, end).mistakes == (f"{KEY}.end_jacobian",)
    assert grade(KEY, W | {"w_x": -W["w_x"], "w_y": -W["w_y"]}).mistakes == (f"{KEY}.lever_sign",)


def test_malformed():
    assert "does not have" in grade(KEY, W | {"w_m": sp.Symbol("c")}).feedback


def test_the_weights_are_the_centres_jacobian():
    c = l / 2 * sp.Matrix([sp.sin(theta), -sp.cos(theta)])
    assert sp.simplify(sp.Matrix([W["w_x"], W["w_y"]]) - c.diff(theta)) == sp.zeros(2, 1)
