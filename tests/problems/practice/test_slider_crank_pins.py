"""slider_crank_pins judged: the nine equations and the solved dict; the reference's τ equals
the Euler–Lagrange τ of slider_crank_torque (the same bodies) at the same points; a × cos θ
equation refused; the named mistake; malformed."""

import numpy as np
import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from lib.problems import lagrange, loader, newton_euler, reference
from tests.problems.practice.derivations import slider_pins_equations

KEY = "slider_crank_pins"
EQS = slider_pins_equations()


def test_right_as_equations():
    assert grade(KEY, EQS).verdict == "correct"


def test_an_equation_multiplied_by_cos_theta_is_refused():
    theta = symbols(KEY)[0]
    result = grade(KEY, [*EQS[:-1], sp.cos(theta) * EQS[-1]])
    assert result.verdict == "wrong" and "θ = π/2" in result.feedback


def test_the_mistake_is_named():
    s = symbols(KEY)
    Fax, Fay = s[11], s[12]
    flipped = [e.xreplace({Fax: -Fax, Fay: -Fay}) for e in EQS]
    result = grade(KEY, flipped)
    assert result.mistakes == (f"{KEY}.joint_sign",) and result.points == 12


def test_malformed():
    assert "contains none of the unknowns" in grade(KEY, [symbols(KEY)[0]]).feedback


def test_newton_euler_torque_equals_euler_lagrange_torque():
    pins, torque = loader.load(KEY), loader.load("slider_crank_torque")
    P = reference.points(torque, np.random.default_rng(3), 20)
    ne = newton_euler.solve(pins.system, pins.symbols, P)["tau"]
    el = lagrange.inverse(torque.system, torque.symbols, P, [torque.symbols.tau])["tau"]
    np.testing.assert_allclose(ne, el, rtol=1e-10, atol=1e-10)
