"""double_pendulum_pins judged: right as pairs and as components, × cos θ1 as equations
refused, the named mistakes (per quantity), malformed; the reference's F_A against rod 2's
force balance."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from tests.problems.practice.derivations import double_pendulum

KEY = "double_pendulum_pins"
F_O, F_A = double_pendulum()


def test_right_in_any_form():
    assert grade(KEY, {"F_O": F_O, "F_A": F_A}).points == 12
    assert grade(KEY, {"F_Ox": F_O[0], "F_Oy": F_O[1], "FA": tuple(F_A)}).verdict == "correct"


def test_equations_multiplied_by_cos_theta1_are_refused():
    th1, *_, Fox, Foy, Fax, Fay, _, _ = symbols(KEY)
    eqs = [sp.Eq(Fax, F_A[0]), sp.Eq(Fay, F_A[1]), sp.Eq(Fox, F_O[0]),
           sp.Eq(sp.cos(th1) * Foy, sp.cos(th1) * F_O[1])]
    result = grade(KEY, eqs)
    assert result.verdict == "wrong" and "θ1 = π/2" in result.feedback


def test_the_mistakes_are_named():
    result = grade(KEY, {"F_O": F_O, "F_A": -F_A})
    assert result.mistakes == (f"{KEY}.joint_sign",) and result.points == 6
    assert grade(KEY, dict(zip(("F_O", "F_A"), double_pendulum(-1), strict=False))).mistakes == \
        (f"{KEY}.gravity_sign",)


def test_malformed():
    result = grade(KEY, {"F_O": F_O, "F_A": 3})
    assert result.points == 6 and "pair" in result.feedback
