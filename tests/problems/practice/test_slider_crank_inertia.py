"""slider_crank_inertia judged: M = ∂²T/∂θ̇² of the student's T, and the torque problem's own
T; × cos θ wrong; the named mistakes; malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols, t
from lib.problems import loader
from tests.problems.practice.derivations_fourbar import slider_energies

KEY = "slider_crank_inertia"
theta, a, b, m1, m2, m3, sigma = symbols(KEY)
W = theta.diff(t)


def inertia(spin=True):
    T = slider_energies(KEY, spin)[0]
    return sp.diff(T, W, 2).subs(W, 0)


def test_right_in_any_form():
    assert grade(KEY, {"M": inertia()}).verdict == "correct"


def test_the_torque_problems_T_is_half_M_theta_dot_squared():
    torque = loader.load("slider_crank_torque").system.T
    assert grade(KEY, sp.diff(torque, torque.atoms(sp.Derivative).pop(), 2)).verdict == \
        "correct"


def test_a_value_multiplied_by_cos_theta_is_wrong():
    assert grade(KEY, sp.cos(theta) * inertia()).verdict == "wrong"


def test_the_mistakes_are_named():
    assert grade(KEY, inertia(spin=False)).mistakes == (f"{KEY}.rod_spin",)
    about_centre = inertia() - m1 * a**2 / 4
    assert grade(KEY, about_centre).mistakes == (f"{KEY}.crank_about_centre",)


def test_malformed():
    assert grade(KEY, [inertia(), inertia()]).verdict == "wrong"
