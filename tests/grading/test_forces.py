"""Part 2b judged (lib.grading.forces): the torque and the pin forces credited one by one, keys
matched by spelling, a pin force of the opposite sign named with the pin's meaning, the
inertia model that gives the most chosen. The corpus (test_checks) grades whole answers; these
tests look at the steps."""

import numpy as np
import pytest
import sympy as sp

from lib.grading import checks, forces
from lib.grading.feedback import Wrong
from lib.symbols import fourbar
from tests.grading.corpus.answers import answer_of

FINGERPRINTS = checks.load_fingerprints()



def solved():
    """A correct answer in the mapping form."""
    return dict(answer_of("2b: solved: the mapping form (tuple, Matrix and list pairs)"))


def test_keys_are_matched_by_spelling_and_pin_forces_may_be_two_keys():
    answer = {"τ": 1, "FO": 2, "f_a": 3, sp.Symbol("F_C"): 4, "F_Bx": 5, "F_By": 6,
              "comment": 7}
    found, extra = forces._quantities_of(answer)
    assert {q: v for q, (_, v) in found.items()} == {"tau": 1, "F_O": 2, "F_A": 3, "F_C": 4,
                                                      "F_B": (5, 6)}
    assert found["F_B"][0] == "'F_Bx' and 'F_By'"
    assert extra == ["comment"]
    found, _ = forces._quantities_of({fourbar.tau: 1})
    assert found["tau"][1] == 1


@pytest.mark.parametrize("pair", [(1, 2), [1, 2], [[1], [2]], sp.Matrix([1, 2]),
                                  sp.Matrix([[1, 2]]), np.array([1.0, 2.0]),
                                  np.array([[1.0], [2.0]])])
def test_a_pin_force_may_be_any_pair(pair):
    assert [float(x) for x in forces._pair(pair, "F")] == [1.0, 2.0]


@pytest.mark.parametrize("pair", [(1, 2, 3), 5, "Fx, Fy", sp.Matrix([[1, 2], [3, 4]]),
                                  np.zeros(3)])
def test_anything_else_is_not_a_pair(pair):
    with pytest.raises(Wrong, match="expected a pair"):
        forces._pair(pair, "F")


def test_each_quantity_costs_only_its_own_points():
    answer = solved()
    result = forces.grade_2b(answer, FINGERPRINTS)
    assert (result.verdict, result.points) == ("correct", 20)
    answer["tau"] = "τ"
    result = forces.grade_2b(answer, FINGERPRINTS)
    assert (result.verdict, result.points) == ("wrong", 12)
    assert "τ: 0 — answer_2b['tau'] is str 'τ'" in result.feedback
    del answer["tau"]
    answer["F_C"] = (fourbar.F_Cx, 0)
    result = forces.grade_2b(answer, FINGERPRINTS)
    assert result.points == 9 and "still contains the unknowns F_Cx" in result.feedback


def test_an_ignored_key_costs_nothing_and_is_noted():
    answer = solved() | {"note": 0}
    result = forces.grade_2b(answer, FINGERPRINTS)
    assert (result.verdict, result.points) == ("correct", 20)
    assert "(Ignored keys, which name no quantity of 2b: note.)" in result.feedback


def test_a_pin_force_of_the_opposite_sign_is_named_with_the_pin_s_meaning():
    answer = solved()
    answer["F_B"] = tuple(-x for x in forces._pair(answer["F_B"], "F_B"))
    result = forces.grade_2b(answer, FINGERPRINTS)
    assert (result.points, result.mistakes) == (17, ("2b.pin_sign",))
    assert "F_Bx, F_By have the opposite sign: F_B is the force of link 2 on link 3" in \
        result.feedback


def test_the_inertia_model_that_gives_the_most_is_chosen():
    result = forces.grade_2b(answer_of("2b: uniform slender rods substituted"), FINGERPRINTS)
    assert (result.verdict, result.points) == ("correct", 20)
    assert "Uniform slender rods" in result.feedback
    result = forces.grade_2b(answer_of("2b: point masses (I_i = 0)"), FINGERPRINTS)
    assert (result.verdict, result.points) == ("correct", 20)
    assert "Point-mass links" in result.feedback


def test_equations_that_leave_out_a_link_cost_its_pin_forces_and_are_counted():
    result = forces.grade_2b(answer_of("2b: the rocker's equations missing (six equations)"),
                             FINGERPRINTS)
    assert result.points == 0
    assert "(6 equations: the three links give nine)" in result.feedback
