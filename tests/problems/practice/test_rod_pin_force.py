"""rod_pin_force judged: right as a pair and as components, equations × cos θ refused with the
state named, the named mistakes, malformed; the reference at rest."""

import numpy as np
import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from lib.problems import loader, reference
from tests.problems.practice.derivations_exercise1 import rod_pin

KEY = "rod_pin_force"
F_O = rod_pin()


def test_right_in_any_form():
    assert grade(KEY, {"F_O": tuple(F_O)}).points == 8
    assert grade(KEY, {"F_Ox": F_O[0], "F_Oy": sp.expand(F_O[1])}).verdict == "correct"


def test_equations_multiplied_by_cos_theta_are_refused():
    theta, _m, _l, _g, Fox, Foy, _tau = symbols(KEY)
    eqs = [sp.Eq(sp.cos(theta) * Fox, sp.cos(theta) * F_O[0]), sp.Eq(Foy, F_O[1])]
    result = grade(KEY, eqs)
    assert result.verdict == "wrong" and "θ = π/2" in result.feedback


def test_the_mistakes_are_named():
    assert grade(KEY, {"F_O": tuple(rod_pin(arm=1))}).mistakes == (f"{KEY}.centre_at_end",)
    assert grade(KEY, {"F_O": tuple(rod_pin(gravity=-1))}).mistakes == (f"{KEY}.gravity_sign",)


def test_malformed():
    assert "pair" in grade(KEY, {"F_O": 3}).feedback


def test_at_rest_the_pin_holds_the_weight():
    problem = loader.load(KEY)
    P = reference.points(problem, np.random.default_rng(3), 4)
    P["theta_dot"][:], P["theta_ddot"][:] = 0.0, 0.0
    v = reference.values(problem, P)
    np.testing.assert_allclose(v["F_Oy"], P["m"] * P["g"], rtol=1e-12)
    np.testing.assert_allclose(v["F_Ox"], 0, atol=1e-12)
