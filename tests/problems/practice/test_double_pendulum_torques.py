"""double_pendulum_torques judged: Euler–Lagrange's torques accepted (the equivalence), as
values and as equations; equations × cos θ1 refused with the state named; the named mistakes;
malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from tests.problems.practice.derivations_exercise1 import double_pendulum_torques

KEY = "double_pendulum_torques"
TAU = double_pendulum_torques()


def test_right_in_any_form():
    assert grade(KEY, TAU).points == 12
    *_, tau1, tau2 = symbols(KEY)
    eqs = [sp.Eq(tau1 - tau2, TAU["tau1"] - TAU["tau2"]), sp.Eq(tau2, TAU["tau2"])]
    assert grade(KEY, eqs).verdict == "correct"


def test_equations_multiplied_by_cos_theta1_are_refused():
    th1, *_, tau1, tau2 = symbols(KEY)
    eqs = [sp.Eq(sp.cos(th1) * tau1, sp.cos(th1) * TAU["tau1"]), sp.Eq(tau2, TAU["tau2"])]
    result = grade(KEY, eqs)
    assert result.verdict == "wrong" and "θ1 = π/2" in result.feedback


def test_the_mistakes_are_named():
    result = grade(KEY, double_pendulum_torques(reaction=False))
    assert result.mistakes == (f"{KEY}.no_reaction",) and result.points == 6


def test_malformed():
    assert grade(KEY, {"tau1": TAU["tau1"]}).verdict == "wrong"
