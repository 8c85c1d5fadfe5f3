"""The three judges of the problem kinds on small cases (each problem's own tests are under
tests/problems/practice/)."""

import sympy as sp

from lib.grading import practice, problem_kinds
from lib.grading.checks import grade
from tests.problems.practice.derivations import cart_cartesian, double_pendulum

DATA = practice.load()


def test_motion_adds_the_constraint_and_names_the_convention():
    result = problem_kinds.grade_motion("cart_pendulum_cartesian", cart_cartesian(scale=2), DATA)
    assert result.verdict == "correct" and "c̈ = 0, was added" in result.feedback
    assert "0.5 times" in result.feedback


def test_quantities_credit_each_quantity_and_note_ignored_keys():
    F_O, F_A = double_pendulum()
    result = grade("double_pendulum_pins", {"F_O": F_O, "F_A": F_A, "tau": 0})
    assert result.points == 12 and "Ignored keys" in result.feedback
    result = grade("double_pendulum_pins", {"F_O": 2 * F_O, "F_A": F_A})
    assert result.points == 6 and "F_O: differs" in result.feedback


def test_quantities_refuse_an_unsolved_value():
    *_, Fox, _Foy, _Fax, _Fay, _tau1, _tau2 = practice.symbols("double_pendulum_pins")
    _F_O, F_A = double_pendulum()
    result = grade("double_pendulum_pins", {"F_O": (Fox, 0), "F_A": F_A})
    assert "still contains the unknowns F_Ox" in result.feedback


def test_equivalence_needs_a_dict():
    assert "expected a dict" in grade("cart_pendulum_equivalence", sp.Integer(1)).feedback
